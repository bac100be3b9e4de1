//! `tractive signals`: the recorded signals of a scenario with units and meanings.

use std::path::Path;

use crate::error::CliError;
use crate::stdout::outln;
use tractive::scenario::Scenario;
use tractive::sim::{recorded_signals, SignalSet, System};

/// Print the signal list of the scenario (the default one without a path) as an aligned table.
pub fn print(scenario_path: Option<&Path>, overrides: &[String]) -> Result<(), CliError> {
    let scenario =
        Scenario::load(scenario_path, overrides).map_err(|e| CliError::Input(e.to_string()))?;
    let mut system =
        System::from_scenario(&scenario).map_err(|e| CliError::Failure(e.to_string()))?;
    let signals = recorded_signals(&mut system, SignalSet::All);
    let width = signals.iter().map(|s| s.name.len()).max().unwrap_or(0);
    let unit_width = signals
        .iter()
        .map(|s| s.unit.chars().count() + 2)
        .max()
        .unwrap_or(0);
    outln!(
        "Columns of timeseries.csv for {} (header: name [unit]):",
        scenario.name
    )?;
    for s in &signals {
        let unit = format!("[{}]", s.unit);
        let pad = unit_width.saturating_sub(unit.chars().count());
        outln!(
            "  {:width$}  {unit}{}  {}",
            s.name,
            " ".repeat(pad),
            s.meaning
        )?;
    }
    Ok(())
}
