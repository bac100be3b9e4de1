//! The optimisation study file as written: TOML read into plain structs, unknown keys refused.
//! What each entry means is checked in [`super`], so that all problems are reported with their
//! paths.

use serde::Deserialize;
use toml::Value;

/// An optimisation study file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct OptimiseFile {
    /// Base scenario file, relative to the study file; absent for the embedded default.
    pub base: Option<String>,
    /// `path=value` overrides applied to every run.
    #[serde(default)]
    pub set: Vec<String>,
    /// Count a run whose overload relay tripped as failed.
    #[serde(default)]
    pub fail_on_overload_trip: bool,
    /// The metric to minimise or maximise.
    pub objective: ObjectiveEntry,
    /// The scenario values searched over.
    #[serde(default)]
    pub parameter: Vec<ParameterEntry>,
    /// Conditions on other metrics.
    #[serde(default)]
    pub constraint: Vec<ConstraintEntry>,
    /// Settings of the search.
    #[serde(default)]
    pub search: SearchEntry,
}

/// `[objective]`: one of the two keys.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ObjectiveEntry {
    pub minimise: Option<String>,
    pub maximise: Option<String>,
}

/// One `[[parameter]]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ParameterEntry {
    /// The scenario path, e.g. `drive.gear_ratio`.
    pub path: String,
    /// `[lo, hi]`.
    pub bounds: Vec<f64>,
    /// Only whole numbers.
    #[serde(default)]
    pub integer: bool,
    /// Width of the final bracket (one parameter), in the parameter's unit.
    pub tolerance: Option<f64>,
}

/// One `[[constraint]]`: the metric and one bound, a number or a scenario path.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ConstraintEntry {
    pub metric: String,
    pub at_most: Option<Value>,
    pub at_least: Option<Value>,
}

/// `[search]`.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct SearchEntry {
    /// Most runs of the search.
    pub max_runs: Option<i64>,
    /// Penalty weight μ, objective units per unit of relative violation.
    pub penalty: Option<f64>,
    /// Nelder–Mead's stop: the spread of its vertices' costs, objective units.
    pub cost_tolerance: Option<f64>,
}
