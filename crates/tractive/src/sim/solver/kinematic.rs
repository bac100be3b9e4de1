//! Elimination of kinematic states from the stage systems. A state q whose derivative is
//! exactly another state, q′ = y_u (a position and its velocity), has the row
//! x_q/(hγ) − x_u = b_q in (I/(hγ) − J)·x = b, so x_q = hγ (b_q + x_u). Substituting it leaves
//! a system in the other states r, c only, one row and column fewer per pair:
//!
//! ```text
//! Σ_c (δ_rc/(hγ) − J_rc − hγ Σ_{q: u(q) = c} J_rq) x_c = b_r + hγ Σ_q J_rq b_q
//! ```
//!
//! For a multibody vehicle half its states are positions: the LU's dimension halves and its
//! cost falls to an eighth. Without pairs the reduced system is the whole one, entry for entry.

use super::lu::{DenseLu, Singular};
use super::sparsity::Sparsity;

/// The states kept in the stage systems of the leading m (non-quadrature) states, and how the
/// eliminated ones follow from them.
#[derive(Debug, Clone)]
pub(crate) struct KinematicReduction {
    /// The eliminated pairs (q, u), q′ = y_u.
    pairs: Vec<(usize, usize)>,
    /// Index among the kept states of each pair's u.
    velocity_columns: Vec<usize>,
    /// For each pair, the kept rows r (index among the kept, state) whose J_rq may be non-zero.
    coupled_rows: Vec<Vec<(usize, usize)>>,
    /// The kept states, in state order.
    kept: Vec<usize>,
    /// Right-hand side and solution of the reduced system.
    reduced: Vec<f64>,
}

impl KinematicReduction {
    /// The reduction of m states by `pairs`, each q and u below m, each q once, no u a q (the
    /// caller checks these); with the declared `pattern`, J_rq is taken as zero outside it.
    pub(crate) fn new(m: usize, pairs: &[(usize, usize)], pattern: Option<&Sparsity>) -> Self {
        let mut eliminated = vec![false; m];
        for &(q, _) in pairs {
            eliminated[q] = true;
        }
        let kept: Vec<usize> = (0..m).filter(|&k| !eliminated[k]).collect();
        let mut reduced_index = vec![0; m];
        for (i, &k) in kept.iter().enumerate() {
            reduced_index[k] = i;
        }
        let coupled_rows = pairs
            .iter()
            .map(|&(q, _)| {
                let kept_row = |&r: &usize| r < m && !eliminated[r];
                match pattern {
                    Some(p) => p
                        .rows_of(q)
                        .iter()
                        .filter(|r| kept_row(r))
                        .copied()
                        .collect(),
                    None => kept.clone(),
                }
                .into_iter()
                .map(|r| (reduced_index[r], r))
                .collect()
            })
            .collect();
        Self {
            pairs: pairs.to_vec(),
            velocity_columns: pairs.iter().map(|&(_, u)| reduced_index[u]).collect(),
            coupled_rows,
            reduced: vec![0.0; kept.len()],
            kept,
        }
    }

    /// Dimension of the reduced system.
    pub(crate) fn size(&self) -> usize {
        self.kept.len()
    }

    /// The reduced matrix of I/(hγ) − J into `lu` and its factors, J column-major with n rows.
    pub(crate) fn factorize(
        &self,
        jac: &[f64],
        n: usize,
        h_gamma: f64,
        lu: &mut DenseLu,
    ) -> Result<(), Singular> {
        let k = self.kept.len();
        let diagonal = 1.0 / h_gamma;
        let matrix = lu.matrix_mut();
        for (ci, (column, &c)) in matrix.chunks_exact_mut(k).zip(&self.kept).enumerate() {
            let source = &jac[c * n..(c + 1) * n];
            for (entry, &r) in column.iter_mut().zip(&self.kept) {
                *entry = -source[r];
            }
            column[ci] += diagonal;
        }
        for ((&(q, _), &cu), rows) in self
            .pairs
            .iter()
            .zip(&self.velocity_columns)
            .zip(&self.coupled_rows)
        {
            let source = &jac[q * n..(q + 1) * n];
            let column = &mut matrix[cu * k..(cu + 1) * k];
            for &(ri, r) in rows {
                column[ri] -= h_gamma * source[r];
            }
        }
        lu.factorize()
    }

    /// Solves (I/(hγ) − J)·x = b for the leading m states in place (`dynamic` holds b, then
    /// x), with the factors of [`Self::factorize`] at the same J and hγ.
    pub(crate) fn solve(
        &mut self,
        lu: &DenseLu,
        jac: &[f64],
        n: usize,
        h_gamma: f64,
        dynamic: &mut [f64],
    ) {
        for (z, &r) in self.reduced.iter_mut().zip(&self.kept) {
            *z = dynamic[r];
        }
        for (&(q, _), rows) in self.pairs.iter().zip(&self.coupled_rows) {
            let b_q = dynamic[q];
            if b_q == 0.0 {
                continue;
            }
            let source = &jac[q * n..(q + 1) * n];
            for &(ri, r) in rows {
                self.reduced[ri] += h_gamma * source[r] * b_q;
            }
        }
        lu.solve(&mut self.reduced);
        for (&z, &r) in self.reduced.iter().zip(&self.kept) {
            dynamic[r] = z;
        }
        for &(q, u) in &self.pairs {
            dynamic[q] = h_gamma * (dynamic[q] + dynamic[u]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// J of 6 states, column-major, rows 0 and 2 the positions of states 3 and 5.
    fn jacobian() -> Vec<f64> {
        let n = 6;
        let mut jac = vec![0.0; n * n];
        for c in 0..n {
            for r in [1, 3, 4, 5] {
                jac[c * n + r] = ((7 * r + 3 * c) % 11) as f64 / 5.0 - 1.0;
            }
        }
        jac[3 * n] = 1.0;
        jac[5 * n + 2] = 1.0;
        jac
    }

    /// With J dense, or sparse with its pattern declared, the reduced solve gives the whole
    /// system's solution.
    #[test]
    fn the_reduced_solve_gives_the_whole_systems_solution() {
        let (n, h_gamma) = (6, 0.05);
        let jac = jacobian();
        let b = [1.0, -2.0, 0.5, 3.0, -1.5, 2.5];
        // The same J without the positions' couplings to rows 1 and 4, and its pattern.
        let mut sparse = jac.clone();
        let mut pattern = Sparsity::new(n);
        for c in 0..n {
            for r in 0..n {
                if [0, 2].contains(&c) && [1, 4].contains(&r) {
                    sparse[c * n + r] = 0.0;
                }
                if sparse[c * n + r] != 0.0 {
                    pattern.add(r, c);
                }
            }
        }
        for (jac, pattern) in [(&jac, None), (&sparse, Some(&pattern))] {
            let mut whole = DenseLu::new(n);
            let matrix = whole.matrix_mut();
            matrix.iter_mut().zip(jac).for_each(|(a, j)| *a = -j);
            (0..n).for_each(|k| matrix[k * n + k] += 1.0 / h_gamma);
            whole.factorize().unwrap();
            let mut expected = b;
            whole.solve(&mut expected);
            let mut reduction = KinematicReduction::new(n, &[(0, 3), (2, 5)], pattern);
            assert_eq!(reduction.size(), 4);
            let mut lu = DenseLu::new(reduction.size());
            reduction.factorize(jac, n, h_gamma, &mut lu).unwrap();
            let mut x = b;
            reduction.solve(&lu, jac, n, h_gamma, &mut x);
            for (a, e) in x.iter().zip(&expected) {
                assert!(
                    (a - e).abs() < 1e-12 * e.abs().max(1.0),
                    "{x:?} vs {expected:?}"
                );
            }
        }
    }
}
