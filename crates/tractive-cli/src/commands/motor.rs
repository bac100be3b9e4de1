//! `tractive motor fit-magnetisation`: k(I) from a mechanical characteristic (paper section 2.1).

use crate::error::CliError;
use crate::stdout::outln;
use std::path::Path;
use tractive::electric::fit::{
    magnetisation_from_characteristic, parse_characteristic_csv, FitError,
};

/// Print a `[motor.magnetisation]` table derived from the characteristic file.
pub fn fit_magnetisation(path: &Path, voltage: f64, resistance: f64) -> Result<(), CliError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::Input(format!("cannot read {}: {e}", path.display())))?;
    let points = parse_characteristic_csv(&text)
        .map_err(|e| CliError::Input(format!("{}: {e}", path.display())))?;
    let table = magnetisation_from_characteristic(&points, voltage, resistance).map_err(|e| {
        let source = match e {
            FitError::InvalidVoltage { .. } => "--voltage".to_string(),
            FitError::InvalidResistance { .. } => "--resistance".to_string(),
            _ => path.display().to_string(),
        };
        CliError::Input(format!("{source}: {e}"))
    })?;
    let list = |f: fn(&(f64, f64)) -> f64| {
        table
            .iter()
            .map(|p| format!("{:.4}", f(p)))
            .collect::<Vec<_>>()
            .join(", ")
    };
    outln!(
        "# k(I) = (U - I R) / omega at full field, from {} ({} points, U = {voltage} V, R = {resistance} ohm)",
        path.display(),
        points.len()
    )?;
    outln!("[motor.magnetisation]")?;
    outln!("current_a    = [{}]", list(|p| p.0))?;
    outln!("k_vs_per_rad = [{}]", list(|p| p.1))?;
    Ok(())
}
