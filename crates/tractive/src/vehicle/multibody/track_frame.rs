//! Track-following frames: where the frame of a body sits on the track, how one frame lies
//! in another, and the accelerations a moving frame adds to the bodies that ride in it.
//!
//! A frame at chainage σ has its origin on the track centre line in the top-of-rail plane,
//! x along the centre line, y left and z up, rolled about x by the cant angle φ_t(σ) (positive
//! lifting the left rail). The centre line turns with curvature κ(σ) (positive to the left):
//! its heading is H(σ) = ∫κ dσ and its plan position P(σ) = ∫(cos H, sin H) dσ. Gradient only
//! tilts gravity along the track; the frame itself stays level along x.

use nalgebra::Vector3;

use crate::track::geometry::TrackGeometry;
use crate::track::irregularity::Irregularity;
use crate::track::GRAVITY;

/// The track at one chainage, as the frames need it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FramePoint {
    /// Curvature κ, positive to the left (1/m).
    pub curvature: f64,
    /// dκ/dσ (1/m²).
    pub curvature_rate: f64,
    /// Cant angle φ_t, roll of the track plane positive lifting the left rail (rad).
    pub cant_angle: f64,
    /// dφ_t/dσ (rad/m).
    pub cant_rate: f64,
    /// Gradient, rise per length (-).
    pub gradient: f64,
    /// Heading H of the centre line (rad).
    pub heading: f64,
    /// Plan position P of the centre line (m).
    pub position: [f64; 2],
    /// Irregularities of the rails relative to this frame, and their σ-derivatives.
    pub irregularity: Irregularity,
}

/// A track as the multibody vehicle reads it: the frame at any chainage.
pub trait TrackLine {
    /// The track at chainage `s` (m); continuous in s.
    fn at(&self, s: f64) -> FramePoint;
}

impl TrackLine for TrackGeometry {
    fn at(&self, s: f64) -> FramePoint {
        let p = TrackGeometry::at(self, s);
        FramePoint {
            curvature: p.curvature,
            curvature_rate: p.curvature_rate,
            cant_angle: p.cant_angle,
            cant_rate: p.cant_rate,
            gradient: p.gradient,
            heading: p.heading,
            position: p.position,
            irregularity: p.irregularity,
        }
    }
}

/// Straight level track.
#[derive(Debug, Clone, Copy, Default)]
pub struct StraightTrack;

impl TrackLine for StraightTrack {
    fn at(&self, s: f64) -> FramePoint {
        FramePoint {
            position: [s, 0.0],
            ..FramePoint::default()
        }
    }
}

/// A circular curve of constant curvature κ and cant φ_t from chainage 0 on (for steady
/// curving; before 0 the same curve continues).
#[derive(Debug, Clone, Copy)]
pub struct SteadyCurve {
    /// Curvature κ (1/m), positive to the left.
    pub curvature: f64,
    /// Cant angle φ_t (rad).
    pub cant_angle: f64,
}

impl TrackLine for SteadyCurve {
    /// Heading κσ and plan position (sin κσ, 1 − cos κσ)/κ of the circle.
    fn at(&self, s: f64) -> FramePoint {
        let k = self.curvature;
        let heading = k * s;
        let position = if k == 0.0 {
            [s, 0.0]
        } else {
            [heading.sin() / k, (1.0 - heading.cos()) / k]
        };
        FramePoint {
            curvature: k,
            cant_angle: self.cant_angle,
            heading,
            position,
            ..FramePoint::default()
        }
    }
}

/// Frame B seen from frame A, to first order in the relative angles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelativeFrame {
    /// Origin of B in A's axes, T (m).
    pub translation: Vector3<f64>,
    /// Small rotation Δ of B's axes relative to A's: R_AB ≈ I + \[Δ\]× (rad).
    pub rotation: Vector3<f64>,
    /// dT/dσ while both frames move along the track together (-).
    pub translation_rate: Vector3<f64>,
    /// dΔ/dσ (rad/m).
    pub rotation_rate: Vector3<f64>,
}

impl RelativeFrame {
    /// B from A: u = R(−H_A)(P_B − P_A), T = (u_x, u_y cos φ_A, −u_y sin φ_A),
    /// Δ = (φ_B − φ_A, ΔH sin φ_A, ΔH cos φ_A) with ΔH = H_B − H_A; and their σ-derivatives.
    pub fn between(a: &FramePoint, b: &FramePoint) -> RelativeFrame {
        let (sh, ch) = a.heading.sin_cos();
        let (dx, dy) = (b.position[0] - a.position[0], b.position[1] - a.position[1]);
        let (ux, uy) = (ch * dx + sh * dy, -sh * dx + ch * dy);
        let turn = b.heading - a.heading;
        let (st, ct) = turn.sin_cos();
        let dux = ct - 1.0 + a.curvature * uy;
        let duy = st - a.curvature * ux;
        let (sa, ca) = a.cant_angle.sin_cos();
        let cant_rate = a.cant_rate;
        let turn_rate = b.curvature - a.curvature;
        RelativeFrame {
            translation: Vector3::new(ux, uy * ca, -uy * sa),
            rotation: Vector3::new(b.cant_angle - a.cant_angle, turn * sa, turn * ca),
            translation_rate: Vector3::new(
                dux,
                duy * ca - uy * sa * cant_rate,
                -duy * sa - uy * ca * cant_rate,
            ),
            rotation_rate: Vector3::new(
                b.cant_rate - a.cant_rate,
                turn_rate * sa + turn * ca * cant_rate,
                turn_rate * ca - turn * sa * cant_rate,
            ),
        }
    }
}

/// What a frame moving along the track at speed v adds to the bodies that ride in it.
///
/// The frame turns at ω_f = v τ with τ = (φ_t′, κ sin φ_t, κ cos φ_t) (frame axes), so its
/// angular acceleration is α_f = v̇ τ + v² (κ′ (0, sin φ_t, cos φ_t) + κ φ_t′ (0, cos φ_t,
/// −sin φ_t)) (the cant's second derivative, non-zero only at the ends of linear ramps, is
/// left out), and its origin accelerates at a_O = (v̇, v² κ cos φ_t, −v² κ sin φ_t).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameMotion {
    /// Turning rate per unit speed τ (rad/m).
    turn: Vector3<f64>,
    /// Angular velocity ω_f = v τ (rad/s).
    pub angular_velocity: Vector3<f64>,
    /// The part of α_f independent of v̇, v² (κ′ (0, sin φ_t, cos φ_t) + κ φ_t′ (0, cos φ_t,
    /// −sin φ_t)) (rad/s²).
    steady_angular_acceleration: Vector3<f64>,
    /// The part of a_O independent of v̇, (0, v² κ cos φ_t, −v² κ sin φ_t) (m/s²).
    steady_origin_acceleration: Vector3<f64>,
    /// Gravity g_f = g (−i, −sin φ_t, −cos φ_t), i the gradient (small-slope, as the
    /// longitudinal model's gradient resistance m·g·i), frame axes (m/s²).
    pub gravity: Vector3<f64>,
}

impl FrameMotion {
    /// The motion of the frame at `point` travelling at v (m/s).
    pub fn of(point: &FramePoint, v: f64) -> FrameMotion {
        let (s, c) = point.cant_angle.sin_cos();
        let k = point.curvature;
        let turn = Vector3::new(point.cant_rate, k * s, k * c);
        FrameMotion {
            turn,
            angular_velocity: turn * v,
            steady_angular_acceleration: (Vector3::new(0.0, s, c) * point.curvature_rate
                + Vector3::new(0.0, c, -s) * (k * point.cant_rate))
                * (v * v),
            steady_origin_acceleration: Vector3::new(0.0, v * v * k * c, -v * v * k * s),
            gravity: Vector3::new(-point.gradient, -s, -c) * GRAVITY,
        }
    }

    /// Angular acceleration α_f at v̇ (m/s²) (rad/s²).
    pub fn angular_acceleration(&self, v_dot: f64) -> Vector3<f64> {
        self.steady_angular_acceleration + self.turn * v_dot
    }

    /// Acceleration a body's own coordinates leave out, a_O + α_f × ρ + ω_f × (ω_f × ρ) +
    /// 2 ω_f × ρ̇ for its centre at ρ (frame axes, nominal height included) moving at ρ̇
    /// relative to the frame, without the v̇ along x of the origin, which the reference
    /// carries (m/s²).
    pub fn transport_acceleration(
        &self,
        rho: &Vector3<f64>,
        rho_dot: &Vector3<f64>,
        v_dot: f64,
    ) -> Vector3<f64> {
        let w = &self.angular_velocity;
        self.steady_origin_acceleration
            + self.angular_acceleration(v_dot).cross(rho)
            + w.cross(&w.cross(rho))
            + 2.0 * w.cross(rho_dot)
    }

    /// Velocity of a centre at ρ moving at ρ̇ relative to the frame, whose origin runs at v
    /// along x: v e_x + ω_f × ρ + ρ̇ (frame axes, m/s).
    pub fn absolute_velocity(
        &self,
        v: f64,
        rho: &Vector3<f64>,
        rho_dot: &Vector3<f64>,
    ) -> Vector3<f64> {
        Vector3::new(v, 0.0, 0.0) + self.angular_velocity.cross(rho) + rho_dot
    }

    /// ∂(transport acceleration)/∂v̇ = τ × ρ (s²/m · m/s² = -).
    pub fn transport_per_acceleration(&self, rho: &Vector3<f64>) -> Vector3<f64> {
        self.turn.cross(rho)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_on_a_circle_sit_on_its_chord_and_turn_by_its_angle() {
        let curve = SteadyCurve {
            curvature: 1.0 / 300.0,
            cant_angle: 0.0,
        };
        let (a, b) = (curve.at(100.0), curve.at(110.0));
        let rel = RelativeFrame::between(&a, &b);
        let angle: f64 = 10.0 / 300.0;
        // Chord of length 2R sin(θ/2), at θ/2 to A's tangent.
        let chord = 2.0 * 300.0 * (0.5 * angle).sin();
        assert!((rel.translation.x - chord * (0.5 * angle).cos()).abs() < 1e-12);
        assert!((rel.translation.y - chord * (0.5 * angle).sin()).abs() < 1e-12);
        assert!((rel.rotation.z - angle).abs() < 1e-15);
        // On a circle the relative frame does not change as both move on.
        assert!(rel.translation_rate.norm() < 1e-15 && rel.rotation_rate.norm() < 1e-15);
    }

    #[test]
    fn relative_frame_rates_are_the_derivatives_of_the_relative_frame() {
        // A clothoid-like track: κ = c σ, cant growing linearly; heading and position by quadrature.
        struct Ramp;
        impl TrackLine for Ramp {
            fn at(&self, s: f64) -> FramePoint {
                let c = 1e-4;
                let n = 2000;
                let h = s / n as f64;
                let (mut x, mut y) = (0.0, 0.0);
                for i in 0..n {
                    let m = (i as f64 + 0.5) * h;
                    let heading = 0.5 * c * m * m;
                    x += h * heading.cos();
                    y += h * heading.sin();
                }
                FramePoint {
                    curvature: c * s,
                    curvature_rate: c,
                    cant_angle: -2e-3 * s,
                    cant_rate: -2e-3,
                    gradient: 0.0,
                    heading: 0.5 * c * s * s,
                    position: [x, y],
                    ..FramePoint::default()
                }
            }
        }
        let (sa, sb, ds) = (20.0, 24.0, 1e-3);
        let rel = |d: f64| RelativeFrame::between(&Ramp.at(sa + d), &Ramp.at(sb + d));
        let r = rel(0.0);
        let fd_t = (rel(ds).translation - rel(-ds).translation) / (2.0 * ds);
        let fd_r = (rel(ds).rotation - rel(-ds).rotation) / (2.0 * ds);
        assert!(
            (fd_t - r.translation_rate).norm() < 1e-6,
            "{fd_t} vs {}",
            r.translation_rate
        );
        assert!(
            (fd_r - r.rotation_rate).norm() < 1e-6,
            "{fd_r} vs {}",
            r.rotation_rate
        );
    }

    #[test]
    fn a_body_at_rest_in_a_curve_feels_the_centripetal_acceleration() {
        let curve = SteadyCurve {
            curvature: 1.0 / 500.0,
            cant_angle: 0.0,
        };
        let motion = FrameMotion::of(&curve.at(0.0), 20.0);
        let a = motion.transport_acceleration(&Vector3::zeros(), &Vector3::zeros(), 0.0);
        assert!((a.y - 400.0 / 500.0).abs() < 1e-12 && a.x.abs() < 1e-15);
    }
}
