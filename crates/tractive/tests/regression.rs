//! Every ready scenario, run on the longitudinal model, against its outputs as first written
//! (`tests/data/reference/`, see its README): speed, motion and energies within 1e-4 relative,
//! currents within 0.5 A at every output sample, the energy accounts within 1e-4 and the solver
//! work within 10 %.

use tractive::scenario::Scenario;
use tractive::sim::summary::Summary;
use tractive::sim::{simulate, Simulation};

const CURRENT_TOLERANCE_A: f64 = 0.5;
const RELATIVE_TOLERANCE: f64 = 1e-4;
const SOLVER_WORK_TOLERANCE: f64 = 0.10;

const CURRENTS: [&str; 5] = ["I_line", "I_t", "I_t34", "I_sz12", "I_sz34"];
const RELATIVE: [&str; 5] = ["omega_w1", "x_w1", "v_w1", "E_line", "E_start"];
const EXACT: [&str; 3] = ["t", "position", "field_step"];

struct Reference {
    columns: Vec<String>,
    rows: Vec<Vec<f64>>,
    summary: serde_json::Value,
}

fn reference(name: &str) -> Reference {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/reference");
    let text = std::fs::read_to_string(format!("{dir}/{name}.csv")).expect("reference CSV");
    let mut lines = text.lines();
    let columns = lines
        .next()
        .expect("header")
        .split(',')
        .map(String::from)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().expect("number")).collect())
        .collect();
    let json = std::fs::read_to_string(format!("{dir}/{name}.json")).expect("reference JSON");
    Reference {
        columns,
        rows,
        summary: serde_json::from_str(&json).expect("reference summary"),
    }
}

/// The scenario on the longitudinal model, whose outputs the references are (the default
/// vehicle is the multibody one).
fn run(text: Option<&str>) -> (Scenario, Simulation) {
    let longitudinal = ["vehicle.model=longitudinal".to_string()];
    let scenario = Scenario::from_sources(text.map(|t| ("scenario".to_string(), t)), &longitudinal)
        .expect("valid");
    let sim = simulate(&scenario, &mut |_| {}).expect("run succeeds");
    (scenario, sim)
}

fn column(sim: &Simulation, name: &str) -> Vec<f64> {
    sim.recording
        .column(name)
        .unwrap_or_else(|| panic!("signal {name} is recorded"))
}

/// Largest |a − b| / (|b| + 1e-6·max|b|) over the samples, for a relative comparison that does
/// not divide by the zero at the start of a run.
fn worst_relative(got: &[f64], expected: &[f64]) -> (f64, usize) {
    let floor = 1e-6 * expected.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    got.iter()
        .zip(expected)
        .map(|(a, b)| (a - b).abs() / (b.abs() + floor).max(f64::MIN_POSITIVE))
        .enumerate()
        .fold(
            (0.0, 0),
            |(worst, at), (k, e)| {
                if e > worst {
                    (e, k)
                } else {
                    (worst, at)
                }
            },
        )
}

fn check(name: &str, text: Option<&str>) {
    let reference = reference(name);
    let (scenario, sim) = run(text);
    assert_eq!(
        sim.recording.len(),
        reference.rows.len(),
        "{name}: number of output samples"
    );
    let expected = |c: &str| -> Vec<f64> {
        let k = reference
            .columns
            .iter()
            .position(|x| x == c)
            .expect("column");
        reference.rows.iter().map(|r| r[k]).collect()
    };
    for c in EXACT {
        let got = column(&sim, c);
        let want = expected(c);
        for (k, (a, b)) in got.iter().zip(&want).enumerate() {
            assert!(
                (a - b).abs() <= 1e-9 * b.abs(),
                "{name}: {c} at row {k}: {a} vs {b}"
            );
        }
    }
    for c in CURRENTS {
        let got = column(&sim, c);
        let want = expected(c);
        for (k, (a, b)) in got.iter().zip(&want).enumerate() {
            assert!(
                (a - b).abs() <= CURRENT_TOLERANCE_A,
                "{name}: {c} at t = {} s: {a} A vs {b} A",
                expected("t")[k]
            );
        }
    }
    for c in RELATIVE {
        let (worst, at) = worst_relative(&column(&sim, c), &expected(c));
        assert!(
            worst <= RELATIVE_TOLERANCE,
            "{name}: {c} off by {worst:e} relative at t = {} s",
            expected("t")[at]
        );
    }
    let summary = serde_json::to_value(Summary::of(
        &scenario.name,
        scenario.simulation.duration_s,
        &sim,
    ))
    .expect("summary serialises");
    let balance = &reference.summary["energy_balance"];
    for (key, want) in balance.as_object().expect("energy balance") {
        if key == "relative_residual" {
            continue;
        }
        let want = want.as_f64().expect("number");
        let got = summary["energy_balance"][key].as_f64().expect("number");
        let scale = balance["from_line_mj"].as_f64().expect("number");
        assert!(
            (got - want).abs() <= RELATIVE_TOLERANCE * want.abs().max(1e-3 * scale),
            "{name}: energy {key}: {got} MJ vs {want} MJ"
        );
    }
    for key in ["notches", "overload_trips"] {
        assert_eq!(summary[key], reference.summary[key], "{name}: {key}");
    }
    for key in ["steps", "jacobian_evaluations"] {
        let want = reference.summary["solver"][key].as_f64().expect("count");
        let got = summary["solver"][key].as_f64().expect("count");
        assert!(
            (got - want).abs() <= SOLVER_WORK_TOLERANCE * want,
            "{name}: solver {key}: {got} vs {want}"
        );
    }
}

#[test]
fn default_start_up_matches_the_reference() {
    check("default", None);
}

#[test]
fn paper_fast_control_matches_the_reference() {
    check(
        "paper_fast_control",
        Some(include_str!("../../../scenarios/paper_fast_control.toml")),
    );
}

#[test]
fn paper_slow_control_matches_the_reference() {
    check(
        "paper_slow_control",
        Some(include_str!("../../../scenarios/paper_slow_control.toml")),
    );
}

#[test]
fn wet_rail_wheel_slip_matches_the_reference() {
    check(
        "wet_rail_wheel_slip",
        Some(include_str!("../../../scenarios/wet_rail_wheel_slip.toml")),
    );
}

#[test]
fn drawbar_gradient_curve_matches_the_reference() {
    check(
        "drawbar_gradient_curve",
        Some(include_str!(
            "../../../scenarios/drawbar_gradient_curve.toml"
        )),
    );
}
