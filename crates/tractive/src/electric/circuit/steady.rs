//! Algebraic operating point of the circuit at fixed motor speeds (eq. 2.1–2.5 with d/dt = 0).

use super::currents::Currents;
use super::params::{CircuitError, CircuitParams};
use super::roots::find_root;
use super::setting::CircuitSetting;

/// Steady currents in A at fixed speeds in rad/s (paper eq. 2.1–2.5 with d/dt = 0); one speed
/// per motor (2m).
///
/// In steady state a shunted group's fields carry I_sz = β·I, β = R_b/(R_b + m·R_sz), so each
/// loop reduces to one equation V = R_loop·I + Σ_groups k(β·I)·Σ_group ω at bus voltage V, solved
/// by safeguarded Newton; in series-parallel with R_s > 0 the line current S solves
/// S = Σ_branches I(U − R_s·S), again by safeguarded Newton. For speeds >= 0 each equation is
/// strictly monotone and the solution unique. With negative speeds (a series motor driven
/// backwards can self-excite) several solutions may exist: the one returned lies in the first
/// bracket found by widening from zero current, and an error is returned if none is found.
pub fn steady_state(
    params: &CircuitParams,
    setting: &CircuitSetting,
    motor_speeds: &[f64],
) -> Result<Currents, CircuitError> {
    params.validate()?;
    setting.validate()?;
    params.debug_assert_per_motor(motor_speeds);
    for &speed in motor_speeds {
        if !speed.is_finite() {
            return Err(CircuitError::InvalidParameter {
                name: "motor_speeds",
                rule: "finite",
                value: speed,
            });
        }
    }
    let group_speed_sums = [0, 1].map(|g| params.group_speeds(motor_speeds, g).iter().sum());
    let operating = Operating {
        params,
        beta: setting.field_fraction(params),
        group_resistance: setting.group_resistance(params),
        series_resistance: setting.starting_resistance + params.fixed_resistance,
        loops: setting.grouping.loops(),
        group_speed_sums,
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
    for (groups, &i) in operating.loops.iter().zip(&branch) {
        for &g in groups.iter() {
            currents.armature[g] = i;
            currents.field[g] = operating.beta * i;
        }
    }
    Ok(currents)
}

/// The reduced steady-state equations of one setting.
struct Operating<'a> {
    params: &'a CircuitParams,
    beta: f64,
    group_resistance: f64,
    series_resistance: f64,
    loops: &'static [&'static [usize]],
    /// Σ ω over the motors of each group, rad/s.
    group_speed_sums: [f64; 2],
}

impl Operating<'_> {
    /// Current of each loop at bus voltage `v` (V), their sum (A) and d(sum)/dv (A/V).
    fn branch_currents(&self, v: f64) -> Result<([f64; 2], f64, f64), CircuitError> {
        let mut currents = [0.0; 2];
        let (mut total, mut d_total) = (0.0, 0.0);
        for (l, groups) in self.loops.iter().enumerate() {
            let resistance = self.series_resistance + groups.len() as f64 * self.group_resistance;
            let m = &self.params.magnetisation;
            let beta = self.beta;
            let equation = |i: f64| {
                let (mut value, mut slope) = (resistance * i - v, resistance);
                for &g in groups.iter() {
                    let omega = self.group_speed_sums[g];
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
    use super::super::test_support::{co_co, eu07, integrate, setting, shunt};
    use super::super::{derivatives, line_current, Field, Grouping};
    use super::*;

    /// |L_loop·dI/dt| and |m·L_sz·dI_sz/dt| relative to the line voltage.
    fn voltage_residuals(params: &CircuitParams, s: &CircuitSetting, c: &Currents, w: &[f64]) {
        let d = derivatives(params, s, c, w);
        let l = &params.windings;
        let m = params.motors_per_group as f64;
        // Motors in one loop: all 2m in series, m per branch in series-parallel.
        let motors = match s.grouping {
            Grouping::Series => 2.0 * m,
            Grouping::SeriesParallel => m,
        };
        let loop_inductance = match s.field {
            Field::Full => motors * (l.armature_inductance + l.field_inductance),
            Field::Shunted { .. } => motors * l.armature_inductance,
        };
        for g in 0..2 {
            let armature = (loop_inductance * d.armature[g]).abs() / params.line_voltage;
            let field = (m * l.field_inductance * d.field[g]).abs() / params.line_voltage;
            assert!(armature <= 1e-9 && field <= 1e-9, "{d:?}");
        }
    }

    #[test]
    fn series_shunted_operating_point_solves_the_circuit() {
        let params = CircuitParams {
            supply_resistance: 0.25,
            ..eu07()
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
            ..eu07()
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
        let params = eu07();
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
            ..eu07()
        };
        let s = setting(Grouping::SeriesParallel, 1.0, Field::Full);
        assert_eq!(steady_state(&params, &s, &[10.0; 4]), Ok(Currents::ZERO));
    }

    #[test]
    fn rejects_invalid_input_by_name() {
        let mut params = eu07();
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
        let params = eu07();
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

    #[test]
    fn co_co_operating_point_is_where_integration_settles() {
        let params = CircuitParams {
            supply_resistance: 0.4,
            ..co_co()
        };
        // A slipping leading axle in each group: unequal motor speeds.
        let w = [70.0, 61.0, 60.0, 64.0, 59.5, 60.5];
        for case in 0..4 {
            let grouping = [Grouping::Series, Grouping::SeriesParallel][case % 2];
            let field = [Field::Full, shunt(0.098)][case / 2];
            let s = setting(grouping, 0.89, field);
            let c = steady_state(&params, &s, &w).unwrap();
            voltage_residuals(&params, &s, &c, &w);
            // Slowest mode: the shunted field, 3L_sz/(R_b + 3R_sz) ≈ 0.11 s; 3 s is ~27 of them.
            let end = integrate(&params, &s, Currents::ZERO, &w, 1e-4, 30_000);
            for g in 0..2 {
                assert!(
                    (end.armature[g] - c.armature[g]).abs() <= 1e-8 * c.armature[g],
                    "case {case}: {end:?} vs {c:?}"
                );
                assert!((end.field[g] - c.field[g]).abs() <= 1e-8 * c.armature[g]);
            }
            // Hand formula of each loop at the steady currents (eq. 2.1 with d/dt = 0).
            let k = |i: f64| params.magnetisation.k(i);
            let bus = 3000.0 - 0.4 * line_current(Some(&s), &c);
            let loops: &[&[usize]] = match grouping {
                Grouping::Series => &[&[0, 1]],
                Grouping::SeriesParallel => &[&[0], &[1]],
            };
            for groups in loops {
                let i = c.armature[groups[0]];
                let mut residual = bus - i * (0.89 + 0.5);
                for &g in groups.iter() {
                    let speeds: f64 = w[3 * g..3 * g + 3].iter().sum();
                    let fields = match field {
                        Field::Full => 3.0 * 0.04 * i,
                        Field::Shunted { shunt_resistance } => shunt_resistance * (i - c.field[g]),
                    };
                    residual -= k(c.field[g]) * speeds + 3.0 * 0.10 * i + fields;
                }
                assert!(residual.abs() <= 1e-9 * 3000.0, "case {case}: {residual} V");
            }
        }
    }

    #[test]
    fn rejects_groups_without_motors() {
        let params = CircuitParams {
            motors_per_group: 0,
            ..eu07()
        };
        let s = setting(Grouping::Series, 0.0, Field::Full);
        assert!(matches!(
            steady_state(&params, &s, &[]),
            Err(CircuitError::InvalidParameter {
                name: "motors_per_group",
                ..
            })
        ));
    }
}
