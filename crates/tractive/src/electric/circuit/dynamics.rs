//! Current derivatives, EMFs, torques (paper eq. 2.1–2.6, generalised to series-parallel).

use super::currents::Currents;
use super::params::CircuitParams;
use super::setting::{CircuitSetting, Field, Grouping};

/// d/dt of every current in A/s (paper eq. 2.1, 2.2, 2.4; per-branch analogue in series-parallel;
/// full field exact); `motor_speeds` are the 2m rotor angular velocities in rad/s.
///
/// Each loop (the series loop, or one branch) obeys
/// L_loop·dI/dt = U − R_s·I_line − Σe − I·(R_start + R_fixed + Σ m·R_t) − Σ_groups u_group, where
/// a group's field voltage is u = R_b·(I − I_sz) when shunted (and m·L_sz·dI_sz/dt = u − m·R_sz·I_sz),
/// or m·R_sz·I with m·L_sz added to L_loop at full field. The supply is purely resistive, so
/// U_bus depends on the currents only and every derivative is explicit (no linear solve).
pub fn derivatives(
    params: &CircuitParams,
    setting: &CircuitSetting,
    currents: &Currents,
    motor_speeds: &[f64],
) -> Currents {
    let c = currents.effective(setting);
    derivatives_with_field_k(params, setting, &c, field_k(params, &c), motor_speeds)
}

/// `derivatives` for currents already made effective for the setting, with k(I_sz) of each
/// group given (V·s/rad), so a caller that knows k need not look it up again (A/s).
pub fn derivatives_with_field_k(
    params: &CircuitParams,
    setting: &CircuitSetting,
    c: &Currents,
    field_k: [f64; 2],
    motor_speeds: &[f64],
) -> Currents {
    params.debug_assert_per_motor(motor_speeds);
    let w = &params.windings;
    let m = params.group_size();
    let bus = params.line_voltage - params.supply_resistance * line_current(Some(setting), c);
    let mut d = Currents::ZERO;
    for groups in setting.grouping.loops() {
        let i = c.armature[groups[0]];
        let mut drive = bus - i * (setting.starting_resistance + params.fixed_resistance);
        let mut inductance = 0.0;
        for &g in groups.iter() {
            let emf: f64 = params
                .group_speeds(motor_speeds, g)
                .iter()
                .map(|omega| field_k[g] * omega)
                .sum();
            drive -= emf + m * w.armature_resistance * i;
            inductance += m * w.armature_inductance;
            match setting.field {
                Field::Full => {
                    drive -= m * w.field_resistance * i;
                    inductance += m * w.field_inductance;
                }
                Field::Shunted { shunt_resistance } => {
                    let shunt_voltage = shunt_resistance * (i - c.field[g]);
                    drive -= shunt_voltage;
                    d.field[g] = (shunt_voltage - m * w.field_resistance * c.field[g])
                        / (m * w.field_inductance);
                }
            }
        }
        let di = drive / inductance;
        for &g in groups.iter() {
            d.armature[g] = di;
            if matches!(setting.field, Field::Full) {
                d.field[g] = di;
            }
        }
    }
    d
}

/// Armature EMF of each motor e_i = k(I_sz of its group)·ω_i in V (paper eq. 2.3, 2.5), written
/// to `out`; ω in rad/s, both slices of length 2m.
pub fn emfs(params: &CircuitParams, currents: &Currents, motor_speeds: &[f64], out: &mut [f64]) {
    params.debug_assert_per_motor(motor_speeds);
    params.debug_assert_per_motor(out);
    let k = field_k(params, currents);
    let m = params.motors_per_group;
    for (j, (e, omega)) in out.iter_mut().zip(motor_speeds).enumerate() {
        *e = k[j / m] * omega;
    }
}

/// Electromagnetic torque of each motor M_i = k(I_sz)·I_t in N·m (paper eq. 2.6 in the form
/// that stays finite at standstill), written to `out` of length 2m.
pub fn torques(params: &CircuitParams, currents: &Currents, out: &mut [f64]) {
    torques_with_field_k(params, currents, field_k(params, currents), out);
}

/// Torques M_i = k(I_sz)·I_t with k of each group given (N·m), written to `out` of length 2m.
pub fn torques_with_field_k(
    params: &CircuitParams,
    currents: &Currents,
    field_k: [f64; 2],
    out: &mut [f64],
) {
    params.debug_assert_per_motor(out);
    let m = params.motors_per_group;
    for (g, group) in out.chunks_exact_mut(m).enumerate() {
        group.fill(field_k[g] * currents.armature[g]);
    }
}

/// Current drawn from the line in A: I_t in Series, I₁ + I₂ in SeriesParallel, 0 when open.
pub fn line_current(setting: Option<&CircuitSetting>, currents: &Currents) -> f64 {
    match setting.map(|s| s.grouping) {
        None => 0.0,
        Some(Grouping::Series) => 0.5 * (currents.armature[0] + currents.armature[1]),
        Some(Grouping::SeriesParallel) => currents.armature[0] + currents.armature[1],
    }
}

/// Effective DC resistance per branch in Ω: starting + fixed + windings (a shunted group's fields
/// as R_b ∥ m·R_sz) + (number of branches)·R_s, so that the locked-rotor branch current is
/// U/total_resistance (Ohm's law on eq. 2.1 with e = 0 and d/dt = 0).
pub fn total_resistance(params: &CircuitParams, setting: &CircuitSetting) -> f64 {
    let loops = setting.grouping.loops();
    let groups_per_loop = loops[0].len() as f64;
    setting.starting_resistance
        + params.fixed_resistance
        + groups_per_loop * setting.group_resistance(params)
        + loops.len() as f64 * params.supply_resistance
}

/// k(I_sz) of each group in V·s/rad.
pub fn field_k(params: &CircuitParams, currents: &Currents) -> [f64; 2] {
    currents.field.map(|i| params.magnetisation.k(i))
}

#[cfg(test)]
mod tests {
    use super::super::steady_state;
    use super::super::test_support::{co_co, eu07, integrate, setting, shunt};
    use super::*;

    const LOCKED: [f64; 4] = [0.0; 4];

    fn relative(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    #[test]
    fn locked_rotor_series_full_field_is_ohms_law() {
        let params = eu07();
        let s = setting(Grouping::Series, 24.891, Field::Full);
        // Hand formula: every resistance of the loop once, R_s = 0.
        let r = 24.891 + 0.5 + 4.0 * (0.10 + 0.04);
        assert!(relative(total_resistance(&params, &s), r) <= 1e-15);
        // Loop time constant 4(L_t + L_sz)/R ≈ 1.2 ms; 50 ms is ~40 time constants.
        let end = integrate(&params, &s, Currents::ZERO, &LOCKED, 1e-5, 5000);
        assert!(relative(line_current(Some(&s), &end), 3000.0 / r) <= 1e-9);
        assert_eq!(end.field, end.armature);
        assert_eq!(end.armature[0], end.armature[1]);
        let steady = steady_state(&params, &s, &LOCKED).unwrap();
        assert!(relative(steady.armature[0], 3000.0 / r) <= 1e-12);
    }

    #[test]
    fn locked_rotor_series_shunted_with_supply_resistance() {
        let params = CircuitParams {
            supply_resistance: 0.3,
            ..eu07()
        };
        let r_b = 0.098;
        let s = setting(Grouping::Series, 0.0, shunt(r_b));
        let fields = 2.0 * 0.04;
        let r = 0.3 + 0.5 + 4.0 * 0.10 + 2.0 * r_b * fields / (r_b + fields);
        assert!(relative(total_resistance(&params, &s), r) <= 1e-15);
        // Slowest mode ≈ 2L_sz/(R_b + 2R_sz) ≈ 0.09 s; 3 s is ~33 of them.
        let end = integrate(&params, &s, Currents::ZERO, &LOCKED, 1e-4, 30_000);
        let i = 3000.0 / r;
        assert!(relative(line_current(Some(&s), &end), i) <= 1e-9);
        let beta = r_b / (r_b + fields);
        for p in 0..2 {
            assert!(relative(end.field[p], beta * i) <= 1e-9);
        }
        let steady = steady_state(&params, &s, &LOCKED).unwrap();
        assert!(relative(steady.armature[0], i) <= 1e-12);
        assert!(relative(steady.field[1], beta * i) <= 1e-12);
    }

    #[test]
    fn locked_rotor_series_parallel_shares_the_supply() {
        let params = CircuitParams {
            supply_resistance: 0.3,
            ..eu07()
        };
        for field in [Field::Full, shunt(0.206)] {
            let s = setting(Grouping::SeriesParallel, 5.44, field);
            // Per branch: U − R_s·2I = I·R_branch, so I = U/(R_branch + 2R_s).
            let r_pair = match field {
                Field::Full => 2.0 * (0.10 + 0.04),
                Field::Shunted { shunt_resistance } => {
                    2.0 * 0.10 + shunt_resistance * 0.08 / (shunt_resistance + 0.08)
                }
            };
            let r = 5.44 + 0.5 + r_pair + 2.0 * 0.3;
            assert!(relative(total_resistance(&params, &s), r) <= 1e-15);
            let end = integrate(&params, &s, Currents::ZERO, &LOCKED, 1e-4, 30_000);
            assert!(relative(end.armature[0], 3000.0 / r) <= 1e-9);
            assert!(relative(end.armature[1], 3000.0 / r) <= 1e-9);
            assert!(relative(line_current(Some(&s), &end), 6000.0 / r) <= 1e-9);
            let steady = steady_state(&params, &s, &LOCKED).unwrap();
            assert!(relative(steady.armature[1], 3000.0 / r) <= 1e-12);
        }
    }

    #[test]
    fn eu07_position_one_at_standstill_draws_116_amperes() {
        let params = eu07();
        let s = setting(Grouping::Series, 24.891, Field::Full);
        let i = steady_state(&params, &s, &LOCKED).unwrap().armature[0];
        // eu07.md [der]: 3000 / (24.891 + 0.5 + 4·0.14) ≈ 116 A.
        assert!(relative(i, 3000.0 / 25.951) <= 1e-12);
        assert!((i - 116.0).abs() < 0.5, "{i} A");
    }

    #[test]
    fn torque_finite_at_standstill() {
        let params = eu07();
        let s = setting(Grouping::Series, 24.891, shunt(0.03));
        let c = steady_state(&params, &s, &LOCKED).unwrap();
        let (mut m, mut e) = ([0.0; 4], [0.0; 4]);
        torques(&params, &c, &mut m);
        emfs(&params, &c, &LOCKED, &mut e);
        for motor in 0..4 {
            let expected = params.magnetisation.k(c.field[motor / 2]) * c.armature[motor / 2];
            assert!(m[motor].is_finite() && m[motor] > 0.0);
            assert_eq!(m[motor], expected);
            assert_eq!(e[motor], 0.0);
        }
    }

    /// Wheel speed (km/h) and total tractive effort (kN) of 4 motors at motor speed ω (rad/s) and
    /// torque M (N·m), gear 79:18 \[pub\], wheel radius 0.625 m \[pub\], gear efficiency 0.97 \[der\].
    fn at_rail(omega: f64, torque: f64) -> (f64, f64) {
        let gear = 79.0 / 18.0;
        let radius = 0.625;
        let speed_kmh = omega / gear * radius * 3.6;
        let effort_kn = 4.0 * torque * gear * 0.97 / radius / 1000.0;
        (speed_kmh, effort_kn)
    }

    /// Solves the steady circuit at speed `omega` on all motors and checks the armature current.
    fn check_operating_point(s: &CircuitSetting, omega: f64, armature: f64) -> (f64, f64) {
        let params = eu07();
        let c = steady_state(&params, s, &[omega; 4]).unwrap();
        for p in 0..2 {
            assert!(relative(c.armature[p], armature) <= 1e-9, "{:?}", c);
        }
        let mut m = [0.0; 4];
        torques(&params, &c, &mut m);
        at_rail(omega, m[0])
    }

    #[test]
    fn tractive_effort_cross_checks_of_eu07_sheet() {
        let k = eu07().magnetisation;
        let w = eu07().windings;
        let winding = w.armature_resistance + w.field_resistance;
        // Series, full field, 600 A, no starting resistance: 3000 = 600·(0.5 + 4·0.14) + 4k(600)ω.
        let omega = (3000.0 - 600.0 * (0.5 + 4.0 * winding)) / (4.0 * k.k(600.0));
        let series = setting(Grouping::Series, 0.0, Field::Full);
        let (v, f) = check_operating_point(&series, omega, 600.0);
        assert!(
            relative(v, 18.0) <= 0.03 && relative(f, 272.0) <= 0.03,
            "{v} km/h {f} kN"
        );
        // Series-parallel, full field, 400 A: 3000 = 400·(0.5 + 2·0.14) + 2k(400)ω.
        let omega = (3000.0 - 400.0 * (0.5 + 2.0 * winding)) / (2.0 * k.k(400.0));
        let parallel = setting(Grouping::SeriesParallel, 0.0, Field::Full);
        let (v, f) = check_operating_point(&parallel, omega, 400.0);
        assert!(
            relative(v, 45.0) <= 0.03 && relative(f, 167.0) <= 0.03,
            "{v} km/h {f} kN"
        );
        // Series-parallel, field step 6 (R_b = 0.021 Ω [der], β = 0.208), 400 A armature.
        let r_b = 0.021;
        let beta = r_b / (r_b + 0.08);
        let r_pair = 2.0 * w.armature_resistance + r_b * 0.08 / (r_b + 0.08);
        let omega = (3000.0 - 400.0 * (0.5 + r_pair)) / (2.0 * k.k(beta * 400.0));
        let weakened = setting(Grouping::SeriesParallel, 0.0, shunt(r_b));
        let (v, f) = check_operating_point(&weakened, omega, 400.0);
        assert!(
            relative(v, 93.0) <= 0.03 && relative(f, 81.0) <= 0.03,
            "{v} km/h {f} kN"
        );
    }

    #[test]
    fn series_keeps_one_loop_current() {
        let params = eu07();
        let s = setting(Grouping::Series, 3.0, shunt(0.06));
        let c = Currents {
            armature: [420.0; 2],
            field: [250.0, 260.0],
        };
        let d = derivatives(&params, &s, &c, &[40.0, 41.0, 39.0, 40.5]);
        assert_eq!(d.armature[0], d.armature[1]);
        assert_ne!(d.field[0], d.field[1]);
    }

    #[test]
    fn series_parallel_branches_swap_with_their_motors() {
        let params = CircuitParams {
            supply_resistance: 0.2,
            ..eu07()
        };
        let s = setting(Grouping::SeriesParallel, 1.0, shunt(0.06));
        let c = Currents {
            armature: [420.0, 380.0],
            field: [250.0, 200.0],
        };
        let swapped = Currents {
            armature: [380.0, 420.0],
            field: [200.0, 250.0],
        };
        let d = derivatives(&params, &s, &c, &[40.0, 41.0, 39.0, 38.0]);
        let ds = derivatives(&params, &s, &swapped, &[39.0, 38.0, 40.0, 41.0]);
        assert_eq!(d.armature, [ds.armature[1], ds.armature[0]]);
        assert_eq!(d.field, [ds.field[1], ds.field[0]]);
    }

    #[test]
    fn full_field_is_the_limit_of_a_large_shunt_at_first_order() {
        let params = eu07();
        let speeds = [40.0; 4];
        let full = setting(Grouping::Series, 0.0, Field::Full);
        let steady_full = steady_state(&params, &full, &speeds).unwrap().armature[0];
        // Transient from rest: 20 ms ≈ 10 loop time constants at this speed, sampled every 1 ms.
        let step = 2e-6;
        let trajectory = |s: &CircuitSetting| {
            let mut c = Currents::ZERO;
            (0..20)
                .map(|_| {
                    c = integrate(&params, s, c, &speeds, step, 500);
                    c.armature[0]
                })
                .collect::<Vec<f64>>()
        };
        let reference = trajectory(&full);
        let mut steady_errors = Vec::new();
        let mut transient_errors = Vec::new();
        for r_b in [10.0, 100.0, 1000.0] {
            let shunted = setting(Grouping::Series, 0.0, shunt(r_b));
            let i = steady_state(&params, &shunted, &speeds).unwrap().armature[0];
            steady_errors.push((i - steady_full).abs());
            let worst = trajectory(&shunted)
                .iter()
                .zip(&reference)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            transient_errors.push(worst);
        }
        // β = 1 − 2R_sz/R_b + O(R_b⁻²): the error falls tenfold per decade of R_b (order 1).
        for errors in [&steady_errors, &transient_errors] {
            for pair in errors.windows(2) {
                let order = (pair[0] / pair[1]).log10();
                assert!((order - 1.0).abs() < 0.02, "order {order} from {errors:?}");
            }
        }
        // Steady bound: from U = R·I + k(β·I)·Ω, |ΔI/I| <= |Δβ|/β ≈ 2R_sz/R_b.
        for (error, r_b) in steady_errors.iter().zip([10.0, 100.0, 1000.0]) {
            assert!(
                error / steady_full <= 2.0 * 0.04 / r_b,
                "{error} A at R_b = {r_b}"
            );
        }
    }

    /// Six locked motors of a Co'Co'.
    const LOCKED_CO_CO: [f64; 6] = [0.0; 6];

    #[test]
    fn co_co_locked_rotor_series_is_ohms_law() {
        let params = CircuitParams {
            supply_resistance: 0.3,
            ..co_co()
        };
        // Full field: all six motors' windings once in the loop.
        let s = setting(Grouping::Series, 24.891, Field::Full);
        let r = 0.3 + 24.891 + 0.5 + 6.0 * (0.10 + 0.04);
        assert!(relative(total_resistance(&params, &s), r) <= 1e-15);
        // Loop time constant 6(L_t + L_sz)/R ≈ 2.8 ms; 100 ms is ~36 time constants.
        let end = integrate(&params, &s, Currents::ZERO, &LOCKED_CO_CO, 1e-5, 10_000);
        assert!(relative(line_current(Some(&s), &end), 3000.0 / r) <= 1e-9);
        let steady = steady_state(&params, &s, &LOCKED_CO_CO).unwrap();
        assert!(relative(steady.armature[0], 3000.0 / r) <= 1e-12);
        assert_eq!(steady.field, steady.armature);
        // Shunted: each group's three fields (3R_sz) in parallel with R_b.
        let r_b = 0.098;
        let s = setting(Grouping::Series, 0.0, shunt(r_b));
        let fields = 3.0 * 0.04;
        let r = 0.3 + 0.5 + 6.0 * 0.10 + 2.0 * r_b * fields / (r_b + fields);
        assert!(relative(total_resistance(&params, &s), r) <= 1e-15);
        // Slowest mode ≈ 3L_sz/(R_b + 3R_sz) ≈ 0.11 s; 3 s is ~27 of them.
        let end = integrate(&params, &s, Currents::ZERO, &LOCKED_CO_CO, 1e-4, 30_000);
        let i = 3000.0 / r;
        let beta = r_b / (r_b + fields);
        assert!(relative(line_current(Some(&s), &end), i) <= 1e-9);
        let steady = steady_state(&params, &s, &LOCKED_CO_CO).unwrap();
        for g in 0..2 {
            assert!(relative(end.field[g], beta * i) <= 1e-9);
            assert!(relative(steady.armature[g], i) <= 1e-12);
            assert!(relative(steady.field[g], beta * i) <= 1e-12);
        }
    }

    #[test]
    fn co_co_locked_rotor_series_parallel_shares_the_supply() {
        let params = CircuitParams {
            supply_resistance: 0.3,
            ..co_co()
        };
        for field in [Field::Full, shunt(0.206)] {
            let s = setting(Grouping::SeriesParallel, 5.44, field);
            // Per branch of three motors: U − R_s·2I = I·R_branch, so I = U/(R_branch + 2R_s).
            let r_group = match field {
                Field::Full => 3.0 * (0.10 + 0.04),
                Field::Shunted { shunt_resistance } => {
                    3.0 * 0.10 + shunt_resistance * 0.12 / (shunt_resistance + 0.12)
                }
            };
            let r = 5.44 + 0.5 + r_group + 2.0 * 0.3;
            assert!(relative(total_resistance(&params, &s), r) <= 1e-15);
            let end = integrate(&params, &s, Currents::ZERO, &LOCKED_CO_CO, 1e-4, 30_000);
            let steady = steady_state(&params, &s, &LOCKED_CO_CO).unwrap();
            for g in 0..2 {
                assert!(relative(end.armature[g], 3000.0 / r) <= 1e-9);
                assert!(relative(steady.armature[g], 3000.0 / r) <= 1e-12);
            }
            assert!(relative(line_current(Some(&s), &end), 6000.0 / r) <= 1e-9);
        }
    }

    #[test]
    fn co_co_motors_take_the_field_and_current_of_their_group() {
        let params = co_co();
        let c = Currents {
            armature: [420.0, 380.0],
            field: [250.0, 200.0],
        };
        let speeds = [40.0, 41.0, 39.0, 38.0, 37.5, 36.0];
        let (mut m, mut e) = ([0.0; 6], [0.0; 6]);
        torques(&params, &c, &mut m);
        emfs(&params, &c, &speeds, &mut e);
        let k = |i: f64| params.magnetisation.k(i);
        for j in 0..6 {
            let g = j / 3;
            assert_eq!(m[j], k(c.field[g]) * c.armature[g]);
            assert_eq!(e[j], k(c.field[g]) * speeds[j]);
        }
        // Series-parallel branch g: L·dI/dt = U − Σe_g − I·(R_start + R_fixed + 3R_t) − R_b·(I − I_sz).
        let s = setting(Grouping::SeriesParallel, 1.0, shunt(0.06));
        let d = derivatives(&params, &s, &c, &speeds);
        for g in 0..2 {
            let i = c.armature[g];
            let emf: f64 = e[3 * g..3 * g + 3].iter().sum();
            let shunt_voltage = 0.06 * (i - c.field[g]);
            let drive = 3000.0 - emf - i * (1.0 + 0.5 + 3.0 * 0.10) - shunt_voltage;
            assert!(relative(d.armature[g], drive / (3.0 * 0.004)) <= 1e-12);
            let field = (shunt_voltage - 3.0 * 0.04 * c.field[g]) / (3.0 * 0.008);
            assert!(relative(d.field[g], field) <= 1e-12);
        }
    }

    #[cfg(debug_assertions)]
    #[test]
    #[should_panic(expected = "one value per motor")]
    fn a_speed_slice_of_the_wrong_length_is_caught_in_debug_builds() {
        let s = setting(Grouping::Series, 0.0, Field::Full);
        derivatives(&co_co(), &s, &Currents::ZERO, &LOCKED);
    }
}
