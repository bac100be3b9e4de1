//! Scenario errors: each names the scenario path, the rule broken and the value.

use std::fmt;

/// One broken rule at one place of the scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioIssue {
    /// Dotted scenario path, e.g. `train.mass_t` or `control.schedule[2].t_s`.
    pub path: String,
    /// The rule, e.g. `must be > 0`.
    pub rule: String,
    /// The offending value as written (empty when the rule message already contains it).
    pub value: String,
}

impl ScenarioIssue {
    /// Whether the issue is a key the scenario does not have (a misspelt path), rather than a
    /// value that breaks a rule.
    pub fn is_unknown_key(&self) -> bool {
        self.rule.starts_with("unknown field")
    }
}

impl fmt::Display for ScenarioIssue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let path = if self.path.is_empty() || self.path == "." {
            "(top level)"
        } else {
            &self.path
        };
        if self.value.is_empty() {
            write!(f, "{path}: {}", self.rule)
        } else {
            write!(f, "{path}: {}, got {}", self.rule, self.value)
        }
    }
}

/// Why a scenario could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The scenario file could not be read.
    #[error("cannot read scenario file {path}: {reason}")]
    Read { path: String, reason: String },
    /// The file is not valid TOML.
    #[error("{origin}: not valid TOML: {reason}")]
    Syntax { origin: String, reason: String },
    /// A `--set path=value` argument is malformed.
    #[error("--set {assignment}: {reason}")]
    Override { assignment: String, reason: String },
    /// Values that break a rule (all of them, not only the first).
    #[error("{}", join_issues(.0))]
    Invalid(Vec<ScenarioIssue>),
}

fn join_issues(issues: &[ScenarioIssue]) -> String {
    issues
        .iter()
        .map(|i| i.to_string())
        .collect::<Vec<_>>()
        .join("\n")
}
