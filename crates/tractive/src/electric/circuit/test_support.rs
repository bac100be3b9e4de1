//! Helpers shared by the electric tests: the EU07 parameters of the default scenario, a
//! fixed-step RK4 integrator and a tiny random source.

use super::{derivatives, CircuitParams, CircuitSetting, Currents, Field, Grouping};
use crate::scenario::Scenario;

/// The EU07 circuit (two groups of two motors) of the embedded default scenario.
pub(crate) fn eu07() -> CircuitParams {
    let scenario = Scenario::eu07_default().expect("default scenario is valid");
    scenario
        .circuit_params()
        .expect("default magnetisation is valid")
}

/// The EU07 circuit with its motors regrouped as two groups of three (a Co'Co').
pub(super) fn co_co() -> CircuitParams {
    CircuitParams {
        motors_per_group: 3,
        ..eu07()
    }
}

/// Integrates `derivatives` at fixed speeds with classical RK4 for `steps` steps of `step` s.
pub(super) fn integrate(
    params: &CircuitParams,
    setting: &CircuitSetting,
    start: Currents,
    speeds: &[f64],
    step: f64,
    steps: usize,
) -> Currents {
    let f = |c: &Currents| derivatives(params, setting, c, speeds);
    let mut c = start;
    for _ in 0..steps {
        let k1 = f(&c);
        let k2 = f(&axpy(&c, 0.5 * step, &k1));
        let k3 = f(&axpy(&c, 0.5 * step, &k2));
        let k4 = f(&axpy(&c, step, &k3));
        let slope = Currents {
            armature: std::array::from_fn(|p| {
                (k1.armature[p] + 2.0 * k2.armature[p] + 2.0 * k3.armature[p] + k4.armature[p])
                    / 6.0
            }),
            field: std::array::from_fn(|p| {
                (k1.field[p] + 2.0 * k2.field[p] + 2.0 * k3.field[p] + k4.field[p]) / 6.0
            }),
        };
        c = axpy(&c, step, &slope);
    }
    c
}

/// c + h·d, component-wise.
pub(super) fn axpy(c: &Currents, h: f64, d: &Currents) -> Currents {
    Currents {
        armature: std::array::from_fn(|p| c.armature[p] + h * d.armature[p]),
        field: std::array::from_fn(|p| c.field[p] + h * d.field[p]),
    }
}

/// A setting from its three parts.
pub(super) fn setting(
    grouping: Grouping,
    starting_resistance: f64,
    field: Field,
) -> CircuitSetting {
    CircuitSetting {
        grouping,
        starting_resistance,
        field,
    }
}

/// A shunt of `r` Ω.
pub(super) fn shunt(r: f64) -> Field {
    Field::Shunted {
        shunt_resistance: r,
    }
}

/// Case k of a sweep over every grouping and field: even k series, odd series-parallel; k mod 4
/// below 2 full field, else a random shunt; a random starting resistance up to `max_starting` Ω.
pub(super) fn setting_of_case(
    random: &mut Random,
    case: usize,
    max_starting: f64,
) -> CircuitSetting {
    let grouping = if case % 2 == 0 {
        Grouping::Series
    } else {
        Grouping::SeriesParallel
    };
    let field = if case % 4 < 2 {
        Field::Full
    } else {
        shunt(random.uniform(0.01, 1.0))
    };
    setting(grouping, random.uniform(0.0, max_starting), field)
}

/// Deterministic xorshift64* generator for reproducible random states.
pub(super) struct Random(u64);

impl Random {
    /// A generator with a fixed non-zero seed.
    pub(super) fn new(seed: u64) -> Self {
        Self(seed | 1)
    }

    /// Uniform sample in [lo, hi).
    pub(super) fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let bits = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11;
        lo + (hi - lo) * (bits as f64 / (1u64 << 53) as f64)
    }
}
