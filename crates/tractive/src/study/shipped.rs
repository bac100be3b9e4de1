//! Cases run away from their study, in another process or on another machine: each goes as
//! its resolved scenario text, so the worker needs nothing but the library, and comes back as
//! its row of the results table, which [`StudyTable::merge`] puts in its place. A shipped case
//! runs as the case itself would in [`Study::run`].

use super::case::Case;
use super::merge::TablePart;
use super::table::StudyTable;
use super::Study;
use crate::scenario::Scenario;

/// A case ready to be sent away.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ShippedCase {
    /// The case's number in its study, from 1.
    pub number: usize,
    /// The case's resolved scenario as TOML text, or why the study could not build it.
    pub scenario: Result<String, String>,
    /// Whether an overload trip fails the case (the study's `fail_on_overload_trip`).
    pub fail_on_overload_trip: bool,
}

impl Study {
    /// Every case as it is sent away, in case order.
    pub fn shipped_cases(&self) -> Vec<ShippedCase> {
        self.cases
            .iter()
            .map(|case| ShippedCase {
                number: case.number,
                scenario: case
                    .scenario
                    .as_ref()
                    .map(Scenario::to_toml)
                    .map_err(String::clone),
                fail_on_overload_trip: self.fail_on_overload_trip,
            })
            .collect()
    }
}

impl ShippedCase {
    /// Run the case and give its row of the results table (without the varied inputs, which
    /// the study fills in when it merges the rows).
    pub fn run(&self) -> TablePart {
        let origin = format!("case {}", self.number);
        let scenario = self.scenario.clone().and_then(|text| {
            Scenario::from_sources(Some((origin.clone(), &text)), &[]).map_err(|e| e.to_string())
        });
        let study = Study {
            origin: origin.clone(),
            base: None,
            set: Vec::new(),
            dimensions: Vec::new(),
            fail_on_overload_trip: self.fail_on_overload_trip,
            metrics: super::DEFAULT_METRICS.map(String::from).to_vec(),
            cases: vec![Case {
                number: self.number,
                inputs: Vec::new(),
                scenario,
            }],
        };
        let result = study.run_case(&study.cases[0]);
        TablePart::of(&origin, &StudyTable::of(&study, &[result]))
    }
}
