//! The recorded time series: one row per output sample, the columns the assembled system names.

use super::signals::Signal;
use super::sink::RowSink;
use std::io;

/// Samples of every recorded signal, stored row by row.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Recording {
    signals: Vec<Signal>,
    values: Vec<f64>,
}

impl Recording {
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
}

/// The in-memory sink: every row kept, for programs that read the signals afterwards.
impl RowSink for Recording {
    fn columns(&mut self, signals: &[Signal]) -> io::Result<()> {
        self.signals = signals.to_vec();
        Ok(())
    }

    fn row(&mut self, values: &[f64]) -> io::Result<()> {
        debug_assert_eq!(values.len(), self.signals.len());
        self.values.extend_from_slice(values);
        Ok(())
    }
}
