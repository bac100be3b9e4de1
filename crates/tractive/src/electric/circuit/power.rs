//! Instantaneous power flows of the circuit (energy balance of eq. 2.1–2.5).

use super::currents::Currents;
use super::dynamics::{derivatives, field_k, line_current};
use super::params::CircuitParams;
use super::setting::{CircuitSetting, Field};

/// Power flows in W; `from_line = supply_loss + resistive_loss + electromechanical + magnetic_rate`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PowerFlows {
    /// U·I_line delivered by the line (no-load voltage times line current).
    pub from_line: f64,
    /// R_s·I_line² lost in the substation and catenary.
    pub supply_loss: f64,
    /// Σ R·I² in the loop: starting, fixed, armature, field and shunt resistors.
    pub resistive_loss: f64,
    /// Σ e_i·I_a,i = Σ M_i·ω_i converted to mechanical power.
    pub electromechanical: f64,
    /// d/dt of the magnetic energy ½ Σ L·I², from the current derivatives.
    pub magnetic_rate: f64,
}

/// Power flows in W at one instant (energy balance of paper eq. 2.1–2.5); the 2m motor speeds
/// in rad/s.
pub fn power(
    params: &CircuitParams,
    setting: &CircuitSetting,
    currents: &Currents,
    motor_speeds: &[f64],
) -> PowerFlows {
    let c = currents.effective(setting);
    let d = derivatives(params, setting, &c, motor_speeds);
    let w = &params.windings;
    let m = params.group_size();
    let mut magnetic_rate = 0.0;
    for g in 0..2 {
        magnetic_rate += m * w.armature_inductance * c.armature[g] * d.armature[g]
            + m * w.field_inductance * c.field[g] * d.field[g];
    }
    // Σ e_i·I_a,i with e_i = k(I_sz)·ω_i (eq. 2.3, 2.5), motor by motor.
    let k = field_k(params, &c);
    let group = params.motors_per_group;
    let electromechanical = motor_speeds
        .iter()
        .enumerate()
        .map(|(j, omega)| k[j / group] * omega * c.armature[j / group])
        .sum();
    let losses = dissipation(params, setting, &c);
    PowerFlows {
        from_line: params.line_voltage * line_current(Some(setting), &c),
        supply_loss: losses.supply,
        resistive_loss: losses.resistive,
        electromechanical,
        magnetic_rate,
    }
}

/// Heat in W: R_s·I_line² in the supply, Σ R·I² in the loop resistors (starting, fixed,
/// windings, shunts), without evaluating the magnetisation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dissipation {
    pub supply: f64,
    pub resistive: f64,
}

/// Joule heat R·I² of the supply and of every loop resistor, W.
pub fn dissipation(
    params: &CircuitParams,
    setting: &CircuitSetting,
    currents: &Currents,
) -> Dissipation {
    let c = currents.effective(setting);
    let w = &params.windings;
    let m = params.group_size();
    let line = line_current(Some(setting), &c);
    let series_resistance = setting.starting_resistance + params.fixed_resistance;
    let mut resistive = 0.0;
    for groups in setting.grouping.loops() {
        let i = c.armature[groups[0]];
        resistive += series_resistance * i * i;
    }
    for g in 0..2 {
        let (ia, is) = (c.armature[g], c.field[g]);
        resistive += m * w.armature_resistance * ia * ia + m * w.field_resistance * is * is;
        if let Field::Shunted { shunt_resistance } = setting.field {
            resistive += shunt_resistance * (ia - is) * (ia - is);
        }
    }
    Dissipation {
        supply: params.supply_resistance * line * line,
        resistive,
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::{axpy, co_co, eu07, setting, setting_of_case, shunt, Random};
    use super::super::{magnetic_energy, torques, Grouping};
    use super::*;

    /// `from_line = supply_loss + resistive_loss + electromechanical + magnetic_rate` and
    /// Σ e·I = Σ M·ω at 2000 random states of every grouping and field of `base`.
    fn check_power_balance_on_random_states(base: &CircuitParams) {
        let mut random = Random::new(20_140_052);
        let motors = 2 * base.motors_per_group;
        for case in 0..2000 {
            let params = CircuitParams {
                supply_resistance: random.uniform(0.0, 1.0),
                line_voltage: random.uniform(0.0, 4000.0),
                ..base.clone()
            };
            let s = setting_of_case(&mut random, case, 25.0);
            let (grouping, field) = (s.grouping, s.field);
            let mut c = Currents {
                armature: [random.uniform(-200.0, 900.0), random.uniform(-200.0, 900.0)],
                field: [random.uniform(-200.0, 900.0), random.uniform(-200.0, 900.0)],
            };
            if grouping == Grouping::Series {
                c.armature[1] = c.armature[0];
            }
            if matches!(field, Field::Full) {
                c.field = c.armature;
            }
            let w: Vec<f64> = (0..motors).map(|_| random.uniform(-20.0, 200.0)).collect();
            let p = power(&params, &s, &c, &w);
            let terms = [
                p.supply_loss,
                p.resistive_loss,
                p.electromechanical,
                p.magnetic_rate,
            ];
            let scale: f64 = terms.iter().map(|t| t.abs()).sum::<f64>() + p.from_line.abs();
            let imbalance = p.from_line - terms.iter().sum::<f64>();
            assert!(imbalance.abs() <= 1e-9 * scale, "case {case}: {p:?}");
            // Σ e·I equals Σ M·ω (torque in the k(I_sz)·I_t form).
            let mut m = vec![0.0; motors];
            torques(&params, &c, &mut m);
            let mechanical: f64 = (0..motors).map(|i| m[i] * w[i]).sum();
            assert!((mechanical - p.electromechanical).abs() <= 1e-12 * scale);
        }
    }

    #[test]
    fn power_balance_holds_on_random_states() {
        check_power_balance_on_random_states(&eu07());
    }

    #[test]
    fn co_co_power_balance_holds_on_random_states() {
        check_power_balance_on_random_states(&co_co());
    }

    #[test]
    fn magnetic_rate_is_the_time_derivative_of_magnetic_energy() {
        for params in [eu07(), co_co()] {
            check_magnetic_rate(&params);
        }
    }

    /// The magnetic rate of `power` against a central difference of `magnetic_energy`.
    fn check_magnetic_rate(params: &CircuitParams) {
        let mut random = Random::new(7);
        for case in 0..200 {
            let s = setting_of_case(&mut random, case, 10.0);
            let c = Currents {
                armature: [random.uniform(0.0, 900.0), random.uniform(0.0, 900.0)],
                field: [random.uniform(0.0, 900.0), random.uniform(0.0, 900.0)],
            }
            .effective(&s);
            let w: Vec<f64> = (0..2 * params.motors_per_group)
                .map(|_| random.uniform(0.0, 150.0))
                .collect();
            let d = derivatives(params, &s, &c, &w);
            // E is quadratic in the currents, so the central difference along d is exact up to
            // rounding.
            let h = 1e-3;
            let energy = |t: f64| magnetic_energy(params, Some(&s), &axpy(&c, t, &d));
            let numeric = (energy(h) - energy(-h)) / (2.0 * h);
            let rate = power(params, &s, &c, &w).magnetic_rate;
            assert!(
                (numeric - rate).abs() <= 1e-6 * rate.abs().max(1.0),
                "case {case}: {numeric} vs {rate}"
            );
        }
    }

    #[test]
    fn locked_rotor_steady_state_turns_all_power_into_heat() {
        let params = CircuitParams {
            supply_resistance: 0.2,
            ..eu07()
        };
        let s = setting(Grouping::SeriesParallel, 5.44, shunt(0.098));
        let c = super::super::steady_state(&params, &s, &[0.0; 4]).unwrap();
        let p = power(&params, &s, &c, &[0.0; 4]);
        assert_eq!(p.electromechanical, 0.0);
        assert!(p.magnetic_rate.abs() <= 1e-9 * p.from_line);
        let heat = p.supply_loss + p.resistive_loss;
        assert!((heat - p.from_line).abs() <= 1e-9 * p.from_line);
    }
}
