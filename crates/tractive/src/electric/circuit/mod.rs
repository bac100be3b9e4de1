//! Four DC series motors on one line: paper eq. (2.1)–(2.6), generalised.
//!
//! Motors 1–2 form pair 0 and motors 3–4 pair 1; each pair's two series fields can be shunted by
//! one resistor (R_b12, R_b34 of eq. 2.1–2.2). In [`Grouping::Series`] all four armatures carry
//! the one loop current I_t; in [`Grouping::SeriesParallel`] each pair is a branch with its own
//! starting resistor, the two branches meeting at the bus, U_bus = U − R_s·(I₁ + I₂).
//!
//! State: [`Currents`] (armature and field current of each pair). Invariants kept by every
//! function here: in Series both armature entries are equal (the loop current; functions read
//! their mean); with [`Field::Full`] the field current *is* the armature current (exact case,
//! field inductance in the loop), so `field[p] == armature[p]`.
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
mod test_support;
