//! Optimisation studies through the library: the ready gear-ratio study's optimum meets every
//! constraint and beats its neighbouring grid points; bad study files are refused with the
//! place, the rule and the value.

use std::path::Path;
use tractive::scenario::{Scenario, SignalSet};
use tractive::sim::simulate;
use tractive::sim::summary::Summary;
use tractive::study::{Optimisation, StudyError};

fn optimisation(text: &str) -> Result<Optimisation, StudyError> {
    Optimisation::from_text("test.toml", text, Path::new("."))
}

/// The issues of a study that must fail, as `path: message` lines.
fn issues(text: &str) -> Vec<String> {
    let error = optimisation(text).expect_err("the study is refused");
    error.issues.iter().map(|i| i.to_string()).collect()
}

/// One run of the default scenario with `overrides`, no time series.
fn single_run(overrides: &[String]) -> Summary {
    let mut scenario = Scenario::from_sources(None, overrides).expect("valid scenario");
    scenario.simulation.signals = SignalSet::SummaryOnly;
    let sim = simulate(&scenario, &mut |_| {}).expect("the run finishes");
    Summary::of(&scenario.name, scenario.simulation.duration_s, &sim)
}

#[test]
fn the_gear_ratio_optimum_meets_every_constraint_and_beats_its_grid_neighbours() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../studies/gear_ratio_optimum.toml");
    let study = Optimisation::load(&path).expect("the ready study is valid");
    let searched = study.run().expect("the search runs");
    let best = &searched.path[searched.best.expect("a feasible optimum")];
    let ratio = best.values[0];
    let summary = best.detail.result.summary.as_ref().unwrap();
    assert!(summary.peak_main_current_a <= 600.0);
    assert!(summary.top_speed_kmh.is_some_and(|v| v >= 125.0));
    assert!(summary.overload_trips == 0);
    let t100 = summary.time_to_100_kmh_s.unwrap();
    // The motor-speed limit binds: 2390 rpm at 125 km/h is i = 4.505.
    assert!(ratio > 4.4 && ratio < 4.505, "{ratio}");
    // The grid of studies/gear_ratio.toml, 3.5 to 5.5 by 0.25: its points on either side of
    // the optimum are no better, or break a constraint.
    let below = 3.5 + 0.25 * ((ratio - 3.5) / 0.25).floor();
    for neighbour in [below, below + 0.25] {
        let mut overrides = study.set.clone();
        overrides.push(format!("drive.gear_ratio={neighbour}"));
        let s = single_run(&overrides);
        let feasible =
            s.peak_main_current_a <= 600.0 && s.top_speed_kmh.is_some_and(|v| v >= 125.0);
        if feasible {
            let t = s.time_to_100_kmh_s.unwrap();
            assert!(
                t >= t100,
                "i = {neighbour}: {t} s beats the optimum's {t100} s at {ratio}"
            );
        } else {
            assert!(neighbour > 4.505, "i = {neighbour} should be feasible");
        }
    }
    // The path holds each run once, the optimum among them.
    assert!(searched.path.len() <= 20, "{} runs", searched.path.len());
    let report = study.report(&searched);
    assert_eq!(report.objective.value, Some(t100));
    assert_eq!(report.parameters.unwrap()["drive.gear_ratio"], ratio);
    assert!(report.constraints.iter().all(|c| c.satisfied));
    assert_eq!(report.constraints[0].bound, Some(600.0));
    assert_eq!(
        report.constraints[0].bound_from,
        Some("control.overload_current_a")
    );
}

const GOOD: &str = "[objective]\nminimise = \"time_to_100_kmh_s\"\n\
    [[parameter]]\npath = \"drive.gear_ratio\"\nbounds = [3.5, 5.5]\n";

#[test]
fn a_good_study_is_accepted_with_its_defaults() {
    let o = optimisation(GOOD).unwrap();
    assert_eq!(o.parameters.len(), 1);
    assert_eq!(o.parameters[0].dimension.tolerance, 2e-3);
    assert_eq!(o.settings.max_runs, 200);
}

#[test]
fn bad_studies_are_refused_naming_the_place_the_rule_and_the_value() {
    let cases: &[(&str, &str)] = &[
        (
            "[objective]\nminimise = \"time_to_100_kmh_s\"\n\
             [[parameter]]\npath = \"drive.gear_ratio\"\nbounds = [5.5, 3.5]\n",
            "parameter[0].bounds: lo must be below hi, got [5.5, 3.5]",
        ),
        (
            "[objective]\nminimise = \"time_to_110_kmh_s\"\n\
             [[parameter]]\npath = \"drive.gear_ratio\"\nbounds = [3.5, 5.5]\n",
            "objective.minimise: the summary has no metric \"time_to_110_kmh_s\"",
        ),
        (
            "[objective]\nminimise = \"time_to_100_kmh_s\"\n",
            "parameter: give one to three [[parameter]] entries, got 0",
        ),
        (
            "[objective]\nmaximise = \"final_speed_kmh\"\nminimise = \"notches\"\n\
             [[parameter]]\npath = \"drive.gear_ratio\"\nbounds = [3.5, 5.5]\n",
            "objective: give one of",
        ),
        (
            "[objective]\nminimise = \"time_to_100_kmh_s\"\n\
             [[parameter]]\npath = \"drive.gear_ratio\"\nbounds = [3.5, 5.5]\ntolerance = 0\n",
            "parameter[0].tolerance: must be > 0 and below the range hi - lo = 2, got 0",
        ),
        (
            "[objective]\nminimise = \"time_to_100_kmh_s\"\n\
             [[parameter]]\npath = \"drive.gear_ratio\"\nbounds = [0.5, 5.5]\n",
            "parameter[0].bounds: drive.gear_ratio=0.5: ",
        ),
        (
            "[objective]\nminimise = \"time_to_100_kmh_s\"\n\
             [[parameter]]\npath = \"drive.gear_rate\"\nbounds = [3.5, 5.5]\n",
            "parameter[0].bounds: drive.gear_rate=3.5: ",
        ),
        (
            "[objective]\nminimise = \"notches\"\n\
             [[parameter]]\npath = \"train.coaches\"\nbounds = [1.5, 5]\ninteger = true\n",
            "parameter[0].bounds: an integer parameter needs whole-number bounds, got [1.5, 5]",
        ),
        (
            &format!("{GOOD}[[constraint]]\nmetric = \"peak_current\"\nat_most = 600\n"),
            "constraint[0].metric: the summary has no metric \"peak_current\"",
        ),
        (
            &format!(
                "{GOOD}[[constraint]]\nmetric = \"peak_main_current_a\"\nat_most = \"control.relay\"\n"
            ),
            "constraint[0].at_most: the scenario has no number at control.relay",
        ),
        (
            &format!("{GOOD}[[constraint]]\nmetric = \"peak_main_current_a\"\n"),
            "constraint[0]: give one of `at_most` or `at_least`",
        ),
        (
            &format!("{GOOD}[search]\nmax_runs = 0\n"),
            "search.max_runs: must be at least 1, got 0",
        ),
        (
            &format!("{GOOD}[search]\npenalty = -1\n"),
            "search.penalty: must be finite and > 0, got -1",
        ),
        (
            &format!("{GOOD}[search]\nsteps = 3\n"),
            "search.steps: unknown field `steps`",
        ),
    ];
    for (text, expected) in cases {
        let found = issues(text);
        assert!(
            found.iter().any(|i| i.starts_with(expected)),
            "expected {expected:?} in {found:?}"
        );
    }
}
