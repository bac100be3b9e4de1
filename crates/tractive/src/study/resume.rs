//! Resuming a sweep: each finished case is recorded in a journal under a stable hash of its
//! resolved scenario, so that a sweep started again with the same cases (after an interruption)
//! takes their results from it instead of running them again.
//!
//! The hash is FNV-1a, 64 bits (G. Fowler, L. C. Noll, K.-P. Vo), of the resolved scenario's
//! TOML text: the same on every machine and every run, unlike the standard library's randomly
//! seeded hasher. Summaries are kept as JSON, whose numbers read back to the same doubles.

use super::case::Case;
use super::run::{CaseResult, CaseStatus};
use crate::sim::summary::Summary;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::io;
use std::path::{Path, PathBuf};

/// FNV-1a offset basis, 64 bits.
const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

/// FNV-1a prime, 64 bits.
const FNV_PRIME: u64 = 0x0000_0100_0000_01b3;

/// The FNV-1a hash of `bytes`: h ← (h ⊕ b)·p for each byte from the offset basis.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(FNV_OFFSET, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(FNV_PRIME)
    })
}

/// A case's key: the hash of its resolved scenario as hex; `None` for a case whose scenario
/// could not be built (it fails at once, nothing to save).
pub fn case_key(case: &Case) -> Option<String> {
    let scenario = case.scenario.as_ref().ok()?;
    Some(format!("{:016x}", fnv1a64(scenario.to_toml().as_bytes())))
}

/// What the journal keeps of a finished case.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Entry {
    ok: bool,
    error: Option<String>,
    summary: Option<Summary>,
}

/// The journal of a sweep: one JSON file per finished case, named by its key.
#[derive(Debug, Clone)]
pub struct Journal {
    dir: PathBuf,
}

impl Journal {
    /// The journal in `dir` (created when the first case is recorded).
    pub fn new(dir: &Path) -> Journal {
        Journal {
            dir: dir.to_path_buf(),
        }
    }

    /// Forget every recorded case.
    pub fn clear(&self) -> io::Result<()> {
        match std::fs::remove_dir_all(&self.dir) {
            Err(e) if e.kind() != io::ErrorKind::NotFound => Err(e),
            _ => Ok(()),
        }
    }

    /// Record a finished case under `key`, written to a temporary file and renamed, so that an
    /// entry is whole or absent.
    pub fn record(&self, key: &str, result: &CaseResult) -> io::Result<()> {
        std::fs::create_dir_all(&self.dir)?;
        let entry = Entry {
            ok: result.status == CaseStatus::Ok,
            error: result.error.clone(),
            summary: result.summary.clone(),
        };
        let json = serde_json::to_string(&entry).map_err(io::Error::other)?;
        let part = self.dir.join(format!("{key}.json.part"));
        std::fs::write(&part, json)?;
        std::fs::rename(&part, self.dir.join(format!("{key}.json")))
    }

    /// The recorded result of `case`, numbered as the case; `None` when it is not recorded
    /// (or its entry cannot be read: the case runs again).
    pub fn recorded(&self, case: &Case) -> Option<CaseResult> {
        let key = case_key(case)?;
        let text = std::fs::read_to_string(self.dir.join(format!("{key}.json"))).ok()?;
        let entry: Entry = serde_json::from_str(&text).ok()?;
        Some(CaseResult {
            number: case.number,
            status: if entry.ok {
                CaseStatus::Ok
            } else {
                CaseStatus::Failed
            },
            error: entry.error,
            summary: entry.summary,
        })
    }

    /// The recorded results of `cases`, by case number.
    pub fn recorded_cases(&self, cases: &[Case]) -> HashMap<usize, CaseResult> {
        cases
            .iter()
            .filter_map(|c| Some((c.number, self.recorded(c)?)))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a64_gives_the_published_test_vectors() {
        // From the FNV reference test suite (Noll's fnv test vectors).
        assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a64(b"foobar"), 0x8594_4171_f739_67e8);
    }
}
