//! A thinned copy of a run's time series for its plots, kept while the full series streams to
//! disk: memory grows with the number of time slices, not with the length of the run.
//!
//! The run's time span is cut into [`SLICES`] equal slices, more than any figure has pixel
//! columns (under a thousand), so each pixel column covers whole slices but for its edges. Of
//! the rows in a slice the copy keeps the first, the last, and for every signal the row where it
//! is lowest and the row where it is highest, in their order. The figures' own pixel-column
//! decimation ([`super::decimate`]) then sees every extreme it would have seen in the full
//! series; a run with fewer rows than slices is kept whole.

use std::io;

use tractive::sim::{RowSink, Signal};

use crate::table::SignalTable;

/// Number of equal time slices the copy keeps extremes of.
pub const SLICES: usize = 4096;

/// The thinned rows so far, and the rows of the slice being filled.
pub struct Thinned {
    table: SignalTable,
    /// Simulated time the slices divide, s.
    duration_s: f64,
    /// Index of the slice being filled.
    slice: Option<usize>,
    /// Its rows, one after another.
    pending: Vec<f64>,
}

impl Thinned {
    /// An empty copy of a run over `duration_s` of simulated time.
    pub fn new(duration_s: f64) -> Thinned {
        Thinned {
            table: SignalTable {
                names: Vec::new(),
                units: Vec::new(),
                columns: Vec::new(),
            },
            duration_s,
            slice: None,
            pending: Vec::new(),
        }
    }

    /// The kept rows as a table.
    pub fn into_table(mut self) -> SignalTable {
        self.close_slice();
        self.table
    }

    /// Move the kept rows of the slice being filled into the table.
    fn close_slice(&mut self) {
        let width = self.table.names.len();
        if width == 0 || self.pending.is_empty() {
            return;
        }
        let rows: Vec<&[f64]> = self.pending.chunks_exact(width).collect();
        let mut keep = vec![0, rows.len() - 1];
        for column in 0..width {
            let (mut low, mut high) = (0, 0);
            for (i, row) in rows.iter().enumerate() {
                if row[column] < rows[low][column] {
                    low = i;
                }
                if row[column] > rows[high][column] {
                    high = i;
                }
            }
            keep.extend([low, high]);
        }
        keep.sort_unstable();
        keep.dedup();
        for i in keep {
            for (column, &v) in self.table.columns.iter_mut().zip(rows[i]) {
                column.push(v);
            }
        }
        self.pending.clear();
    }
}

impl RowSink for Thinned {
    fn columns(&mut self, signals: &[Signal]) -> io::Result<()> {
        self.table = SignalTable {
            names: signals.iter().map(|s| s.name.clone()).collect(),
            units: signals.iter().map(|s| s.unit.to_string()).collect(),
            columns: vec![Vec::new(); signals.len()],
        };
        Ok(())
    }

    /// The first value of a row is its time, as in every run's time series.
    fn row(&mut self, values: &[f64]) -> io::Result<()> {
        let t = values.first().copied().unwrap_or(0.0);
        let fraction = if self.duration_s > 0.0 {
            t / self.duration_s
        } else {
            0.0
        };
        // Saturating conversion: times outside the span fall into the edge slices.
        let slice = ((fraction * SLICES as f64) as usize).min(SLICES - 1);
        if self.slice != Some(slice) {
            self.close_slice();
            self.slice = Some(slice);
        }
        self.pending.extend_from_slice(values);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn thinned(duration_s: f64, rows: impl Iterator<Item = [f64; 3]>) -> SignalTable {
        let mut copy = Thinned::new(duration_s);
        copy.columns(&[
            Signal::new("t", "s", "time"),
            Signal::new("a", "A", "a smooth signal"),
            Signal::new("b", "A", "a signal with spikes"),
        ])
        .unwrap();
        for row in rows {
            copy.row(&row).unwrap();
        }
        copy.into_table()
    }

    #[test]
    fn a_short_run_is_kept_whole() {
        let rows: Vec<[f64; 3]> = (0..1000)
            .map(|i| [i as f64, i as f64, -(i as f64)])
            .collect();
        let table = thinned(999.0, rows.iter().copied());
        assert_eq!(table.column("t").unwrap().len(), 1000);
        assert_eq!(table.column("b").unwrap()[999], -999.0);
    }

    #[test]
    fn a_long_run_keeps_few_rows_and_every_extreme_in_order() {
        let n = 1_000_000;
        let duration = 100.0;
        let row = |i: usize| {
            let t = duration * i as f64 / (n - 1) as f64;
            let spike = match i {
                123_457 => 50.0,
                876_543 => -70.0,
                _ => 0.0,
            };
            [t, (t * 0.3).sin(), (t * 7.0).cos() + spike]
        };
        let table = thinned(duration, (0..n).map(row));
        let t = table.column("t").unwrap();
        assert!(t.len() <= 6 * SLICES, "{} rows", t.len());
        assert!(t.windows(2).all(|w| w[0] < w[1]), "rows stay in time order");
        let b = table.column("b").unwrap();
        assert!(b.contains(&row(123_457)[2]) && b.contains(&row(876_543)[2]));
        assert_eq!(t.first(), Some(&0.0));
        assert_eq!(t.last(), Some(&duration));
        // Every slice keeps the extremes of its rows.
        let slice_of = |t: f64| ((t / duration * SLICES as f64) as usize).min(SLICES - 1);
        let mut full_max = vec![f64::NEG_INFINITY; SLICES];
        for r in (0..n).map(row) {
            let s = slice_of(r[0]);
            full_max[s] = full_max[s].max(r[1]);
        }
        let mut kept_max = vec![f64::NEG_INFINITY; SLICES];
        for (&ti, &a) in t.iter().zip(table.column("a").unwrap()) {
            let s = slice_of(ti);
            kept_max[s] = kept_max[s].max(a);
        }
        assert_eq!(kept_max, full_max);
    }
}
