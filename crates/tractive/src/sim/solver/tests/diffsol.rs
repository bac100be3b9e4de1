//! diffsol's BDF behind the `Solver` trait on the problems our integrator is tested on: the
//! same solutions within tolerance, the same event semantics, the same output samples.

use super::*;
use crate::sim::solver::test_problems::StiffChain;

/// Integrates with `solver` from y0 over [0, t_end] without events; the end state.
fn end_state(
    solver: &mut impl Solver,
    system: &mut impl OdeSystem,
    y0: &[f64],
    t_end: f64,
) -> Vec<f64> {
    let (mut t, mut y) = (0.0, y0.to_vec());
    let reason = solver
        .integrate(
            system,
            &NoEvents,
            &mut t,
            &mut y,
            t_end,
            &mut NoObserver,
            &mut OutputClock::never(),
        )
        .expect("integration succeeds");
    assert_eq!((reason, t), (StopReason::ReachedStop, t_end));
    y
}

fn bdf(n: usize, options: SolverOptions) -> DiffsolBdf {
    DiffsolBdf::new(n, options).expect("valid options")
}

/// Robertson to t = 40 against Hairer & Wanner's reference values, as for our integrator.
#[test]
fn robertson_matches_the_reference() {
    let options = SolverOptions {
        relative_tolerance: 1e-6,
        absolute_tolerance: 1e-10,
        ..SolverOptions::default()
    };
    let mut solver = bdf(3, options);
    let y = end_state(&mut solver, &mut Robertson, &[1.0, 0.0, 0.0], 40.0);
    let reference = [0.715_827_068_7, 9.185_534_764e-6, 0.284_163_745_7];
    for (got, want) in y.iter().zip(&reference) {
        assert!(((got - want) / want).abs() < 1e-4, "{got} vs {want}");
    }
    let stats = solver.stats();
    assert!(
        stats.steps > 50 && stats.jacobian_evaluations > 0,
        "{stats:?}"
    );
    assert!(
        stats.lu_decompositions >= stats.jacobian_evaluations,
        "{stats:?}"
    );
}

/// The 128-state Brusselator: BDF with coloured differences repeats BDF with dense ones (the
/// Jacobians are equal bit for bit) for far fewer evaluations, and lands on our integrator's
/// solution within the tolerance.
#[test]
fn brusselator_agrees_with_ours_and_colours_the_same_way() {
    let dense = Brusselator {
        points: 64,
        declare_sparsity: false,
    };
    let coloured = Brusselator {
        declare_sparsity: true,
        ..dense
    };
    let y0 = dense.initial_state();
    let options = SolverOptions::default();
    let mut dense_bdf = bdf(128, options);
    let y_dense = end_state(&mut dense_bdf, &mut dense.clone(), &y0, 10.0);
    let mut coloured_bdf = bdf(128, options);
    let y_coloured = end_state(&mut coloured_bdf, &mut coloured.clone(), &y0, 10.0);
    assert_eq!(y_dense, y_coloured);
    let (d, c) = (dense_bdf.stats(), coloured_bdf.stats());
    assert_eq!(
        (d.steps, d.jacobian_evaluations),
        (c.steps, c.jacobian_evaluations)
    );
    assert_eq!(
        d.rhs_evaluations - c.rhs_evaluations,
        c.jacobian_evaluations * (128 - 4)
    );
    let mut ours = Integrator::new(128, options).expect("valid options");
    let y_ours = end_state(&mut ours, &mut coloured.clone(), &y0, 10.0);
    let worst = y_ours
        .iter()
        .zip(&y_coloured)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-3, "largest difference {worst}");
}

/// The stiff chain of lags (rates 1e6 … 0.1 1/s) settles at 1 for both solvers.
#[test]
fn stiff_chain_settles_like_ours() {
    let mut system = StiffChain::new(20, 1e6, 0.1);
    let y0 = vec![0.0; 20];
    let options = SolverOptions::default();
    let theirs = end_state(&mut bdf(20, options), &mut system, &y0, 100.0);
    let mut ours = Integrator::new(20, options).expect("valid options");
    let mine = end_state(&mut ours, &mut system, &y0, 100.0);
    for (a, b) in theirs.iter().zip(&mine) {
        assert!((a - b).abs() < 1e-4, "{a} vs {b}");
    }
}

/// Van der Pol μ = 1000: two upward crossings of y₁ through zero a period apart, the downward
/// ones between them (which diffsol reports too) skipped.
#[test]
fn van_der_pol_period_matches_the_asymptotic_formula() {
    let mu: f64 = 1000.0;
    let expected = (3.0 - 2.0 * 2f64.ln()) * mu + 3.0 * 2.338_107 * mu.powf(-1.0 / 3.0)
        - 2.0 / 3.0 * mu.ln() / mu;
    let options = SolverOptions {
        relative_tolerance: 1e-7,
        absolute_tolerance: 1e-8,
        ..SolverOptions::default()
    };
    let mut solver = bdf(2, options);
    let mut system = VanDerPol {
        mu,
        analytic_jacobian: false,
    };
    let (mut t, mut y) = (0.0, vec![2.0, 0.0]);
    let mut crossings = Vec::new();
    while crossings.len() < 2 {
        let reason = solver
            .integrate(
                &mut system,
                &UpwardZero,
                &mut t,
                &mut y,
                4000.0,
                &mut NoObserver,
                &mut OutputClock::never(),
            )
            .expect("integration succeeds");
        assert_eq!(reason, StopReason::Event { index: 0 }, "at t = {t}");
        assert!(y[1] > 0.0, "upward: y₂ = {}", y[1]);
        assert!(y[0].abs() < 1e-6, "event state {y:?}");
        crossings.push(t);
    }
    let period = crossings[1] - crossings[0];
    assert!(
        (period - expected).abs() < 0.05,
        "T = {period}, expected {expected}"
    );
}

/// The bouncing ball: impacts at the analytic times, output samples at exact multiples of the
/// interval without gaps or repeats across the restarts, as for our integrator.
#[test]
fn bouncing_ball_impacts_and_output_samples() {
    let (h0, restitution) = (10.0, 0.8);
    let options = SolverOptions {
        relative_tolerance: 1e-8,
        absolute_tolerance: 1e-10,
        ..SolverOptions::default()
    };
    let mut solver = bdf(2, options);
    let mut clock = OutputClock::new(0.01).expect("valid interval");
    let (mut t, mut y) = (0.0, vec![h0, 0.0]);
    let mut samples: Vec<(f64, f64)> = Vec::new();
    let mut impacts = Vec::new();
    loop {
        let reason = solver
            .integrate(
                &mut Ball,
                &Floor,
                &mut t,
                &mut y,
                5.0,
                &mut |ts: f64, ys: &[f64]| samples.push((ts, ys[0])),
                &mut clock,
            )
            .expect("integration succeeds");
        match reason {
            StopReason::ReachedStop => break,
            StopReason::Event { index } => {
                assert_eq!(index, 0);
                impacts.push(t);
                y[1] *= -restitution;
            }
        }
    }
    let first = (2.0 * h0 / G).sqrt();
    let second = first + 2.0 * restitution * G * first / G;
    assert_eq!(impacts.len(), 2, "{impacts:?}");
    assert!((impacts[0] - first).abs() < 1e-6, "{impacts:?}");
    assert!((impacts[1] - second).abs() < 1e-6, "{impacts:?}");
    assert_eq!(samples.len(), 501);
    for (k, (ts, height)) in samples.iter().enumerate() {
        assert_eq!(*ts, k as f64 / 100.0, "sample {k}");
        assert!(*height > -1e-6, "height {height} at {ts}");
    }
    let (ts, height) = samples[50];
    assert!((height - (h0 - 0.5 * G * ts * ts)).abs() < 1e-6);
}

/// g₀ = 0.5 − y falls through zero at t = 0.5 and must not fire; g₁ = y − 0.5001 rises 0.1 ms
/// later inside the same step, where diffsol, having reported g₀, no longer looks.
struct FallThenRise;

impl EventFunctions for FallThenRise {
    fn count(&self) -> usize {
        2
    }
    fn evaluate(&self, _t: f64, y: &[f64], out: &mut [f64]) {
        out[0] = 0.5 - y[0];
        out[1] = y[0] - 0.5001;
    }
}

#[test]
fn only_upward_crossings_fire_also_after_a_downward_one_in_the_same_step() {
    let mut solver = bdf(1, SolverOptions::default());
    let (mut t, mut y) = (0.0, vec![0.0]);
    let reason = solver
        .integrate(
            &mut Ramp { level: 0.0 },
            &FallThenRise,
            &mut t,
            &mut y,
            2.0,
            &mut NoObserver,
            &mut OutputClock::never(),
        )
        .expect("integration succeeds");
    assert_eq!(reason, StopReason::Event { index: 1 });
    assert!((t - 0.5001).abs() < 1e-9, "t = {t}");
    assert!((y[0] - t).abs() < 1e-9);
    // And the restart at the event point does not fire again.
    let reason = solver
        .integrate(
            &mut Ramp { level: 0.0 },
            &FallThenRise,
            &mut t,
            &mut y,
            2.0,
            &mut NoObserver,
            &mut OutputClock::never(),
        )
        .expect("integration succeeds");
    assert_eq!((reason, t), (StopReason::ReachedStop, 2.0));
    assert_eq!(solver.stats().events, 1);
}

/// Per-state tolerances reach diffsol: the copy in units 1024 times smaller with declared
/// factors costs what the copy in the same unit costs.
#[test]
fn per_state_tolerances_reach_diffsol() {
    let options = SolverOptions {
        relative_tolerance: 1e-6,
        absolute_tolerance: 1e-3,
        ..SolverOptions::default()
    };
    let run = |unit: f64, declare_scales: bool| {
        let mut solver = bdf(4, options);
        let mut system = TwoUnits {
            unit,
            declare_scales,
        };
        let y = end_state(&mut solver, &mut system, &[2.0, 0.0, 2.0 * unit, 0.0], 20.0);
        (y, solver.stats())
    };
    let (same, same_stats) = run(1.0, false);
    let (scaled, scaled_stats) = run(1024.0, true);
    let (_, unscaled_stats) = run(1024.0, false);
    assert_eq!(same_stats.steps, scaled_stats.steps);
    assert!((scaled[2] / 1024.0 - same[2]).abs() < 1e-9);
    assert!(
        unscaled_stats.steps > same_stats.steps,
        "{unscaled_stats:?}"
    );
}

#[test]
fn a_largest_step_is_refused() {
    let options = SolverOptions {
        max_step: Some(0.1),
        ..SolverOptions::default()
    };
    assert!(matches!(
        DiffsolBdf::new(2, options),
        Err(SolverError::InvalidOption {
            name: "max_step",
            ..
        })
    ));
}
