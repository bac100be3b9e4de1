//! The drive between motor and wheelset: gear with efficiency and an optional torsional spring.
//!
//! Angles and torques of the flexible part are referred to the wheelset: the twist is
//! θ = φ_m / i − φ_w, the spring torque acts on the wheelset, and the gear sits on the motor side.

/// Gear ratio i = ω_motor / ω_wheelset and mesh efficiency η.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gear {
    pub ratio: f64,
    pub efficiency: f64,
}

impl Gear {
    /// Motor-side torque that delivers wheelset-side torque `t_out` at motor speed ω_m, N·m:
    /// T_in = T_out/(i·η) while the motor drives (T_out·ω_m ≥ 0), T_out·η/i when driven back.
    pub fn input_torque(&self, t_out: f64, motor_speed: f64) -> f64 {
        if t_out * motor_speed >= 0.0 {
            t_out / (self.ratio * self.efficiency)
        } else {
            t_out * self.efficiency / self.ratio
        }
    }

    /// Mesh loss P = T_in·ω_m − T_out·ω_m/i ≥ 0, W.
    pub fn loss(&self, t_out: f64, motor_speed: f64) -> f64 {
        self.input_torque(t_out, motor_speed) * motor_speed - t_out * motor_speed / self.ratio
    }
}

/// Torsional spring–damper between gear output and wheelset, referred to the wheelset.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Torsion {
    /// k, N·m/rad.
    pub stiffness: f64,
    /// c, N·m·s/rad.
    pub damping: f64,
}

impl Torsion {
    /// Damping c = 2ζ·√(k·J) for the two inertias J_a, J_b in series (J = J_a J_b / (J_a + J_b)).
    pub fn with_damping_ratio(stiffness: f64, ratio: f64, inertia_a: f64, inertia_b: f64) -> Self {
        let reduced = inertia_a * inertia_b / (inertia_a + inertia_b);
        Torsion {
            stiffness,
            damping: 2.0 * ratio * (stiffness * reduced).sqrt(),
        }
    }

    /// Shaft torque T = k·θ + c·θ̇ on the wheelset, N·m.
    pub fn torque(&self, twist: f64, twist_rate: f64) -> f64 {
        self.stiffness * twist + self.damping * twist_rate
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gear_loss_is_never_negative_and_is_one_minus_eta_of_the_input_when_motoring() {
        let g = Gear {
            ratio: 4.3889,
            efficiency: 0.97,
        };
        for &(t, w) in &[
            (1000.0, 100.0),
            (-1000.0, 100.0),
            (1000.0, -100.0),
            (-500.0, -30.0),
            (0.0, 5.0),
        ] {
            assert!(g.loss(t, w) >= 0.0);
        }
        let t_in = g.input_torque(1000.0, 100.0);
        assert!((g.loss(1000.0, 100.0) - 0.03 * t_in * 100.0).abs() < 1e-9);
    }

    #[test]
    fn damping_ratio_gives_the_critical_fraction() {
        let t = Torsion::with_damping_ratio(4.0, 1.0, 2.0, 2.0);
        // J = 1, critical damping 2√(kJ) = 4.
        assert!((t.damping - 4.0).abs() < 1e-12);
    }
}
