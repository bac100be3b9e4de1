//! The scenario: every input of a run, typed and validated, with the EU07 default embedded.
//!
//! A scenario file only needs the keys it changes: it is merged over the embedded default
//! (tables merge key by key, arrays and scalars replace), then `--set path=value` overrides are
//! applied, then the result is deserialised (unknown keys are errors) and checked for physically
//! impossible values. Every error names the scenario path of the offending value. The physics
//! parameters are then built from it ([`Scenario::circuit_params`]).

mod build;
mod error;
mod merge;
mod model;
mod multibody;
mod track_layout;
mod validate;

pub use error::{ScenarioError, ScenarioIssue};
pub use model::*;
pub use multibody::*;
pub use track_layout::*;

use std::path::Path;

/// The embedded default scenario, with comments and source labels: `tractive scenario default`.
pub const DEFAULT_SCENARIO_TOML: &str = include_str!("eu07_default.toml");

impl Scenario {
    /// The embedded EU07 default scenario.
    pub fn eu07_default() -> Result<Scenario, ScenarioError> {
        Scenario::from_sources(None, &[])
    }

    /// Load a scenario file (or the default when `path` is `None`) and apply `path=value` overrides.
    pub fn load(path: Option<&Path>, overrides: &[String]) -> Result<Scenario, ScenarioError> {
        let text = match path {
            Some(p) => Some(std::fs::read_to_string(p).map_err(|e| ScenarioError::Read {
                path: p.display().to_string(),
                reason: e.to_string(),
            })?),
            None => None,
        };
        let origin = path.map(|p| p.display().to_string());
        Scenario::from_sources_in(
            path.and_then(Path::parent),
            text.as_deref().map(|t| (origin.unwrap_or_default(), t)),
            overrides,
        )
    }

    /// Parse scenario text (with a name for messages) merged over the default, then overrides;
    /// relative file paths in it stay relative to the working directory.
    pub fn from_sources(
        user: Option<(String, &str)>,
        overrides: &[String],
    ) -> Result<Scenario, ScenarioError> {
        Scenario::from_sources_in(None, user, overrides)
    }

    /// As [`Scenario::from_sources`], with relative file paths (the irregularity file) taken
    /// relative to `dir`, the directory of the scenario file, and stored joined to it.
    pub fn from_sources_in(
        dir: Option<&Path>,
        user: Option<(String, &str)>,
        overrides: &[String],
    ) -> Result<Scenario, ScenarioError> {
        let mut tree = merge::parse_toml("embedded default scenario", DEFAULT_SCENARIO_TOML)?;
        if let Some((origin, text)) = user {
            let user_tree = merge::parse_toml(&origin, text)?;
            merge::merge_into(&mut tree, user_tree);
        }
        for assignment in overrides {
            merge::apply_override(&mut tree, assignment)?;
        }
        let mut scenario: Scenario = serde_path_to_error::deserialize(tree).map_err(|e| {
            let path = toml_path(e.path());
            ScenarioError::Invalid(vec![ScenarioIssue {
                path,
                rule: first_line(&e.into_inner().to_string()),
                value: String::new(),
            }])
        })?;
        let file = scenario
            .track
            .irregularities
            .as_mut()
            .and_then(|i| i.file.as_mut());
        if let Some((dir, file)) = dir.zip(file) {
            *file = dir.join(&*file).display().to_string();
        }
        scenario.validate()?;
        Ok(scenario)
    }

    /// Check every rule a scenario must satisfy beyond its types, collecting all broken ones.
    /// `simulate` calls it, so a scenario built in code is held to the same rules as a file.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        let issues = validate::check(self);
        if issues.is_empty() {
            Ok(())
        } else {
            Err(ScenarioError::Invalid(issues))
        }
    }

    /// The fully resolved scenario as TOML text (written beside the results of a run).
    pub fn to_toml(&self) -> String {
        toml::to_string_pretty(self).unwrap_or_else(|e| format!("# could not serialise: {e}\n"))
    }
}

/// The scenario's name followed by the overrides that changed what it describes, e.g.
/// `EU07 start-up (--set train.mass_t=400)`; an override of the name itself is the name.
pub fn name_with_overrides(name: &str, overrides: &[String]) -> String {
    let changes: Vec<String> = overrides
        .iter()
        .filter(|o| {
            o.split_once('=')
                .is_none_or(|(path, _)| path.trim() != "name")
        })
        .map(|o| format!("--set {}", o.trim()))
        .collect();
    if changes.is_empty() {
        name.to_string()
    } else {
        format!("{name} ({})", changes.join(" "))
    }
}

/// A deserialiser path as a scenario file spells it: indices in brackets, and quoted the keys
/// that are not bare TOML keys (the empty key, keys with dots, spaces or other characters), so
/// that `'' = 1` is reported at `""`, not at an empty path.
fn toml_path(path: &serde_path_to_error::Path) -> String {
    use serde_path_to_error::Segment;
    let mut text = String::new();
    for segment in path.iter() {
        if !matches!(segment, Segment::Seq { .. }) && !text.is_empty() {
            text.push('.');
        }
        match segment {
            Segment::Seq { index } => text.push_str(&format!("[{index}]")),
            Segment::Map { key } | Segment::Enum { variant: key } => {
                let bare = !key.is_empty()
                    && key
                        .chars()
                        .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
                if bare {
                    text.push_str(key);
                } else {
                    text.push_str(&format!("{key:?}"));
                }
            }
            Segment::Unknown => text.push('?'),
        }
    }
    text
}

/// The first line of a deserialiser message (the rest repeats the location).
fn first_line(message: &str) -> String {
    message
        .lines()
        .next()
        .unwrap_or_default()
        .trim()
        .to_string()
}
