//! Two equal groups of DC series motors on one line: paper eq. (2.1)–(2.6), generalised.
//!
//! With m = [`CircuitParams::motors_per_group`], motors `0..m` form group 0 and motors `m..2m`
//! group 1 (the paper's EU07: m = 2, motors 1–2 and 3–4; a Co'Co': m = 3); each group's m series
//! fields can be shunted by one resistor (R_b12, R_b34 of eq. 2.1–2.2). In [`Grouping::Series`]
//! all 2m armatures carry the one loop current I_t; in [`Grouping::SeriesParallel`] each group is
//! a branch with its own starting resistor, the two branches meeting at the bus,
//! U_bus = U − R_s·(I₁ + I₂). Motor speeds and torques are slices of 2m values in motor order.
//!
//! State: [`Currents`] (armature and field current of each group). Invariants kept by every
//! function here: in Series both armature entries are equal (the loop current; functions read
//! their mean); with [`Field::Full`] the field current *is* the armature current (exact case,
//! field inductance in the loop), so `field[g] == armature[g]`.
//!
//! The controller's open state is `Option<CircuitSetting>::None`: an open circuit carries no
//! current and all derivatives are 0. Functions that make sense in the open state
//! ([`line_current`], [`magnetic_energy`], [`map_currents`]) take `Option<&CircuitSetting>`; the
//! dynamics of a closed circuit take `&CircuitSetting`.

mod currents;
mod dynamics;
mod params;
mod power;
mod roots;
mod setting;
mod steady;
mod switching;

pub use currents::Currents;
pub use dynamics::{
    derivatives, derivatives_with_field_k, emfs, field_k, line_current, torques,
    torques_with_field_k, total_resistance,
};
pub use params::{CircuitError, CircuitParams, MotorWindings};
pub use power::{dissipation, power, Dissipation, PowerFlows};
pub use setting::{CircuitSetting, Field, Grouping};
pub use steady::steady_state;
pub use switching::{magnetic_energy, map_currents};

#[cfg(test)]
pub(crate) mod test_support;
