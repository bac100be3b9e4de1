//! The calibration study file as written: TOML read into plain structs, unknown keys refused.
//! What each entry means is checked in [`super`], so that all problems are reported with their
//! paths.

use serde::Deserialize;

/// A calibration study file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct CalibrateFile {
    /// Base scenario file, relative to the study file; absent for the embedded default.
    pub base: Option<String>,
    /// `path=value` overrides applied to every run.
    #[serde(default)]
    pub set: Vec<String>,
    /// The scenario values fitted.
    #[serde(default)]
    pub parameter: Vec<ParameterEntry>,
    /// `SIM=MEASURED` pairs of a simulated signal and a measured column.
    #[serde(default)]
    pub map: Vec<String>,
    /// The measured file's time column, s.
    pub time_column: Option<String>,
    /// Settings of the fit.
    #[serde(default)]
    pub fit: FitEntry,
}

/// One `[[parameter]]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ParameterEntry {
    /// The scenario path, e.g. `motor.armature_inductance_h`.
    pub path: String,
    /// `[lo, hi]`.
    pub bounds: Vec<f64>,
    /// Where the fit starts; the base scenario's value when left out.
    pub start: Option<f64>,
}

/// `[fit]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct FitEntry {
    /// Most runs of the search.
    pub max_runs: Option<i64>,
    /// Relative step of the forward differences.
    pub relative_step: Option<f64>,
    /// Levenberg–Marquardt's relative tolerance on the cost and on the parameters.
    pub tolerance: Option<f64>,
}
