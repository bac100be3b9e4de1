//! Studies through the library: the file's checks, the cases it makes, runs that match single
//! runs bit for bit whatever the number of worker threads, failures recorded per case.

use std::path::Path;
use tractive::scenario::{name_with_overrides, Scenario, SignalSet};
use tractive::sim::simulate;
use tractive::sim::summary::Summary;
use tractive::study::{CaseStatus, Study, StudyError};

fn study(text: &str) -> Result<Study, StudyError> {
    Study::from_text("test.toml", text, Path::new("."))
}

/// The issues of a study that must fail, as `path: message` lines.
fn issues(text: &str) -> Vec<String> {
    let error = study(text).expect_err("the study is refused");
    error.issues.iter().map(|i| i.to_string()).collect()
}

/// A single run as `tractive run --set …` makes it, with no time series.
fn single_run(overrides: &[String]) -> Summary {
    let mut scenario = Scenario::from_sources(None, overrides).expect("valid scenario");
    scenario.name = name_with_overrides(&scenario.name, overrides);
    scenario.simulation.signals = SignalSet::SummaryOnly;
    let sim = simulate(&scenario, &mut |_| {}).expect("the run finishes");
    Summary::of(&scenario.name, scenario.simulation.duration_s, &sim)
}

const SHORT: &str = "set = [\"simulation.duration_s=20\"]\n";

#[test]
fn a_range_gives_evenly_spaced_values_with_both_ends() {
    let s =
        study("[[vary]]\npath = \"drive.gear_ratio\"\nfrom = 3.5\nto = 5.5\nsteps = 9\n").unwrap();
    let ratios: Vec<String> = s.cases.iter().map(|c| c.overrides().join(" ")).collect();
    assert_eq!(ratios.len(), 9);
    assert_eq!(ratios[0], "drive.gear_ratio=3.5");
    assert_eq!(ratios[1], "drive.gear_ratio=3.75");
    assert_eq!(ratios[8], "drive.gear_ratio=5.5");
    let scenario = s.cases[1].scenario.as_ref().unwrap();
    assert_eq!(scenario.drive.gear_ratio, 3.75);
    assert_eq!(scenario.simulation.signals, SignalSet::SummaryOnly);
}

#[test]
fn entries_combine_as_a_grid_and_paired_lists_move_together() {
    let s = study(
        "[[vary]]\npaths = [\"train.mass_t\", \"adhesion.rail\"]\n\
         values = [[200, \"dry\"], [300, \"wet\"]]\n\
         [[vary]]\npath = \"drive.gear_ratio\"\nvalues = [4.0, 5.0, 6.0]\n",
    )
    .unwrap();
    assert_eq!(s.cases.len(), 6);
    assert_eq!(
        s.cases[4].overrides(),
        [
            "train.mass_t=300",
            "adhesion.rail=\"wet\"",
            "drive.gear_ratio=5.0"
        ]
    );
    assert_eq!(
        s.varied_paths(),
        ["train.mass_t", "adhesion.rail", "drive.gear_ratio"]
    );
}

#[test]
fn random_samples_are_reproducible_from_the_seed() {
    let text = |seed: u64| {
        format!(
            "[[vary]]\npath = \"train.mass_t\"\nuniform = [150, 450]\nsamples = 50\nseed = {seed}\n\
             [[vary]]\npath = \"adhesion.friction_coefficient\"\nnormal = [0.3, 0.03]\n\
             samples = 2\nseed = {seed}\n"
        )
    };
    let values =
        |s: &Study| -> Vec<Vec<String>> { s.cases.iter().map(|c| c.overrides()).collect() };
    let first = study(&text(7)).unwrap();
    assert_eq!(first.cases.len(), 100);
    assert_eq!(values(&first), values(&study(&text(7)).unwrap()));
    assert_ne!(values(&first), values(&study(&text(8)).unwrap()));
    for case in &first.cases {
        let mass = case.scenario.as_ref().unwrap().train.mass_t;
        assert!((150.0..450.0).contains(&mass), "{mass}");
    }
    // The resolved study holds the drawn values: loading it again gives the same cases.
    let again = study(&first.resolved_toml()).unwrap();
    assert_eq!(values(&first), values(&again));
}

#[test]
fn every_problem_of_a_study_file_is_named_with_its_place() {
    assert_eq!(
        issues("[[vary]]\npath = \"drive.gear_ratio\"\nvalues = [4.0]\nstep = 3\n"),
        ["vary[0].step: unknown field `step`, expected one of `path`, `paths`, `values`, `from`, \
          `to`, `steps`, `uniform`, `normal`, `samples`, `seed`"]
    );
    assert_eq!(
        issues("bases = \"x.toml\"\n")[0].split(':').next(),
        Some("bases")
    );
    assert_eq!(
        issues(
            "[[vary]]\npath = \"drive.gear_ratio\"\nfrom = 3.5\nto = 5.5\nsteps = 1\n\
             [[vary]]\npaths = [\"train.mass_t\", \"drive.gear_ratio\"]\nvalues = [[200, 4.0], [300]]\n"
        ),
        [
            "vary[0].steps: must be at least 2 (the range includes both ends), got 1",
            "vary[1].values[1]: has 1 values but `paths` names 2: paired lists need one value \
             per path",
        ]
    );
    let unknown = issues("[[vary]]\npath = \"drive.gear_ratoi\"\nvalues = [4.0, 5.0]\n");
    assert_eq!(unknown.len(), 1, "{unknown:?}");
    assert!(
        unknown[0].starts_with("vary[0]: the scenario has no path drive.gear_ratoi"),
        "{unknown:?}"
    );
    let missing = issues("base = \"no/such/scenario.toml\"\n");
    assert!(
        missing[0].starts_with("base: cannot read ./no/such/scenario.toml"),
        "{missing:?}"
    );
    let set = issues("set = [\"train.masss_t=3\"]\n");
    assert!(
        set[0].starts_with("set: train.masss_t: unknown field"),
        "{set:?}"
    );
    let mixed = issues("[[vary]]\npath = \"train.mass_t\"\nvalues = [1]\nsteps = 3\n");
    assert!(mixed[0].starts_with("vary[0]: give one of"), "{mixed:?}");
    let metric = issues("metrics = [\"time_to_100_kmh_s\", \"peak_curent_a\"]\n");
    assert_eq!(metric.len(), 1, "{metric:?}");
    assert!(
        metric[0].starts_with("metrics[1]: \"peak_curent_a\" is not a summary metric"),
        "{metric:?}"
    );
}

#[test]
fn a_study_shows_the_metrics_it_names_or_the_four_key_ones() {
    let chosen = study("metrics = [\"time_to_100_kmh_s\", \"rms_main_current_a\"]\n").unwrap();
    assert_eq!(chosen.metrics, ["time_to_100_kmh_s", "rms_main_current_a"]);
    // The resolved study keeps them.
    assert_eq!(
        study(&chosen.resolved_toml()).unwrap().metrics,
        chosen.metrics
    );
    let default = study("").unwrap();
    assert_eq!(default.metrics, tractive::study::DEFAULT_METRICS);
}

#[test]
fn a_sweep_over_8_gear_ratios_matches_8_single_runs_bit_for_bit_on_1_and_2_threads() {
    let s = study(&format!(
        "{SHORT}[[vary]]\npath = \"drive.gear_ratio\"\nfrom = 3.5\nto = 5.25\nsteps = 8\n"
    ))
    .unwrap();
    let singles: Vec<Summary> = s
        .cases
        .iter()
        .map(|case| {
            let overrides: Vec<String> = s.set.iter().cloned().chain(case.overrides()).collect();
            single_run(&overrides)
        })
        .collect();
    for jobs in [1, 2] {
        let results = s.run(jobs, &|_| {}).unwrap();
        assert_eq!(results.len(), 8);
        for (single, result) in singles.iter().zip(&results) {
            assert_eq!(result.status, CaseStatus::Ok, "{:?}", result.error);
            assert_eq!(
                result.summary.as_ref(),
                Some(single),
                "case {}",
                result.number
            );
        }
    }
    // The ratios really differ in effect: a higher ratio starts with more tractive effort.
    let efforts: Vec<f64> = singles.iter().map(|s| s.peak_tractive_effort_kn).collect();
    assert!(efforts.windows(2).all(|w| w[0] < w[1]), "{efforts:?}");
}

#[test]
fn a_failed_case_is_recorded_and_the_others_run() {
    let s = study(&format!(
        "{SHORT}[[vary]]\npath = \"drive.gear_ratio\"\nvalues = [4.0, -1.0, \"high\", 5.0]\n"
    ))
    .unwrap();
    let results = s.run(2, &|_| {}).unwrap();
    let status: Vec<CaseStatus> = results.iter().map(|r| r.status).collect();
    assert_eq!(
        status,
        [
            CaseStatus::Ok,
            CaseStatus::Failed,
            CaseStatus::Failed,
            CaseStatus::Ok
        ]
    );
    let negative = results[1].error.as_deref().unwrap();
    assert!(negative.contains("drive.gear_ratio"), "{negative}");
    assert!(results[1].summary.is_none() && results[3].summary.is_some());
}

#[test]
fn an_overload_trip_fails_the_case_only_when_asked() {
    // A relay set just above the notching current trips at the first notch's current peak.
    let text = |fail: bool| {
        format!(
            "fail_on_overload_trip = {fail}\nset = [\"simulation.duration_s=20\", \
             \"control.overload_current_a=370\"]\n\
             [[vary]]\npath = \"drive.gear_ratio\"\nvalues = [4.0]\n"
        )
    };
    let lenient = study(&text(false)).unwrap().run(1, &|_| {}).unwrap();
    let summary = lenient[0].summary.as_ref().unwrap();
    assert!(summary.overload_trips > 0, "the relay trips in this case");
    assert_eq!(lenient[0].status, CaseStatus::Ok);
    let strict = study(&text(true)).unwrap().run(1, &|_| {}).unwrap();
    assert_eq!(strict[0].status, CaseStatus::Failed);
    assert!(strict[0]
        .error
        .as_deref()
        .unwrap()
        .contains("overload relay tripped"));
}
