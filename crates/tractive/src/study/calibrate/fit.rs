//! The fit: Levenberg–Marquardt (the `levenberg-marquardt` crate, MINPACK's trust-region
//! method with its diagonal scaling) on the scaled residuals of [`super::Traces`], then the
//! statistics of [`super::statistics`] at the best point any run reached.
//!
//! A parameter the Jacobian at the start already shows unidentifiable (by the rule of
//! [`super::statistics`]) is held at its start during the search: a column of zeros stalls
//! LM's trust region. The statistics at the fit judge every parameter again.

use super::problem::{Interval, Problem};
use super::statistics::{identifiable, statistics};
use super::{Calibration, CalibrationError, Traces};
use levenberg_marquardt::LevenbergMarquardt;
use nalgebra::DVector;
use serde::Serialize;

/// A fitted parameter.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FittedParameter {
    /// The scenario path.
    pub path: String,
    pub start: f64,
    pub bounds: [f64; 2],
    /// Whether the data identify it.
    pub identifiable: bool,
    /// The fitted value; `None` when unidentifiable.
    pub value: Option<f64>,
    /// Its standard error; `None` when unidentifiable.
    pub standard_error: Option<f64>,
    /// Whether the value lies on a bound.
    pub at_bound: bool,
}

/// How well one mapped signal is fitted.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SignalFit {
    /// The simulated signal.
    pub simulated: String,
    /// The measured column.
    pub measured: String,
    /// The simulated signal's unit, which the measured column is taken to share.
    pub unit: &'static str,
    /// The scale its residuals are divided by: the RMS of the measured samples.
    pub scale: f64,
    /// RMS of `simulated − measured` at the fit, in the signal's unit.
    pub residual_rms: f64,
    /// Samples compared.
    pub samples: usize,
}

/// The result of a calibration.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fit {
    pub study: String,
    pub method: &'static str,
    /// Why Levenberg–Marquardt stopped.
    pub stopped: String,
    /// Runs made, the final Jacobian's included.
    pub runs: usize,
    /// Residuals `m`: samples times signals.
    pub residuals: usize,
    /// `Σ r²` of the scaled residuals at the fit.
    pub ssr: f64,
    /// `s² = SSR / (m − q)`, `q` the identifiable parameters.
    pub residual_variance: f64,
    pub degrees_of_freedom: usize,
    pub parameters: Vec<FittedParameter>,
    /// The unidentifiable parameters' paths.
    pub unidentifiable: Vec<String>,
    /// Correlations, rows and columns in the parameters' order; `None` where a parameter is
    /// unidentifiable.
    pub correlation: Vec<Vec<Option<f64>>>,
    pub signals: Vec<SignalFit>,
    /// The measured times, s.
    #[serde(skip)]
    pub time: Vec<f64>,
    /// The simulated signals at the fit at the measured times, per signal.
    #[serde(skip)]
    pub simulated: Vec<Vec<f64>>,
}

impl Calibration {
    /// Fit the parameters to `traces` (see [`super`]); an error when no run succeeded or the
    /// Jacobian at the fit cannot be taken.
    pub fn fit(&self, traces: &Traces) -> Result<Fit, CalibrationError> {
        let bounds: Vec<Interval> = self
            .parameters
            .iter()
            .map(|p| Interval { lo: p.lo, hi: p.hi })
            .collect();
        let start: Vec<f64> = self.parameters.iter().map(|p| p.start).collect();
        let run = |values: &[f64]| self.run(traces, values);
        let mut problem = Problem::new(
            &start,
            bounds,
            traces,
            &run,
            self.settings.relative_step,
            self.settings.max_runs,
        );
        let every: Vec<usize> = (0..start.len()).collect();
        let widths: Vec<f64> = self.parameters.iter().map(|p| p.hi - p.lo).collect();
        let first = problem.jacobian_at(&DVector::from_column_slice(&start), &every);
        let stop = |problem: &Problem<'_>| problem.stop.lock().ok().and_then(|s| s.clone());
        let failed = |why: Option<String>| {
            CalibrationError::Run(format!("{}: {}", self.origin, why.unwrap_or_default()))
        };
        let first = first.ok_or_else(|| failed(stop(&problem)))?;
        let held: Vec<usize> = identifiable(&first, &widths)
            .iter()
            .enumerate()
            .filter_map(|(j, &seen)| (!seen).then_some(j))
            .collect();
        problem.hold(&held);
        let mut stopped = "no parameter to move: every one is unidentifiable at the start".into();
        if problem.has_free() {
            let report;
            (problem, report) = LevenbergMarquardt::new()
                .with_ftol(self.settings.tolerance)
                .with_xtol(self.settings.tolerance)
                .with_patience(self.settings.max_runs)
                .minimize(problem);
            stopped = stop(&problem).unwrap_or_else(|| format!("{:?}", report.termination));
        }
        let best = problem
            .best()
            .ok_or_else(|| failed(Some(stopped.clone())))?;
        problem.finish_search();
        let jacobian = problem
            .jacobian_at(&DVector::from_column_slice(&best.params), &every)
            .ok_or_else(|| failed(stop(&problem)))?;
        let stats = statistics(&jacobian, &best.residuals, &widths);
        let parameters: Vec<FittedParameter> = self
            .parameters
            .iter()
            .enumerate()
            .map(|(j, p)| {
                let identifiable = stats.identifiable[j];
                let value = best.params[j];
                FittedParameter {
                    path: p.path.clone(),
                    start: p.start,
                    bounds: [p.lo, p.hi],
                    identifiable,
                    value: identifiable.then_some(value),
                    standard_error: stats.standard_errors[j],
                    at_bound: identifiable && (value == p.lo || value == p.hi),
                }
            })
            .collect();
        let signals = self
            .maps
            .iter()
            .zip(&traces.measured)
            .zip(&traces.scales)
            .zip(&best.simulated)
            .zip(&self.units)
            .map(|((((map, measured), &scale), simulated), &unit)| {
                let sum: f64 = simulated
                    .iter()
                    .zip(measured)
                    .map(|(s, m)| (s - m) * (s - m))
                    .sum();
                SignalFit {
                    simulated: map.simulated.clone(),
                    measured: map.measured.clone(),
                    unit,
                    scale,
                    residual_rms: (sum / measured.len() as f64).sqrt(),
                    samples: measured.len(),
                }
            })
            .collect();
        Ok(Fit {
            study: self.origin.clone(),
            method: "Levenberg-Marquardt (levenberg-marquardt crate), forward-difference Jacobian",
            stopped,
            runs: problem.runs(),
            residuals: traces.len(),
            ssr: best.ssr,
            residual_variance: stats.variance,
            degrees_of_freedom: stats.degrees_of_freedom,
            unidentifiable: parameters
                .iter()
                .filter(|p| !p.identifiable)
                .map(|p| p.path.clone())
                .collect(),
            parameters,
            correlation: stats.correlation,
            signals,
            time: traces.time.clone(),
            simulated: best.simulated,
        })
    }
}
