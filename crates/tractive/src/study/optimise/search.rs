//! The derivative-free search of an optimisation, on any evaluation of a point: golden-section
//! search in one dimension, Nelder–Mead beyond (both from the `argmin` crate), on a penalised
//! cost, each distinct point evaluated once and kept as the path of the search.
//!
//! **Constraints.** The cost of a point is φ = s·f + μ·Σ_i v_i + μ·Σ_k d_k, with s = +1 to
//! minimise and −1 to maximise the objective f, v_i the violation of constraint i relative to
//! its bound (max(0, g_i − b_i)/|b_i| for g_i ≤ b_i, |b_i| taken as 1 for a zero bound; a
//! constraint whose metric is missing counts as violated by 1), μ the penalty weight in the
//! objective's units, and d_k how far, relative to the range, a Nelder–Mead vertex lies outside
//! the bounds of parameter k (it is evaluated at the nearest point within them). A point whose
//! run failed, or whose objective is missing (a speed never reached), costs [`FAILED`]. The
//! penalty only guides the search: the optimum reported is chosen feasibility first, the best
//! objective among the evaluated points that meet every constraint, and none when no point
//! does.
//!
//! **Integer parameters** are rounded before evaluation; once the method has stopped, the best
//! point's integer neighbours (±1 in each integer parameter) are tried until none is better.

use argmin::core::{CostFunction, Error, Executor, State, TerminationReason};
use argmin::solver::goldensectionsearch::GoldenSectionSearch;
use argmin::solver::neldermead::NelderMead;
use std::cell::RefCell;

/// The cost of a point whose run failed or lacks the objective: worse than any real cost, and
/// finite so that the simplex's arithmetic stays defined.
pub const FAILED: f64 = 1.0e300;

/// Golden ratio conjugate: golden-section search keeps this share of its bracket per step.
const SHRINK: f64 = 0.618_033_988_749_895;

/// One parameter of the search.
#[derive(Debug, Clone, PartialEq)]
pub struct Dimension {
    /// Smallest value.
    pub lo: f64,
    /// Largest value.
    pub hi: f64,
    /// Whether only whole numbers are evaluated.
    pub integer: bool,
    /// Width of the final bracket (golden section), in the parameter's unit.
    pub tolerance: f64,
}

/// Whether the objective is minimised or maximised.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sense {
    Minimise,
    Maximise,
}

/// The side of its bound a constrained metric must stay on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Relation {
    /// g ≤ b.
    AtMost,
    /// g ≥ b.
    AtLeast,
}

impl Relation {
    /// Whether g meets bound b.
    pub fn holds(self, g: f64, b: f64) -> bool {
        match self {
            Relation::AtMost => g <= b,
            Relation::AtLeast => g >= b,
        }
    }

    /// `<=` or `>=`.
    pub fn symbol(self) -> &'static str {
        match self {
            Relation::AtMost => "<=",
            Relation::AtLeast => ">=",
        }
    }
}

/// What an evaluation of a point gives.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    /// Whether the run gave usable numbers.
    pub ok: bool,
    /// The objective; `None` when the run failed or the metric is missing.
    pub objective: Option<f64>,
    /// Each constraint's metric value (`None` when missing) and its bound.
    pub constraints: Vec<(Option<f64>, f64)>,
}

/// The settings of a search.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    pub sense: Sense,
    /// The relation of each constraint, in the order of [`Outcome::constraints`].
    pub relations: Vec<Relation>,
    /// Penalty weight μ, objective units per unit of relative violation.
    pub penalty: f64,
    /// Most distinct points evaluated.
    pub max_runs: usize,
    /// Nelder–Mead stops when the standard deviation of its vertices' costs falls below this.
    pub cost_tolerance: f64,
}

/// One distinct point evaluated, in the order of the search.
#[derive(Debug, Clone, PartialEq)]
pub struct Point<T> {
    /// The parameter values evaluated (within the bounds, integers rounded).
    pub values: Vec<f64>,
    pub outcome: Outcome,
    /// Whether the run was ok, has the objective and meets every constraint.
    pub feasible: bool,
    /// Penalised cost φ, without any distance outside the bounds.
    pub cost: f64,
    /// What the evaluation returned besides the outcome (the run's summary).
    pub detail: T,
}

/// The result of a search.
#[derive(Debug, Clone, PartialEq)]
pub struct Searched<T> {
    /// Every distinct point, in the order evaluated.
    pub path: Vec<Point<T>>,
    /// Index in `path` of the optimum: the best objective among the feasible points.
    pub best: Option<usize>,
    /// The method used.
    pub method: &'static str,
    /// Why the search stopped.
    pub stopped: String,
}

/// Why the search could not run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("the search failed: {0}")]
pub struct SearchError(pub String);

/// The message a cost call returns when the run budget is used up.
const BUDGET: &str = "run budget used";

/// Search the box `dimensions` by `evaluate`, which gives a point's outcome and detail.
pub fn search<T: Clone>(
    dimensions: &[Dimension],
    settings: &Settings,
    evaluate: &mut Evaluate<'_, T>,
) -> Result<Searched<T>, SearchError> {
    if dimensions.is_empty() {
        return Err(SearchError("there is no parameter to search over".into()));
    }
    let problem = Penalised {
        dimensions,
        settings,
        evaluate: RefCell::new(evaluate),
        path: RefCell::new(Vec::new()),
    };
    let (method, ran) = if dimensions.len() == 1 {
        ("golden-section search", golden_section(&problem))
    } else {
        ("Nelder-Mead", nelder_mead(&problem))
    };
    let mut stopped = match ran {
        Ok(reason) => reason,
        Err(e) if e.to_string().contains(BUDGET) => {
            format!("stopped: the budget of {} runs was used", settings.max_runs)
        }
        Err(e) => return Err(SearchError(e.to_string())),
    };
    if dimensions.iter().any(|d| d.integer) && problem.polish_integers() {
        stopped += "; integer neighbours tried";
    }
    let path = problem.path.into_inner();
    let best = best_feasible(&path, settings.sense);
    Ok(Searched {
        path,
        best,
        method,
        stopped,
    })
}

/// The index of the best objective among the feasible points (the first of equals).
fn best_feasible<T>(path: &[Point<T>], sense: Sense) -> Option<usize> {
    let signed = |p: &Point<T>| signed(sense, p.outcome.objective.unwrap_or(f64::NAN));
    let mut best: Option<usize> = None;
    for (i, point) in path.iter().enumerate() {
        if point.feasible && best.is_none_or(|b| signed(point) < signed(&path[b])) {
            best = Some(i);
        }
    }
    best
}

/// s·f: the objective as a quantity to minimise.
fn signed(sense: Sense, f: f64) -> f64 {
    match sense {
        Sense::Minimise => f,
        Sense::Maximise => -f,
    }
}

/// Relative violation of g against bound b: max(0, g − b)/|b| for ≤, max(0, b − g)/|b| for ≥
/// (|b| taken as 1 for b = 0); 1 for a missing g.
fn violation(relation: Relation, value: Option<f64>, bound: f64) -> f64 {
    let Some(g) = value else {
        return 1.0;
    };
    let excess = match relation {
        Relation::AtMost => g - bound,
        Relation::AtLeast => bound - g,
    };
    let scale = if bound == 0.0 { 1.0 } else { bound.abs() };
    excess.max(0.0) / scale
}

/// The evaluation of a point: its outcome and what else it returns.
type Evaluate<'a, T> = dyn FnMut(&[f64]) -> (Outcome, T) + 'a;

/// The penalised problem handed to argmin, keeping every distinct point.
struct Penalised<'a, T> {
    dimensions: &'a [Dimension],
    settings: &'a Settings,
    evaluate: RefCell<&'a mut Evaluate<'a, T>>,
    path: RefCell<Vec<Point<T>>>,
}

impl<T: Clone> Penalised<'_, T> {
    /// The point within the bounds nearest to x, integers rounded, and the distance of x
    /// outside the bounds relative to each range, summed.
    fn project(&self, x: &[f64]) -> (Vec<f64>, f64) {
        let mut outside = 0.0;
        let values = x
            .iter()
            .zip(self.dimensions)
            .map(|(&v, d)| {
                let inside = v.clamp(d.lo, d.hi);
                outside += (v - inside).abs() / (d.hi - d.lo);
                if d.integer {
                    inside.round().clamp(d.lo, d.hi)
                } else {
                    inside
                }
            })
            .collect();
        (values, outside)
    }

    /// φ at the values (evaluated once, then taken from the path).
    fn cost_at(&self, values: &[f64]) -> Result<f64, Error> {
        if let Some(p) = self.path.borrow().iter().find(|p| p.values == values) {
            return Ok(p.cost);
        }
        if self.path.borrow().len() >= self.settings.max_runs {
            return Err(Error::msg(BUDGET));
        }
        let (outcome, detail) = (self.evaluate.borrow_mut())(values);
        let s = self.settings;
        let violations: f64 = outcome
            .constraints
            .iter()
            .zip(&s.relations)
            .map(|(&(value, bound), &relation)| violation(relation, value, bound))
            .sum();
        let feasible = outcome.ok && outcome.objective.is_some() && violations == 0.0;
        let cost = match outcome.objective.filter(|_| outcome.ok) {
            Some(f) => signed(s.sense, f) + s.penalty * violations,
            None => FAILED,
        };
        self.path.borrow_mut().push(Point {
            values: values.to_vec(),
            outcome,
            feasible,
            cost,
            detail,
        });
        Ok(cost)
    }

    /// Try the integer neighbours of the best point until none is better; whether any was tried.
    fn polish_integers(&self) -> bool {
        let mut tried = false;
        loop {
            let path = self.path.borrow();
            let Some(centre) = best_feasible(&path, self.settings.sense)
                .or_else(|| (0..path.len()).min_by(|&a, &b| path[a].cost.total_cmp(&path[b].cost)))
            else {
                return tried;
            };
            let (values, cost) = (path[centre].values.clone(), path[centre].cost);
            drop(path);
            let mut improved = false;
            for (k, d) in self.dimensions.iter().enumerate() {
                for step in [-1.0, 1.0] {
                    let mut next = values.clone();
                    next[k] += step;
                    if !d.integer || next[k] < d.lo || next[k] > d.hi {
                        continue;
                    }
                    tried = true;
                    match self.cost_at(&next) {
                        Ok(c) if c < cost => improved = true,
                        Ok(_) => {}
                        Err(_) => return tried,
                    }
                }
            }
            if !improved {
                return tried;
            }
        }
    }
}

impl<T: Clone> CostFunction for Penalised<'_, T> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, x: &Vec<f64>) -> Result<f64, Error> {
        let (values, outside) = self.project(x);
        Ok(self.cost_at(&values)? + self.settings.penalty * outside)
    }
}

/// One parameter as a scalar problem for golden-section search.
struct Scalar<'p, 'a, T>(&'p Penalised<'a, T>);

impl<T: Clone> CostFunction for Scalar<'_, '_, T> {
    type Param = f64;
    type Output = f64;

    fn cost(&self, x: &f64) -> Result<f64, Error> {
        self.0.cost(&vec![*x])
    }
}

/// Golden-section search over [lo, hi] (widened by ½ at each end for an integer, so that the
/// ends round to themselves), run until its bracket is narrower than the tolerance: the
/// bracket keeps 0.618 of its width per step, so n = ⌈ln(tol/(hi − lo)) / ln 0.618⌉ steps.
fn golden_section<T: Clone>(problem: &Penalised<'_, T>) -> Result<String, Error> {
    let d = &problem.dimensions[0];
    let widen = if d.integer { 0.5 } else { 0.0 };
    let (lo, hi) = (d.lo - widen, d.hi + widen);
    let tolerance = if d.integer { 1.0 } else { d.tolerance };
    let steps = ((tolerance / (hi - lo)).ln() / SHRINK.ln()).ceil().max(1.0);
    // The method's own test, relative to |x|, is made too tight to act: the step count decides.
    let solver = GoldenSectionSearch::new(lo, hi)?.with_tolerance(f64::EPSILON)?;
    let start = lo + (1.0 - SHRINK) * (hi - lo);
    Executor::new(Scalar(problem), solver)
        .configure(|state| state.param(start).max_iters(steps as u64))
        .run()?;
    Ok(format!(
        "converged: bracket narrower than {tolerance} after {steps} steps"
    ))
}

/// Nelder–Mead from the centre of the box, the first simplex reaching a quarter of each range
/// along each axis.
fn nelder_mead<T: Clone>(problem: &Penalised<'_, T>) -> Result<String, Error> {
    let centre: Vec<f64> = problem
        .dimensions
        .iter()
        .map(|d| 0.5 * (d.lo + d.hi))
        .collect();
    let mut simplex = vec![centre.clone()];
    for (k, d) in problem.dimensions.iter().enumerate() {
        let mut vertex = centre.clone();
        vertex[k] += 0.25 * (d.hi - d.lo);
        simplex.push(vertex);
    }
    let tolerance = problem.settings.cost_tolerance;
    let solver = NelderMead::new(simplex).with_sd_tolerance(tolerance)?;
    let result = Executor::new(CostOf(problem), solver)
        .configure(|state| state.max_iters(problem.settings.max_runs as u64))
        .run()?;
    let iterations = result.state().get_iter();
    Ok(match result.state().get_termination_reason() {
        Some(TerminationReason::SolverConverged) => format!(
            "converged: the vertices' costs agree within {tolerance} after {iterations} iterations"
        ),
        Some(reason) => format!("stopped: {reason} after {iterations} iterations"),
        None => format!("stopped after {iterations} iterations"),
    })
}

/// The problem by reference, as the simplex method takes it.
struct CostOf<'p, 'a, T>(&'p Penalised<'a, T>);

impl<T: Clone> CostFunction for CostOf<'_, '_, T> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, x: &Vec<f64>) -> Result<f64, Error> {
        self.0.cost(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn settings(sense: Sense, relations: Vec<Relation>) -> Settings {
        Settings {
            sense,
            relations,
            penalty: 1000.0,
            max_runs: 500,
            cost_tolerance: 1e-10,
        }
    }

    fn continuous(lo: f64, hi: f64, tolerance: f64) -> Dimension {
        Dimension {
            lo,
            hi,
            integer: false,
            tolerance,
        }
    }

    /// An outcome computed from the point: objective f(x), constraints g_i(x) with bounds.
    fn analytic(
        f: impl Fn(&[f64]) -> f64,
        g: impl Fn(&[f64]) -> Vec<(Option<f64>, f64)>,
    ) -> impl FnMut(&[f64]) -> (Outcome, ()) {
        move |x| {
            (
                Outcome {
                    ok: true,
                    objective: Some(f(x)),
                    constraints: g(x),
                },
                (),
            )
        }
    }

    fn optimum(found: &Searched<()>) -> Vec<f64> {
        found.path[found.best.expect("a feasible optimum")]
            .values
            .clone()
    }

    #[test]
    fn golden_section_finds_the_minimum_of_a_parabola_within_its_tolerance() {
        // f = (x − 2)² + 1 on [0, 5]: the minimum is x = 2.
        let mut f = analytic(|x| (x[0] - 2.0).powi(2) + 1.0, |_| vec![]);
        let found = search(
            &[continuous(0.0, 5.0, 1e-4)],
            &settings(Sense::Minimise, vec![]),
            &mut f,
        )
        .unwrap();
        assert_eq!(found.method, "golden-section search");
        let x = optimum(&found)[0];
        assert!((x - 2.0).abs() < 1e-4, "{x}");
        // ⌈ln(1e-4 / 5) / ln 0.618⌉ = 23 steps, one new point each, two to start.
        assert_eq!(found.path.len(), 25);
    }

    #[test]
    fn an_active_constraint_puts_the_optimum_on_its_bound() {
        // Maximise f = −(x − 4)² subject to x ≤ 3 on [0, 10]: the optimum is x = 3 (KKT:
        // f' = 2 at the bound, multiplier 2 per unit of x, 6 per unit of relative violation,
        // well under μ = 1000).
        let mut f = analytic(|x| -(x[0] - 4.0).powi(2), |x| vec![(Some(x[0]), 3.0)]);
        let found = search(
            &[continuous(0.0, 10.0, 1e-5)],
            &settings(Sense::Maximise, vec![Relation::AtMost]),
            &mut f,
        )
        .unwrap();
        let x = optimum(&found)[0];
        assert!(x <= 3.0 && x > 3.0 - 1e-5, "{x}");
        assert!(
            found.path.iter().any(|p| !p.feasible),
            "the search tried x > 3"
        );
    }

    #[test]
    fn nelder_mead_finds_the_constrained_minimum_of_a_quadratic_in_two_dimensions() {
        // Minimise (x − 1)² + (y − 2)² subject to x + y ≤ 2: the optimum is the projection of
        // (1, 2) on the line, (0.5, 1.5).
        let mut f = analytic(
            |x| (x[0] - 1.0).powi(2) + (x[1] - 2.0).powi(2),
            |x| vec![(Some(x[0] + x[1]), 2.0)],
        );
        let found = search(
            &[continuous(-3.0, 3.0, 1e-6), continuous(-3.0, 3.0, 1e-6)],
            &settings(Sense::Minimise, vec![Relation::AtMost]),
            &mut f,
        )
        .unwrap();
        assert_eq!(found.method, "Nelder-Mead");
        assert!(found.stopped.starts_with("converged"), "{}", found.stopped);
        let x = optimum(&found);
        assert!(
            (x[0] - 0.5).abs() < 2e-3 && (x[1] - 1.5).abs() < 2e-3,
            "{x:?}"
        );
    }

    #[test]
    fn an_integer_parameter_ends_on_the_best_whole_number() {
        // (n − 6.3)² over the integers 0..=20: n = 6.
        let mut f = analytic(|x| (x[0] - 6.3).powi(2), |_| vec![]);
        let found = search(
            &[Dimension {
                lo: 0.0,
                hi: 20.0,
                integer: true,
                tolerance: 1.0,
            }],
            &settings(Sense::Minimise, vec![]),
            &mut f,
        )
        .unwrap();
        assert_eq!(optimum(&found), [6.0]);
        assert!(found.path.iter().all(|p| p.values[0].fract() == 0.0));
    }

    #[test]
    fn no_parameter_is_an_error_not_a_run() {
        let mut f = analytic(|_| 0.0, |_| vec![]);
        let error = search(&[], &settings(Sense::Minimise, vec![]), &mut f).unwrap_err();
        assert_eq!(
            error.to_string(),
            "the search failed: there is no parameter to search over"
        );
    }

    #[test]
    fn failed_points_and_the_run_budget_are_reported_not_hidden() {
        // Every run fails: no optimum; a bracket of 1e-9 would take 44 steps, the budget is 5.
        let mut failing = |_: &[f64]| {
            (
                Outcome {
                    ok: false,
                    objective: None,
                    constraints: vec![],
                },
                (),
            )
        };
        let found = search(
            &[continuous(0.0, 1.0, 1e-9)],
            &Settings {
                max_runs: 5,
                ..settings(Sense::Minimise, vec![])
            },
            &mut failing,
        )
        .unwrap();
        assert_eq!(found.best, None);
        assert_eq!(found.path.len(), 5);
        assert!(
            found.stopped.contains("budget of 5 runs"),
            "{}",
            found.stopped
        );
        assert!(found.path.iter().all(|p| p.cost == FAILED && !p.feasible));
    }
}
