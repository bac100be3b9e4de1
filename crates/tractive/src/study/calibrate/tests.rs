//! Calibration against synthetic measurements: a run with known values plus seeded noise.

use super::*;
use crate::sim::simulate;
use crate::study::SplitMix64;

/// Ten seconds of the default start-up (series notching from standstill), sampled every 10 ms
/// to resolve the current's transients after each notch (where the inductance shows), with the solver
/// held tighter than the default so that its noise stays far below the forward differences'.
/// `train.drawbar_stiffness_n_per_m` is read only with `train.coupling = "drawbar"`; the
/// default couples the train as a lumped mass, so that value cannot change any signal.
const STUDY: &str = r#"
set = [
    "simulation.duration_s=10",
    "simulation.output_interval_s=0.01",
    "simulation.relative_tolerance=1e-6",
]
map = ["I_t=current_A", "speed=speed_kmh"]

[[parameter]]
path = "motor.armature_inductance_h"
bounds = [0.001, 0.02]
start = 0.0065

[[parameter]]
path = "train.resistance.a_n_per_t"
bounds = [5.0, 60.0]
start = 32.0
"#;

/// The unidentifiable parameter added to [`STUDY`].
const DRAWBAR: &str = r#"
[[parameter]]
path = "train.drawbar_stiffness_n_per_m"
bounds = [1.0e6, 1.0e7]
start = 4.0e6
"#;

/// The true values of the synthetic measurement.
const TRUTH: [f64; 2] = [0.0052, 24.0];

/// Noise of each signal: this share of its RMS, so the scaled residuals share one variance.
const NOISE_SHARE: f64 = 0.005;

/// The measured times and, per mapped signal, the noisy samples of a run at [`TRUTH`].
fn measurement(seed: u64) -> (Vec<f64>, Vec<Vec<f64>>) {
    let overrides = [
        "simulation.duration_s=10".to_string(),
        "simulation.output_interval_s=0.01".to_string(),
        "simulation.relative_tolerance=1e-6".to_string(),
        format!("motor.armature_inductance_h={}", TRUTH[0]),
        format!("train.resistance.a_n_per_t={}", TRUTH[1]),
    ];
    let scenario = Scenario::from_sources_in(None, None, &overrides).unwrap();
    let sim = simulate(&scenario, &mut |_| {}).unwrap();
    let time = sim.recording.column("t").unwrap();
    let mut noise = SplitMix64::new(seed);
    let columns = ["I_t", "speed"]
        .iter()
        .map(|name| {
            let clean = sim.recording.column(name).unwrap();
            let rms = (clean.iter().map(|v| v * v).sum::<f64>() / clean.len() as f64).sqrt();
            let sigma = NOISE_SHARE * rms;
            clean.iter().map(|v| v + noise.normal(0.0, sigma)).collect()
        })
        .collect();
    (time, columns)
}

/// Load `text` as a study and fit it to [`measurement`].
fn fit(text: &str) -> Fit {
    let calibration = Calibration::from_text("test.toml", text, Path::new("")).unwrap();
    let (time, columns) = measurement(2024);
    let traces = calibration.traces(&time, &columns).unwrap();
    calibration.fit(&traces).unwrap()
}

#[test]
fn calibration_recovers_the_true_values_within_three_standard_errors() {
    let fit = fit(STUDY);
    assert!(fit.unidentifiable.is_empty(), "{fit:#?}");
    for (p, truth) in fit.parameters.iter().zip(TRUTH) {
        let (value, se) = (p.value.unwrap(), p.standard_error.unwrap());
        assert!(se.is_finite() && se > 0.0, "{p:?}");
        // The record determines both values (about 10 % and 0.2 % here): an error that is a
        // large share of the value would make the next check empty.
        assert!(se < 0.2 * truth, "{p:?}");
        assert!(
            (value - truth).abs() <= 3.0 * se,
            "{}: {value} ± {se}, truth {truth}",
            p.path
        );
        assert!(!p.at_bound, "{p:?}");
    }
    let r = fit.correlation[0][1].unwrap();
    assert!(r.abs() < 1.0, "{r}");
    // The noise is 0.5 % of each signal's RMS: the residuals' RMS is about that.
    for s in &fit.signals {
        let share = s.residual_rms / s.scale;
        assert!((0.004..0.006).contains(&share), "{s:?}");
    }
    assert!(fit.runs >= 3 && fit.runs <= 200, "{}", fit.runs);
}

#[test]
fn a_value_that_no_mapped_signal_depends_on_is_reported_unidentifiable() {
    let fit = fit(&format!("{STUDY}{DRAWBAR}"));
    assert_eq!(fit.unidentifiable, ["train.drawbar_stiffness_n_per_m"]);
    let drawbar = &fit.parameters[2];
    assert!(!drawbar.identifiable);
    assert_eq!((drawbar.value, drawbar.standard_error), (None, None));
    assert!(fit.correlation[2].iter().all(Option::is_none));
    assert!(fit.parameters[..2].iter().all(|p| p.identifiable));
}

#[test]
fn bad_studies_are_refused_with_the_place_and_the_rule() {
    // The error of a study mapping `map` with one parameter at `path` with `rest` of its keys.
    let error = |map: &str, path: &str, rest: &str| {
        let text = format!("map = [\"{map}\"]\n[[parameter]]\npath = \"{path}\"\n{rest}\n");
        Calibration::from_text("bad.toml", &text, Path::new(""))
            .unwrap_err()
            .to_string()
    };
    let inductance = "motor.armature_inductance_h";
    let cases = [
        (
            error("I_t=a", "motor.no_such_h", "bounds = [0, 1]"),
            "parameter[0].path: the scenario has no number at motor.no_such_h",
        ),
        (
            error("I_t=a", inductance, "bounds = [0.01, 0.001]"),
            "parameter[0].bounds: lo must be below hi",
        ),
        (
            error("I_t=a", inductance, "bounds = [0.001, 0.01]\nstart = 0.02"),
            "parameter[0].start: start 0.02 does not lie strictly within the bounds",
        ),
        (
            error("I_nope=a", inductance, "bounds = [0.001, 0.01]"),
            "map: I_nope=a: the scenario records no signal `I_nope`",
        ),
    ];
    for (message, expected) in cases {
        assert!(message.contains(expected), "{message}");
    }
}

#[test]
fn measured_traces_are_checked_before_any_run() {
    let calibration = Calibration::from_text("test.toml", STUDY, Path::new("")).unwrap();
    let back = calibration
        .traces(&[0.0, 1.0, 0.5], &[vec![1.0; 3], vec![1.0; 3]])
        .unwrap_err();
    assert!(back.to_string().contains("strictly increase"), "{back}");
    let zero = calibration
        .traces(&[0.0, 1.0, 2.0], &[vec![1.0; 3], vec![0.0; 3]])
        .unwrap_err();
    assert!(zero.to_string().contains("`speed_kmh` is zero"), "{zero}");
}
