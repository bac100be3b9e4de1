//! Longitudinal adhesion of one wheel on a straight rail, from the contact module's creep law.

use crate::contact::normal::hertz::{HertzEllipse, HertzError};
use crate::contact::normal::Material;
use crate::contact::tangential::creepage;
use crate::contact::tangential::kalker::KalkerCoefficients;
use crate::contact::tangential::polach::{Polach, PolachParams};
use crate::contact::tangential::{friction_power, ContactPatch};

/// The wheel–rail pair of a longitudinal vehicle: one Hertz patch under the static wheel load.
#[derive(Debug, Clone)]
pub struct WheelOnRail {
    patch: ContactPatch,
    coefficients: KalkerCoefficients,
    law: Polach,
    wheel_radius: f64,
    regularisation_speed: f64,
}

/// Contact state of one wheel.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelContact {
    /// Longitudinal creepage ξ = (v − ωr)/V_ref, -.
    pub creepage: f64,
    /// Longitudinal force of the rail on the wheel, forward positive, N.
    pub force: f64,
    /// Frictional power dissipated in the contact, W (≥ 0).
    pub friction_power: f64,
}

impl WheelOnRail {
    /// Hertz patch of a cylindrical tread (radius r) on the rail crown (radius R_c) under load Q.
    pub fn new(
        wheel_load: f64,
        wheel_radius: f64,
        rail_crown_radius: f64,
        params: PolachParams,
        regularisation_speed: f64,
    ) -> Result<Self, HertzError> {
        let material = Material::steel();
        let ellipse = HertzEllipse::from_radii(
            wheel_radius,
            f64::INFINITY,
            rail_crown_radius,
            wheel_load,
            &material,
        )?;
        Ok(WheelOnRail {
            coefficients: KalkerCoefficients::at(ellipse.a / ellipse.b, material.poisson_ratio),
            patch: ContactPatch {
                a: ellipse.a,
                b: ellipse.b,
                normal_force: wheel_load,
            },
            law: Polach { params, material },
            wheel_radius,
            regularisation_speed,
        })
    }

    /// The contact patch (semi-axes and normal force).
    pub fn patch(&self) -> &ContactPatch {
        &self.patch
    }

    /// Creep force of one wheel at vehicle speed v (m/s) and wheel angular velocity ω (rad/s), Polach (1999).
    pub fn contact(&self, vehicle_speed: f64, wheel_speed: f64) -> WheelContact {
        let circumferential = wheel_speed * self.wheel_radius;
        let reference =
            creepage::reference_speed(vehicle_speed, circumferential, self.regularisation_speed);
        let creep =
            creepage::longitudinal(vehicle_speed, circumferential, self.regularisation_speed);
        let forces = self
            .law
            .forces_with(&self.patch, &self.coefficients, &creep, reference);
        WheelContact {
            creepage: creep.longitudinal,
            force: forces.fx,
            friction_power: friction_power(&forces, &creep, reference),
        }
    }
}
