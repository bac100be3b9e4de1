//! In-place LU factorisation with partial pivoting for small dense systems, without allocation.

/// LU factors of an n×n matrix stored column-major, P·A = L·U with unit lower L.
#[derive(Debug, Clone)]
pub(crate) struct DenseLu {
    n: usize,
    /// Column-major factors: L below the diagonal, U on and above it.
    factors: Vec<f64>,
    /// Row swapped with row k at elimination step k.
    pivots: Vec<usize>,
    /// 1/U_kk, so that back substitution multiplies instead of dividing.
    inverse_diagonal: Vec<f64>,
}

/// The matrix has a zero (or non-finite) pivot.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Singular;

impl DenseLu {
    /// Workspace for n×n matrices.
    pub(crate) fn new(n: usize) -> Self {
        Self {
            n,
            factors: vec![0.0; n * n],
            pivots: vec![0; n],
            inverse_diagonal: vec![0.0; n],
        }
    }

    /// Dimension n of the matrices it factorises.
    pub(crate) fn dimension(&self) -> usize {
        self.n
    }

    /// The column-major matrix to be factorised; fill it, then call `factorize`.
    pub(crate) fn matrix_mut(&mut self) -> &mut [f64] {
        &mut self.factors
    }

    /// Gaussian elimination with partial pivoting (Golub & Van Loan 2013, Alg. 3.4.1).
    pub(crate) fn factorize(&mut self) -> Result<(), Singular> {
        let n = self.n;
        let a = &mut self.factors;
        for k in 0..n {
            let mut pivot_row = k;
            let mut pivot_abs = a[k * n + k].abs();
            for i in k + 1..n {
                let v = a[k * n + i].abs();
                if v > pivot_abs {
                    pivot_abs = v;
                    pivot_row = i;
                }
            }
            if pivot_abs == 0.0 || !pivot_abs.is_finite() {
                return Err(Singular);
            }
            self.pivots[k] = pivot_row;
            if pivot_row != k {
                for j in 0..n {
                    a.swap(j * n + k, j * n + pivot_row);
                }
            }
            let inv_pivot = 1.0 / a[k * n + k];
            self.inverse_diagonal[k] = inv_pivot;
            let (left, right) = a.split_at_mut((k + 1) * n);
            // Column k (the multipliers below the diagonal) and the columns right of it, each
            // resliced to n entries so that the index loops need no bounds checks.
            let multipliers = &mut left[k * n..k * n + n];
            // An index loop: on these short columns it takes fewer instructions than an
            // iterator's vectorised loop with its set-up (measured).
            #[allow(clippy::needless_range_loop)]
            for i in k + 1..n {
                multipliers[i] *= inv_pivot;
            }
            for col_j in right.chunks_exact_mut(n) {
                let col_j = &mut col_j[..n];
                let akj = col_j[k];
                if akj != 0.0 {
                    for i in k + 1..n {
                        col_j[i] -= multipliers[i] * akj;
                    }
                }
            }
        }
        Ok(())
    }

    /// Overwrites b with the solution x of A·x = b (forward and back substitution).
    pub(crate) fn solve(&self, b: &mut [f64]) {
        let n = self.n;
        let b = &mut b[..n];
        let factors = &self.factors[..n * n];
        let inverse_diagonal = &self.inverse_diagonal[..n];
        for (k, &p) in self.pivots.iter().enumerate() {
            // Mostly the diagonal: nothing to swap.
            if p != k {
                b.swap(k, p);
            }
        }
        for j in 0..n {
            let bj = b[j];
            let column = &factors[j * n..j * n + n];
            for i in j + 1..n {
                b[i] -= column[i] * bj;
            }
        }
        for j in (0..n).rev() {
            let bj = b[j] * inverse_diagonal[j];
            b[j] = bj;
            let column = &factors[j * n..j * n + n];
            for i in 0..j {
                b[i] -= column[i] * bj;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_system_that_needs_pivoting() {
        // A = [[0, 2, 1], [1, 1, 0], [3, 0, 1]] (row-major), x = [1, -2, 3].
        let rows = [[0.0, 2.0, 1.0], [1.0, 1.0, 0.0], [3.0, 0.0, 1.0]];
        let x = [1.0, -2.0, 3.0];
        let mut lu = DenseLu::new(3);
        for (i, row) in rows.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                lu.matrix_mut()[j * 3 + i] = *v;
            }
        }
        lu.factorize().expect("regular matrix");
        let mut b: Vec<f64> = rows
            .iter()
            .map(|row| row.iter().zip(&x).map(|(a, b)| a * b).sum())
            .collect();
        lu.solve(&mut b);
        for (got, want) in b.iter().zip(&x) {
            assert!((got - want).abs() < 1e-14, "{got} vs {want}");
        }
    }

    #[test]
    fn reports_a_singular_matrix() {
        let mut lu = DenseLu::new(2);
        lu.matrix_mut().copy_from_slice(&[1.0, 2.0, 2.0, 4.0]);
        assert_eq!(lu.factorize(), Err(Singular));
    }
}
