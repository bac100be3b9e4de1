//! Where a run's time series goes: each output row is handed on as soon as it is recorded, so a
//! caller can keep it in memory ([`super::Recording`]) or stream it to a file without holding
//! the run in memory.

use super::signals::Signal;
use std::io;

/// Receives the time series of a run: the columns once, then the rows in time order.
pub trait RowSink {
    /// The recorded signals, in column order; called once, before the first row.
    fn columns(&mut self, signals: &[Signal]) -> io::Result<()>;

    /// One output sample: a value per column, in the unit its signal names. An error ends the
    /// run with [`super::SimError::Output`].
    fn row(&mut self, values: &[f64]) -> io::Result<()>;
}
