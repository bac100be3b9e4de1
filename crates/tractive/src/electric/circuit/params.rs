//! Circuit parameters: motor windings, fixed and supply resistance, line voltage, magnetisation.

use crate::electric::magnetisation::Magnetisation;
use thiserror::Error;

/// Errors of the circuit model.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum CircuitError {
    /// A parameter outside its physical range.
    #[error("{name} must be {rule}, got {value}")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// The rule it breaks.
        rule: &'static str,
        /// The value given.
        value: f64,
    },
    /// The algebraic steady-state equations have no solution the solver could bracket.
    #[error("no steady operating point: {reason}")]
    NoOperatingPoint {
        /// What failed.
        reason: &'static str,
    },
}

/// Windings of one motor (all four motors are alike).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotorWindings {
    /// Armature resistance R_t, Ω.
    pub armature_resistance: f64,
    /// Series-field resistance R_sz, Ω.
    pub field_resistance: f64,
    /// Armature inductance L_t, H.
    pub armature_inductance: f64,
    /// Series-field inductance L_sz, H.
    pub field_inductance: f64,
}

impl MotorWindings {
    /// EE541 windings: R_t = 0.10 Ω, R_sz = 0.04 Ω (0.14 Ω total \[sim\], split \[est\]);
    /// L_t = 4 mH, L_sz = 8 mH \[est\].
    pub fn eu07() -> Self {
        Self {
            armature_resistance: 0.10,
            field_resistance: 0.04,
            armature_inductance: 0.004,
            field_inductance: 0.008,
        }
    }
}

/// Everything about the circuit that the controller does not switch.
#[derive(Debug, Clone, PartialEq)]
pub struct CircuitParams {
    /// Windings of each motor.
    pub windings: MotorWindings,
    /// Wiring and contact resistance per branch, Ω.
    pub fixed_resistance: f64,
    /// Line (catenary) no-load voltage U, V.
    pub line_voltage: f64,
    /// Substation + catenary resistance R_s, Ω.
    pub supply_resistance: f64,
    /// Full-field magnetisation curve of each motor.
    pub magnetisation: Magnetisation,
}

impl CircuitParams {
    /// EU07 on 3000 V DC \[pub\], fixed resistance 0.5 Ω per branch \[sim\], supply resistance 0 \[est\],
    /// windings [`MotorWindings::eu07`], magnetisation [`Magnetisation::eu07`].
    pub fn eu07() -> Self {
        Self {
            windings: MotorWindings::eu07(),
            fixed_resistance: 0.5,
            line_voltage: 3000.0,
            supply_resistance: 0.0,
            magnetisation: Magnetisation::eu07(),
        }
    }

    /// Checks every value: resistances finite and >= 0 (armature > 0), inductances finite and
    /// > 0, line voltage finite and >= 0. The dynamics functions assume valid parameters.
    pub fn validate(&self) -> Result<(), CircuitError> {
        let w = &self.windings;
        positive("windings.armature_resistance", w.armature_resistance)?;
        non_negative("windings.field_resistance", w.field_resistance)?;
        positive("windings.armature_inductance", w.armature_inductance)?;
        positive("windings.field_inductance", w.field_inductance)?;
        non_negative("fixed_resistance", self.fixed_resistance)?;
        non_negative("line_voltage", self.line_voltage)?;
        non_negative("supply_resistance", self.supply_resistance)
    }
}

/// Accepts finite values > 0.
pub(super) fn positive(name: &'static str, value: f64) -> Result<(), CircuitError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(CircuitError::InvalidParameter {
            name,
            rule: "finite and > 0",
            value,
        })
    }
}

/// Accepts finite values >= 0.
pub(super) fn non_negative(name: &'static str, value: f64) -> Result<(), CircuitError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(CircuitError::InvalidParameter {
            name,
            rule: "finite and >= 0",
            value,
        })
    }
}
