//! Column colouring of a sparse Jacobian: which columns one finite difference can share.

use super::sparsity::Sparsity;

/// A partition of the columns of a sparsity pattern into groups ("colours") in which no two
/// columns share a row. Perturbing all columns of one group at once then changes each f_i
/// through at most one of them, so a single right-hand-side evaluation yields all their
/// Jacobian columns. Columns with an empty pattern belong to no group: they are exactly zero
/// and cost nothing.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Colouring {
    groups: Vec<Vec<usize>>,
}

impl Colouring {
    /// The sequential greedy colouring of Curtis, Powell & Reid (1974, "On the estimation of
    /// sparse Jacobian matrices", J. Inst. Maths Applics 13, 117–119): columns in their natural
    /// order, each given the lowest colour not yet used by a column it shares a row with. For a
    /// banded pattern of bandwidth w (w entries per row, consecutive) this gives the optimum, w
    /// colours.
    pub fn greedy(pattern: &Sparsity) -> Self {
        let n = pattern.dimension();
        let mut columns_by_row: Vec<Vec<usize>> = vec![Vec::new(); n];
        for col in 0..n {
            for &row in pattern.rows_of(col) {
                columns_by_row[row].push(col);
            }
        }
        let mut colour_of: Vec<Option<usize>> = vec![None; n];
        // forbidden[c] == col marks colour c as taken by a neighbour of column `col`.
        let mut forbidden: Vec<usize> = Vec::new();
        let mut groups: Vec<Vec<usize>> = Vec::new();
        for col in 0..n {
            let rows = pattern.rows_of(col);
            if rows.is_empty() {
                continue;
            }
            for &row in rows {
                for &other in &columns_by_row[row] {
                    if let Some(c) = colour_of[other] {
                        forbidden[c] = col;
                    }
                }
            }
            let colour = (0..groups.len())
                .find(|&c| forbidden[c] != col)
                .unwrap_or_else(|| {
                    groups.push(Vec::new());
                    forbidden.push(usize::MAX);
                    groups.len() - 1
                });
            colour_of[col] = Some(colour);
            groups[colour].push(col);
        }
        Self { groups }
    }

    /// Number of colours: right-hand-side evaluations per Jacobian.
    pub fn colour_count(&self) -> usize {
        self.groups.len()
    }

    /// The columns of every colour, each group in increasing column order.
    pub fn groups(&self) -> &[Vec<usize>] {
        &self.groups
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Marsaglia's xorshift64 (Marsaglia 2003, "Xorshift RNGs", J. Stat. Softw. 8(14)): a tiny
    /// deterministic source of random patterns.
    struct XorShift(u64);

    impl XorShift {
        /// The next state x ← x ⊕ (x ≪ 13), x ⊕ (x ≫ 7), x ⊕ (x ≪ 17).
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            self.0
        }

        /// A draw below `bound`.
        fn below(&mut self, bound: usize) -> usize {
            (self.next() % bound as u64) as usize
        }
    }

    /// A random n×n pattern with about `per_row` entries per row (repeats allowed) and
    /// some empty columns.
    fn random_pattern(rng: &mut XorShift, n: usize, per_row: usize) -> Sparsity {
        let mut pattern = Sparsity::new(n);
        let empty_from = n - n / 5;
        for row in 0..n {
            for _ in 0..per_row {
                pattern.add(row, rng.below(empty_from));
            }
        }
        pattern
    }

    /// Every non-empty column has exactly one colour, no empty column has one, and no two
    /// columns of one colour share a row.
    fn assert_valid(pattern: &Sparsity, colouring: &Colouring) {
        let n = pattern.dimension();
        let mut seen = vec![0_usize; n];
        for group in colouring.groups() {
            let mut row_taken = vec![false; n];
            for &col in group {
                seen[col] += 1;
                for &row in pattern.rows_of(col) {
                    assert!(!row_taken[row], "row {row} twice in one colour");
                    row_taken[row] = true;
                }
            }
        }
        for (col, count) in seen.iter().enumerate() {
            let expected = usize::from(!pattern.rows_of(col).is_empty());
            assert_eq!(*count, expected, "column {col}");
        }
    }

    #[test]
    fn random_patterns_get_valid_colourings() {
        let mut rng = XorShift(0x9e37_79b9_7f4a_7c15);
        for case in 0..200 {
            let n = 1 + rng.below(60);
            let per_row = 1 + rng.below(6);
            let pattern = random_pattern(&mut rng, n.max(5), per_row);
            let colouring = Colouring::greedy(&pattern);
            assert_valid(&pattern, &colouring);
            // Greedy never needs more colours than the most columns one column shares a row
            // with, plus one.
            let n = pattern.dimension();
            let degree = (0..n)
                .map(|a| {
                    (0..n)
                        .filter(|&b| {
                            b != a
                                && (0..n).any(|r| pattern.contains(r, a) && pattern.contains(r, b))
                        })
                        .count()
                })
                .max()
                .unwrap_or(0);
            assert!(colouring.colour_count() <= degree + 1, "case {case}");
        }
    }

    #[test]
    fn banded_patterns_need_as_many_colours_as_the_band_is_wide() {
        let n = 40;
        for (below, above) in [(0, 0), (1, 1), (2, 2), (1, 3)] {
            let mut pattern = Sparsity::new(n);
            for row in 0..n {
                for col in row.saturating_sub(below)..(row + above + 1).min(n) {
                    pattern.add(row, col);
                }
            }
            let colouring = Colouring::greedy(&pattern);
            assert_valid(&pattern, &colouring);
            assert_eq!(colouring.colour_count(), below + above + 1);
        }
        assert_eq!(Colouring::greedy(&Sparsity::dense(7)).colour_count(), 7);
        assert_eq!(Colouring::greedy(&Sparsity::new(7)).colour_count(), 0);
    }
}
