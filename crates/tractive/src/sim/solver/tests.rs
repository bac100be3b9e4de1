//! Numerical tests of the integrator against analytic solutions and published reference values.

use nalgebra::DMatrix;

use super::test_problems::{Brusselator, Robertson, VanDerPol};
use super::*;

#[cfg(feature = "diffsol")]
mod diffsol;

/// Integrates without events or output and returns the final state and the work counters.
fn solve(
    system: &mut impl OdeSystem,
    options: SolverOptions,
    y0: &[f64],
    t_end: f64,
) -> (Vec<f64>, SolverStats) {
    let mut integrator = Integrator::new(y0.len(), options).expect("valid options");
    let mut t = 0.0;
    let mut y = y0.to_vec();
    let reason = integrator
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
    assert_eq!(reason, StopReason::ReachedStop);
    assert_eq!(t, t_end);
    (y, integrator.stats())
}

/// Options that make every step exactly `h`: the error test always passes and the step is
/// capped at `h`.
fn fixed_step(h: f64) -> SolverOptions {
    SolverOptions {
        relative_tolerance: 0.5,
        absolute_tolerance: 1e6,
        initial_step: Some(h),
        max_step: Some(h),
        max_steps: 1_000_000,
        ..SolverOptions::default()
    }
}

/// Harmonic oscillator y₁' = y₂, y₂' = −y₁ (exact solution cos t, −sin t); the Jacobian it
/// hands the solver is `jacobian_scale` times the true one, to exercise the W-method property.
struct Rotation {
    jacobian_scale: f64,
}

impl OdeSystem for Rotation {
    fn dimension(&self) -> usize {
        2
    }
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = y[1];
        dy[1] = -y[0];
    }
    fn jacobian(&mut self, _t: f64, _y: &[f64], jac: &mut DMatrix<f64>) -> bool {
        jac.fill(0.0);
        jac[(0, 1)] = self.jacobian_scale;
        jac[(1, 0)] = -self.jacobian_scale;
        true
    }
}

/// Non-autonomous y' = −2ty, y(0) = 1, exact e^(−t²); checks the ∂f/∂t terms.
struct Gaussian;

impl OdeSystem for Gaussian {
    fn dimension(&self) -> usize {
        1
    }
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = -2.0 * t * y[0];
    }
}

/// Global error at t = 2 with fixed step h.
fn rotation_error(h: f64, jacobian_scale: f64) -> f64 {
    let (y, _) = solve(
        &mut Rotation { jacobian_scale },
        fixed_step(h),
        &[1.0, 0.0],
        2.0,
    );
    ((y[0] - 2f64.cos()).powi(2) + (y[1] + 2f64.sin()).powi(2)).sqrt()
}

fn observed_order(error: impl Fn(f64) -> f64, h: f64) -> f64 {
    (error(h) / error(h / 2.0)).log2()
}

#[test]
fn converges_with_order_three_on_a_rotation() {
    let order = observed_order(|h| rotation_error(h, 1.0), 0.02);
    assert!((order - 3.0).abs() < 0.1, "observed order {order}");
}

/// W-method: the order survives a wrong Jacobian (here half the true one, and none at all).
#[test]
fn keeps_order_three_with_a_wrong_jacobian() {
    for scale in [0.5, 0.0] {
        let order = observed_order(|h| rotation_error(h, scale), 0.02);
        assert!((order - 3.0).abs() < 0.15, "J scale {scale}: order {order}");
    }
}

/// With at most 20 steps the Jacobian and ∂f/∂t of t = 0 (J = 0, ∂f/∂t = −2) serve the whole
/// run (see `Integrator`), so the error constants of both runs belong to the same W-method.
#[test]
fn converges_with_order_three_on_a_time_dependent_problem() {
    let error = |h: f64| {
        let (y, stats) = solve(&mut Gaussian, fixed_step(h), &[1.0], 1.0);
        assert_eq!(stats.jacobian_evaluations, 1);
        (y[0] - (-1f64).exp()).abs()
    };
    let order = observed_order(error, 0.1);
    assert!((order - 3.0).abs() < 0.15, "observed order {order}");
}

/// Tolerance proportionality: with error-per-step control the global error scales like
/// tol^(p/(p+1)) = tol^(3/4) in theory for order p = 3 with an order-2 estimate driving the step
/// (local error ∝ h⁴, controlled quantity ∝ h³); observed close to tol¹ here. Two decades of
/// tolerance must give between 1.2 and 2.8 decades of error.
#[test]
fn global_error_follows_the_tolerance() {
    let error = |rtol: f64| {
        let options = SolverOptions {
            relative_tolerance: rtol,
            absolute_tolerance: rtol,
            ..SolverOptions::default()
        };
        let (y, _) = solve(&mut Gaussian, options, &[1.0], 3.0);
        (y[0] - (-9f64).exp()).abs()
    };
    let (coarse, fine) = (error(1e-5), error(1e-7));
    let ratio = (coarse / fine).log10() / 2.0;
    assert!(coarse < 1e-4 && fine < 1e-6, "errors {coarse:e}, {fine:e}");
    assert!((0.6..1.4).contains(&ratio), "error ∝ tol^{ratio}");
}

/// Robertson's problem to t = 40 against the reference values of Hairer & Wanner (1996, §IV.10):
/// y = (0.7158270687, 9.185534764e-6, 0.2841637457). The linear invariant Σy = 1 is kept to
/// rounding (the analytic Jacobian has zero column sums, which Rosenbrock stages inherit).
#[test]
fn robertson_matches_the_reference_with_pinned_work() {
    let options = SolverOptions {
        relative_tolerance: 1e-6,
        absolute_tolerance: 1e-10,
        ..SolverOptions::default()
    };
    let (y, stats) = solve(&mut Robertson, options, &[1.0, 0.0, 0.0], 40.0);
    let reference = [0.715_827_068_7, 9.185_534_764e-6, 0.284_163_745_7];
    for (got, want) in y.iter().zip(&reference) {
        assert!(((got - want) / want).abs() < 1e-5, "{got} vs {want}");
    }
    assert!((y.iter().sum::<f64>() - 1.0).abs() < 1e-13);
    // Snapshot of the work (3 % band): a change shows a performance regression or improvement.
    assert!((210..=222).contains(&stats.steps), "{stats:?}");
    assert!(stats.rejected_steps <= 6, "{stats:?}");
    assert!((34..=36).contains(&stats.jacobian_evaluations), "{stats:?}");
}

/// The lazy Jacobian reuse still meets the reference on Robertson's problem (a W-method keeps
/// its order with an old Jacobian), with fewer Jacobians than the eager one.
#[test]
fn lazy_jacobian_reuse_keeps_the_accuracy_with_fewer_jacobians() {
    let eager = SolverOptions {
        relative_tolerance: 1e-6,
        absolute_tolerance: 1e-10,
        ..SolverOptions::default()
    };
    let lazy = SolverOptions {
        jacobian_reuse: JacobianReuse::Lazy,
        ..eager
    };
    let (_, eager_stats) = solve(&mut Robertson, eager, &[1.0, 0.0, 0.0], 40.0);
    let (y, stats) = solve(&mut Robertson, lazy, &[1.0, 0.0, 0.0], 40.0);
    let reference = [0.715_827_068_7, 9.185_534_764e-6, 0.284_163_745_7];
    for (got, want) in y.iter().zip(&reference) {
        assert!(((got - want) / want).abs() < 1e-5, "{got} vs {want}");
    }
    assert!(
        stats.jacobian_evaluations < eager_stats.jacobian_evaluations,
        "lazy {stats:?}, eager {eager_stats:?}"
    );
}

/// Fires when y₁ rises through zero (the upward relaxation jump of Van der Pol).
struct UpwardZero;

impl EventFunctions for UpwardZero {
    fn count(&self) -> usize {
        1
    }
    fn evaluate(&self, _t: f64, y: &[f64], out: &mut [f64]) {
        out[0] = y[0];
    }
}

/// Van der Pol μ = 1000: the relaxation period between two upward jumps matches the asymptotic
/// expansion T = (3 − 2 ln 2)μ + 3a·μ^(−1/3) − (2/3)μ⁻¹ln μ (Dorodnicyn 1947; a = 2.338107,
/// the first zero of Ai(−x)), 1614.40 s, whose next terms are O(μ⁻¹) ≈ 1e-3 s.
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
    let mut integrator = Integrator::new(2, options).expect("valid options");
    let mut system = VanDerPol {
        mu,
        analytic_jacobian: false,
    };
    let (mut t, mut y) = (0.0, vec![2.0, 0.0]);
    let mut crossings = Vec::new();
    while crossings.len() < 2 {
        let reason = integrator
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
        // Located to 1e-12·t in time, so y₁ ∈ [0, y₂·1e-12·t].
        assert!(y[0] >= 0.0 && y[0] <= y[1] * 1e-12 * t, "event state {y:?}");
        crossings.push(t);
    }
    let period = crossings[1] - crossings[0];
    assert!(
        (period - expected).abs() < 0.01,
        "T = {period}, expected {expected}"
    );
}

/// Van der Pol μ = 1000 over [0, 2000] with default options and finite-difference Jacobians
/// (the configuration of the traction model): pinned work, and the end state within the
/// tolerance of a run with 100 times tighter tolerances.
#[test]
fn van_der_pol_work_is_pinned() {
    let mut system = VanDerPol {
        mu: 1000.0,
        analytic_jacobian: false,
    };
    let (y, stats) = solve(&mut system, SolverOptions::default(), &[2.0, 0.0], 2000.0);
    let tight = SolverOptions {
        relative_tolerance: 1e-7,
        absolute_tolerance: 1e-8,
        ..SolverOptions::default()
    };
    let (reference, _) = solve(&mut system, tight, &[2.0, 0.0], 2000.0);
    assert!((y[0] - reference[0]).abs() < 1e-4, "{y:?} vs {reference:?}");
    assert!((y[1] - reference[1]).abs() < 1e-6, "{y:?} vs {reference:?}");
    assert!((1100..=1168).contains(&stats.steps), "{stats:?}");
    assert!(stats.rejected_steps <= 120, "{stats:?}");
    assert!(
        (401..=427).contains(&stats.jacobian_evaluations),
        "{stats:?}"
    );
}

/// Prothero–Robinson y' = λ(y − cos t) − sin t, λ = −10⁶, y(0) = 1: exact y = cos t. An
/// explicit method needs h < 2/|λ| = 2 µs; the L-stable method takes large steps and stays on
/// the solution.
struct ProtheroRobinson;

impl OdeSystem for ProtheroRobinson {
    fn dimension(&self) -> usize {
        1
    }
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = -1e6 * (y[0] - t.cos()) - t.sin();
    }
}

/// The step points are on the solution to far below the tolerance (stiff accuracy). The dense
/// output between them carries the cubic Hermite remainder h⁴/384·max|y⁗| (≤ 1.0e-5 with h
/// capped at 0.25 s) plus the step-point error ε of this stiff component amplified through the
/// end slopes f(y) by about 0.15·h·|λ| (ε ≈ 1e-10 gives ≈ 4e-6): together within twice the
/// per-step tolerance atol + rtol·|y| ≤ 1.1e-5.
#[test]
fn linear_stiff_problem_takes_large_steps_and_stays_accurate() {
    let h_max: f64 = 0.25;
    let options = SolverOptions {
        max_step: Some(h_max),
        ..SolverOptions::default()
    };
    let mut integrator = Integrator::new(1, options).expect("valid options");
    let (mut t, mut y) = (0.0, vec![1.0]);
    let mut worst: f64 = 0.0;
    let mut clock = OutputClock::new(0.01).expect("valid interval");
    let mut record = |ts: f64, ys: &[f64]| worst = worst.max((ys[0] - ts.cos()).abs());
    integrator
        .integrate(
            &mut ProtheroRobinson,
            &NoEvents,
            &mut t,
            &mut y,
            10.0,
            &mut record,
            &mut clock,
        )
        .expect("integration succeeds");
    let stats = integrator.stats();
    assert!(
        (y[0] - 10f64.cos()).abs() < 1e-9,
        "end error {}",
        y[0] - 10f64.cos()
    );
    assert!(worst < 2.2e-5, "worst sampled error {worst}");
    assert!(stats.steps < 120, "{stats:?}");
    assert!(
        10.0 / stats.steps as f64 > 1e4 * 2e-6,
        "mean step not large: {stats:?}"
    );
    let (y_free, free) = solve(
        &mut ProtheroRobinson,
        SolverOptions::default(),
        &[1.0],
        10.0,
    );
    assert!(
        (y_free[0] - 10f64.cos()).abs() < 1e-9 && free.steps < 100,
        "{free:?}"
    );
}

/// y' = 1 from y(0) = 0; event when y rises through `level`.
struct Ramp {
    level: f64,
}

impl OdeSystem for Ramp {
    fn dimension(&self) -> usize {
        1
    }
    fn rhs(&mut self, _t: f64, _y: &[f64], dy: &mut [f64]) {
        dy[0] = 1.0;
    }
}

impl EventFunctions for Ramp {
    fn count(&self) -> usize {
        1
    }
    fn evaluate(&self, _t: f64, y: &[f64], out: &mut [f64]) {
        out[0] = y[0] - self.level;
    }
}

#[test]
fn ramp_crossing_is_located_and_does_not_refire() {
    let mut ramp = Ramp { level: 0.731_6 };
    let events = Ramp { level: ramp.level };
    let mut integrator = Integrator::new(1, SolverOptions::default()).expect("valid options");
    let (mut t, mut y) = (0.0, vec![0.0]);
    let mut clock = OutputClock::never();
    let reason = integrator
        .integrate(
            &mut ramp,
            &events,
            &mut t,
            &mut y,
            2.0,
            &mut NoObserver,
            &mut clock,
        )
        .expect("integration succeeds");
    assert_eq!(reason, StopReason::Event { index: 0 });
    assert!((t - 0.731_6).abs() < 1e-9, "t = {t}");
    assert!((y[0] - t).abs() < 1e-12, "y = {}", y[0]);
    // Restarting at the event point with an unchanged state must not fire again.
    let reason = integrator
        .integrate(
            &mut ramp,
            &events,
            &mut t,
            &mut y,
            2.0,
            &mut NoObserver,
            &mut clock,
        )
        .expect("integration succeeds");
    assert_eq!(reason, StopReason::ReachedStop);
    assert_eq!(t, 2.0);
    assert!((y[0] - 2.0).abs() < 1e-12);
    assert_eq!(integrator.stats().events, 1);
}

/// A ball falling under gravity: height, velocity; y'' = −g.
struct Ball;

/// Standard gravity, m/s² (CGPM 1901).
const G: f64 = 9.806_65;

impl OdeSystem for Ball {
    fn dimension(&self) -> usize {
        2
    }
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = y[1];
        dy[1] = -G;
    }
}

/// Impact: the height falls through zero, i.e. −height rises through zero.
struct Floor;

impl EventFunctions for Floor {
    fn count(&self) -> usize {
        1
    }
    fn evaluate(&self, _t: f64, y: &[f64], out: &mut [f64]) {
        out[0] = -y[0];
    }
}

/// Bouncing ball with restitution e: impacts at t₁ = √(2h₀/g), t_{k+1} = t_k + 2e^k·v₁/g with
/// v₁ = g·t₁. Each impact is located to 1e-9 s; output samples are exact multiples of the
/// interval, increasing, without gaps or duplicates across the restarts.
#[test]
fn bouncing_ball_impacts_and_output_samples() {
    let (h0, restitution, interval) = (10.0, 0.8, 0.01);
    let mut integrator = Integrator::new(2, SolverOptions::default()).expect("valid options");
    let mut clock = OutputClock::new(interval).expect("valid interval");
    let (mut t, mut y) = (0.0, vec![h0, 0.0]);
    let mut samples: Vec<(f64, f64)> = Vec::new();
    let mut impacts = Vec::new();
    let t_end = 5.0;
    loop {
        let reason = integrator
            .integrate(
                &mut Ball,
                &Floor,
                &mut t,
                &mut y,
                t_end,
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
    let mut expected = vec![first];
    let mut speed = G * first;
    while expected.len() < impacts.len() + 1 {
        speed *= restitution;
        let next = expected[expected.len() - 1] + 2.0 * speed / G;
        expected.push(next);
    }
    let expected: Vec<f64> = expected.into_iter().filter(|&ti| ti < t_end).collect();
    assert_eq!(impacts.len(), expected.len(), "{impacts:?} vs {expected:?}");
    for (got, want) in impacts.iter().zip(&expected) {
        assert!(
            (got - want).abs() < 1e-9,
            "impact at {got}, expected {want}"
        );
    }
    assert_eq!(samples.len(), 501);
    for (k, (ts, height)) in samples.iter().enumerate() {
        // 0.01 s = 1/100: the clock gives the correctly rounded decimal k/100.
        assert_eq!(*ts, k as f64 / 100.0, "sample {k} (interval {interval})");
        assert!(*height > -1e-9, "height {height} at {ts}");
    }
    // Free flight between impacts is a parabola, reproduced by the dense output.
    let (ts, height) = samples[50];
    assert!((height - (h0 - 0.5 * G * ts * ts)).abs() < 1e-9);
}

/// y' = −k(y − 1) where the caller switches k from 1 to 10⁵ at an event (t = 1): the restart
/// must not reuse the Jacobian of k = 1, with which large steps would be unstable.
struct SwitchedLag {
    rate: f64,
}

impl OdeSystem for SwitchedLag {
    fn dimension(&self) -> usize {
        1
    }
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = -self.rate * (y[0] - 1.0);
    }
}

struct AtTime(f64);

impl EventFunctions for AtTime {
    fn count(&self) -> usize {
        1
    }
    fn evaluate(&self, t: f64, _y: &[f64], out: &mut [f64]) {
        out[0] = t - self.0;
    }
}

#[test]
fn restart_after_a_model_change_uses_a_fresh_jacobian() {
    let mut system = SwitchedLag { rate: 1.0 };
    let mut integrator = Integrator::new(1, SolverOptions::default()).expect("valid options");
    let (mut t, mut y) = (0.0, vec![0.0]);
    let mut clock = OutputClock::never();
    let reason = integrator
        .integrate(
            &mut system,
            &AtTime(1.0),
            &mut t,
            &mut y,
            10.0,
            &mut NoObserver,
            &mut clock,
        )
        .expect("integration succeeds");
    assert_eq!(reason, StopReason::Event { index: 0 });
    assert!((y[0] - (1.0 - (-t).exp())).abs() < 1e-5);
    let before = integrator.stats();
    system.rate = 1e5;
    y[0] = 0.5;
    integrator
        .integrate(
            &mut system,
            &AtTime(1.0),
            &mut t,
            &mut y,
            10.0,
            &mut NoObserver,
            &mut clock,
        )
        .expect("integration succeeds");
    let after = integrator.stats();
    assert!((y[0] - 1.0).abs() < 1e-9, "y = {}", y[0]);
    assert!(after.jacobian_evaluations > before.jacobian_evaluations);
    assert!(
        after.rejected_steps - before.rejected_steps <= 3,
        "{after:?}"
    );
    assert!(after.steps - before.steps < 60, "{after:?}");
}

/// Right-hand side that turns NaN for t > `from` (or at once).
struct PoisonedAfter {
    from: f64,
}

impl OdeSystem for PoisonedAfter {
    fn dimension(&self) -> usize {
        2
    }
    fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = -y[0];
        dy[1] = if t > self.from { f64::NAN } else { 1.0 };
    }
}

#[test]
fn non_finite_values_give_errors_not_panics() {
    let mut integrator = Integrator::new(2, SolverOptions::default()).expect("valid options");
    let mut clock = OutputClock::never();
    let mut run = |system: &mut PoisonedAfter, y0: [f64; 2]| {
        let (mut t, mut y) = (0.0, y0.to_vec());
        let result = integrator.integrate(
            system,
            &NoEvents,
            &mut t,
            &mut y,
            3.0,
            &mut NoObserver,
            &mut clock,
        );
        (result, t)
    };
    let (result, _) = run(&mut PoisonedAfter { from: -1.0 }, [1.0, 0.0]);
    assert_eq!(
        result,
        Err(SolverError::NonFiniteDerivative { t: 0.0, index: 1 })
    );
    let (result, _) = run(&mut PoisonedAfter { from: 10.0 }, [1.0, f64::INFINITY]);
    assert_eq!(
        result,
        Err(SolverError::NonFiniteState { t: 0.0, index: 1 })
    );
    let (result, t_reached) = run(&mut PoisonedAfter { from: 1.0 }, [1.0, 0.0]);
    match result {
        Err(SolverError::NonFiniteDerivative { t, index }) => {
            assert_eq!(index, 1);
            // Found by a stage, or by the ∂f/∂t probe √ε·max(t, 1 s) ≈ 1.5e-8 s ahead of t.
            assert!((t - 1.0).abs() < 2e-8, "t = {t}");
            assert!(
                t_reached <= 1.0 && t_reached > 1.0 - 2e-8,
                "stopped at {t_reached}"
            );
        }
        other => panic!("expected NonFiniteDerivative, got {other:?}"),
    }
}

#[test]
fn bad_calls_are_typed_errors() {
    let mut integrator = Integrator::new(2, SolverOptions::default()).expect("valid options");
    let mut clock = OutputClock::never();
    let (mut t, mut y) = (0.0, vec![1.0]);
    let result = integrator.integrate(
        &mut Ball,
        &NoEvents,
        &mut t,
        &mut y,
        1.0,
        &mut NoObserver,
        &mut clock,
    );
    assert!(matches!(
        result,
        Err(SolverError::DimensionMismatch { what: "state", .. })
    ));
    let mut y = vec![1.0, 0.0];
    let result = integrator.integrate(
        &mut Ball,
        &NoEvents,
        &mut t,
        &mut y,
        -1.0,
        &mut NoObserver,
        &mut clock,
    );
    assert!(matches!(result, Err(SolverError::InvalidInterval { .. })));
    let options = SolverOptions {
        max_steps: 10,
        ..SolverOptions::default()
    };
    let mut short = Integrator::new(2, options).expect("valid options");
    let mut vdp = VanDerPol {
        mu: 1000.0,
        analytic_jacobian: true,
    };
    let result = short.integrate(
        &mut vdp,
        &NoEvents,
        &mut t,
        &mut y,
        2000.0,
        &mut NoObserver,
        &mut clock,
    );
    assert!(matches!(
        result,
        Err(SolverError::TooManySteps { max_steps: 10, .. })
    ));
    assert!(t > 0.0 && t < 2000.0 && y.iter().all(|v| v.is_finite()));
    assert!(matches!(
        Integrator::new(
            2,
            SolverOptions {
                absolute_tolerance: -1.0,
                ..SolverOptions::default()
            }
        ),
        Err(SolverError::InvalidOption {
            name: "absolute_tolerance",
            ..
        })
    ));
}

/// Van der Pol with its energy-like integral q' = y₁² appended as a quadrature, declared or not.
struct VanDerPolWithIntegral {
    declared: bool,
}

impl OdeSystem for VanDerPolWithIntegral {
    fn dimension(&self) -> usize {
        3
    }
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
        let mu = 10.0;
        dy[0] = y[1];
        dy[1] = mu * ((1.0 - y[0] * y[0]) * y[1] - y[0]);
        dy[2] = y[0] * y[0];
    }
    fn quadrature_count(&self) -> usize {
        usize::from(self.declared)
    }
    fn is_autonomous(&self) -> bool {
        self.declared
    }
}

/// Declaring quadratures and autonomy changes the work, not the solution: the block-triangular
/// solve is exact, the skipped Jacobian column and ∂f/∂t are exactly zero.
#[test]
fn declared_quadratures_give_the_same_solution_with_less_work() {
    let options = SolverOptions::default();
    let y0 = [2.0, 0.0, 0.0];
    let (plain, plain_stats) = solve(
        &mut VanDerPolWithIntegral { declared: false },
        options,
        &y0,
        20.0,
    );
    let (fast, fast_stats) = solve(
        &mut VanDerPolWithIntegral { declared: true },
        options,
        &y0,
        20.0,
    );
    assert_eq!(plain_stats.steps, fast_stats.steps);
    for (a, b) in plain.iter().zip(&fast) {
        assert!((a - b).abs() <= 1e-9 * a.abs().max(1.0), "{a} vs {b}");
    }
    let jacobians = fast_stats.jacobian_evaluations;
    assert_eq!(
        plain_stats.rhs_evaluations - fast_stats.rhs_evaluations,
        2 * jacobians
    );
}

/// The 128-state Brusselator with and without its declared band: the coloured Jacobians equal
/// the dense ones bit for bit, so the runs are identical step for step, at 4 instead of 128
/// evaluations per Jacobian (a third of all evaluations in total); and the solution agrees with a run at 1000 times tighter
/// tolerances to within the default tolerance (rtol 1e-5 on values of order 1, times the
/// usual global-to-local factor of ten).
#[test]
fn brusselator_with_declared_sparsity_repeats_the_dense_run_for_far_less_work() {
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
    let (y_dense, dense_stats) = solve(&mut dense.clone(), options, &y0, 10.0);
    let (y_coloured, coloured_stats) = solve(&mut coloured.clone(), options, &y0, 10.0);
    for (a, b) in y_dense.iter().zip(&y_coloured) {
        assert_eq!(a.to_bits(), b.to_bits(), "{a} vs {b}");
    }
    let same_work = |s: SolverStats| (s.steps, s.rejected_steps, s.jacobian_evaluations);
    assert_eq!(same_work(dense_stats), same_work(coloured_stats));
    let saved = coloured_stats.jacobian_evaluations * (128 - 4);
    assert_eq!(
        dense_stats.rhs_evaluations - coloured_stats.rhs_evaluations,
        saved
    );
    assert!(
        3 * coloured_stats.rhs_evaluations < dense_stats.rhs_evaluations,
        "{coloured_stats:?} vs {dense_stats:?}"
    );
    let tight = SolverOptions {
        relative_tolerance: 1e-8,
        absolute_tolerance: 1e-9,
        ..options
    };
    let (reference, _) = solve(&mut coloured.clone(), tight, &y0, 10.0);
    let worst = y_coloured
        .iter()
        .zip(&reference)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-4, "largest deviation {worst}");
}

/// Two Van der Pol oscillators (μ = 10): (y₁, y₂), and a copy z = `unit`·y in its own unit,
/// z' = unit·f(z/unit), whose tolerance factors are declared as (1, 1, unit, unit) or not.
struct TwoUnits {
    unit: f64,
    declare_scales: bool,
}

/// Van der Pol right-hand side with μ = 10 for one oscillator.
fn van_der_pol_10(y1: f64, y2: f64) -> [f64; 2] {
    [y2, 10.0 * (1.0 - y1 * y1) * y2 - y1]
}

impl OdeSystem for TwoUnits {
    fn dimension(&self) -> usize {
        4
    }
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
        let [a, b] = van_der_pol_10(y[0], y[1]);
        let [c, d] = van_der_pol_10(y[2] / self.unit, y[3] / self.unit);
        dy.copy_from_slice(&[a, b, self.unit * c, self.unit * d]);
    }
    fn absolute_tolerance_scales(&self) -> Option<Vec<f64>> {
        self.declare_scales
            .then(|| vec![1.0, 1.0, self.unit, self.unit])
    }
}

/// Scaling a state by a power of two and its absolute tolerance with it changes no rounding,
/// so the copy in units 1024 times smaller with declared factors is integrated exactly like a
/// copy in the same unit: equal work, and z = 1024·y to the bit. Without the factors the small
/// unit is held to a 1024 times tighter tolerance (atol dominates here) and costs more steps.
#[test]
fn per_state_tolerances_follow_the_unit_of_each_state() {
    let options = SolverOptions {
        relative_tolerance: 1e-6,
        absolute_tolerance: 1e-3,
        ..SolverOptions::default()
    };
    let y0 = |unit: f64| [2.0, 0.0, 2.0 * unit, 0.0];
    let run = |unit: f64, declare_scales: bool| {
        let mut system = TwoUnits {
            unit,
            declare_scales,
        };
        solve(&mut system, options, &y0(unit), 20.0)
    };
    let (same_unit, same_stats) = run(1.0, false);
    let (scaled, scaled_stats) = run(1024.0, true);
    let (unscaled, unscaled_stats) = run(1024.0, false);
    assert_eq!(same_stats, scaled_stats);
    for k in 0..4 {
        let unit = if k < 2 { 1.0 } else { 1024.0 };
        assert_eq!(scaled[k].to_bits(), (unit * same_unit[k]).to_bits(), "{k}");
    }
    assert!(
        unscaled_stats.steps > same_stats.steps + same_stats.steps / 2,
        "{unscaled_stats:?} vs {same_stats:?}"
    );
    assert!((unscaled[2] / 1024.0 - same_unit[2]).abs() < 1e-2);
    // Declaring all factors 1 is the same as declaring none, bit for bit.
    let mut ones = TwoUnits {
        unit: 1.0,
        declare_scales: true,
    };
    let (y_ones, ones_stats) = solve(&mut ones, options, &y0(1.0), 20.0);
    assert_eq!(ones_stats, same_stats);
    assert_eq!(y_ones, same_unit);
}

/// A Van der Pol oscillator with a chosen list of tolerance factors and pattern.
#[derive(Default)]
struct Declared {
    scales: Option<Vec<f64>>,
    pattern: Option<Sparsity>,
    quadratures: usize,
    pairs: Vec<(usize, usize)>,
}

impl OdeSystem for Declared {
    fn dimension(&self) -> usize {
        2
    }
    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
        dy.copy_from_slice(&van_der_pol_10(y[0], y[1]));
    }
    fn absolute_tolerance_scales(&self) -> Option<Vec<f64>> {
        self.scales.clone()
    }
    fn sparsity(&self) -> Option<Sparsity> {
        self.pattern.clone()
    }
    fn quadrature_count(&self) -> usize {
        self.quadratures
    }
    fn kinematic_pairs(&self) -> Vec<(usize, usize)> {
        self.pairs.clone()
    }
}

#[test]
fn bad_declarations_are_typed_errors() {
    let mut integrator = Integrator::new(2, SolverOptions::default()).expect("valid options");
    let mut attempt = |system: Declared| {
        let (mut t, mut y) = (0.0, vec![2.0, 0.0]);
        let mut system = system;
        integrator.integrate(
            &mut system,
            &NoEvents,
            &mut t,
            &mut y,
            1.0,
            &mut NoObserver,
            &mut OutputClock::never(),
        )
    };
    let with_scales = |scales: Vec<f64>| Declared {
        scales: Some(scales),
        ..Declared::default()
    };
    for (scales, index) in [
        (vec![1.0, 0.0], 1),
        (vec![f64::NAN, 1.0], 0),
        (vec![1.0, -2.0], 1),
    ] {
        match attempt(with_scales(scales.clone())) {
            Err(SolverError::InvalidToleranceScale { index: i, value }) => {
                assert_eq!(i, index);
                assert_eq!(value.to_bits(), scales[index].to_bits());
            }
            other => panic!("{scales:?}: got {other:?}"),
        }
    }
    assert!(matches!(
        attempt(with_scales(vec![1.0])),
        Err(SolverError::DimensionMismatch {
            what: "absolute tolerance scales",
            expected: 2,
            found: 1
        })
    ));
    let with_pattern = |pattern: Sparsity, quadratures: usize| Declared {
        pattern: Some(pattern),
        quadratures,
        ..Declared::default()
    };
    assert!(matches!(
        attempt(with_pattern(Sparsity::dense(3), 0)),
        Err(SolverError::DimensionMismatch {
            what: "sparsity pattern",
            ..
        })
    ));
    // Declaring y₂ a quadrature while its column is read is a contradiction.
    assert_eq!(
        attempt(with_pattern(Sparsity::dense(2), 1)),
        Err(SolverError::QuadratureInPattern { index: 1, row: 0 })
    );
    assert_eq!(
        attempt(with_pattern(Sparsity::dense(2), 0)),
        Ok(StopReason::ReachedStop)
    );
    // A kinematic pair is a position q and its velocity u, q′ = y_u and nothing else.
    let with_pairs =
        |pairs: Vec<(usize, usize)>, pattern: Option<Sparsity>, quadratures| Declared {
            pairs,
            pattern,
            quadratures,
            ..Declared::default()
        };
    for (pairs, pattern, quadratures) in [
        (vec![(0, 0)], None, 0),
        (vec![(0, 2)], None, 0),
        (vec![(0, 1)], None, 1),
        (vec![(0, 1), (0, 1)], None, 0),
        (vec![(0, 1), (1, 0)], None, 0),
        (vec![(0, 1)], Some(Sparsity::dense(2)), 0),
    ] {
        let result = attempt(with_pairs(pairs.clone(), pattern, quadratures));
        assert!(
            matches!(result, Err(SolverError::InvalidKinematicPair { .. })),
            "{pairs:?}: {result:?}"
        );
    }
}

/// Eliminating y₁ from the stage systems (x₁ = hγ (b₁ + x₂)) is exact algebra: the run takes
/// the same steps to the same solution, to rounding.
#[test]
fn an_eliminated_kinematic_state_gives_the_same_solution() {
    let options = SolverOptions::default();
    let y0 = [2.0, 0.0];
    let (plain, plain_stats) = solve(&mut Declared::default(), options, &y0, 20.0);
    let mut paired = Declared {
        pairs: vec![(0, 1)],
        ..Declared::default()
    };
    let (reduced, reduced_stats) = solve(&mut paired, options, &y0, 20.0);
    assert_eq!(plain_stats.steps, reduced_stats.steps);
    assert_eq!(plain_stats.rejected_steps, reduced_stats.rejected_steps);
    for (a, b) in plain.iter().zip(&reduced) {
        assert!((a - b).abs() <= 1e-9 * a.abs().max(1.0), "{a} vs {b}");
    }
}

/// Records what an observer is told.
#[derive(Default)]
struct Log {
    samples: Vec<f64>,
    accepted: Vec<(f64, Vec<f64>)>,
}

impl Observer for Log {
    fn sample(&mut self, t: f64, _y: &[f64]) {
        self.samples.push(t);
    }
    fn accepted(&mut self, t: f64, y: &[f64]) {
        self.accepted.push((t, y.to_vec()));
    }
}

/// The observer hears every accepted step end once, in order, ending at each event point with
/// the state returned there, and the samples between them.
#[test]
fn the_observer_hears_every_accepted_step_and_the_event_points() {
    let mut integrator = Integrator::new(2, SolverOptions::default()).expect("valid options");
    let mut clock = OutputClock::new(0.1).expect("valid interval");
    let mut log = Log::default();
    let (mut t, mut y) = (0.0, vec![10.0, 0.0]);
    let mut impacts = 0;
    loop {
        let before = log.accepted.len();
        let reason = integrator
            .integrate(&mut Ball, &Floor, &mut t, &mut y, 4.0, &mut log, &mut clock)
            .expect("integration succeeds");
        assert!(log.accepted.len() > before);
        let (t_last, y_last) = log.accepted.last().expect("a step").clone();
        assert_eq!((t_last, y_last), (t, y.clone()));
        match reason {
            StopReason::ReachedStop => break,
            StopReason::Event { .. } => {
                impacts += 1;
                y[1] *= -0.8;
            }
        }
    }
    let stats = integrator.stats();
    assert_eq!(impacts, 2);
    assert_eq!(log.accepted.len(), stats.steps);
    assert!(log.accepted.windows(2).all(|w| w[0].0 < w[1].0));
    assert_eq!(log.samples.len(), 41);
}
