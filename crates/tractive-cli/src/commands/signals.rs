//! `tractive signals`: the recorded signals of the default scenario with units and meanings.

use crate::error::CliError;
use crate::stdout::outln;
use tractive::scenario::Scenario;
use tractive::sim::{recorded_signals, SignalSet, System};

/// Print the signal list of the default scenario as an aligned table.
pub fn print() -> Result<(), CliError> {
    let scenario = Scenario::eu07_default().map_err(|e| CliError::Failure(e.to_string()))?;
    let mut system =
        System::from_scenario(&scenario).map_err(|e| CliError::Failure(e.to_string()))?;
    let signals = recorded_signals(&mut system, SignalSet::All);
    let width = signals.iter().map(|s| s.name.len()).max().unwrap_or(0);
    let unit_width = signals
        .iter()
        .map(|s| s.unit.chars().count() + 2)
        .max()
        .unwrap_or(0);
    outln!("Columns of timeseries.csv for the default scenario (header: name [unit]):")?;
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
