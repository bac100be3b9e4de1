//! What the Jacobian at the fit says about it: which parameters the data identify, their
//! standard errors and correlations.
//!
//! Identifiability rule: the Jacobian's columns are first weighed by their parameter's range,
//! `c_j = ‖J_j‖ (hi_j − lo_j)` (the change of the residuals over the whole range, to first
//! order). A parameter with `c_j ≤ 10⁻⁸ max_k c_k` does not move the residuals: it is
//! unidentifiable. The other columns are scaled to unit length and decomposed,
//! `A = U Σ Vᵀ`; every right singular vector `v` whose singular value is below `10⁻⁸ σ_max`
//! is a combination of parameters the data cannot see, and each parameter with `|v_j| ≥ 0.1`
//! in it is unidentifiable too. The remaining `q` parameters get the covariance
//! `C = s² (J_qᵀ J_q)⁻¹` with `s² = SSR / (m − q)`, their standard errors `√C_jj` and
//! correlations `C_ij / √(C_ii C_jj)`.

use nalgebra::{DMatrix, DVector};

/// Relative size below which a column or a singular value counts as zero.
pub const RELATIVE_SINGULAR_LIMIT: f64 = 1e-8;

/// Share of a null direction from which a parameter counts as taking part in it.
const NULL_SHARE: f64 = 0.1;

/// The statistics of a fit.
#[derive(Debug, Clone, PartialEq)]
pub struct Statistics {
    /// Per parameter, whether the data identify it.
    pub identifiable: Vec<bool>,
    /// Per parameter, its standard error; `None` when unidentifiable.
    pub standard_errors: Vec<Option<f64>>,
    /// Correlation of each pair of identifiable parameters; `None` where either is not.
    pub correlation: Vec<Vec<Option<f64>>>,
    /// Residual variance `s² = SSR / (m − q)`.
    pub variance: f64,
    /// Degrees of freedom `m − q`.
    pub degrees_of_freedom: usize,
}

/// The statistics of the fit with Jacobian `jacobian` (m × n) and residuals `residuals`, the
/// parameters ranging over `widths` (`hi_j − lo_j`).
pub fn statistics(jacobian: &DMatrix<f64>, residuals: &DVector<f64>, widths: &[f64]) -> Statistics {
    let n = jacobian.ncols();
    let mut identifiable = identifiable(jacobian, widths);
    let kept: Vec<usize> = (0..n).filter(|&j| identifiable[j]).collect();
    let m = residuals.len();
    let degrees_of_freedom = m.saturating_sub(kept.len());
    let variance = residuals.norm_squared() / degrees_of_freedom.max(1) as f64;
    let mut standard_errors = vec![None; n];
    let mut correlation = vec![vec![None; n]; n];
    if !kept.is_empty() {
        let sub = jacobian.select_columns(&kept);
        let svd = sub.svd(false, true);
        let covariance = svd.v_t.map(|v_t| {
            let inverse = DMatrix::from_diagonal(&svd.singular_values.map(|s| 1.0 / (s * s)));
            v_t.transpose() * inverse * v_t * variance
        });
        match covariance {
            Some(c) if c.iter().all(|x| x.is_finite()) => {
                for (a, &i) in kept.iter().enumerate() {
                    standard_errors[i] = Some(c[(a, a)].sqrt());
                    for (b, &j) in kept.iter().enumerate() {
                        correlation[i][j] = Some(c[(a, b)] / (c[(a, a)] * c[(b, b)]).sqrt());
                    }
                }
            }
            _ => identifiable.iter_mut().for_each(|i| *i = false),
        }
    }
    Statistics {
        identifiable,
        standard_errors,
        correlation,
        variance,
        degrees_of_freedom,
    }
}

/// Per parameter, whether the data identify it, by the rule of the module documentation.
pub(super) fn identifiable(jacobian: &DMatrix<f64>, widths: &[f64]) -> Vec<bool> {
    let n = jacobian.ncols();
    let sizes: Vec<f64> = (0..n)
        .map(|j| jacobian.column(j).norm() * widths[j])
        .collect();
    let largest = sizes.iter().copied().fold(0.0, f64::max);
    let mut identifiable: Vec<bool> = sizes
        .iter()
        .map(|&c| c.is_finite() && c > RELATIVE_SINGULAR_LIMIT * largest)
        .collect();
    let kept: Vec<usize> = (0..n).filter(|&j| identifiable[j]).collect();
    if kept.len() < 2 {
        return identifiable;
    }
    let mut unit = jacobian.select_columns(&kept);
    for mut column in unit.column_iter_mut() {
        let norm = column.norm();
        column /= norm;
    }
    let svd = unit.svd(false, true);
    let Some(v_t) = svd.v_t else {
        return identifiable;
    };
    let top = svd.singular_values.max();
    for (row, &sigma) in svd.singular_values.iter().enumerate() {
        if sigma < RELATIVE_SINGULAR_LIMIT * top {
            for (a, &j) in kept.iter().enumerate() {
                if v_t[(row, a)].abs() >= NULL_SHARE {
                    identifiable[j] = false;
                }
            }
        }
    }
    identifiable
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_straight_line_fit_has_the_textbook_standard_errors() {
        // y = a + b x at x = 0, 1, 2, 3 with residuals ±0.1: JᵀJ = [[4, 6], [6, 14]],
        // (JᵀJ)⁻¹ = [[0.7, −0.3], [−0.3, 0.2]], s² = 0.04 / 2 = 0.02.
        let jacobian = DMatrix::from_row_slice(4, 2, &[1.0, 0.0, 1.0, 1.0, 1.0, 2.0, 1.0, 3.0]);
        let residuals = DVector::from_vec(vec![0.1, -0.1, 0.1, -0.1]);
        let s = statistics(&jacobian, &residuals, &[1.0, 1.0]);
        assert_eq!(s.identifiable, [true, true]);
        assert_eq!(s.degrees_of_freedom, 2);
        assert!((s.variance - 0.02).abs() < 1e-15);
        let se: Vec<f64> = s.standard_errors.iter().flatten().copied().collect();
        assert!((se[0] - (0.7f64 * 0.02).sqrt()).abs() < 1e-12, "{se:?}");
        assert!((se[1] - (0.2f64 * 0.02).sqrt()).abs() < 1e-12, "{se:?}");
        let r = s.correlation[0][1].unwrap();
        assert!((r + 0.3 / (0.7f64 * 0.2).sqrt()).abs() < 1e-12, "{r}");
        assert!((s.correlation[1][1].unwrap() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn a_zero_column_and_a_copied_column_are_unidentifiable() {
        let jacobian = DMatrix::from_row_slice(
            4,
            4,
            &[
                1.0, 0.0, 2.0, 0.5, //
                1.0, 0.0, 2.0, 1.0, //
                1.0, 0.0, 2.0, -1.0, //
                1.0, 0.0, 2.0, 3.0,
            ],
        );
        let residuals = DVector::from_vec(vec![0.1, -0.1, 0.1, -0.1]);
        let s = statistics(&jacobian, &residuals, &[1.0; 4]);
        // Column 1 is zero; columns 0 and 2 move the residuals only together.
        assert_eq!(s.identifiable, [false, false, false, true]);
        assert_eq!(s.standard_errors[..3], [None, None, None]);
        assert!(s.standard_errors[3].is_some_and(|e| e.is_finite() && e > 0.0));
        assert_eq!(s.correlation[0][3], None);
    }
}
