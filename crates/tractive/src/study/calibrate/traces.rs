//! The measured traces a calibration fits, and the residuals of one run against them.
//!
//! Residual `r_kj = (simulated_k(t_j) − measured_kj) / scale_k` for mapped signal `k` at
//! measured time `t_j`, the simulated signal linearly interpolated at `t_j`
//! ([`crate::compare::interpolate`]). The scale is the RMS of the measured signal over the
//! samples used, `scale_k = √(Σ_j measured_kj² / m_k)`: a current in A and a speed in km/h
//! then weigh alike, each by its share of its own size. Measured times are simulation times
//! (no shift); samples after `simulation.duration_s` are left out.

use crate::compare::{interpolate, Mapping};
use crate::sim::{RowSink, Signal};
use std::io;

/// Measured samples of the mapped signals, ready to be held against runs.
#[derive(Debug, Clone, PartialEq)]
pub struct Traces {
    /// Sample times used, s, strictly increasing, within the run's duration.
    pub time: Vec<f64>,
    /// Per mapped signal, its samples at `time`.
    pub measured: Vec<Vec<f64>>,
    /// Per mapped signal, its scale `√(Σ_j measured_j² / m)`.
    pub scales: Vec<f64>,
}

impl Traces {
    /// The samples of `columns` (one per mapping) at `time` that lie in `[0, duration_s]`,
    /// checked: as many values as times, finite values, strictly increasing times, more samples
    /// than `parameters`, and no signal that is zero throughout (it would have no scale).
    pub fn new(
        maps: &[Mapping],
        time: &[f64],
        columns: &[Vec<f64>],
        duration_s: f64,
        parameters: usize,
    ) -> Result<Traces, String> {
        if columns.len() != maps.len() || columns.iter().any(|c| c.len() != time.len()) {
            return Err(format!(
                "{} measured columns of {} samples for {} mapped signals and {} times",
                columns.len(),
                columns.first().map_or(0, Vec::len),
                maps.len(),
                time.len()
            ));
        }
        let increasing = |w: &&[f64]| w[1].partial_cmp(&w[0]) == Some(std::cmp::Ordering::Greater);
        if let Some(w) = time.windows(2).find(|w| !increasing(w)) {
            return Err(format!(
                "measured time {} does not come after {}: the times must strictly increase",
                w[1], w[0]
            ));
        }
        let used: Vec<usize> = (0..time.len())
            .filter(|&j| (0.0..=duration_s).contains(&time[j]))
            .collect();
        let samples = used.len() * maps.len();
        if samples <= parameters {
            return Err(format!(
                "{} measured samples within the run's 0 … {duration_s} s for {parameters} \
                 parameters: a fit needs more samples than parameters",
                samples
            ));
        }
        let mut traces = Traces {
            time: used.iter().map(|&j| time[j]).collect(),
            measured: Vec::new(),
            scales: Vec::new(),
        };
        for (map, column) in maps.iter().zip(columns) {
            let values: Vec<f64> = used.iter().map(|&j| column[j]).collect();
            if let Some(bad) = values.iter().find(|v| !v.is_finite()) {
                return Err(format!(
                    "measured `{}`: value {bad} is not a finite number",
                    map.measured
                ));
            }
            let scale = (values.iter().map(|v| v * v).sum::<f64>() / values.len() as f64).sqrt();
            if scale == 0.0 {
                return Err(format!(
                    "measured `{}` is zero at every sample within 0 … {duration_s} s: it has \
                     no scale to weigh its residuals by",
                    map.measured
                ));
            }
            traces.measured.push(values);
            traces.scales.push(scale);
        }
        Ok(traces)
    }

    /// Number of residuals: samples times signals.
    pub fn len(&self) -> usize {
        self.time.len() * self.measured.len()
    }

    /// Whether there is no residual.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The simulated signals at the measured times, one vector per signal; an error when the
    /// run does not cover a measured time.
    pub fn simulated(&self, run: &SignalSink) -> Result<Vec<Vec<f64>>, String> {
        run.columns
            .iter()
            .map(|column| {
                self.time
                    .iter()
                    .map(|&t| {
                        interpolate(&run.time, column, t).ok_or_else(|| {
                            format!(
                                "the run's time series ends at {} s, before the measured \
                                 sample at {t} s",
                                run.time.last().copied().unwrap_or(0.0)
                            )
                        })
                    })
                    .collect()
            })
            .collect()
    }

    /// Scaled residuals `r_kj = (simulated_kj − measured_kj) / scale_k`, signal after signal.
    pub fn residuals(&self, simulated: &[Vec<f64>]) -> Vec<f64> {
        simulated
            .iter()
            .zip(&self.measured)
            .zip(&self.scales)
            .flat_map(|((sim, meas), &scale)| {
                sim.iter().zip(meas).map(move |(s, m)| (s - m) / scale)
            })
            .collect()
    }
}

/// A run's sink that keeps the time and the named signals only.
#[derive(Debug, Clone, Default)]
pub struct SignalSink {
    /// Signal names kept, in order.
    names: Vec<String>,
    /// Column index of the time and of each kept signal in a row.
    indices: Vec<usize>,
    /// Output times, s.
    pub time: Vec<f64>,
    /// Kept signals, in the order of `names`.
    pub columns: Vec<Vec<f64>>,
}

impl SignalSink {
    /// A sink keeping `t` and the signals `names`.
    pub fn new(names: &[&str]) -> SignalSink {
        SignalSink {
            names: names.iter().map(|n| n.to_string()).collect(),
            ..SignalSink::default()
        }
    }
}

impl RowSink for SignalSink {
    /// Find the time and each kept signal among the run's columns.
    fn columns(&mut self, signals: &[Signal]) -> io::Result<()> {
        let find = |name: &str| {
            signals.iter().position(|s| s.name == name).ok_or_else(|| {
                io::Error::new(
                    io::ErrorKind::NotFound,
                    format!("the run records no signal `{name}`"),
                )
            })
        };
        self.indices = std::iter::once("t")
            .chain(self.names.iter().map(String::as_str))
            .map(find)
            .collect::<io::Result<_>>()?;
        self.columns = vec![Vec::new(); self.names.len()];
        Ok(())
    }

    /// Keep the time and the kept signals of one row.
    fn row(&mut self, values: &[f64]) -> io::Result<()> {
        self.time.push(values[self.indices[0]]);
        for (column, &index) in self.columns.iter_mut().zip(&self.indices[1..]) {
            column.push(values[index]);
        }
        Ok(())
    }
}
