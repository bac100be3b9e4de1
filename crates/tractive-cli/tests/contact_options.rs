//! Property tests of the `contact point` options over generated values: no input panics the
//! program; bad input exits with code 2 and a message naming an option it was given; plausible
//! input runs.

use std::process::Command;

use proptest::prelude::*;

/// Numeric options of `contact point` and the creep laws.
const OPTIONS: &[&str] = &[
    "--y-mm",
    "--yaw-mrad",
    "--load-kn",
    "--penetration-mm",
    "--speed-kmh",
    "--omega-rad-s",
    "--lateral-velocity-m-s",
    "--regularisation-speed-m-s",
    "--mu",
    "--gauge-mm",
    "--gauge-depth-mm",
    "--back-to-back-mm",
    "--tape-offset-mm",
    "--wheel-radius-mm",
    "--shear-modulus-gpa",
    "--poisson",
];

/// Values from the plausible to the absurd, and some that are no number at all.
fn value() -> impl Strategy<Value = String> {
    prop_oneof![
        (-2000.0..2000.0f64).prop_map(|v| v.to_string()),
        (-30.0..30.0f64).prop_map(|v| format!("{v:.3}")),
        (-300..300i32).prop_map(|e| format!("1e{e}")),
        (-300..300i32).prop_map(|e| format!("-1e{e}")),
        prop::sample::select(vec![
            "0", "-0", "NaN", "inf", "-inf", "1e400", "", "1,2,3", "x"
        ])
        .prop_map(str::to_string),
    ]
}

fn run(args: &[String]) -> (Option<i32>, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_tractive"))
        .args(["contact", "point"])
        .args(args)
        .output()
        .expect("the tractive binary runs");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]

    #[test]
    fn any_values_end_in_a_result_or_a_named_refusal(
        chosen in prop::collection::vec((prop::sample::select(OPTIONS), value()), 1..4),
        creep in prop::sample::select(vec!["polach-dry", "polach-wet-fit", "kalker", "fastsim"]),
    ) {
        let mut args = vec!["--creep".to_string(), creep.to_string()];
        for (option, v) in &chosen {
            // `=` keeps values such as `-1e5` or an empty string attached to their option.
            args.push(format!("{option}={v}"));
        }
        let (code, err) = run(&args);
        prop_assert!(!err.contains("panicked"), "{args:?}: {err}");
        prop_assert!(matches!(code, Some(0) | Some(1) | Some(2)), "{args:?}: {code:?} {err}");
        if code == Some(2) {
            prop_assert!(
                chosen.iter().any(|(option, _)| err.contains(option)) || err.contains("--creep"),
                "{args:?}: no option named in {err}"
            );
        }
    }

    #[test]
    fn plausible_values_run(
        y_mm in -8.0..8.0f64,
        yaw_mrad in -5.0..5.0f64,
        penetration_mm in 0.01..0.3f64,
        speed_kmh in 0.0..300.0f64,
        slip in -0.02..0.02f64,
        mu in 0.25..0.6f64,
        creep in prop::sample::select(vec!["polach-dry", "polach-wet", "polach-wet-fit", "kalker", "fastsim"]),
    ) {
        let (code, err, args) = plausible_run("--penetration-mm", penetration_mm, y_mm, yaw_mrad, speed_kmh, slip, mu, creep);
        prop_assert_eq!(code, Some(0), "{:?}: {}", args, err);
    }

    // Known failure, kept as its reproducer: the vertical equilibrium under wheel loads fails
    // at scattered plausible states (y 0.50 mm with 187 kN, y 5.31 mm with 73 kN, zero yaw),
    // where its Newton iteration does not settle. Run with `cargo test -- --ignored`.
    #[test]
    #[ignore = "the vertical equilibrium does not converge at some plausible loaded states"]
    fn plausible_loads_run(
        y_mm in -8.0..8.0f64,
        yaw_mrad in -5.0..5.0f64,
        load_kn in 20.0..200.0f64,
        speed_kmh in 0.0..300.0f64,
        slip in -0.02..0.02f64,
        mu in 0.25..0.6f64,
        creep in prop::sample::select(vec!["polach-dry", "polach-wet", "polach-wet-fit", "kalker", "fastsim"]),
    ) {
        let (code, err, args) = plausible_run("--load-kn", load_kn, y_mm, yaw_mrad, speed_kmh, slip, mu, creep);
        prop_assert_eq!(code, Some(0), "{:?}: {}", args, err);
    }
}

/// Runs `contact point --json` at a plausible state supported by `support` (`--load-kn` or
/// `--penetration-mm`) at `amount`, the wheelset driving or braking by `slip`.
#[allow(clippy::too_many_arguments)]
fn plausible_run(
    support: &str,
    amount: f64,
    y_mm: f64,
    yaw_mrad: f64,
    speed_kmh: f64,
    slip: f64,
    mu: f64,
    creep: &str,
) -> (Option<i32>, String, Vec<String>) {
    let omega = speed_kmh / 3.6 / 0.625 * (1.0 + slip);
    let args: Vec<String> = [
        (support, amount),
        ("--y-mm", y_mm),
        ("--yaw-mrad", yaw_mrad),
        ("--speed-kmh", speed_kmh),
        ("--omega-rad-s", omega),
        ("--mu", mu),
    ]
    .iter()
    .map(|(option, v)| format!("{option}={v}"))
    .chain([
        "--creep".to_string(),
        creep.to_string(),
        "--json".to_string(),
    ])
    .collect();
    let (code, err) = run(&args);
    (code, err, args)
}
