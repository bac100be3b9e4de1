//! Forward finite-difference approximation of ∂f/∂y (dense or by column colours) and ∂f/∂t.

use nalgebra::DMatrix;

use super::colouring::Colouring;
use super::sparsity::Sparsity;
use super::structure::Structure;
use super::system::OdeSystem;

/// √ε of f64: the increment that balances truncation and rounding in a forward difference.
const SQRT_EPSILON: f64 = 1.490_116_119_384_765_6e-8;

/// The perturbed component y_j + √ε·max(|y_j|, scale_j) (Dennis & Schnabel 1996, §5.4), in the
/// unit of y_j; the increment actually taken is this value minus y_j, exact in floating point.
fn perturbed(yj: f64, scale: f64) -> f64 {
    yj + SQRT_EPSILON * yj.abs().max(scale)
}

/// Fills `jac` column by column with (f(t, y + δ_j e_j) − f(t, y))/δ_j, δ_j from [`perturbed`]
/// with `scales[j]` (unit of y_j), for the columns before `columns`; the others are set to
/// zero (the system's quadratures). `y` is restored on return; `f0` is f(t, y). Returns the
/// number of right-hand-side evaluations spent.
#[allow(clippy::too_many_arguments)]
pub(crate) fn finite_difference(
    system: &mut impl OdeSystem,
    t: f64,
    y: &mut [f64],
    f0: &[f64],
    scales: &[f64],
    columns: usize,
    work: &mut [f64],
    jac: &mut DMatrix<f64>,
) -> usize {
    let n = y.len();
    let columns = columns.min(n);
    let (differenced, quadratures) = jac.as_mut_slice().split_at_mut(columns * n);
    quadratures.fill(0.0);
    for (j, column) in differenced.chunks_exact_mut(n).enumerate() {
        let yj = y[j];
        y[j] = perturbed(yj, scales[j]);
        let delta = y[j] - yj;
        system.rhs(t, y, work);
        y[j] = yj;
        for ((entry, w), f) in column.iter_mut().zip(work.iter()).zip(f0) {
            *entry = (w - f) / delta;
        }
    }
    columns
}

/// Coloured forward differences (Curtis, Powell & Reid 1974): for each colour of `colouring`,
/// one evaluation f(t, y + Σ_j δ_j e_j) over the columns j of that colour, and
/// J_ij = (f_i(t, y + Σ δ e) − f_i(t, y))/δ_j for the rows i of `pattern` in column j. Since no
/// two columns of a colour share a row, f_i sees only the perturbation of column j, and each
/// entry equals the dense forward difference of [`finite_difference`] bit for bit when f
/// honours the pattern. Every entry outside the pattern is zero: set to zero first when
/// `zero_first`, else left as it is (a caller that keeps `jac` zero there saves zeroing the
/// whole matrix for each Jacobian). `perturbation` is a work vector of length n; `f0` is
/// f(t, y). Returns the number of right-hand-side evaluations spent, the number of colours.
#[allow(clippy::too_many_arguments)]
pub(crate) fn coloured_difference(
    system: &mut impl OdeSystem,
    t: f64,
    y: &[f64],
    f0: &[f64],
    scales: &[f64],
    pattern: &Sparsity,
    colouring: &Colouring,
    perturbation: &mut [f64],
    work: &mut [f64],
    jac: &mut DMatrix<f64>,
    zero_first: bool,
) -> usize {
    if zero_first {
        // Through the slice: a memset, where `DMatrix::fill` goes element by element (it cost
        // as much as the whole coloured difference on the 128-state Brusselator).
        jac.as_mut_slice().fill(0.0);
    }
    perturbation.copy_from_slice(y);
    for group in colouring.groups() {
        for &j in group {
            perturbation[j] = perturbed(y[j], scales[j]);
        }
        system.rhs(t, perturbation, work);
        for &j in group {
            let delta = perturbation[j] - y[j];
            perturbation[j] = y[j];
            for &i in pattern.rows_of(j) {
                jac[(i, j)] = (work[i] - f0[i]) / delta;
            }
        }
    }
    colouring.colour_count()
}

/// The Jacobian the system's `structure` calls for: coloured finite differences when it
/// declared a pattern, with the analytic entries it computes itself written over them when the
/// structure takes those, else dense differences over the columns before its quadratures.
/// With a pattern, the entries outside it are zeroed first only when `zero_first` (see
/// [`coloured_difference`]). `perturbation` and `work` are work vectors of length n, `f0` is
/// f(t, y), and `y` is restored on return. Returns the number of right-hand-side evaluations
/// spent.
#[allow(clippy::too_many_arguments)]
pub(crate) fn approximate(
    system: &mut impl OdeSystem,
    t: f64,
    y: &mut [f64],
    f0: &[f64],
    structure: &Structure,
    perturbation: &mut [f64],
    work: &mut [f64],
    jac: &mut DMatrix<f64>,
    zero_first: bool,
) -> usize {
    let scales = &structure.difference_scales;
    match &structure.pattern {
        Some((pattern, colouring)) => {
            let differenced = coloured_difference(
                system,
                t,
                y,
                f0,
                scales,
                pattern,
                colouring,
                perturbation,
                work,
                jac,
                zero_first,
            );
            let analytic = match structure.analytic {
                Some(_) => system.analytic_jacobian(t, y, jac),
                None => 0,
            };
            differenced + analytic
        }
        None => {
            let columns = y.len() - structure.quadratures;
            finite_difference(system, t, y, f0, scales, columns, work, jac)
        }
    }
}

/// Fills `dfdt` with (f(t + δ_t, y) − f(t, y))/δ_t, δ_t = √ε·max(|t|, 1 s).
pub(crate) fn time_derivative(
    system: &mut impl OdeSystem,
    t: f64,
    y: &[f64],
    f0: &[f64],
    work: &mut [f64],
    dfdt: &mut [f64],
) {
    let shifted = t + SQRT_EPSILON * t.abs().max(1.0);
    let delta_t = shifted - t;
    system.rhs(shifted, y, work);
    for (i, d) in dfdt.iter_mut().enumerate() {
        *d = (work[i] - f0[i]) / delta_t;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::solver::test_problems::{Brusselator, VanDerPol};

    /// Forward differences agree with the analytic Van der Pol Jacobian to O(√ε) relative.
    #[test]
    fn finite_differences_match_the_analytic_jacobian() {
        let mut system = VanDerPol {
            mu: 1000.0,
            analytic_jacobian: true,
        };
        let mut y = [1.3, -0.7];
        let mut f0 = [0.0; 2];
        system.rhs(0.0, &y, &mut f0);
        let mut exact = DMatrix::zeros(2, 2);
        assert!(system.jacobian(0.0, &y, &mut exact));
        let mut approx = DMatrix::zeros(2, 2);
        let mut work = [0.0; 2];
        finite_difference(
            &mut system,
            0.0,
            &mut y,
            &f0,
            &[0.1, 0.1],
            2,
            &mut work,
            &mut approx,
        );
        assert_eq!(y, [1.3, -0.7]);
        for (a, e) in approx.iter().zip(exact.iter()) {
            assert!((a - e).abs() <= 1e-6 * e.abs().max(1.0), "{a} vs {e}");
        }
        let mut dfdt = [1.0; 2];
        time_derivative(&mut system, 0.0, &y, &f0, &mut work, &mut dfdt);
        assert_eq!(dfdt, [0.0, 0.0]);
    }

    /// Counts right-hand-side evaluations of the system it wraps.
    struct Counted<S> {
        system: S,
        evaluations: usize,
    }

    impl<S: OdeSystem> OdeSystem for Counted<S> {
        fn dimension(&self) -> usize {
            self.system.dimension()
        }
        fn rhs(&mut self, t: f64, y: &[f64], dy: &mut [f64]) {
            self.evaluations += 1;
            self.system.rhs(t, y, dy);
        }
    }

    /// On the 128-state Brusselator, coloured differences reproduce the dense ones bit for bit
    /// (the right-hand side reads only its declared states), with one evaluation per colour;
    /// a row reads 4 states, so no colouring has fewer than 4 colours, and the greedy one has 4,
    /// against 128 columns.
    #[test]
    fn coloured_differences_equal_dense_ones_bit_for_bit() {
        let problem = Brusselator {
            points: 64,
            declare_sparsity: true,
        };
        let pattern = problem.sparsity().expect("declared");
        let colouring = Colouring::greedy(&pattern);
        let n = problem.dimension();
        let mut system = Counted {
            system: problem,
            evaluations: 0,
        };
        let mut y = problem.initial_state();
        // Away from the symmetric start, with components of both signs and sizes.
        for (k, v) in y.iter_mut().enumerate() {
            *v += 0.37 * (k as f64 * 0.71).sin() - 0.05;
        }
        let scales: Vec<f64> = (0..n).map(|k| 0.1 + 0.01 * k as f64).collect();
        let mut f0 = vec![0.0; n];
        system.rhs(0.0, &y, &mut f0);
        let (mut work, mut perturbation) = (vec![0.0; n], vec![0.0; n]);
        let mut dense = DMatrix::zeros(n, n);
        system.evaluations = 0;
        let spent = finite_difference(
            &mut system,
            0.0,
            &mut y,
            &f0,
            &scales,
            n,
            &mut work,
            &mut dense,
        );
        assert_eq!((spent, system.evaluations), (n, n));
        let mut coloured = DMatrix::from_element(n, n, f64::NAN);
        system.evaluations = 0;
        let spent = coloured_difference(
            &mut system,
            0.0,
            &y,
            &f0,
            &scales,
            &pattern,
            &colouring,
            &mut perturbation,
            &mut work,
            &mut coloured,
            true,
        );
        assert_eq!(colouring.colour_count(), 4);
        assert_eq!((spent, system.evaluations), (4, 4));
        assert_eq!(perturbation, y, "work vector back at y");
        for (k, (c, d)) in coloured.iter().zip(dense.iter()).enumerate() {
            assert_eq!(c.to_bits(), d.to_bits(), "entry {k}: {c} vs {d}");
        }
        // The pattern is exactly the non-zeros: 4 per row, less the 4 missing at the ends.
        let non_zero = dense.iter().filter(|v| **v != 0.0).count();
        assert_eq!(non_zero, pattern.entry_count());
        assert_eq!(non_zero, 4 * n - 4);
    }

    /// Columns with an empty pattern cost nothing and come out exactly zero.
    #[test]
    fn empty_columns_are_free_and_zero() {
        let mut system = Counted {
            system: VanDerPol {
                mu: 5.0,
                analytic_jacobian: false,
            },
            evaluations: 0,
        };
        let mut pattern = Sparsity::new(2);
        pattern.add(0, 1);
        pattern.add(1, 1);
        let colouring = Colouring::greedy(&pattern);
        let y = [0.4, -1.1];
        let mut f0 = [0.0; 2];
        system.rhs(0.0, &y, &mut f0);
        system.evaluations = 0;
        let mut jac = DMatrix::from_element(2, 2, f64::NAN);
        let (mut work, mut perturbation) = ([0.0; 2], [0.0; 2]);
        // Differences into `jac`, zeroing it first if `zero`: the colours spent and the
        // evaluations so far.
        let mut difference = |jac: &mut DMatrix<f64>, zero: bool| {
            let spent = coloured_difference(
                &mut system,
                0.0,
                &y,
                &f0,
                &[1.0, 1.0],
                &pattern,
                &colouring,
                &mut perturbation,
                &mut work,
                jac,
                zero,
            );
            (spent, system.evaluations)
        };
        assert_eq!(difference(&mut jac, true), (1, 1));
        assert_eq!((jac[(0, 0)], jac[(1, 0)]), (0.0, 0.0));
        // Column 1 is ∂f/∂y₂ = (1, μ(1 − y₁²)) to O(√ε).
        assert!((jac[(0, 1)] - 1.0).abs() < 1e-7);
        assert!((jac[(1, 1)] - 5.0 * (1.0 - 0.16)).abs() < 1e-6);
        // Without zeroing first, only the pattern's entries are written: the same ones again.
        let first = jac.clone();
        jac[(1, 0)] = 7.0;
        difference(&mut jac, false);
        assert_eq!(jac[(1, 0)], 7.0, "outside the pattern: left as it was");
        assert_eq!((jac[(0, 1)], jac[(1, 1)]), (first[(0, 1)], first[(1, 1)]));
    }

    /// f = (sin y₀ + y₁·y₂, y₁², y₂³): the first row reads every state; with it analytic the
    /// other two columns share a colour and the first is not perturbed at all.
    struct Coupled {
        analytic_first_row: bool,
        evaluations: usize,
    }

    impl Coupled {
        fn first_row() -> Sparsity {
            let mut row = Sparsity::new(3);
            (0..3).for_each(|column| row.add(0, column));
            row
        }
    }

    impl OdeSystem for Coupled {
        fn dimension(&self) -> usize {
            3
        }
        fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
            self.evaluations += 1;
            dy[0] = y[0].sin() + y[1] * y[2];
            dy[1] = y[1] * y[1];
            dy[2] = y[2].powi(3);
        }
        fn sparsity(&self) -> Option<Sparsity> {
            let mut pattern = Self::first_row();
            pattern.add(1, 1);
            pattern.add(2, 2);
            Some(pattern)
        }
        fn analytic_pattern(&self) -> Option<Sparsity> {
            self.analytic_first_row.then(Self::first_row)
        }
        fn analytic_jacobian(&mut self, _t: f64, y: &[f64], jac: &mut DMatrix<f64>) -> usize {
            jac[(0, 0)] = y[0].cos();
            jac[(0, 1)] = y[2];
            jac[(0, 2)] = y[1];
            0
        }
    }

    /// Analytic rows with coloured differences for the rest: the same Jacobian as differences
    /// alone (to their accuracy) from one evaluation instead of three.
    #[test]
    fn analytic_rows_take_the_place_of_differences() {
        let options = crate::sim::solver::SolverOptions::default();
        let mut jacobians = Vec::new();
        for analytic_first_row in [false, true] {
            let mut system = Coupled {
                analytic_first_row,
                evaluations: 0,
            };
            let mut structure = Structure::new(3, &options);
            structure.learn(&system, &options).expect("valid structure");
            assert_eq!(structure.analytic.is_some(), analytic_first_row);
            let mut y = [0.3, -1.2, 0.7];
            let mut f0 = [0.0; 3];
            system.rhs(0.0, &y, &mut f0);
            system.evaluations = 0;
            let mut jac = DMatrix::from_element(3, 3, f64::NAN);
            let (mut perturbation, mut work) = ([0.0; 3], [0.0; 3]);
            let spent = approximate(
                &mut system,
                0.0,
                &mut y,
                &f0,
                &structure,
                &mut perturbation,
                &mut work,
                &mut jac,
                true,
            );
            let colours = if analytic_first_row { 1 } else { 3 };
            assert_eq!((spent, system.evaluations), (colours, colours));
            jacobians.push(jac);
        }
        for (d, a) in jacobians[0].iter().zip(jacobians[1].iter()) {
            assert!((d - a).abs() <= 1e-6 * a.abs().max(1.0), "{d} vs {a}");
        }
        assert_eq!(jacobians[1][(1, 0)], 0.0);
    }

    /// Analytic entries that save no colour are left to the differences; entries outside the
    /// pattern are refused.
    #[test]
    fn analytic_entries_are_taken_only_where_they_pay() {
        struct Diagonal(Option<Sparsity>);
        impl OdeSystem for Diagonal {
            fn dimension(&self) -> usize {
                2
            }
            fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
                dy[0] = y[0].exp();
                dy[1] = -y[1];
            }
            fn sparsity(&self) -> Option<Sparsity> {
                let mut pattern = Sparsity::new(2);
                pattern.add(0, 0);
                pattern.add(1, 1);
                Some(pattern)
            }
            fn analytic_pattern(&self) -> Option<Sparsity> {
                self.0.clone()
            }
        }
        let options = crate::sim::solver::SolverOptions::default();
        let mut one = Sparsity::new(2);
        one.add(1, 1);
        let mut structure = Structure::new(2, &options);
        structure
            .learn(&Diagonal(Some(one)), &options)
            .expect("valid");
        assert!(structure.analytic.is_none(), "one colour either way");
        let mut outside = Sparsity::new(2);
        outside.add(0, 1);
        let refused = structure.learn(&Diagonal(Some(outside)), &options);
        assert!(matches!(
            refused,
            Err(super::super::error::SolverError::AnalyticOutsidePattern { row: 0, column: 1 })
        ));
    }
}
