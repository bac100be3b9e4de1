//! What the controller switches: grouping, starting resistance, field shunt.

use super::params::{non_negative, positive, CircuitError, MotorWindings};

/// How the four motors are connected.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Grouping {
    /// All four motors in one loop (paper Fig. 2).
    Series,
    /// Two branches in parallel, motors 1–2 and 3–4.
    SeriesParallel,
}

/// Series-field connection, the same on both pairs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Field {
    /// Field carries the armature current.
    Full,
    /// A resistor across each pair of series fields (R_b12, R_b34 of eq. 2.1–2.2).
    Shunted {
        /// Shunt resistance across one pair of fields, Ω.
        shunt_resistance: f64,
    },
}

/// One closed state of the controller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CircuitSetting {
    /// Motor grouping.
    pub grouping: Grouping,
    /// Starting resistance in each branch, Ω.
    pub starting_resistance: f64,
    /// Field connection.
    pub field: Field,
}

impl CircuitSetting {
    /// Checks the starting resistance (finite, >= 0) and the shunt (finite, > 0).
    pub fn validate(&self) -> Result<(), CircuitError> {
        non_negative("starting_resistance", self.starting_resistance)?;
        match self.field {
            Field::Full => Ok(()),
            Field::Shunted { shunt_resistance } => {
                positive("field.shunt_resistance", shunt_resistance)
            }
        }
    }

    /// Steady-state field current over armature current, β = R_b/(R_b + 2R_sz) (1 at full field).
    pub(super) fn field_fraction(&self, windings: &MotorWindings) -> f64 {
        match self.field {
            Field::Full => 1.0,
            Field::Shunted { shunt_resistance } => {
                shunt_resistance / (shunt_resistance + 2.0 * windings.field_resistance)
            }
        }
    }

    /// DC resistance of one pair (two armatures + two fields, the fields with their shunt), Ω.
    pub(super) fn pair_resistance(&self, windings: &MotorWindings) -> f64 {
        let fields = 2.0 * windings.field_resistance;
        let field_part = match self.field {
            Field::Full => fields,
            Field::Shunted { shunt_resistance } => {
                shunt_resistance * fields / (shunt_resistance + fields)
            }
        };
        2.0 * windings.armature_resistance + field_part
    }
}

impl Grouping {
    /// The motor pairs in each loop (branch): Series one loop of both pairs, SeriesParallel two.
    pub(super) fn loops(self) -> &'static [&'static [usize]] {
        match self {
            Grouping::Series => &[&[0, 1]],
            Grouping::SeriesParallel => &[&[0], &[1]],
        }
    }
}
