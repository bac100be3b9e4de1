//! State of the circuit: armature and field current of each motor group.

use super::setting::{CircuitSetting, Field, Grouping};

/// Currents in A; index 0 = group 0 (motors `0..m`), index 1 = group 1 (motors `m..2m`); see the
/// module invariants.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Currents {
    /// Armature current of each group, A (in Series both are the loop current I_t).
    pub armature: [f64; 2],
    /// Series-field current of each group, A (I_sz12, I_sz34; equal to the armature at full field).
    pub field: [f64; 2],
}

impl Currents {
    /// All currents zero (open circuit).
    pub const ZERO: Currents = Currents {
        armature: [0.0; 2],
        field: [0.0; 2],
    };

    /// The currents as the setting defines them: in Series the mean of the two armature entries
    /// is the loop current; at full field the field current is the armature current.
    pub fn effective(&self, setting: &CircuitSetting) -> Currents {
        let mut c = *self;
        if setting.grouping == Grouping::Series {
            let loop_current = 0.5 * (c.armature[0] + c.armature[1]);
            c.armature = [loop_current; 2];
        }
        if matches!(setting.field, Field::Full) {
            c.field = c.armature;
        }
        c
    }
}
