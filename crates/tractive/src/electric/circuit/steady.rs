//! Algebraic operating point of the circuit at fixed motor speeds (eq. 2.1–2.5 with d/dt = 0).

use super::currents::Currents;
use super::params::{CircuitError, CircuitParams};
use super::roots::find_root;
use super::setting::CircuitSetting;

/// Steady currents in A at fixed speeds in rad/s (paper eq. 2.1–2.5 with d/dt = 0).
///
/// In steady state a shunted pair's field carries I_sz = β·I, β = R_b/(R_b + 2R_sz), so each loop
/// reduces to one equation V = R_loop·I + Σ_pairs k(β·I)·(ω_a + ω_b) at bus voltage V, solved
/// by safeguarded Newton; in series-parallel with R_s > 0 the line current S solves
/// S = Σ_branches I(U − R_s·S), again by safeguarded Newton. For speeds >= 0 each equation is
/// strictly monotone and the solution unique. With negative speeds (a series motor driven
/// backwards can self-excite) several solutions may exist: the one returned lies in the first
/// bracket found by widening from zero current, and an error is returned if none is found.
pub fn steady_state(
    params: &CircuitParams,
    setting: &CircuitSetting,
    motor_speeds: &[f64; 4],
) -> Result<Currents, CircuitError> {
    params.validate()?;
    setting.validate()?;
    for &speed in motor_speeds {
        if !speed.is_finite() {
            return Err(CircuitError::InvalidParameter {
                name: "motor_speeds",
                rule: "finite",
                value: speed,
            });
        }
    }
    let operating = Operating {
        params,
        beta: setting.field_fraction(&params.windings),
        pair_resistance: setting.pair_resistance(&params.windings),
        series_resistance: setting.starting_resistance + params.fixed_resistance,
        loops: setting.grouping.loops(),
        motor_speeds,
    };
    let u = params.line_voltage;
    let r_s = params.supply_resistance;
    let branch = if r_s == 0.0 {
        operating.branch_currents(u)?.0
    } else {
        let line = find_root(
            |s| {
                let (_, total, d_total) = operating.branch_currents(u - r_s * s)?;
                Ok((s - total, 1.0 + r_s * d_total))
            },
            0.0,
            u / r_s,
        )?;
        operating.branch_currents(u - r_s * line)?.0
    };
    let mut currents = Currents::ZERO;
    for (pairs, &i) in operating.loops.iter().zip(&branch) {
        for &p in pairs.iter() {
            currents.armature[p] = i;
            currents.field[p] = operating.beta * i;
        }
    }
    Ok(currents)
}

/// The reduced steady-state equations of one setting.
struct Operating<'a> {
    params: &'a CircuitParams,
    beta: f64,
    pair_resistance: f64,
    series_resistance: f64,
    loops: &'static [&'static [usize]],
    motor_speeds: &'a [f64; 4],
}

impl Operating<'_> {
    /// Current of each loop at bus voltage `v` (V), their sum (A) and d(sum)/dv (A/V).
    fn branch_currents(&self, v: f64) -> Result<([f64; 2], f64, f64), CircuitError> {
        let mut currents = [0.0; 2];
        let (mut total, mut d_total) = (0.0, 0.0);
        for (l, pairs) in self.loops.iter().enumerate() {
            let resistance = self.series_resistance + pairs.len() as f64 * self.pair_resistance;
            let speed_sums: Vec<f64> = pairs
                .iter()
                .map(|&p| self.motor_speeds[2 * p] + self.motor_speeds[2 * p + 1])
                .collect();
            let m = &self.params.magnetisation;
            let beta = self.beta;
            let equation = |i: f64| {
                let (mut value, mut slope) = (resistance * i - v, resistance);
                for &omega in &speed_sums {
                    value += m.k(beta * i) * omega;
                    slope += beta * m.dk_di(beta * i) * omega;
                }
                (value, slope)
            };
            let i = find_root(|i| Ok(equation(i)), 0.0, v / resistance)?;
            currents[l] = i;
            total += i;
            d_total += 1.0 / equation(i).1;
        }
        Ok((currents, total, d_total))
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::{setting, shunt};
    use super::super::{derivatives, Field, Grouping};
    use super::*;

    /// |L_loop·dI/dt| and |2L_sz·dI_sz/dt| relative to the line voltage.
    fn voltage_residuals(params: &CircuitParams, s: &CircuitSetting, c: &Currents, w: &[f64; 4]) {
        let d = derivatives(params, s, c, w);
        let l = &params.windings;
        let loop_inductance = match (s.grouping, s.field) {
            (Grouping::Series, Field::Full) => 4.0 * (l.armature_inductance + l.field_inductance),
            (Grouping::Series, _) => 4.0 * l.armature_inductance,
            (_, Field::Full) => 2.0 * (l.armature_inductance + l.field_inductance),
            (_, _) => 2.0 * l.armature_inductance,
        };
        for p in 0..2 {
            let armature = (loop_inductance * d.armature[p]).abs() / params.line_voltage;
            let field = (2.0 * l.field_inductance * d.field[p]).abs() / params.line_voltage;
            assert!(armature <= 1e-9 && field <= 1e-9, "{d:?}");
        }
    }

    #[test]
    fn series_shunted_operating_point_solves_the_circuit() {
        let params = CircuitParams {
            supply_resistance: 0.25,
            ..CircuitParams::eu07()
        };
        let r_b = 0.06;
        let s = setting(Grouping::Series, 2.025, shunt(r_b));
        // A slipping first axle: unequal motor speeds.
        let w = [60.0, 60.0, 45.0, 45.0];
        let c = steady_state(&params, &s, &w).unwrap();
        voltage_residuals(&params, &s, &c, &w);
        // Eq. 2.1 with d/dt = 0, written out by hand.
        let k = |i: f64| params.magnetisation.k(i);
        let i = c.armature[0];
        let residual = 3000.0
            - 0.25 * i
            - k(c.field[0]) * (w[0] + w[1])
            - k(c.field[1]) * (w[2] + w[3])
            - i * (2.025 + 0.5 + 4.0 * 0.10)
            - r_b * (i - c.field[0])
            - r_b * (i - c.field[1]);
        assert!(residual.abs() <= 1e-9 * 3000.0, "{residual} V");
        // Eq. 2.2/2.4 with d/dt = 0.
        for p in 0..2 {
            let field_residual = r_b * (i - c.field[p]) - 2.0 * 0.04 * c.field[p];
            assert!(field_residual.abs() <= 1e-9 * 3000.0);
        }
        assert_eq!(c.armature[0], c.armature[1]);
        assert!(i > 0.0 && i < 3000.0 / 3.0);
    }

    #[test]
    fn series_parallel_operating_point_solves_the_circuit() {
        let params = CircuitParams {
            supply_resistance: 0.4,
            ..CircuitParams::eu07()
        };
        let r_b = 0.098;
        let s = setting(Grouping::SeriesParallel, 0.89, shunt(r_b));
        let w = [120.0, 121.0, 100.0, 99.0];
        let c = steady_state(&params, &s, &w).unwrap();
        voltage_residuals(&params, &s, &c, &w);
        let k = |i: f64| params.magnetisation.k(i);
        let bus = 3000.0 - 0.4 * (c.armature[0] + c.armature[1]);
        for p in 0..2 {
            let i = c.armature[p];
            let residual = bus
                - k(c.field[p]) * (w[2 * p] + w[2 * p + 1])
                - i * (0.89 + 0.5 + 2.0 * 0.10)
                - r_b * (i - c.field[p]);
            assert!(residual.abs() <= 1e-9 * 3000.0, "branch {p}: {residual} V");
            let field_residual = r_b * (i - c.field[p]) - 2.0 * 0.04 * c.field[p];
            assert!(field_residual.abs() <= 1e-9 * 3000.0);
        }
        // The slower branch has less EMF and so carries more current.
        assert!(c.armature[1] > c.armature[0]);
    }

    #[test]
    fn full_field_operating_point_has_field_equal_to_armature() {
        let params = CircuitParams::eu07();
        for grouping in [Grouping::Series, Grouping::SeriesParallel] {
            let s = setting(grouping, 0.0, Field::Full);
            let w = [80.0; 4];
            let c = steady_state(&params, &s, &w).unwrap();
            assert_eq!(c.field, c.armature);
            voltage_residuals(&params, &s, &c, &w);
        }
    }

    #[test]
    fn zero_line_voltage_gives_zero_current() {
        let params = CircuitParams {
            line_voltage: 0.0,
            supply_resistance: 0.1,
            ..CircuitParams::eu07()
        };
        let s = setting(Grouping::SeriesParallel, 1.0, Field::Full);
        assert_eq!(steady_state(&params, &s, &[10.0; 4]), Ok(Currents::ZERO));
    }

    #[test]
    fn rejects_invalid_input_by_name() {
        let mut params = CircuitParams::eu07();
        let s = setting(Grouping::Series, 0.0, Field::Full);
        params.windings.field_inductance = 0.0;
        let error = steady_state(&params, &s, &[0.0; 4]).unwrap_err();
        assert!(matches!(
            error,
            CircuitError::InvalidParameter {
                name: "windings.field_inductance",
                ..
            }
        ));
        let params = CircuitParams::eu07();
        let bad_shunt = setting(Grouping::Series, 0.0, shunt(-1.0));
        let message = steady_state(&params, &bad_shunt, &[0.0; 4])
            .unwrap_err()
            .to_string();
        assert!(message.contains("field.shunt_resistance"), "{message}");
        let nan_speed = steady_state(&params, &s, &[0.0, f64::NAN, 0.0, 0.0]);
        assert!(matches!(
            nan_speed,
            Err(CircuitError::InvalidParameter {
                name: "motor_speeds",
                ..
            })
        ));
    }
}
