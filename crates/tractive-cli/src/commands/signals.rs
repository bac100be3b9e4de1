//! `tractive signals`: the recorded signals with units and meanings.

use crate::error::CliError;
use crate::stdout::outln;
use tractive::sim::SIGNALS;

/// Print the signal list as an aligned table.
pub fn print() -> Result<(), CliError> {
    let width = SIGNALS.iter().map(|s| s.name.len()).max().unwrap_or(0);
    let unit_width = SIGNALS
        .iter()
        .map(|s| s.unit.chars().count() + 2)
        .max()
        .unwrap_or(0);
    outln!("Columns of timeseries.csv (header: name [unit]):")?;
    for s in SIGNALS {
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
