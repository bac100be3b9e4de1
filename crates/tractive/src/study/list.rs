//! A study of given scenarios, one case each, for programs that build their cases themselves
//! (the Python package's `tractive.sweep([...])`): nothing varies, so the results table has no
//! input columns, and the cases run as a study file's would, without a time series.

use super::case::Case;
use super::Study;
use crate::scenario::{Scenario, SignalSet};

impl Study {
    /// A study whose cases are `scenarios`, numbered from 1 in their order, each recording no
    /// time series (`simulation.signals = "summary_only"`).
    pub fn of_scenarios(origin: &str, scenarios: Vec<Scenario>) -> Study {
        let cases = scenarios
            .into_iter()
            .enumerate()
            .map(|(i, mut scenario)| {
                scenario.simulation.signals = SignalSet::SummaryOnly;
                Case {
                    number: i + 1,
                    inputs: Vec::new(),
                    scenario: Ok(scenario),
                }
            })
            .collect();
        Study {
            origin: origin.to_string(),
            base: None,
            set: Vec::new(),
            dimensions: Vec::new(),
            fail_on_overload_trip: false,
            metrics: super::DEFAULT_METRICS.map(String::from).to_vec(),
            cases,
        }
    }
}
