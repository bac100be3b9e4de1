//! Event map of the currents when the controller switches, and the magnetic energy it costs.

use super::currents::Currents;
use super::params::CircuitParams;
use super::setting::{CircuitSetting, Field};

/// Currents just after switching from `from` to `to` (A), by conservation of flux linkage: every
/// set of inductors that the new circuit forces to carry one current takes
/// I_new = Σ L·I_old / Σ L (Kirchhoff's voltage law integrated over an instantaneous switch).
/// Every group holds m armatures and m fields, so the common factor m cancels from the weights.
///
/// Consequences: a new starting resistance or shunt value keeps all currents; closing a shunt
/// keeps them (the shunt starts at zero current); opening a shunt merges armature and field
/// currents by flux; Series → SeriesParallel gives each branch the former loop current;
/// SeriesParallel → Series merges the branch currents by flux; to or from the open circuit
/// (None) all currents are zero. The energy lost in the switch is
/// `magnetic_energy(from, before) − magnetic_energy(to, after)` (≥ 0).
pub fn map_currents(
    params: &CircuitParams,
    from: Option<&CircuitSetting>,
    to: Option<&CircuitSetting>,
    currents: &Currents,
) -> Currents {
    let (Some(from), Some(to)) = (from, to) else {
        return Currents::ZERO;
    };
    let old = currents.effective(from);
    let w = &params.windings;
    let mut new = old;
    for groups in to.grouping.loops() {
        let mut linked: Vec<(f64, f64)> = groups
            .iter()
            .map(|&g| (w.armature_inductance, old.armature[g]))
            .collect();
        if matches!(to.field, Field::Full) {
            linked.extend(groups.iter().map(|&g| (w.field_inductance, old.field[g])));
        }
        let i = flux_weighted_current(&linked);
        for &g in groups.iter() {
            new.armature[g] = i;
            if matches!(to.field, Field::Full) {
                new.field[g] = i;
            }
        }
    }
    new
}

/// Magnetic energy ½ Σ L·I² of all windings in J (0 when open).
pub fn magnetic_energy(
    params: &CircuitParams,
    setting: Option<&CircuitSetting>,
    currents: &Currents,
) -> f64 {
    let Some(setting) = setting else {
        return 0.0;
    };
    let c = currents.effective(setting);
    let w = &params.windings;
    // m motors per group: ½·m·L·I² per group and winding.
    let half_m = 0.5 * params.group_size();
    (0..2)
        .map(|g| {
            half_m * w.armature_inductance * c.armature[g] * c.armature[g]
                + half_m * w.field_inductance * c.field[g] * c.field[g]
        })
        .sum()
}

/// Σ L·I / Σ L over (L, I) pairs, returning the common current exactly when all are equal.
fn flux_weighted_current(linked: &[(f64, f64)]) -> f64 {
    let first = linked[0].1;
    if linked.iter().all(|&(_, i)| i == first) {
        return first;
    }
    let flux: f64 = linked.iter().map(|&(l, i)| l * i).sum();
    let inductance: f64 = linked.iter().map(|&(l, _)| l).sum();
    flux / inductance
}

#[cfg(test)]
mod tests {
    use super::super::test_support::{co_co, eu07, setting, setting_of_case, shunt, Random};
    use super::super::{line_current, Grouping};
    use super::*;

    fn flux_of_loop(params: &CircuitParams, s: &CircuitSetting, c: &Currents) -> f64 {
        let c = c.effective(s);
        let w = &params.windings;
        let m = params.motors_per_group as f64;
        (0..2)
            .map(|g| m * (w.armature_inductance * c.armature[g] + w.field_inductance * c.field[g]))
            .sum()
    }

    #[test]
    fn starting_resistance_and_shunt_value_changes_keep_currents() {
        let params = eu07();
        let c = Currents {
            armature: [512.3; 2],
            field: [301.0, 299.5],
        };
        let from = setting(Grouping::Series, 4.443, shunt(0.098));
        let to = setting(Grouping::Series, 4.099, shunt(0.060));
        assert_eq!(map_currents(&params, Some(&from), Some(&to), &c), c);
    }

    #[test]
    fn closing_a_shunt_keeps_currents_and_energy() {
        let params = eu07();
        let full = setting(Grouping::SeriesParallel, 0.0, Field::Full);
        let weakened = setting(Grouping::SeriesParallel, 0.0, shunt(0.206));
        let c = Currents {
            armature: [410.0, 395.0],
            field: [410.0, 395.0],
        };
        let after = map_currents(&params, Some(&full), Some(&weakened), &c);
        assert_eq!(after, c);
        let lost = magnetic_energy(&params, Some(&full), &c)
            - magnetic_energy(&params, Some(&weakened), &after);
        assert_eq!(lost, 0.0);
    }

    #[test]
    fn opening_a_shunt_conserves_flux_and_loses_energy() {
        let params = eu07();
        let w = params.windings;
        let weakened = setting(Grouping::Series, 0.0, shunt(0.03));
        let full = setting(Grouping::Series, 0.0, Field::Full);
        let c = Currents {
            armature: [600.0; 2],
            field: [165.0, 170.0],
        };
        let after = map_currents(&params, Some(&weakened), Some(&full), &c);
        let l = (w.armature_inductance, w.field_inductance);
        let expected = (4.0 * l.0 * 600.0 + 2.0 * l.1 * (165.0 + 170.0)) / (4.0 * (l.0 + l.1));
        assert!((after.armature[0] - expected).abs() <= 1e-12 * expected);
        assert_eq!(after.field, after.armature);
        assert_eq!(after.armature[0], after.armature[1]);
        let before_flux = flux_of_loop(&params, &weakened, &c);
        let after_flux = flux_of_loop(&params, &full, &after);
        assert!((before_flux - after_flux).abs() <= 1e-12 * before_flux);
        let lost = magnetic_energy(&params, Some(&weakened), &c)
            - magnetic_energy(&params, Some(&full), &after);
        assert!(lost > 0.0, "{lost} J");
    }

    #[test]
    fn series_to_series_parallel_keeps_each_motor_current() {
        let params = eu07();
        for field in [Field::Full, shunt(0.06)] {
            let series = setting(Grouping::Series, 0.0, field);
            let parallel = setting(Grouping::SeriesParallel, 5.44, field);
            let c = Currents {
                armature: [350.0; 2],
                field: if matches!(field, Field::Full) {
                    [350.0; 2]
                } else {
                    [150.0, 149.0]
                },
            };
            let after = map_currents(&params, Some(&series), Some(&parallel), &c);
            assert_eq!(after, c);
            assert_eq!(line_current(Some(&parallel), &after), 700.0);
            assert_eq!(
                magnetic_energy(&params, Some(&series), &c),
                magnetic_energy(&params, Some(&parallel), &after)
            );
        }
    }

    #[test]
    fn series_parallel_to_series_conserves_the_combined_flux() {
        let params = eu07();
        let parallel = setting(Grouping::SeriesParallel, 0.0, Field::Full);
        let series = setting(Grouping::Series, 0.0, Field::Full);
        let c = Currents {
            armature: [500.0, 400.0],
            field: [500.0, 400.0],
        };
        let after = map_currents(&params, Some(&parallel), Some(&series), &c);
        assert_eq!(after.armature, [450.0; 2]);
        assert_eq!(after.field, [450.0; 2]);
        // Lost: (L_t + L_sz)·(500² + 400²) − 2(L_t + L_sz)·450² = 0.012 H · 5000 A² = 60 J.
        let lost = magnetic_energy(&params, Some(&parallel), &c)
            - magnetic_energy(&params, Some(&series), &after);
        assert!((lost - 60.0).abs() <= 1e-9, "{lost} J");
    }

    #[test]
    fn shunted_series_parallel_to_series_merges_armatures_only() {
        let params = eu07();
        let parallel = setting(Grouping::SeriesParallel, 0.0, shunt(0.1));
        let series = setting(Grouping::Series, 1.0, shunt(0.1));
        let c = Currents {
            armature: [500.0, 300.0],
            field: [280.0, 170.0],
        };
        let after = map_currents(&params, Some(&parallel), Some(&series), &c);
        assert_eq!(after.armature, [400.0; 2]);
        assert_eq!(after.field, c.field);
    }

    #[test]
    fn open_circuit_has_no_current_and_releases_all_energy() {
        let params = eu07();
        let s = setting(Grouping::Series, 0.0, Field::Full);
        let c = Currents {
            armature: [300.0; 2],
            field: [300.0; 2],
        };
        assert_eq!(map_currents(&params, Some(&s), None, &c), Currents::ZERO);
        assert_eq!(map_currents(&params, None, Some(&s), &c), Currents::ZERO);
        assert_eq!(magnetic_energy(&params, None, &c), 0.0);
        // ½·4(L_t + L_sz)·I² = 2·0.012·300² = 2160 J.
        let stored = magnetic_energy(&params, Some(&s), &c);
        assert!((stored - 2160.0).abs() <= 1e-9);
        assert_eq!(line_current(None, &c), 0.0);
    }

    #[test]
    fn co_co_opening_a_shunt_conserves_flux_and_loses_energy() {
        let params = co_co();
        let w = params.windings;
        let weakened = setting(Grouping::Series, 0.0, shunt(0.03));
        let full = setting(Grouping::Series, 0.0, Field::Full);
        let c = Currents {
            armature: [600.0; 2],
            field: [165.0, 170.0],
        };
        let after = map_currents(&params, Some(&weakened), Some(&full), &c);
        // Six armatures at 600 A and two groups of three fields join one loop.
        let l = (w.armature_inductance, w.field_inductance);
        let expected = (6.0 * l.0 * 600.0 + 3.0 * l.1 * (165.0 + 170.0)) / (6.0 * (l.0 + l.1));
        assert!((after.armature[0] - expected).abs() <= 1e-12 * expected);
        assert_eq!(after.field, after.armature);
        let before_flux = flux_of_loop(&params, &weakened, &c);
        let after_flux = flux_of_loop(&params, &full, &after);
        assert!((before_flux - after_flux).abs() <= 1e-12 * before_flux);
        let lost = magnetic_energy(&params, Some(&weakened), &c)
            - magnetic_energy(&params, Some(&full), &after);
        assert!(lost > 0.0, "{lost} J");
    }

    #[test]
    fn co_co_series_parallel_to_series_conserves_the_combined_flux() {
        let params = co_co();
        let parallel = setting(Grouping::SeriesParallel, 0.0, Field::Full);
        let series = setting(Grouping::Series, 0.0, Field::Full);
        let c = Currents {
            armature: [500.0, 400.0],
            field: [500.0, 400.0],
        };
        let after = map_currents(&params, Some(&parallel), Some(&series), &c);
        assert_eq!(after.armature, [450.0; 2]);
        // Lost: ½·3(L_t + L_sz)·(500² + 400²) − ½·6(L_t + L_sz)·450² = 0.018 H · 5000 A² = 90 J.
        let lost = magnetic_energy(&params, Some(&parallel), &c)
            - magnetic_energy(&params, Some(&series), &after);
        assert!((lost - 90.0).abs() <= 1e-9, "{lost} J");
        // ½·6(L_t + L_sz)·450² stored after the switch.
        let stored = magnetic_energy(&params, Some(&series), &after);
        assert!((stored - 3.0 * 0.012 * 450.0 * 450.0).abs() <= 1e-9);
    }

    #[test]
    fn every_switch_conserves_each_loops_flux_and_never_gains_energy() {
        for params in [eu07(), co_co()] {
            let m = params.motors_per_group as f64;
            let w = params.windings;
            let mut random = Random::new(31);
            for case in 0..400 {
                let from = setting_of_case(&mut random, case, 10.0);
                let to = setting_of_case(&mut random, case / 4, 10.0);
                let c = Currents {
                    armature: [random.uniform(-100.0, 900.0), random.uniform(-100.0, 900.0)],
                    field: [random.uniform(-100.0, 900.0), random.uniform(-100.0, 900.0)],
                };
                let old = c.effective(&from);
                let new = map_currents(&params, Some(&from), Some(&to), &c);
                let full = matches!(to.field, Field::Full);
                for groups in to.grouping.loops() {
                    // Flux linkage m·Σ(L_t·I_t + L_sz·I_sz) of the inductors in the new loop.
                    let flux = |c: &Currents| -> f64 {
                        groups
                            .iter()
                            .map(|&g| {
                                let fields = if full {
                                    w.field_inductance * c.field[g]
                                } else {
                                    0.0
                                };
                                m * (w.armature_inductance * c.armature[g] + fields)
                            })
                            .sum()
                    };
                    let scale = m * 0.012 * 2.0 * 900.0;
                    assert!(
                        (flux(&new) - flux(&old)).abs() <= 1e-12 * scale,
                        "case {case}: {old:?} -> {new:?}"
                    );
                    if !full {
                        for &g in groups.iter() {
                            assert_eq!(new.field[g], old.field[g], "case {case}");
                        }
                    }
                }
                let lost = magnetic_energy(&params, Some(&from), &c)
                    - magnetic_energy(&params, Some(&to), &new);
                assert!(lost >= -1e-9, "case {case}: {lost} J");
            }
        }
    }
}
