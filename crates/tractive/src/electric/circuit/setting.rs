//! What the controller switches: grouping, starting resistance, field shunt.

use super::params::{non_negative, positive, CircuitError, CircuitParams};

/// How the two groups of motors are connected.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Grouping {
    /// All 2m motors in one loop (paper Fig. 2).
    Series,
    /// The two groups as two branches in parallel.
    SeriesParallel,
}

/// Series-field connection, the same on both groups.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Field {
    /// Field carries the armature current.
    Full,
    /// A resistor across each group's m series fields (R_b12, R_b34 of eq. 2.1–2.2).
    Shunted {
        /// Shunt resistance across one group's fields, Ω.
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

    /// Steady-state field current over armature current, β = R_b/(R_b + m·R_sz) (1 at full field).
    pub(super) fn field_fraction(&self, params: &CircuitParams) -> f64 {
        match self.field {
            Field::Full => 1.0,
            Field::Shunted { shunt_resistance } => {
                let fields = params.group_size() * params.windings.field_resistance;
                shunt_resistance / (shunt_resistance + fields)
            }
        }
    }

    /// DC resistance of one group (m armatures + m fields, the fields with their shunt), Ω.
    pub(super) fn group_resistance(&self, params: &CircuitParams) -> f64 {
        let m = params.group_size();
        let fields = m * params.windings.field_resistance;
        let field_part = match self.field {
            Field::Full => fields,
            Field::Shunted { shunt_resistance } => {
                shunt_resistance * fields / (shunt_resistance + fields)
            }
        };
        m * params.windings.armature_resistance + field_part
    }
}

impl Grouping {
    /// The motor groups in each loop (branch): Series one loop of both groups, SeriesParallel two.
    pub(super) fn loops(self) -> &'static [&'static [usize]] {
        match self {
            Grouping::Series => &[&[0, 1]],
            Grouping::SeriesParallel => &[&[0], &[1]],
        }
    }
}
