//! A run's `timeseries.csv` written row by row as the run records them, so that memory stays
//! the same however long the run is. The format is the one [`crate::table::SignalTable`] reads.

use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

use tractive::sim::{RowSink, Signal};

use crate::atomic::{create_file, finish_file, Checkpointed};
use crate::table::{push_number, title};

/// The time series file being written; [`CsvRows::finish`] completes it.
pub struct CsvRows {
    path: PathBuf,
    writer: BufWriter<Checkpointed>,
    line: String,
    /// Bytes written so far.
    bytes: u64,
}

impl CsvRows {
    /// Create the file at `path` (empty until the columns arrive).
    pub fn create(path: &Path) -> io::Result<CsvRows> {
        Ok(CsvRows {
            path: path.to_path_buf(),
            writer: create_file(path).map_err(|e| named(path, e))?,
            line: String::new(),
            bytes: 0,
        })
    }

    /// Bytes written so far.
    pub fn bytes(&self) -> u64 {
        self.bytes
    }

    /// Write out the buffer and wait until the file is on disk.
    pub fn finish(self) -> io::Result<()> {
        finish_file(self.writer).map_err(|e| named(&self.path, e))
    }

    /// Write the line held in `self.line`, newline added.
    fn write_line(&mut self) -> io::Result<()> {
        self.line.push('\n');
        self.bytes += self.line.len() as u64;
        self.writer
            .write_all(self.line.as_bytes())
            .map_err(|e| named(&self.path, e))
    }
}

/// An I/O error that names the file it happened to.
fn named(path: &Path, e: io::Error) -> io::Error {
    let name = path.file_name().unwrap_or_default().to_string_lossy();
    io::Error::new(e.kind(), format!("{name}: {e}"))
}

impl RowSink for CsvRows {
    fn columns(&mut self, signals: &[Signal]) -> io::Result<()> {
        self.line = signals
            .iter()
            .map(|s| title(&s.name, s.unit))
            .collect::<Vec<_>>()
            .join(",");
        self.write_line()
    }

    fn row(&mut self, values: &[f64]) -> io::Result<()> {
        self.line.clear();
        for (i, &v) in values.iter().enumerate() {
            if i > 0 {
                self.line.push(',');
            }
            push_number(&mut self.line, v);
        }
        self.write_line()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::table::SignalTable;

    #[test]
    fn rows_written_one_by_one_read_back_bit_for_bit() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("timeseries.csv");
        let mut csv = CsvRows::create(&path).unwrap();
        let signals = [
            Signal::new("t", "s", "time"),
            Signal::new("I_t", "A", "current"),
        ];
        csv.columns(&signals).unwrap();
        let rows = [[0.0, 0.1 + 0.2], [0.05, -1e-300], [0.1, f64::MAX]];
        for row in &rows {
            csv.row(row).unwrap();
        }
        let bytes = csv.bytes();
        csv.finish().unwrap();
        assert_eq!(std::fs::metadata(&path).unwrap().len(), bytes);
        let table = SignalTable::read_csv(&path).unwrap();
        assert_eq!(table.names, ["t", "I_t"]);
        assert_eq!(table.units, ["s", "A"]);
        let current: Vec<u64> = table
            .column("I_t")
            .unwrap()
            .iter()
            .map(|v| v.to_bits())
            .collect();
        let expected: Vec<u64> = rows.iter().map(|r| r[1].to_bits()).collect();
        assert_eq!(current, expected);
    }
}
