//! A simulated signal paired with a measured column, as `--map SIM=MEASURED` and a study file
//! write it.

/// A simulated signal paired with a measured column by `--map SIM=MEASURED`.
#[derive(Debug, Clone, PartialEq)]
pub struct Mapping {
    /// Signal name in the run's time series, e.g. `I_t`.
    pub simulated: String,
    /// Column title in the measured file, e.g. `current_A`.
    pub measured: String,
}

/// Reads `SIM=MEASURED` (`--map`, or an entry of a study file's `map`).
pub fn parse_mapping(text: &str) -> Result<Mapping, String> {
    let (simulated, measured) = text
        .split_once('=')
        .ok_or_else(|| format!("`{text}` has no `=`: expected SIM=MEASURED, e.g. I_t=current_A"))?;
    let (simulated, measured) = (simulated.trim(), measured.trim());
    if simulated.is_empty() || measured.is_empty() {
        return Err(format!(
            "`{text}`: both names are needed: SIM=MEASURED, e.g. I_t=current_A"
        ));
    }
    Ok(Mapping {
        simulated: simulated.to_string(),
        measured: measured.to_string(),
    })
}
