//! Creepages (normalised slip velocities) of the wheel relative to the rail.
//!
//! # Regularisation at standstill
//! The classical reference speed is the mean rolling speed (v + ωr)/2, which vanishes at
//! standstill and makes the creepage (v − ωr)/V_ref infinite or undefined when a locomotive
//! starts or a wheel locks at low speed. Here V_ref = √(((v + ωr)/2)² + v_reg²) with a small
//! regularisation speed v_reg > 0 (typically 0.01–0.1 m/s): V_ref never vanishes, the creepage
//! stays finite and tends to the slip velocity over v_reg at standstill, and above a few v_reg it
//! equals the classical creepage to second order in v_reg/V. Because the creepage is formed
//! by dividing the true slip velocity by this same V_ref, creepage × V_ref reproduces the slip
//! velocity v − ωr exactly, so friction laws depending on slip velocity and the frictional power
//! are not distorted by the regularisation. The creep-force laws are linear in creepage for small
//! creepage, so near standstill the force behaves like a stiff viscous law F ∝ slip/v_reg
//! instead of jumping between ±μN.

/// Creepages of the wheel relative to the rail (see the module conventions of `tangential`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Creepage {
    /// Longitudinal creepage ξ (-).
    pub longitudinal: f64,
    /// Lateral creepage η (-).
    pub lateral: f64,
    /// Spin creepage φ (1/m).
    pub spin: f64,
}

impl Creepage {
    /// Creepages ξ (-), η (-) and spin φ (1/m).
    pub const fn new(longitudinal: f64, lateral: f64, spin: f64) -> Self {
        Self {
            longitudinal,
            lateral,
            spin,
        }
    }

    /// Creepages from the slip velocities of the wheel relative to the rail at the contact:
    /// ξ = w_x/V_ref, η = w_y/V_ref, φ = Ω_z/V_ref (Kalker 1990 definition; m/s, m/s, rad/s).
    ///
    /// `reference_speed` must be positive, as [`reference_speed`] guarantees for v_reg ≠ 0.
    pub fn from_contact_velocities(
        slip_x: f64,
        slip_y: f64,
        spin_angular_velocity: f64,
        reference_speed: f64,
    ) -> Self {
        Self {
            longitudinal: slip_x / reference_speed,
            lateral: slip_y / reference_speed,
            spin: spin_angular_velocity / reference_speed,
        }
    }

    /// Resultant translational creepage √(ξ² + η²) (-).
    pub fn translational_magnitude(&self) -> f64 {
        self.longitudinal.hypot(self.lateral)
    }
}

/// Regularised reference speed V_ref = √(((v + ωr)/2)² + v_reg²) (m/s; see module docs).
pub fn reference_speed(
    vehicle_speed: f64,
    circumferential_speed: f64,
    regularisation_speed: f64,
) -> f64 {
    (0.5 * (vehicle_speed + circumferential_speed)).hypot(regularisation_speed)
}

/// Longitudinal creepage ξ = (v − ωr)/V_ref of a wheel in straight rolling, η = φ = 0 (-).
pub fn longitudinal(
    vehicle_speed: f64,
    circumferential_speed: f64,
    regularisation_speed: f64,
) -> Creepage {
    let v_ref = reference_speed(vehicle_speed, circumferential_speed, regularisation_speed);
    Creepage::from_contact_velocities(vehicle_speed - circumferential_speed, 0.0, 0.0, v_ref)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finite_at_standstill() {
        let c = longitudinal(0.0, 0.0, 0.05);
        assert_eq!(c.longitudinal, 0.0);
        // Wheel starting to spin at standstill: finite, slip over v_reg.
        let c = longitudinal(0.0, 0.02, 0.05);
        assert!(c.longitudinal.is_finite());
        let v_ref = reference_speed(0.0, 0.02, 0.05);
        assert!((c.longitudinal - (-0.02 / v_ref)).abs() < 1e-15);
        assert!(c.longitudinal < 0.0, "driving wheel has negative creepage");
    }

    #[test]
    fn slip_velocity_is_exact() {
        for (v, wr) in [
            (0.0, 0.3),
            (10.0, 10.5),
            (30.0, 28.0),
            (0.01, 0.0),
            (-5.0, -5.2),
        ] {
            let v_ref = reference_speed(v, wr, 0.05);
            let c = longitudinal(v, wr, 0.05);
            assert!((c.longitudinal * v_ref - (v - wr)).abs() < 1e-14 * (1.0 + v.abs()));
            assert_eq!(c.lateral, 0.0);
            assert_eq!(c.spin, 0.0);
        }
    }

    #[test]
    fn classical_creepage_at_speed() {
        // At 30 m/s a 1 cm/s regularisation changes the creepage by (v_reg/V)²/2 ≈ 6e-8.
        let c = longitudinal(30.0, 30.3, 0.01);
        let classical = (30.0 - 30.3) / 30.15;
        assert!(((c.longitudinal - classical) / classical).abs() < 1e-7);
    }

    #[test]
    fn contact_velocities_scale_by_reference_speed() {
        let c = Creepage::from_contact_velocities(0.2, -0.1, 0.5, 20.0);
        assert_eq!((c.longitudinal, c.lateral, c.spin), (0.01, -0.005, 0.025));
        assert!((c.translational_magnitude() - 0.01_f64.hypot(0.005)).abs() < 1e-18);
    }
}
