//! Errors of profile construction and import.

use std::path::PathBuf;

/// What is wrong with a profile's data.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Problem {
    /// A field is not a number.
    #[error("cannot parse {text:?} as a number")]
    Unparsable {
        /// The offending text.
        text: String,
    },
    /// A line holds the wrong number of columns.
    #[error("expected {expected} numeric columns, found {found}")]
    Columns {
        /// Columns required.
        expected: usize,
        /// Columns present.
        found: usize,
    },
    /// A coordinate is NaN or infinite.
    #[error("coordinate is not finite")]
    NotFinite,
    /// The lateral coordinate does not keep its direction (profiles must be graphs z(y)).
    #[error("y is not strictly monotone: {value} follows {previous}")]
    NonMonotone {
        /// Previous y in file units.
        previous: f64,
        /// This y in file units.
        value: f64,
    },
    /// Not enough points to define a curve.
    #[error("too few points: {count}, at least {min} needed")]
    TooFewPoints {
        /// Points found.
        count: usize,
        /// Points required.
        min: usize,
    },
    /// The lateral span does not fit the declared length unit.
    #[error("lateral span {span_m} m after unit conversion is implausible for a wheel or rail profile (expected {min_m}–{max_m} m): wrong length unit (e.g. metres where mm are expected)?")]
    Units {
        /// Span in metres after conversion.
        span_m: f64,
        /// Smallest plausible span (m).
        min_m: f64,
        /// Largest plausible span (m).
        max_m: f64,
    },
    /// A point far off the chord of its neighbours: a misread point, not a profile.
    #[error("point {distance_mm:.3} mm off the chord of its neighbours: {rule}")]
    Spike {
        /// Distance from the chord (mm).
        distance_mm: f64,
        /// The plausibility rule broken.
        rule: String,
    },
    /// A SIMPACK entry or value this importer does not implement.
    #[error("unsupported SIMPACK entry `{key} = {value}`: {reason}")]
    UnsupportedSimpack {
        /// Entry name.
        key: String,
        /// Entry value as written.
        value: String,
        /// Why it is rejected.
        reason: String,
    },
    /// The SIMPACK file structure is broken (missing or unbalanced blocks).
    #[error("malformed SIMPACK file: {0}")]
    MalformedSimpack(String),
    /// The profile kind in the file differs from the one asked for.
    #[error("file holds a {found} profile, a {expected} profile was requested")]
    WrongKind {
        /// Kind requested.
        expected: String,
        /// Kind found.
        found: String,
    },
    /// A processing parameter is out of its range.
    #[error("invalid parameter: {0}")]
    Parameter(String),
}

/// Error of profile construction, naming where the bad data is.
#[derive(Debug, thiserror::Error)]
pub enum ProfileError {
    /// The file cannot be read.
    #[error("{path}: cannot read: {source}")]
    Io {
        /// File path.
        path: PathBuf,
        /// Underlying error.
        source: std::io::Error,
    },
    /// Bad data in a file, at a line (1-based).
    #[error("{path}:{line}: {problem}")]
    File {
        /// File path.
        path: PathBuf,
        /// Line number, 1-based.
        line: usize,
        /// What is wrong.
        problem: Problem,
    },
    /// Bad data in an in-memory point list, at a point index (0-based).
    #[error("point {index}: {problem}")]
    Points {
        /// Point index, 0-based.
        index: usize,
        /// What is wrong.
        problem: Problem,
    },
}
