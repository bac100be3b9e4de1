//! Tangential wheel–rail contact: creepages, creep-force laws (Kalker linear, FASTSIM, Polach)
//! and Kalker's exact theory as their reference.
//!
//! # Conventions
//! Contact frame: x along the rolling direction (the direction the wheel travels over the rail),
//! y lateral in the contact plane, z = x × y along the contact normal; the contact centre is the
//! origin and the ellipse semi-axes are `a` (x) and `b` (y).
//!
//! Creepage is the velocity of the wheel's body point at the contact **relative to the rail**,
//! divided by a reference speed: ξ = (v − ωr)/V_ref for a wheel rolling forward at vehicle speed
//! v with circumferential speed ωr, η the lateral slip velocity over V_ref, φ the wheel's angular
//! velocity about z relative to the rail over V_ref (1/m). The rigid slip at a point (x, y) of the
//! patch is then (ξ − φy, η + φx).
//!
//! Forces are those of the rail **on the wheel**: they oppose the slip, so a driving wheel
//! (ωr > v) has ξ < 0 and F_x > 0, a braking wheel has ξ > 0 and F_x < 0. F_x acts along x, F_y
//! along y, M_z about z. With these signs the frictional power −(F_x ξ + F_y η + M_z φ)·V_ref is
//! non-negative for every law.

pub mod choice;
pub mod creepage;
pub mod exact;
pub mod fastsim;
pub mod kalker;
pub mod polach;
#[cfg(test)]
mod reference_checks;
pub mod traction_grid;

pub use creepage::Creepage;

use crate::contact::normal::semi_hertz::PatchStrip;
use crate::contact::normal::HertzEllipse;

/// Contact patch seen by a creep-force law: Hertz semi-axes and the normal force.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactPatch {
    /// Semi-axis along the rolling direction x (m).
    pub a: f64,
    /// Lateral semi-axis along y (m).
    pub b: f64,
    /// Normal force pressing the wheel on the rail (N, ≥ 0).
    pub normal_force: f64,
}

impl ContactPatch {
    /// Patch of a Hertz ellipse carrying `normal_force` (N).
    pub fn from_ellipse(ellipse: &HertzEllipse, normal_force: f64) -> Self {
        Self {
            a: ellipse.a,
            b: ellipse.b,
            normal_force,
        }
    }

    /// True when the patch can carry traction: positive, finite size and normal force.
    fn is_loaded(&self) -> bool {
        self.a > 0.0
            && self.b > 0.0
            && self.normal_force > 0.0
            && self.a.is_finite()
            && self.b.is_finite()
            && self.normal_force.is_finite()
    }
}

/// Tangential contact forces of the rail on the wheel.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CreepForces {
    /// Longitudinal creep force along x (N).
    pub fx: f64,
    /// Lateral creep force along y (N).
    pub fy: f64,
    /// Spin creep moment about the contact normal z (N·m).
    pub mz: f64,
}

impl CreepForces {
    /// Magnitude of the tangential force √(F_x² + F_y²) (N).
    pub fn tangential_magnitude(&self) -> f64 {
        self.fx.hypot(self.fy)
    }
}

/// A non-elliptic patch seen by a creep-force law: its strips, the creepages of each strip and
/// the equivalent ellipse.
#[derive(Debug, Clone, Copy)]
pub struct StripPatch<'a> {
    /// Strips across the patch; `lateral` is the contact-frame y of the strip centre relative
    /// to the patch's reference point (m).
    pub strips: &'a [PatchStrip],
    /// Creepages of each strip (ξ, η, φ at the strip's own point), parallel to `strips`.
    pub creepages: &'a [Creepage],
    /// Equivalent ellipse (same area and lateral extent) carrying the normal force.
    pub equivalent: ContactPatch,
}

impl StripPatch<'_> {
    /// Creepages averaged with the strips' normal forces N_j = w_j p_j πa_j/2 as weights (-, -, 1/m).
    pub fn mean_creepage(&self) -> Creepage {
        let (mut sum, mut xi, mut eta, mut phi) = (0.0, 0.0, 0.0, 0.0);
        for (s, c) in self.strips.iter().zip(self.creepages) {
            let n = s.width * s.peak_pressure * s.half_length;
            sum += n;
            xi += n * c.longitudinal;
            eta += n * c.lateral;
            phi += n * c.spin;
        }
        if sum > 0.0 {
            Creepage::new(xi / sum, eta / sum, phi / sum)
        } else {
            Creepage::new(0.0, 0.0, 0.0)
        }
    }
}

/// A creep-force law: tangential forces from the patch, the creepages and the reference speed.
pub trait CreepForceLaw {
    /// Forces of the rail on the wheel; `reference_speed` V_ref (m/s) turns creepage into slip
    /// velocity (creepage × V_ref) for velocity-dependent friction.
    fn forces(
        &self,
        patch: &ContactPatch,
        creepage: &Creepage,
        reference_speed: f64,
    ) -> CreepForces;

    /// Forces on a non-elliptic patch (N, N, N·m). By default the law's own forces on the
    /// equivalent ellipse at the load-weighted mean creepage (how Polach and Kalker's linear law
    /// are adapted); FASTSIM works strip by strip instead.
    fn strip_forces(&self, patch: &StripPatch, reference_speed: f64) -> CreepForces {
        self.forces(&patch.equivalent, &patch.mean_creepage(), reference_speed)
    }
}

/// Frictional power dissipated in the contact, P = −(F_x ξ + F_y η + M_z φ)·V_ref (W, ≥ 0).
pub fn friction_power(forces: &CreepForces, creepage: &Creepage, reference_speed: f64) -> f64 {
    -(forces.fx * creepage.longitudinal + forces.fy * creepage.lateral + forces.mz * creepage.spin)
        * reference_speed
}
