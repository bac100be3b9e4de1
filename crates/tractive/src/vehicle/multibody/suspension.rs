//! Suspension elements: springs, dampers and stops between two bodies at one point.
//!
//! An element joins body A to body B at the point P (vehicle axes: x forward from the vehicle
//! centre, y left, z above the rail). Its deflection d is the displacement of B's attachment
//! point relative to A's, in A's frame axes:
//! ```text
//! d = T_AB + (I + [Δ]×)(c_B + r_B + p_B + θ_B × p_B) − (c_A + r_A + p_A + θ_A × p_A),
//! ```
//! with c = (0, 0, h) a body's nominal centre in its own frame, p = P − (x_c, 0, h) the
//! attachment arm, r and θ the body's coordinates and (T_AB, Δ) frame B seen from frame A; on
//! straight track d vanishes in the nominal position. Its rate, with both frames moving at v,
//! ```text
//! ḋ = v (T′_AB + Δ′ × ρ_B) + (I + [Δ]×)(ṙ_B + θ̇_B × p_B) − ṙ_A − θ̇_A × p_A,
//! ```
//! ρ_B = c_B + r_B + p_B + θ_B × p_B the attachment in B's frame.
//! The force on B is f = f₀ − K d − C ḋ − F_stop(d_y) (f₀ the static preload), the moment
//! m = m₀ − K_θ (θ_B + Δ − θ_A) − C_θ (θ̇_B + vΔ′ − θ̇_A); A receives −f and −m, B takes f
//! and m turned into its own axes, (I − \[Δ\]×)f. Both take the force at B's attachment
//! point (see [`super::vehicle`]), so the pair exerts no net couple.

use nalgebra::Vector3;

use super::body::{BodyKind, BodyState, RigidBody};
use super::bump_stop::BumpStop;
use super::track_frame::RelativeFrame;

/// One suspension element.
#[derive(Debug, Clone, PartialEq)]
pub struct Suspension {
    /// Name, for signals and messages.
    pub name: String,
    /// Index of body A.
    pub body_a: usize,
    /// Index of body B.
    pub body_b: usize,
    /// Attachment point P, vehicle axes (m).
    pub point: Vector3<f64>,
    /// Spring stiffness along x, y, z of A's frame (N/m).
    pub stiffness: Vector3<f64>,
    /// Viscous damping along x, y, z (N·s/m).
    pub damping: Vector3<f64>,
    /// Rotational stiffness about x, y, z (N·m/rad).
    pub rotational_stiffness: Vector3<f64>,
    /// Rotational damping about x, y, z (N·m·s/rad).
    pub rotational_damping: Vector3<f64>,
    /// Lateral stop, if fitted.
    pub bump_stop: Option<BumpStop>,
    /// Static preload f₀ on B (N), set by the static equilibrium.
    pub preload: Vector3<f64>,
    /// Static preload moment m₀ on B (N·m), set by the static equilibrium.
    pub moment_preload: Vector3<f64>,
}

/// What an element does at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ElementLoad {
    /// Deflection d (m).
    pub deflection: Vector3<f64>,
    /// Relative rotation θ_B + Δ − θ_A (rad).
    pub rotation: Vector3<f64>,
    /// Force on B in A's frame axes (N).
    pub force: Vector3<f64>,
    /// Moment on B (N·m).
    pub moment: Vector3<f64>,
    /// Power dissipated in the dampers, C ḋ·ḋ + C_θ ω·ω (W, ≥ 0).
    pub dissipation: f64,
    /// Power flowing into the springs and stops, (−f_spring)·ḋ (W).
    pub storage_rate: f64,
}

/// Where an element sits on its two bodies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Attachment {
    /// Arm of the point from A's centre, p_A (m).
    pub arm_a: Vector3<f64>,
    /// Arm of the point from B's centre, p_B (m).
    pub arm_b: Vector3<f64>,
    /// Nominal centre of B in its own frame, c_B (m).
    pub centre_b: Vector3<f64>,
    /// Nominal centre of A in its own frame, c_A (m).
    pub centre_a: Vector3<f64>,
}

impl Suspension {
    /// The arms and nominal centres of the element on `bodies`.
    pub fn attachment(&self, bodies: &[RigidBody]) -> Attachment {
        let (a, b) = (&bodies[self.body_a], &bodies[self.body_b]);
        Attachment {
            arm_a: self.point - a.centre,
            arm_b: self.point - b.centre,
            centre_a: Vector3::new(0.0, 0.0, a.centre.z),
            centre_b: Vector3::new(0.0, 0.0, b.centre.z),
        }
    }

    /// Force and moment on B at the states of A and B, frame B seen from A as `frames`, the
    /// frames moving at `v` (m/s); see the module docs for the equations.
    #[allow(clippy::too_many_arguments)]
    pub fn load(
        &self,
        at: &Attachment,
        kinds: (BodyKind, BodyKind),
        a: &BodyState,
        b: &BodyState,
        frames: &RelativeFrame,
        v: f64,
    ) -> ElementLoad {
        let (theta_a, theta_b) = (a.rotation(kinds.0), b.rotation(kinds.1));
        let (omega_a, omega_b) = (a.angular_velocity(kinds.0), b.angular_velocity(kinds.1));
        let in_b = at.centre_b + b.translation() + at.arm_b + theta_b.cross(&at.arm_b);
        let in_a = at.centre_a + a.translation() + at.arm_a + theta_a.cross(&at.arm_a);
        let deflection = frames.translation + in_b + frames.rotation.cross(&in_b) - in_a;
        let moving_b = b.velocity() + omega_b.cross(&at.arm_b);
        let rate = (frames.translation_rate + frames.rotation_rate.cross(&in_b)) * v
            + moving_b
            + frames.rotation.cross(&moving_b)
            - a.velocity()
            - omega_a.cross(&at.arm_a);
        let rotation = theta_b + frames.rotation - theta_a;
        let spin = omega_b + frames.rotation_rate * v - omega_a;
        let stop = self
            .bump_stop
            .as_ref()
            .map_or(0.0, |s| s.force(deflection.y).0);
        let spring = self.stiffness.component_mul(&deflection) + Vector3::new(0.0, stop, 0.0);
        let damper = self.damping.component_mul(&rate);
        let turn_spring = self.rotational_stiffness.component_mul(&rotation);
        let turn_damper = self.rotational_damping.component_mul(&spin);
        ElementLoad {
            deflection,
            rotation,
            force: self.preload - spring - damper,
            moment: self.moment_preload - turn_spring - turn_damper,
            dissipation: damper.dot(&rate) + turn_damper.dot(&spin),
            storage_rate: (spring - self.preload).dot(&rate)
                + (turn_spring - self.moment_preload).dot(&spin),
        }
    }

    /// Potential energy of the springs and stops at deflection d and rotation θ,
    /// ½ d·K d − f₀·d + ∫F_stop + ½ θ·K_θ θ − m₀·θ (J).
    pub fn potential_energy(&self, load: &ElementLoad) -> f64 {
        let d = &load.deflection;
        let stop = self.bump_stop.as_ref().map_or(0.0, |s| s.energy(d.y));
        0.5 * d.dot(&self.stiffness.component_mul(d)) - self.preload.dot(d)
            + stop
            + 0.5
                * load
                    .rotation
                    .dot(&self.rotational_stiffness.component_mul(&load.rotation))
            - self.moment_preload.dot(&load.rotation)
    }
}
