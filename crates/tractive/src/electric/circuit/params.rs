//! Circuit parameters: motor count, motor windings, fixed and supply resistance, line voltage,
//! magnetisation.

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

/// Windings of one motor (all motors are alike).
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

/// Everything about the circuit that the controller does not switch.
#[derive(Debug, Clone, PartialEq)]
pub struct CircuitParams {
    /// Motors in each of the two groups, m >= 1: group 0 is motors `0..m`, group 1 motors
    /// `m..2m` (2 on a Bo'Bo', 3 on a Co'Co').
    pub motors_per_group: usize,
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
    /// Checks every value: at least one motor per group, resistances finite and >= 0
    /// (armature > 0), inductances finite and > 0, line voltage finite and >= 0. The dynamics
    /// functions assume valid parameters.
    pub fn validate(&self) -> Result<(), CircuitError> {
        if self.motors_per_group == 0 {
            return Err(CircuitError::InvalidParameter {
                name: "motors_per_group",
                rule: ">= 1",
                value: 0.0,
            });
        }
        let w = &self.windings;
        positive("windings.armature_resistance", w.armature_resistance)?;
        non_negative("windings.field_resistance", w.field_resistance)?;
        positive("windings.armature_inductance", w.armature_inductance)?;
        positive("windings.field_inductance", w.field_inductance)?;
        non_negative("fixed_resistance", self.fixed_resistance)?;
        non_negative("line_voltage", self.line_voltage)?;
        non_negative("supply_resistance", self.supply_resistance)
    }

    /// m, the motors in one group, as the factor of a group's windings in the loop equations.
    pub(super) fn group_size(&self) -> f64 {
        self.motors_per_group as f64
    }

    /// The angular velocities (rad/s) of the motors of `group` (0 or 1) out of all 2m.
    pub(super) fn group_speeds<'a>(&self, motor_speeds: &'a [f64], group: usize) -> &'a [f64] {
        let m = self.motors_per_group;
        &motor_speeds[group * m..(group + 1) * m]
    }

    /// Panics in debug builds unless there is one entry per motor (2m).
    pub(super) fn debug_assert_per_motor(&self, values: &[f64]) {
        debug_assert_eq!(
            values.len(),
            2 * self.motors_per_group,
            "one value per motor expected"
        );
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
