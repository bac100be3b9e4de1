//! Adaptive ROS34PW2 integrator with Jacobian reuse, dense output, events and output sampling.

use nalgebra::DMatrix;

use super::dense_output::HermiteStep;
use super::error::SolverError;
use super::event_location::locate_rising_root;
use super::jacobian;
use super::kinematic::KinematicReduction;
use super::lu::DenseLu;
use super::method::{check_call, Solver, StopReason};
use super::observer::Observer;
use super::options::SolverOptions;
use super::output_clock::OutputClock;
use super::stats::SolverStats;
use super::step_control::StepController;
use super::structure::Structure;
use super::system::{EventFunctions, OdeSystem};
use super::tableau::{Tableau, STAGES};

/// Consecutive singular iteration matrices tolerated before giving up.
const MAX_SINGULAR: usize = 5;
/// Relative resolution of the event location.
const EVENT_RELATIVE_TOLERANCE: f64 = 1e-12;

/// A stage value or the new state is not finite.
#[derive(Debug, Clone, Copy)]
struct NonFinite {
    t: f64,
    index: usize,
}

/// The index of the first entry of `v` that is not finite. Whether there is one is asked first
/// of the whole vector at once (a reduction without early exit, which the compiler vectorises),
/// since nearly always there is none.
fn first_non_finite(v: &[f64]) -> Option<usize> {
    let any = v.iter().fold(false, |any, x| any | !x.is_finite());
    if !any {
        return None;
    }
    v.iter().position(|x| !x.is_finite())
}

/// y ← y + a·x, element by element in index order; `x` at least as long as `y`. An index loop
/// over resliced vectors: on vectors of a few dozen states it takes fewer instructions than a
/// zipped iterator's vectorised loop with its set-up (measured).
fn add_scaled(y: &mut [f64], a: f64, x: &[f64]) {
    let x = &x[..y.len()];
    for i in 0..y.len() {
        y[i] += a * x[i];
    }
}

/// Weighted RMS norm √(Σ_i (v_i / (atol_i + rtol·|w_i|))² / n) (Hairer & Wanner 1996, eq.
/// IV.8.20 style), dimensionless; `absolute` holds atol_i in the unit of state i.
fn scaled_rms(v: &[f64], w: &[f64], absolute: &[f64], relative: f64) -> f64 {
    // Indexed over resliced vectors: no bounds checks, no zipped iterators' set-up.
    let (w, absolute) = (&w[..v.len()], &absolute[..v.len()]);
    let sum: f64 = (0..v.len())
        .map(|i| {
            let q = v[i] / (absolute[i] + relative * w[i].abs());
            q * q
        })
        .sum();
    (sum / v.len().max(1) as f64).sqrt()
}

/// Stiff integrator: the linearly implicit Rosenbrock-W method ROS34PW2 (order 3, L-stable,
/// embedded order-2 error estimate, cubic Hermite dense output).
///
/// Structure: a system that declares its sparsity (`OdeSystem::sparsity`) gets coloured finite
/// differences, the colouring built once per `integrate` call; one that declares tolerance
/// scales (`OdeSystem::absolute_tolerance_scales`) gets a per-state absolute tolerance.
///
/// Work saving: the Jacobian is kept across steps (the W-method keeps its order with an old
/// Jacobian) and refreshed when a step with an old one is rejected, when the step size has to
/// shrink while an old one is in use, and after 20 accepted steps. The LU factors of I/(hγ) − J are kept while the step size does not
/// change, and step-size growths below 20 % are not taken for that reason.
///
/// Restarts: every `integrate` call begins like a new problem, because the caller may have
/// changed the model at an event: a fresh Jacobian, no step-size history, and the first step from
/// `SolverOptions::initial_step` or else estimated from f and its change along an Euler step.
///
/// All work arrays are allocated in `new`; a step allocates nothing.
#[derive(Debug, Clone)]
pub struct Integrator {
    n: usize,
    options: SolverOptions,
    tableau: Tableau,
    stats: SolverStats,
    jac: DMatrix<f64>,
    /// Whether every entry of `jac` outside the declared pattern is zero, as coloured
    /// differences leave it: they then write only the pattern, not the whole matrix.
    jac_zero_outside_pattern: bool,
    dfdt: Vec<f64>,
    /// What the system being integrated declares: quadratures, tolerances, sparsity.
    structure: Structure,
    /// h·γ of the current factorisation.
    factored_h_gamma: f64,
    /// LU of the leading (n − quadratures) block of I/(hγ) − J, its kinematic positions
    /// eliminated.
    lu: DenseLu,
    /// The elimination of the kinematic positions from the stage systems.
    reduction: KinematicReduction,
    stages: Vec<f64>,
    f0: Vec<f64>,
    f1: Vec<f64>,
    y1: Vec<f64>,
    stage_y: Vec<f64>,
    work: Vec<f64>,
    error: Vec<f64>,
    interpolated: Vec<f64>,
    /// C·x_d of a stage solve, one entry per quadrature.
    coupling: Vec<f64>,
    g0: Vec<f64>,
    g1: Vec<f64>,
    g_work: Vec<f64>,
}

impl Integrator {
    /// An integrator for systems of `dimension` states with validated `options`.
    pub fn new(dimension: usize, options: SolverOptions) -> Result<Self, SolverError> {
        options.validate()?;
        let n = dimension;
        Ok(Self {
            n,
            options,
            tableau: Tableau::ros34pw2(),
            stats: SolverStats::default(),
            jac: DMatrix::zeros(n, n),
            jac_zero_outside_pattern: false,
            dfdt: vec![0.0; n],
            structure: Structure::new(n, &options),
            factored_h_gamma: 0.0,
            lu: DenseLu::new(n),
            reduction: KinematicReduction::new(n, &[], None),
            stages: vec![0.0; STAGES * n],
            f0: vec![0.0; n],
            f1: vec![0.0; n],
            y1: vec![0.0; n],
            stage_y: vec![0.0; n],
            work: vec![0.0; n],
            error: vec![0.0; n],
            interpolated: vec![0.0; n],
            coupling: vec![0.0; n],
            g0: Vec::new(),
            g1: Vec::new(),
            g_work: Vec::new(),
        })
    }

    /// Number of states.
    pub fn dimension(&self) -> usize {
        self.n
    }

    /// The options in use.
    pub fn options(&self) -> &SolverOptions {
        &self.options
    }

    /// Takes the system's declared structure for this call, and sizes the LU for its
    /// quadratures and kinematic pairs.
    fn learn_structure(&mut self, system: &impl OdeSystem) -> Result<(), SolverError> {
        self.structure.learn(system, &self.options)?;
        // The pattern may have changed with the system's model.
        self.jac_zero_outside_pattern = false;
        let m = self.n - self.structure.quadratures;
        let structure = &self.structure;
        self.reduction =
            KinematicReduction::new(m, &structure.kinematic, structure.declared_pattern());
        if self.lu.dimension() != self.reduction.size() {
            self.lu = DenseLu::new(self.reduction.size());
        }
        Ok(())
    }

    /// f(t, y) into `f0`, or into `f1` when `into_f0` is false; non-finite values are an error.
    fn evaluate_rhs(
        &mut self,
        system: &mut impl OdeSystem,
        t: f64,
        y: &[f64],
        into_f0: bool,
    ) -> Result<(), SolverError> {
        let target = if into_f0 { &mut self.f0 } else { &mut self.f1 };
        system.rhs(t, y, target);
        self.stats.rhs_evaluations += 1;
        match first_non_finite(target) {
            Some(index) => Err(SolverError::NonFiniteDerivative { t, index }),
            None => Ok(()),
        }
    }

    /// f at the candidate point (t1, y1) into `f1`: needed for the dense output and as the
    /// first stage of the next step.
    fn rhs_at_new_point(&mut self, system: &mut impl OdeSystem, t1: f64) -> Result<(), NonFinite> {
        system.rhs(t1, &self.y1, &mut self.f1);
        self.stats.rhs_evaluations += 1;
        match first_non_finite(&self.f1) {
            Some(index) => Err(NonFinite { t: t1, index }),
            None => Ok(()),
        }
    }

    /// First step from f and its change along an explicit Euler probe step (Hairer, Nørsett &
    /// Wanner 1993, §II.4, "starting step size"), for a method of order 3.
    fn initial_step(
        &mut self,
        system: &mut impl OdeSystem,
        t: f64,
        y: &[f64],
        remaining: f64,
    ) -> f64 {
        let rtol = self.options.relative_tolerance;
        let d0 = scaled_rms(y, y, &self.structure.absolute, rtol);
        let d1 = scaled_rms(&self.f0, y, &self.structure.absolute, rtol);
        let h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        }
        .min(remaining);
        for (i, s) in self.stage_y.iter_mut().enumerate() {
            *s = y[i] + h0 * self.f0[i];
        }
        system.rhs(t + h0, &self.stage_y, &mut self.work);
        self.stats.rhs_evaluations += 1;
        for (w, f) in self.work.iter_mut().zip(&self.f0) {
            *w -= f;
        }
        let d2 = scaled_rms(&self.work, y, &self.structure.absolute, rtol) / h0;
        let largest = d1.max(d2);
        let h1 = if !largest.is_finite() {
            h0 * 1e-3
        } else if largest <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / largest).powf(0.25)
        };
        (100.0 * h0).min(h1).min(remaining)
    }

    /// Jacobian and ∂f/∂t at (t, y): analytic if the system has one, else finite differences,
    /// coloured when the system declared its sparsity. `stage_y` serves as the work vector of
    /// the perturbed state: no stage is in progress.
    fn update_jacobian(
        &mut self,
        system: &mut impl OdeSystem,
        t: f64,
        y: &mut [f64],
    ) -> Result<(), SolverError> {
        self.stats.jacobian_evaluations += 1;
        if system.jacobian(t, y, &mut self.jac) {
            self.jac_zero_outside_pattern = false;
            let (rows, cols) = self.jac.shape();
            if rows != self.n || cols != self.n {
                return Err(SolverError::DimensionMismatch {
                    what: "Jacobian",
                    expected: self.n,
                    found: if rows == self.n { cols } else { rows },
                });
            }
        } else {
            self.stats.rhs_evaluations += jacobian::approximate(
                system,
                t,
                y,
                &self.f0,
                &self.structure,
                &mut self.stage_y,
                &mut self.work,
                &mut self.jac,
                !self.jac_zero_outside_pattern,
            );
            // Dense differences write every entry, coloured ones only the pattern.
            self.jac_zero_outside_pattern = self.structure.pattern.is_some();
        }
        if system.is_autonomous() {
            self.dfdt.fill(0.0);
        } else {
            jacobian::time_derivative(system, t, y, &self.f0, &mut self.work, &mut self.dfdt);
            self.stats.rhs_evaluations += 1;
        }
        if let Some(k) = first_non_finite(self.jac.as_slice()) {
            return Err(SolverError::NonFiniteDerivative {
                t,
                index: k % self.n,
            });
        }
        if let Some(index) = first_non_finite(&self.dfdt) {
            return Err(SolverError::NonFiniteDerivative { t, index });
        }
        Ok(())
    }

    /// LU factors of I/(hγ) − J (its kinematic positions eliminated).
    fn factorize(&mut self, h: f64) -> Result<(), super::lu::Singular> {
        self.factored_h_gamma = h * self.tableau.gamma;
        let jac = self.jac.as_slice();
        self.reduction
            .factorize(jac, self.n, self.factored_h_gamma, &mut self.lu)
    }

    /// Solve (I/(hγ) − J)·x = u in place. With the quadratures last, J = [A 0; C 0], so the
    /// matrix is block lower triangular: x_d from the leading block (see
    /// [`KinematicReduction::solve`]), then x_q = hγ·(u_q + C·x_d). C·x_d is summed column by
    /// column (each column of C is contiguous in `jac`) into `coupling`, in the same order for
    /// every entry as a row-wise sum.
    fn solve_stage(
        (lu, reduction): (&DenseLu, &mut KinematicReduction),
        jac: &DMatrix<f64>,
        h_gamma: f64,
        quadratures: usize,
        u: &mut [f64],
        coupling: &mut [f64],
    ) {
        let n = u.len();
        let m = n - quadratures;
        let (dynamic, quadrature) = u.split_at_mut(m);
        reduction.solve(lu, jac.as_slice(), n, h_gamma, dynamic);
        let coupling = &mut coupling[..quadratures];
        coupling.fill(-0.0);
        for (column, xj) in jac.as_slice().chunks_exact(n).zip(dynamic.iter()) {
            let column = &column[m..m + quadratures];
            for q in 0..quadratures {
                coupling[q] += column[q] * xj;
            }
        }
        for (x, sum) in quadrature.iter_mut().zip(coupling.iter()) {
            *x = h_gamma * (*x + sum);
        }
    }

    /// One ROS34PW2 step of size h from (t, y) with f(t, y) in `f0`: the new state into `y1`,
    /// returning the scaled norm of the local error estimate.
    fn attempt(
        &mut self,
        system: &mut impl OdeSystem,
        t: f64,
        y: &[f64],
        h: f64,
    ) -> Result<f64, NonFinite> {
        let n = self.n;
        let tab = self.tableau;
        let inverse_h = 1.0 / h;
        for i in 0..STAGES {
            let (done, rest) = self.stages.split_at_mut(i * n);
            let u = &mut rest[..n];
            if i == 0 {
                u.copy_from_slice(&self.f0);
            } else {
                self.stage_y.copy_from_slice(y);
                for (j, uj) in done.chunks_exact(n).enumerate() {
                    let a = tab.a[i][j];
                    if a != 0.0 {
                        add_scaled(&mut self.stage_y, a, uj);
                    }
                }
                let stage_t = t + tab.c[i] * h;
                system.rhs(stage_t, &self.stage_y, u);
                self.stats.rhs_evaluations += 1;
                if let Some(index) = first_non_finite(u) {
                    return Err(NonFinite { t: stage_t, index });
                }
                for (j, uj) in done.chunks_exact(n).enumerate() {
                    add_scaled(u, tab.s[i][j] * inverse_h, uj);
                }
            }
            add_scaled(u, h * tab.d[i], &self.dfdt);
            Self::solve_stage(
                (&self.lu, &mut self.reduction),
                &self.jac,
                self.factored_h_gamma,
                self.structure.quadratures,
                u,
                &mut self.coupling,
            );
        }
        self.y1.copy_from_slice(y);
        self.error.fill(0.0);
        for (i, ui) in self.stages.chunks_exact(n).enumerate() {
            let (m, e) = (tab.m[i], tab.e[i]);
            for ((y1, err), u) in self.y1.iter_mut().zip(self.error.iter_mut()).zip(ui) {
                *y1 += m * u;
                *err += e * u;
            }
        }
        if let Some(index) = first_non_finite(&self.y1) {
            return Err(NonFinite { t: t + h, index });
        }
        for (w, (a, b)) in self.work.iter_mut().zip(y.iter().zip(&self.y1)) {
            *w = a.abs().max(b.abs());
        }
        Ok(scaled_rms(
            &self.error,
            &self.work,
            &self.structure.absolute,
            self.options.relative_tolerance,
        ))
    }

    /// The earliest event in (t0, t1] located on the dense output, with its index; `g0` holds
    /// the event functions at t0, and `g1` receives them at t1.
    fn find_event(
        &mut self,
        events: &impl EventFunctions,
        t0: f64,
        t1: f64,
        y0: &[f64],
    ) -> Option<(f64, usize)> {
        if self.g0.is_empty() {
            return None;
        }
        events.evaluate(t1, &self.y1, &mut self.g1);
        let step = HermiteStep {
            t0,
            t1,
            y0,
            y1: &self.y1,
            f0: &self.f0,
            f1: &self.f1,
        };
        let tolerance = EVENT_RELATIVE_TOLERANCE * t1.abs().max(1.0);
        let mut earliest: Option<(f64, usize)> = None;
        for k in 0..self.g0.len() {
            let (before, after) = (self.g0[k], self.g1[k]);
            if !(before < 0.0 && after >= 0.0) {
                continue;
            }
            let (interpolated, g_work) = (&mut self.interpolated, &mut self.g_work);
            let root = locate_rising_root(t0, before, t1, after, tolerance, |tc| {
                step.evaluate(tc, interpolated);
                events.evaluate(tc, interpolated, g_work);
                g_work[k]
            });
            if earliest.is_none_or(|(te, _)| root < te) {
                earliest = Some((root, k));
            }
        }
        earliest
    }
}

impl Solver for Integrator {
    fn stats(&self) -> SolverStats {
        self.stats
    }

    fn set_max_steps(&mut self, max_steps: usize) {
        self.options.max_steps = max_steps.max(1);
    }

    fn integrate<S: OdeSystem, E: EventFunctions, O: Observer>(
        &mut self,
        system: &mut S,
        events: &E,
        t: &mut f64,
        y: &mut [f64],
        t_stop: f64,
        observer: &mut O,
        clock: &mut OutputClock,
    ) -> Result<StopReason, SolverError> {
        check_call(self.n, system, *t, y, t_stop)?;
        self.learn_structure(system)?;
        let event_count = events.count();
        for buffer in [&mut self.g0, &mut self.g1, &mut self.g_work] {
            buffer.resize(event_count, 0.0);
        }
        self.evaluate_rhs(system, *t, y, true)?;
        events.evaluate(*t, y, &mut self.g0);
        clock.start(*t);
        clock.emit_until(*t, |ts| observer.sample(ts, y));
        if *t == t_stop {
            return Ok(StopReason::ReachedStop);
        }

        let max_step = self.options.max_step.unwrap_or(f64::INFINITY);
        let mut h = match self.options.initial_step {
            Some(h0) => h0,
            None => self.initial_step(system, *t, y, t_stop - *t),
        }
        .min(max_step);
        let underflow = 16.0 * f64::EPSILON * t.abs().max(t_stop.abs());
        let reuse = self.options.jacobian_reuse;
        let mut need_jacobian = true;
        let mut jacobian_age = 0_usize;
        let mut rejections_in_row = 0_usize;
        let mut lu_step: Option<f64> = None;
        let mut control = StepController::default();
        let mut failure: Option<NonFinite> = None;
        let mut singular_count = 0_usize;
        let mut attempts = 0_usize;

        loop {
            if attempts >= self.options.max_steps {
                return Err(SolverError::TooManySteps {
                    t: *t,
                    max_steps: self.options.max_steps,
                });
            }
            let remaining = t_stop - *t;
            let reaches_stop = h >= remaining;
            let h_try = if reaches_stop { remaining } else { h };
            if !reaches_stop && h_try <= underflow {
                return Err(match failure {
                    Some(f) => SolverError::NonFiniteDerivative {
                        t: f.t,
                        index: f.index,
                    },
                    None => SolverError::StepSizeUnderflow { t: *t, h: h_try },
                });
            }
            attempts += 1;
            if need_jacobian {
                self.update_jacobian(system, *t, y)?;
                need_jacobian = false;
                jacobian_age = 0;
                lu_step = None;
            }
            if lu_step != Some(h_try) {
                self.stats.lu_decompositions += 1;
                if self.factorize(h_try).is_err() {
                    self.stats.rejected_steps += 1;
                    singular_count += 1;
                    if singular_count >= MAX_SINGULAR {
                        return Err(SolverError::SingularMatrix { t: *t, h: h_try });
                    }
                    lu_step = None;
                    h = control.failed(h_try);
                    continue;
                }
                lu_step = Some(h_try);
            }
            singular_count = 0;

            let t1 = if reaches_stop { t_stop } else { *t + h_try };
            let outcome = self
                .attempt(system, *t, y, h_try)
                .and_then(|err| self.rhs_at_new_point(system, t1).map(|()| err));
            let err = match outcome {
                Err(cause) => {
                    self.stats.rejected_steps += 1;
                    failure = Some(cause);
                    need_jacobian = jacobian_age > 0;
                    h = control.failed(h_try);
                    continue;
                }
                Ok(err) if err > 1.0 => {
                    self.stats.rejected_steps += 1;
                    failure = None;
                    rejections_in_row += 1;
                    need_jacobian =
                        jacobian_age > 0 && rejections_in_row >= reuse.rejections_to_refresh();
                    h = control.rejected(h_try, err);
                    continue;
                }
                Ok(err) => err,
            };

            // Accepted.
            rejections_in_row = 0;
            self.stats.steps += 1;
            failure = None;
            jacobian_age += 1;
            let h_next = control.accepted(h_try, err);
            h = h_next.min(max_step);
            // An old Jacobian may be what limits the step: refresh it when the step has to
            // shrink (if the policy says so), and in any case after its largest age.
            let shrinks = h_next < h_try && jacobian_age > 1 && reuse.refresh_on_shrink();
            if shrinks || jacobian_age >= reuse.max_age() {
                need_jacobian = true;
            }

            let event = self.find_event(events, *t, t1, y);
            let t_end = event.map_or(t1, |(te, _)| te);
            {
                let step = HermiteStep {
                    t0: *t,
                    t1,
                    y0: y,
                    y1: &self.y1,
                    f0: &self.f0,
                    f1: &self.f1,
                };
                let interpolated = &mut self.interpolated;
                clock.emit_until(t_end, |ts| {
                    step.evaluate(ts, interpolated);
                    observer.sample(ts, interpolated);
                });
                if event.is_some() {
                    step.evaluate(t_end, interpolated);
                }
            }
            if let Some((te, index)) = event {
                y.copy_from_slice(&self.interpolated);
                *t = te;
                system.step_accepted(te, y);
                observer.accepted(te, y);
                self.stats.events += 1;
                return Ok(StopReason::Event { index });
            }
            y.copy_from_slice(&self.y1);
            std::mem::swap(&mut self.f0, &mut self.f1);
            std::mem::swap(&mut self.g0, &mut self.g1);
            *t = t1;
            system.step_accepted(t1, y);
            observer.accepted(t1, y);
            if reaches_stop {
                return Ok(StopReason::ReachedStop);
            }
        }
    }
}
