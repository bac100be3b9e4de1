//! Resistance to motion of one mass on the track, booked into the ledger by kind.

use crate::sim::ledger::{EnergyTerm, PowerLedger};
use crate::track::{Stretch, GRAVITY};
use crate::train::{RunningResistance, RESISTANCE_FADE_SPEED};

/// The accounts a resistance books on.
pub const RESISTANCE_TERMS: [EnergyTerm; 3] = [
    EnergyTerm::RunningWork,
    EnergyTerm::GradientWork,
    EnergyTerm::CurveWork,
];

/// Running + gradient + Röckl curve resistance of mass m (kg) at speed v (m/s) on `stretch`
/// with the locomotive at chainage x (m), F = r(v)·m + m·g·(i + w_c(x)·tanh(v/v_fade)), N;
/// books F_k·v of each kind.
pub fn resist(
    running: &RunningResistance,
    mass: f64,
    v: f64,
    x: f64,
    stretch: &Stretch,
    ledger: &mut PowerLedger,
) -> f64 {
    let (gradient, curve) = (stretch.gradient(), stretch.curve_per_weight(x));
    let rolling = running.force(mass, v);
    let grade = mass * GRAVITY * gradient;
    let curving = mass * GRAVITY * curve * (v / RESISTANCE_FADE_SPEED).tanh();
    ledger.book(EnergyTerm::RunningWork, rolling * v);
    ledger.book(EnergyTerm::GradientWork, grade * v);
    ledger.book(EnergyTerm::CurveWork, curving * v);
    rolling + grade + curving
}

/// dF/dv of [`resist`] at the locomotive's chainage x (m): the running and curve resistance
/// change with the speed, the gradient force does not; N·s/m.
pub fn resist_slope(
    running: &RunningResistance,
    mass: f64,
    v: f64,
    x: f64,
    stretch: &Stretch,
) -> f64 {
    let curve = stretch.curve_per_weight(x);
    let fade = (v / RESISTANCE_FADE_SPEED).tanh();
    running.slope(mass, v) + mass * GRAVITY * curve * (1.0 - fade * fade) / RESISTANCE_FADE_SPEED
}
