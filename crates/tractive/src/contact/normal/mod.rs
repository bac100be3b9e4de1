//! Normal wheel–rail contact: Hertz's elliptic contact, the semi-Hertzian (non-elliptic) patch
//! by virtual penetration, the pressure of either sampled on a grid and the hysteresis-damped
//! normal force.

pub mod choice;
pub mod damping;
pub mod elliptic;
pub mod hertz;
pub mod pressure_grid;
pub mod semi_hertz;

pub use hertz::{HertzEllipse, HertzError};

/// Linear-elastic isotropic material of a contacting body (wheel and rail are taken identical).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Shear modulus G (Pa).
    pub shear_modulus: f64,
    /// Poisson ratio ν (-).
    pub poisson_ratio: f64,
}

impl Material {
    /// Wheel and rail steel: G = 82 GPa, ν = 0.28 \[pub\].
    pub const fn steel() -> Self {
        Self {
            shear_modulus: 82.0e9,
            poisson_ratio: 0.28,
        }
    }

    /// Young's modulus E = 2G(1 + ν) (Pa).
    pub fn young_modulus(&self) -> f64 {
        2.0 * self.shear_modulus * (1.0 + self.poisson_ratio)
    }

    /// Contact modulus E* of two bodies of this material, 1/E* = 2(1 − ν²)/E, i.e. E* = G/(1 − ν) (Pa).
    pub fn contact_modulus(&self) -> f64 {
        self.shear_modulus / (1.0 - self.poisson_ratio)
    }
}
