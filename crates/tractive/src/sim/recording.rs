//! The recorded time series: one row per output sample, columns as in [`SIGNALS`].

use super::signals::{Signal, SIGNALS};

/// Samples of every signal, stored row by row.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Recording {
    values: Vec<f64>,
}

impl Recording {
    /// The signals (columns).
    pub fn signals(&self) -> &'static [Signal] {
        SIGNALS
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.values.len() / SIGNALS.len()
    }

    /// Whether there are no rows.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// Row `i` (all signals).
    pub fn row(&self, i: usize) -> &[f64] {
        &self.values[i * SIGNALS.len()..(i + 1) * SIGNALS.len()]
    }

    /// Column index of a signal by name.
    pub fn index_of(name: &str) -> Option<usize> {
        SIGNALS.iter().position(|s| s.name == name)
    }

    /// Every sample of one signal.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let k = Self::index_of(name)?;
        Some((0..self.len()).map(|i| self.row(i)[k]).collect())
    }

    /// Append a row given as a buffer the caller filled (cleared here).
    pub(super) fn push_row(&mut self, row: &mut Vec<f64>) {
        debug_assert_eq!(row.len(), SIGNALS.len());
        self.values.append(row);
    }
}
