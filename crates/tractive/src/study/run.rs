//! Running the cases of a study in parallel; the results come back in case order whatever the
//! number of worker threads, each case as it would run alone.

use super::case::Case;
use super::Study;
use crate::sim::simulate;
use crate::sim::summary::Summary;
use rayon::prelude::*;

/// Whether a case gave usable numbers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CaseStatus {
    /// The run finished and passed its own checks.
    Ok,
    /// The scenario could not be built, the run failed, or its checks failed.
    Failed,
}

impl CaseStatus {
    /// `ok` or `failed`, as in the results table.
    pub fn as_str(self) -> &'static str {
        match self {
            CaseStatus::Ok => "ok",
            CaseStatus::Failed => "failed",
        }
    }
}

/// The result of one case.
#[derive(Debug, Clone)]
pub struct CaseResult {
    /// The case's number, from 1.
    pub number: usize,
    /// Whether the case gave usable numbers.
    pub status: CaseStatus,
    /// Why the case failed; `None` for a case that did not.
    pub error: Option<String>,
    /// The summary of the run, also for a run that failed its own checks; `None` when the
    /// scenario could not be built or the run stopped.
    pub summary: Option<Summary>,
}

/// The worker threads could not be started.
#[derive(Debug, thiserror::Error)]
#[error("cannot start {jobs} worker threads: {reason}")]
pub struct WorkersError {
    /// Number of threads asked for.
    pub jobs: usize,
    /// The system's reason.
    pub reason: String,
}

impl Study {
    /// Run every case on `jobs` worker threads (0: one per core), calling `case_done` as each
    /// case finishes (from the worker threads); the results are in case order.
    pub fn run(
        &self,
        jobs: usize,
        case_done: &(dyn Fn(&CaseResult) + Sync),
    ) -> Result<Vec<CaseResult>, WorkersError> {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(jobs)
            .build()
            .map_err(|e| WorkersError {
                jobs,
                reason: e.to_string(),
            })?;
        Ok(pool.install(|| {
            self.cases
                .par_iter()
                .map(|case| {
                    let result = self.run_case(case);
                    case_done(&result);
                    result
                })
                .collect()
        }))
    }

    /// Run one case, recording any failure as the case's result.
    pub fn run_case(&self, case: &Case) -> CaseResult {
        let failed = |error: String, summary: Option<Summary>| CaseResult {
            number: case.number,
            status: CaseStatus::Failed,
            error: Some(error),
            summary,
        };
        let scenario = match &case.scenario {
            Ok(scenario) => scenario,
            Err(error) => return failed(error.clone(), None),
        };
        let sim = match simulate(scenario, &mut |_| {}) {
            Ok(sim) => sim,
            Err(error) => return failed(error.to_string(), None),
        };
        let summary = Summary::of(&scenario.name, scenario.simulation.duration_s, &sim);
        let mut reasons = summary.problems.clone();
        if self.fail_on_overload_trip && summary.overload_trips > 0 {
            reasons.push(format!(
                "the overload relay tripped at {} s (fail_on_overload_trip = true)",
                summary.first_overload_trip_s.unwrap_or(f64::NAN)
            ));
        }
        if reasons.is_empty() {
            CaseResult {
                number: case.number,
                status: CaseStatus::Ok,
                error: None,
                summary: Some(summary),
            }
        } else {
            failed(reasons.join("; "), Some(summary))
        }
    }
}
