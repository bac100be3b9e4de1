//! What a run checks and reports about itself: the energy balance, the end of the track data,
//! the step budget of the whole run and the rows handed to a sink.

use std::io;
use tractive::scenario::Scenario;
use tractive::sim::solver::SolverError;
use tractive::sim::summary::Summary;
use tractive::sim::{simulate, simulate_into, EventKind, RowSink, Signal, SimError, Simulation};

fn scenario(overrides: &[&str]) -> Scenario {
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    Scenario::from_sources(None, &overrides).expect("valid scenario")
}

fn run(overrides: &[&str]) -> Result<Simulation, SimError> {
    simulate(&scenario(overrides), &mut |_| {})
}

/// A 100 m level track.
const SHORT_TRACK: &str = "track.segments=[{ length_m = 100, gradient_permille = 0 }]";

#[test]
fn the_default_run_finds_nothing_wrong_with_itself() {
    let sim = run(&["simulation.duration_s=30"]).unwrap();
    assert!(sim.findings.problems.is_empty(), "{:?}", sim.findings);
    assert!(sim.findings.warnings.is_empty(), "{:?}", sim.findings);
    assert_eq!(sim.end_time, 30.0);
}

#[test]
fn passing_the_end_of_the_track_is_a_warning_and_the_run_goes_on() {
    let sim = run(&["simulation.duration_s=40", SHORT_TRACK]).unwrap();
    let end = sim
        .events
        .iter()
        .find(|e| e.kind == EventKind::EndOfTrack)
        .expect("an end-of-track event");
    let warning = format!(
        "the vehicle passed the end of the track data at 100 m at t = {:.3} s; the last segment \
         was continued",
        end.t
    );
    assert_eq!(sim.findings.warnings, [warning]);
    assert!(sim.findings.problems.is_empty());
    assert_eq!(sim.end_time, 40.0);
    assert!(sim.end.position > 150.0, "{}", sim.end.position);
}

#[test]
fn beyond_end_stop_ends_the_run_at_the_end_of_the_track() {
    let sim = run(&[
        "simulation.duration_s=40",
        SHORT_TRACK,
        "track.beyond_end=stop",
    ])
    .unwrap();
    assert!(sim.end_time < 40.0, "{}", sim.end_time);
    assert!(
        (sim.end.position - 100.0).abs() < 1e-6,
        "{}",
        sim.end.position
    );
    assert_eq!(sim.findings.warnings.len(), 1);
    assert!(
        sim.findings.warnings[0].ends_with("the run stopped there (track.beyond_end = \"stop\")"),
        "{:?}",
        sim.findings.warnings
    );
    let last = sim.recording.column("t").unwrap();
    assert!(*last.last().unwrap() <= sim.end_time);
}

#[test]
fn the_step_budget_counts_the_whole_run_not_each_integration() {
    // The default start-up on the longitudinal model takes about 2700 steps over some 60
    // integrations between events, none of them near 2000 steps. The run stops where the
    // budget ran out, with its results so far.
    let capped = run(&["vehicle.model=longitudinal", "simulation.max_steps=2000"]).unwrap();
    match capped.solver_stop {
        Some(SolverError::TooManySteps { max_steps, t }) => {
            assert_eq!(max_steps, 2000);
            assert!(t > 0.0 && t < 120.0, "{t}");
            assert_eq!(capped.end_time, t);
        }
        other => panic!("expected the step cap, got {other:?}"),
    }
    assert!(
        capped.findings.problems[0].starts_with(
            "the run needed more than simulation.max_steps = 2000 solver steps and stopped at t ="
        ),
        "{:?}",
        capped.findings.problems
    );
    let last = capped.recording.column("t").unwrap();
    assert!(*last.last().unwrap() <= capped.end_time && *last.last().unwrap() > 0.0);
    let full = run(&["vehicle.model=longitudinal", "simulation.max_steps=4000"]).unwrap();
    assert!(full.solver_stop.is_none() && full.findings.problems.is_empty());
}

/// Counts rows and keeps their sum, to compare with the in-memory recording.
#[derive(Default)]
struct Tally {
    columns: usize,
    rows: usize,
    sum: f64,
}

impl RowSink for Tally {
    fn columns(&mut self, signals: &[Signal]) -> io::Result<()> {
        self.columns = signals.len();
        Ok(())
    }

    fn row(&mut self, values: &[f64]) -> io::Result<()> {
        assert_eq!(values.len(), self.columns);
        self.rows += 1;
        self.sum += values.iter().sum::<f64>();
        Ok(())
    }
}

#[test]
fn a_sink_receives_every_row_the_recording_holds() {
    let s = scenario(&["simulation.duration_s=10"]);
    let streamed = simulate_into(&s, Tally::default(), &mut |_| {}).unwrap();
    let kept = simulate(&s, &mut |_| {}).unwrap();
    assert_eq!(streamed.output_rows, kept.recording.len());
    assert_eq!(streamed.recording.rows, kept.recording.len());
    assert_eq!(streamed.recording.columns, kept.recording.signals().len());
    let sum: f64 = (0..kept.recording.len())
        .map(|i| kept.recording.row(i).iter().sum::<f64>())
        .sum();
    assert_eq!(streamed.recording.sum.to_bits(), sum.to_bits());
}

/// Fails on the fifth row, as a full disk would.
#[derive(Debug)]
struct FullDisk(usize);

impl RowSink for FullDisk {
    fn columns(&mut self, _: &[Signal]) -> io::Result<()> {
        Ok(())
    }

    fn row(&mut self, _: &[f64]) -> io::Result<()> {
        self.0 += 1;
        if self.0 == 5 {
            Err(io::Error::other("no space left"))
        } else {
            Ok(())
        }
    }
}

#[test]
fn a_failing_sink_ends_the_run_with_its_error() {
    let s = scenario(&["simulation.duration_s=10"]);
    let error = simulate_into(&s, FullDisk(0), &mut |_| {}).unwrap_err();
    assert!(matches!(error, SimError::Output(_)), "{error}");
    assert_eq!(
        error.to_string(),
        "cannot write the time series: no space left"
    );
}

/// The summary's figures do not depend on how often the time series is sampled: they are
/// tracked on every accepted solver step (issue: 7 s sampling reported 115.1 km/h and 429 A,
/// 500 s sampling 0 A and 0 km/h).
#[test]
fn summary_figures_do_not_depend_on_the_output_interval() {
    let summary = |interval: &str| {
        let s = scenario(&[&format!("simulation.output_interval_s={interval}")]);
        let sim = simulate(&s, &mut |_| {}).expect("runs");
        Summary::of(&s.name, s.simulation.duration_s, &sim)
    };
    let fine = summary("0.05");
    for interval in ["7", "500"] {
        let coarse = summary(interval);
        let close = |a: f64, b: f64, what: &str| {
            assert!(
                (a - b).abs() <= 1e-3 * b.abs(),
                "{what} at {interval} s sampling: {a} vs {b}"
            )
        };
        close(coarse.final_speed_kmh, fine.final_speed_kmh, "final speed");
        close(coarse.final_distance_m, fine.final_distance_m, "distance");
        close(
            coarse.peak_main_current_a,
            fine.peak_main_current_a,
            "peak current",
        );
        close(
            coarse.peak_tractive_effort_kn,
            fine.peak_tractive_effort_kn,
            "peak effort",
        );
        let t40 = |s: &Summary| s.time_to_40_kmh_s.expect("reaches 40 km/h");
        close(t40(&coarse), t40(&fine), "time to 40 km/h");
    }
    assert!(fine.final_speed_kmh > 115.0 && fine.peak_main_current_a > 440.0);
}
