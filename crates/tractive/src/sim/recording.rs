//! The recorded time series: one row per output sample, the columns the assembled system names.

use super::signals::Signal;

/// Samples of every recorded signal, stored row by row.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Recording {
    signals: Vec<Signal>,
    values: Vec<f64>,
}

impl Recording {
    /// An empty recording of the given columns.
    pub fn new(signals: Vec<Signal>) -> Recording {
        Recording {
            signals,
            values: Vec::new(),
        }
    }

    /// The signals (columns).
    pub fn signals(&self) -> &[Signal] {
        &self.signals
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        if self.signals.is_empty() {
            0
        } else {
            self.values.len() / self.signals.len()
        }
    }

    /// Whether there are no rows.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// Row `i` (all signals).
    pub fn row(&self, i: usize) -> &[f64] {
        let n = self.signals.len();
        &self.values[i * n..(i + 1) * n]
    }

    /// Column index of a signal by name.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.signals.iter().position(|s| s.name == name)
    }

    /// Every sample of one signal.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let k = self.index_of(name)?;
        Some((0..self.len()).map(|i| self.row(i)[k]).collect())
    }

    /// Append a row given as a buffer the caller filled (cleared here).
    pub(super) fn push_row(&mut self, row: &mut Vec<f64>) {
        debug_assert_eq!(row.len(), self.signals.len());
        self.values.append(row);
    }
}
