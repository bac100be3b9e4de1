//! The variable-order BDF method of the `diffsol` crate behind our [`Solver`] trait, so that the
//! choice of integrator stays a measured one (cargo feature `diffsol`).
//!
//! What it maps: f from [`OdeSystem::rhs`]; ∂f/∂y from [`OdeSystem::jacobian`] or else our own
//! finite differences (coloured when the system declares its sparsity), handed to diffsol as the
//! Jacobian–vector product it asks for; per-state absolute tolerances; events through diffsol's
//! root functions; output samples from diffsol's interpolant.
//!
//! What diffsol cannot do that we need, and what happens instead:
//! - diffsol reports every sign change of a root function, both ways, and only the earliest
//!   one in a step. Our rule fires upward crossings only (see [`EventFunctions`]): a downward
//!   crossing is skipped, and since diffsol then forgets the rest of that step, the rest is
//!   searched here for upward crossings on diffsol's interpolant.
//! - diffsol has no largest step size: `SolverOptions::max_step` is refused.
//! - diffsol counts accepted steps for its budget; `SolverOptions::max_steps` bounds those
//!   (ours bounds attempts).

use std::cell::{Cell, RefCell};

use diffsol::{
    DiffsolError, NalgebraContext, NalgebraLU, NalgebraMat, NalgebraVec, OdeBuilder,
    OdeSolverMethod, OdeSolverState, OdeSolverStopReason, Vector, VectorCommon,
};
use nalgebra::DMatrix;

use super::error::SolverError;
use super::event_location::locate_rising_root;
use super::jacobian;
use super::method::{check_call, Solver, StopReason};
use super::observer::Observer;
use super::options::SolverOptions;
use super::output_clock::OutputClock;
use super::stats::SolverStats;
use super::structure::Structure;
use super::system::{EventFunctions, OdeSystem};

/// Relative resolution of the event location in a step searched here (as in our integrator).
const EVENT_RELATIVE_TOLERANCE: f64 = 1e-12;

/// The BDF solver of `diffsol` (orders 1–5, Newton iteration with the nalgebra dense LU) as a
/// [`Solver`]. Every `integrate` call builds a new diffsol problem at the current point: a
/// restart at order 1 with an estimated first step, as after every event in our integrator.
#[derive(Debug, Clone)]
pub struct DiffsolBdf {
    n: usize,
    options: SolverOptions,
    stats: SolverStats,
    structure: Structure,
}

impl DiffsolBdf {
    /// A BDF solver for systems of `dimension` states with validated `options`; a `max_step`
    /// is refused (diffsol has none).
    pub fn new(dimension: usize, options: SolverOptions) -> Result<Self, SolverError> {
        options.validate()?;
        if let Some(value) = options.max_step {
            return Err(SolverError::InvalidOption {
                name: "max_step",
                value,
                reason: "diffsol's BDF has no largest step size",
            });
        }
        Ok(Self {
            n: dimension,
            options,
            stats: SolverStats::default(),
            structure: Structure::new(dimension, &options),
        })
    }
}

/// The last Jacobian, for the point it was taken at: diffsol asks for J·v column by column
/// (v = e_j) at one point, and each such product is then a product with this matrix.
struct JacobianAt {
    t: f64,
    y: Vec<f64>,
    jac: DMatrix<f64>,
    f0: Vec<f64>,
    perturbation: Vec<f64>,
    work: Vec<f64>,
    fresh: bool,
}

/// The system and counters shared by the closures handed to diffsol (which take `&self`).
struct Shared<'a, S> {
    system: RefCell<&'a mut S>,
    structure: &'a Structure,
    jacobian: RefCell<JacobianAt>,
    rhs_evaluations: Cell<usize>,
    jacobian_evaluations: Cell<usize>,
}

impl<S: OdeSystem> Shared<'_, S> {
    /// f(t, y) into `dy`.
    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) {
        self.system.borrow_mut().rhs(t, y, dy);
        self.rhs_evaluations.set(self.rhs_evaluations.get() + 1);
    }

    /// out = J(t, y)·v, J analytic or by finite differences, taken anew when (t, y) changed.
    fn jacobian_times(&self, t: f64, y: &[f64], v: &[f64], out: &mut [f64]) {
        let mut at = self.jacobian.borrow_mut();
        if !(at.fresh && at.t == t && at.y == y) {
            let at = &mut *at;
            let mut system = self.system.borrow_mut();
            at.t = t;
            at.y.copy_from_slice(y);
            if !system.jacobian(t, y, &mut at.jac) {
                system.rhs(t, y, &mut at.f0);
                let spent = 1 + jacobian::approximate(
                    &mut **system,
                    t,
                    &mut at.y,
                    &at.f0,
                    self.structure,
                    &mut at.perturbation,
                    &mut at.work,
                    &mut at.jac,
                    true,
                );
                self.rhs_evaluations.set(self.rhs_evaluations.get() + spent);
            }
            at.fresh = true;
            self.jacobian_evaluations
                .set(self.jacobian_evaluations.get() + 1);
        }
        let n = y.len();
        let jac = at.jac.as_slice();
        out.fill(0.0);
        for (column, &vj) in jac.chunks_exact(n).zip(v) {
            if vj != 0.0 {
                for (o, a) in out.iter_mut().zip(column) {
                    *o += a * vj;
                }
            }
        }
    }
}

/// The event functions over part of a step, at both ends.
struct Bracket<'a> {
    t0: f64,
    g0: &'a [f64],
    t1: f64,
    g1: &'a [f64],
}

impl Bracket<'_> {
    /// The earliest upward crossing g_k(t0) < 0 ≤ g_k(t1) in (t0, t1] with its index k, located
    /// as in our integrator to 1e-12·max(|t1|, 1 s) on the solution `state_at` gives (written
    /// into `y_work`); an interpolation failure inside the step counts as g_k = NaN.
    fn earliest_rise<E: EventFunctions>(
        &self,
        events: &E,
        y_work: &mut [f64],
        g_work: &mut [f64],
        mut state_at: impl FnMut(f64, &mut [f64]) -> Result<(), DiffsolError>,
    ) -> Option<(f64, usize)> {
        let tolerance = EVENT_RELATIVE_TOLERANCE * self.t1.abs().max(1.0);
        let mut earliest: Option<(f64, usize)> = None;
        for k in 0..self.g0.len() {
            let (before, after) = (self.g0[k], self.g1[k]);
            if !(before < 0.0 && after >= 0.0) {
                continue;
            }
            let root =
                locate_rising_root(
                    self.t0,
                    before,
                    self.t1,
                    after,
                    tolerance,
                    |tc| match state_at(tc, y_work) {
                        Ok(()) => {
                            events.evaluate(tc, y_work, g_work);
                            g_work[k]
                        }
                        Err(_) => f64::NAN,
                    },
                );
            if earliest.is_none_or(|(te, _)| root < te) {
                earliest = Some((root, k));
            }
        }
        earliest
    }
}

/// The state of a diffsol vector as a slice.
fn slice(v: &NalgebraVec<f64>) -> &[f64] {
    v.inner().as_slice()
}

/// Our error for a diffsol failure at time t (s).
fn failure(error: DiffsolError, t: f64, max_steps: usize) -> SolverError {
    match error {
        DiffsolError::OdeSolverError(diffsol::error::OdeSolverError::TooManyTimesteps {
            ..
        }) => SolverError::TooManySteps { t, max_steps },
        other => SolverError::Diffsol {
            t,
            message: other.to_string(),
        },
    }
}

impl Solver for DiffsolBdf {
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
        let n = self.n;
        check_call(n, system, *t, y, t_stop)?;
        self.structure.learn(system, &self.options)?;
        clock.start(*t);
        clock.emit_until(*t, |ts| observer.sample(ts, y));
        if *t == t_stop {
            return Ok(StopReason::ReachedStop);
        }
        let shared = Shared {
            system: RefCell::new(system),
            structure: &self.structure,
            jacobian: RefCell::new(JacobianAt {
                t: *t,
                y: vec![0.0; n],
                jac: DMatrix::zeros(n, n),
                f0: vec![0.0; n],
                perturbation: vec![0.0; n],
                work: vec![0.0; n],
                fresh: false,
            }),
            rhs_evaluations: Cell::new(0),
            jacobian_evaluations: Cell::new(0),
        };
        let start = y.to_vec();
        let event_count = events.count();
        let built = OdeBuilder::<NalgebraMat<f64>>::new()
            .t0(*t)
            .rtol(self.options.relative_tolerance)
            .atol(self.structure.absolute.iter().copied())
            .rhs_implicit(
                |x: &[f64], _p: &[f64], tx: f64, dy: &mut [f64]| shared.rhs(tx, x, dy),
                |x: &[f64], _p: &[f64], tx: f64, v: &[f64], out: &mut [f64]| {
                    shared.jacobian_times(tx, x, v, out)
                },
            )
            .init(
                |_p: &[f64], _t: f64, y0: &mut [f64]| y0.copy_from_slice(&start),
                n,
            )
            .root(
                |x: &[f64], _p: &[f64], tx: f64, g: &mut [f64]| events.evaluate(tx, x, g),
                event_count,
            )
            .build();
        let max_steps = self.options.max_steps;
        let mut problem = built.map_err(|e| failure(e, *t, max_steps))?;
        problem.ode_options.max_number_timesteps = max_steps;
        let mut state = problem
            .bdf_state::<NalgebraLU<f64>>()
            .map_err(|e| failure(e, *t, max_steps))?;
        if let Some(h0) = self.options.initial_step {
            *state.as_mut().h = h0;
        }
        let mut bdf = problem
            .bdf_solver::<NalgebraLU<f64>>(state)
            .map_err(|e| failure(e, *t, max_steps))?;
        bdf.set_stop_time(t_stop)
            .map_err(|e| failure(e, *t, max_steps))?;

        let mut g_before = vec![0.0; event_count];
        let mut g_after = vec![0.0; event_count];
        let mut g_root = vec![0.0; event_count];
        let mut g_work = vec![0.0; event_count];
        let mut y_work = vec![0.0; n];
        events.evaluate(*t, y, &mut g_before);
        let mut interpolated = NalgebraVec::zeros(n, NalgebraContext::default());
        let outcome = loop {
            let reason = match bdf.step() {
                Ok(reason) => reason,
                Err(error) => break Err(failure(error, *t, max_steps)),
            };
            let step_end = bdf.state().t;
            events.evaluate(step_end, slice(bdf.state().y), &mut g_after);
            let mut event = None;
            if let OdeSolverStopReason::RootFound(t_root, index) = reason {
                if g_before[index] < 0.0 {
                    event = Some((t_root, index));
                } else {
                    // A downward crossing: look for upward ones in the rest of the step.
                    let mut state_at = |tc: f64, out: &mut [f64]| {
                        let found = bdf.interpolate_inplace(tc, &mut interpolated);
                        found.map(|()| out.copy_from_slice(slice(&interpolated)))
                    };
                    if let Err(error) = state_at(t_root, &mut y_work) {
                        break Err(failure(error, *t, max_steps));
                    }
                    events.evaluate(t_root, &y_work, &mut g_root);
                    let rest = Bracket {
                        t0: t_root,
                        g0: &g_root,
                        t1: step_end,
                        g1: &g_after,
                    };
                    event = rest.earliest_rise(events, &mut y_work, &mut g_work, state_at);
                }
            }
            let t_end = event.map_or(step_end, |(te, _)| te);
            let mut interpolation_error = None;
            clock.emit_until(t_end, |ts| {
                match bdf.interpolate_inplace(ts, &mut interpolated) {
                    Ok(()) => observer.sample(ts, slice(&interpolated)),
                    Err(error) => interpolation_error = Some(error),
                }
            });
            if let Some(error) = interpolation_error {
                break Err(failure(error, *t, max_steps));
            }
            if let Some((te, index)) = event {
                if let Err(error) = bdf.interpolate_inplace(te, &mut interpolated) {
                    break Err(failure(error, *t, max_steps));
                }
                y.copy_from_slice(slice(&interpolated));
                *t = te;
                observer.accepted(te, y);
                self.stats.events += 1;
                break Ok(StopReason::Event { index });
            }
            y.copy_from_slice(slice(bdf.state().y));
            *t = step_end;
            observer.accepted(step_end, y);
            std::mem::swap(&mut g_before, &mut g_after);
            if reason == OdeSolverStopReason::TstopReached {
                *t = t_stop;
                break Ok(StopReason::ReachedStop);
            }
        };
        let counts = bdf.get_statistics();
        self.stats.steps += counts.number_of_steps;
        self.stats.rejected_steps +=
            counts.number_of_error_test_failures + counts.number_of_nonlinear_solver_fails;
        self.stats.lu_decompositions += counts.number_of_linear_solver_setups;
        self.stats.rhs_evaluations += shared.rhs_evaluations.get();
        self.stats.jacobian_evaluations += shared.jacobian_evaluations.get();
        outcome
    }
}
