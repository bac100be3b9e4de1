//! Declared structure of ∂f/∂y: which states each derivative reads.

/// The pattern of an n×n Jacobian: entry (i, j) is in the pattern when f_i reads y_j, that is
/// when ∂f_i/∂y_j may be non-zero somewhere. Entries outside the pattern must be exactly zero
/// for every (t, y): f_i must not read y_j at all, not merely be insensitive to it.
///
/// Stored by column (the rows each state is read by, sorted, without repeats), the form that
/// column colouring and finite differences use.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Sparsity {
    rows_by_column: Vec<Vec<usize>>,
}

impl Sparsity {
    /// The empty pattern of an n×n Jacobian: no derivative reads any state yet.
    pub fn new(n: usize) -> Self {
        Self {
            rows_by_column: vec![Vec::new(); n],
        }
    }

    /// The full pattern: every derivative reads every state.
    pub fn dense(n: usize) -> Self {
        Self {
            rows_by_column: vec![(0..n).collect(); n],
        }
    }

    /// Declares that f_row reads y_col. Declaring an entry twice is harmless.
    ///
    /// # Panics
    /// If `row` or `col` is not below the dimension: a pattern is written by model code, and an
    /// index outside the state vector is a defect of that code.
    pub fn add(&mut self, row: usize, col: usize) {
        let n = self.dimension();
        assert!(
            row < n && col < n,
            "sparsity entry ({row}, {col}) outside a {n}×{n} pattern"
        );
        let rows = &mut self.rows_by_column[col];
        if let Err(position) = rows.binary_search(&row) {
            rows.insert(position, row);
        }
    }

    /// Number of states n (the pattern is n×n).
    pub fn dimension(&self) -> usize {
        self.rows_by_column.len()
    }

    /// Whether f_row reads y_col.
    pub fn contains(&self, row: usize, col: usize) -> bool {
        self.rows_by_column
            .get(col)
            .is_some_and(|rows| rows.binary_search(&row).is_ok())
    }

    /// The rows i whose f_i reads y_col, in increasing order.
    ///
    /// # Panics
    /// If `col` is not below the dimension.
    pub fn rows_of(&self, col: usize) -> &[usize] {
        &self.rows_by_column[col]
    }

    /// Number of entries in the pattern.
    pub fn entry_count(&self) -> usize {
        self.rows_by_column.iter().map(Vec::len).sum()
    }

    /// The entries of this pattern that are not in `other` (of any dimension).
    pub fn without(&self, other: &Sparsity) -> Sparsity {
        let rows_by_column = self
            .rows_by_column
            .iter()
            .enumerate()
            .map(|(col, rows)| {
                rows.iter()
                    .copied()
                    .filter(|&row| !other.contains(row, col))
                    .collect()
            })
            .collect();
        Sparsity { rows_by_column }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entries_are_kept_sorted_once_per_column() {
        let mut pattern = Sparsity::new(4);
        for (row, col) in [(3, 1), (0, 1), (3, 1), (2, 0)] {
            pattern.add(row, col);
        }
        assert_eq!(pattern.rows_of(1), &[0, 3]);
        assert_eq!(pattern.rows_of(0), &[2]);
        assert!(pattern.rows_of(2).is_empty());
        assert_eq!(pattern.entry_count(), 3);
        assert!(pattern.contains(3, 1) && !pattern.contains(1, 3) && !pattern.contains(0, 9));
        assert_eq!(Sparsity::dense(3).entry_count(), 9);
        assert!(Sparsity::dense(3).contains(2, 0));
        let mut part = Sparsity::new(4);
        part.add(3, 1);
        let rest = pattern.without(&part);
        assert_eq!((rest.rows_of(1), rest.rows_of(0)), (&[0][..], &[2][..]));
    }

    #[test]
    #[should_panic(expected = "outside a 2×2 pattern")]
    fn an_entry_outside_the_state_is_a_defect() {
        Sparsity::new(2).add(0, 2);
    }
}
