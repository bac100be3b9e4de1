//! Study errors: each names the place in the study file, and all of them are reported at once.

use std::fmt;

/// One problem at one place of a study file.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyIssue {
    /// Where in the study file, e.g. `vary[1].steps` or `base`.
    pub path: String,
    /// What is wrong, e.g. `must be at least 2, got 1`.
    pub message: String,
}

impl fmt::Display for StudyIssue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.path.is_empty() {
            write!(f, "{}", self.message)
        } else {
            write!(f, "{}: {}", self.path, self.message)
        }
    }
}

/// Why a study cannot run; nothing has run when this is returned.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}", describe(.origin, .issues))]
pub struct StudyError {
    /// The study file, as named by the caller.
    pub origin: String,
    /// Every problem found.
    pub issues: Vec<StudyIssue>,
}

impl StudyError {
    /// An error with a single issue.
    pub(super) fn single(origin: &str, path: &str, message: impl Into<String>) -> StudyError {
        StudyError {
            origin: origin.to_string(),
            issues: vec![StudyIssue {
                path: path.to_string(),
                message: message.into(),
            }],
        }
    }
}

fn describe(origin: &str, issues: &[StudyIssue]) -> String {
    issues
        .iter()
        .map(|issue| format!("{origin}: {issue}"))
        .collect::<Vec<_>>()
        .join("\n")
}
