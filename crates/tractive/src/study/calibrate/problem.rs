//! The least-squares problem handed to the `levenberg-marquardt` crate: parameters in, scaled
//! residuals out, each evaluation one run, the Jacobian by forward differences.
//!
//! Bounds: LM moves unbounded variables `u`, each mapped into its parameter's bounds by
//! `p = lo + (hi − lo)(1 + sin u)/2` (the transform of MINUIT, F. James and M. Roos, 1975), so
//! every run lies within the bounds and LM never pushes against one; its Jacobian is the
//! parameters' times `dp/du = (hi − lo) cos(u)/2`. A start on a bound would have `dp/du = 0`:
//! starts lie strictly within the bounds. Every run is remembered by its parameters, so the
//! point LM returns to, and the base point of each Jacobian, cost no second run. Parameters can
//! be held at their start ([`Problem::hold`]): LM then moves only the others.

use super::traces::Traces;
use levenberg_marquardt::LeastSquaresProblem;
use nalgebra::{DMatrix, DVector, Dyn, VecStorage, U1};
use rayon::prelude::*;
use std::sync::Mutex;

/// One scenario value fitted, as the problem sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Interval {
    pub lo: f64,
    pub hi: f64,
}

/// A run's simulated signals at the measured times, or why it failed.
pub(super) type RunResult = Result<Vec<Vec<f64>>, String>;

/// What the problem remembers of one run.
#[derive(Debug, Clone)]
pub(super) struct Evaluation {
    /// The parameters.
    pub params: Vec<f64>,
    /// The scaled residuals.
    pub residuals: DVector<f64>,
    /// The simulated signals at the measured times.
    pub simulated: Vec<Vec<f64>>,
    /// `Σ r²`.
    pub ssr: f64,
}

/// The problem: where LM is, the runs so far, the first failure.
pub(super) struct Problem<'a> {
    /// The current unbounded variables of the free parameters.
    u: DVector<f64>,
    /// The variables of the start.
    u_start: DVector<f64>,
    /// Every parameter's start.
    start: Vec<f64>,
    /// The parameters LM moves, by index; the others stay at their start.
    free: Vec<usize>,
    bounds: Vec<Interval>,
    traces: &'a Traces,
    /// One run of the scenario at the given parameters.
    run: &'a (dyn Fn(&[f64]) -> RunResult + Sync),
    /// Relative step `δ` of the forward differences.
    step: f64,
    /// Runs allowed during the search; past it residuals are refused and LM stops.
    budget: usize,
    /// Whether the budget still applies (not for the final Jacobian).
    searching: bool,
    /// Every run, in order.
    pub evaluations: Mutex<Vec<Evaluation>>,
    /// The first run failure or budget stop.
    pub stop: Mutex<Option<String>>,
}

impl<'a> Problem<'a> {
    /// A problem starting at the parameters `start`, strictly within the bounds.
    pub fn new(
        start: &[f64],
        bounds: Vec<Interval>,
        traces: &'a Traces,
        run: &'a (dyn Fn(&[f64]) -> RunResult + Sync),
        step: f64,
        budget: usize,
    ) -> Problem<'a> {
        let mut problem = Problem {
            u: DVector::zeros(0),
            u_start: DVector::zeros(0),
            start: start.to_vec(),
            free: Vec::new(),
            bounds,
            traces,
            run,
            step,
            budget,
            searching: true,
            evaluations: Mutex::new(Vec::new()),
            stop: Mutex::new(None),
        };
        problem.hold(&[]);
        problem
    }

    /// Hold the parameters `held` at their start and let LM move the others from theirs,
    /// `u_j = asin(2 (p_j − lo_j)/(hi_j − lo_j) − 1)`.
    pub fn hold(&mut self, held: &[usize]) {
        self.free = (0..self.start.len())
            .filter(|j| !held.contains(j))
            .collect();
        let u = self.free.iter().map(|&j| {
            let b = self.bounds[j];
            (2.0 * (self.start[j] - b.lo) / (b.hi - b.lo) - 1.0)
                .clamp(-1.0, 1.0)
                .asin()
        });
        self.u = DVector::from_iterator(self.free.len(), u);
        self.u_start = self.u.clone();
    }

    /// Whether LM has any parameter to move.
    pub fn has_free(&self) -> bool {
        !self.free.is_empty()
    }

    /// End the search: runs asked for from now on are made whatever the budget.
    pub fn finish_search(&mut self) {
        self.searching = false;
    }

    /// The evaluation with the smallest `Σ r²` among those with every held parameter at its
    /// start.
    pub fn best(&self) -> Option<Evaluation> {
        let evaluations = self.evaluations.lock().ok()?;
        let held = |e: &&Evaluation| {
            (0..self.start.len())
                .filter(|j| !self.free.contains(j))
                .all(|j| e.params[j] == self.start[j])
        };
        evaluations
            .iter()
            .filter(held)
            .min_by(|a, b| a.ssr.total_cmp(&b.ssr))
            .cloned()
    }

    /// Number of runs made.
    pub fn runs(&self) -> usize {
        self.evaluations.lock().map_or(0, |e| e.len())
    }

    /// Every parameter at the variables `u` of the free ones,
    /// `p_j = lo_j + (hi_j − lo_j)(1 + sin u_j)/2`, the held ones at their start (and a free one
    /// at its start's variable exactly at its start, despite rounding in `sin(asin(…))`).
    fn parameters(&self, u: &DVector<f64>) -> DVector<f64> {
        let mut p = DVector::from_column_slice(&self.start);
        for ((&j, &u), &u_start) in self.free.iter().zip(u.iter()).zip(self.u_start.iter()) {
            if u == u_start {
                continue;
            }
            let b = self.bounds[j];
            p[j] = (b.lo + (b.hi - b.lo) * (1.0 + u.sin()) / 2.0).clamp(b.lo, b.hi);
        }
        p
    }

    /// Record why the search stops, keeping the first reason.
    fn stop_with(&self, reason: String) {
        if let Ok(mut stop) = self.stop.lock() {
            stop.get_or_insert(reason);
        }
    }

    /// The residuals at each of the parameter vectors `points`, from memory or by a run each (in
    /// parallel); `None` for a point whose run failed or that the budget refuses.
    fn evaluate_all(&self, points: &[Vec<f64>]) -> Vec<Option<DVector<f64>>> {
        let known = |p: &[f64]| {
            let evaluations = self.evaluations.lock().ok()?;
            evaluations
                .iter()
                .find(|e| e.params == p)
                .map(|e| e.residuals.clone())
        };
        let mut found: Vec<Option<DVector<f64>>> = points.iter().map(|p| known(p)).collect();
        let missing: Vec<usize> = (0..points.len()).filter(|&i| found[i].is_none()).collect();
        if self.searching && self.runs() + missing.len() > self.budget {
            self.stop_with(format!(
                "the run budget (fit.max_runs = {}) is spent",
                self.budget
            ));
            return found;
        }
        let results: Vec<(usize, RunResult)> = missing
            .par_iter()
            .map(|&i| (i, (self.run)(&points[i])))
            .collect();
        for (i, result) in results {
            match result {
                Ok(simulated) => {
                    let residuals = DVector::from_vec(self.traces.residuals(&simulated));
                    let evaluation = Evaluation {
                        params: points[i].clone(),
                        ssr: residuals.norm_squared(),
                        residuals: residuals.clone(),
                        simulated,
                    };
                    if let Ok(mut evaluations) = self.evaluations.lock() {
                        evaluations.push(evaluation);
                    }
                    found[i] = Some(residuals);
                }
                Err(reason) => self.stop_with(format!("a run failed: {reason}")),
            }
        }
        found
    }

    /// Forward-difference Jacobian with respect to the parameters `columns` at `p`:
    /// `J_ij = (r_i(p + h_j e_j) − r_i(p)) / h_j` with `h_j = δ · max(|p_j|, 0.01 (hi_j − lo_j))`,
    /// taken backwards (`−h_j`) where `p_j + h_j` would pass `hi_j`.
    pub fn jacobian_at(&self, p: &DVector<f64>, columns: &[usize]) -> Option<DMatrix<f64>> {
        let mut points = vec![p.as_slice().to_vec()];
        for &j in columns {
            let b = self.bounds[j];
            let h = self.step * p[j].abs().max(0.01 * (b.hi - b.lo));
            let mut shifted = p.as_slice().to_vec();
            shifted[j] = if p[j] + h > b.hi { p[j] - h } else { p[j] + h };
            points.push(shifted);
        }
        let residuals = self.evaluate_all(&points);
        let base = residuals[0].as_ref()?;
        let mut jacobian = DMatrix::zeros(base.len(), columns.len());
        for (c, &j) in columns.iter().enumerate() {
            let shifted = residuals[c + 1].as_ref()?;
            let h = points[c + 1][j] - p[j];
            jacobian.set_column(c, &((shifted - base) / h));
        }
        Some(jacobian)
    }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Problem<'_> {
    type ResidualStorage = VecStorage<f64, Dyn, U1>;
    type JacobianStorage = VecStorage<f64, Dyn, Dyn>;
    type ParameterStorage = VecStorage<f64, Dyn, U1>;

    /// Move to the variables `u`.
    fn set_params(&mut self, u: &DVector<f64>) {
        self.u = u.clone();
    }

    /// The current variables.
    fn params(&self) -> DVector<f64> {
        self.u.clone()
    }

    /// The scaled residuals at the current parameters: one run.
    fn residuals(&self) -> Option<DVector<f64>> {
        let p = self.parameters(&self.u);
        self.evaluate_all(&[p.as_slice().to_vec()]).pop().flatten()
    }

    /// The Jacobian with respect to the variables, `∂r/∂u_j = ∂r/∂p_j · (hi_j − lo_j) cos(u_j)/2`:
    /// one run per free parameter.
    fn jacobian(&self) -> Option<DMatrix<f64>> {
        let mut jacobian = self.jacobian_at(&self.parameters(&self.u), &self.free)?;
        for (c, &j) in self.free.iter().enumerate() {
            let b = self.bounds[j];
            let mut column = jacobian.column_mut(c);
            column *= (b.hi - b.lo) * self.u[c].cos() / 2.0;
        }
        Some(jacobian)
    }
}
