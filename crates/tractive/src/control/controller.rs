//! The discrete side of a run: a controller watches the model through event functions and
//! decides, when one fires or a time it asked for comes, how the circuit is set.

use super::{ControllerState, PositionTable};
use crate::electric::circuit::CircuitSetting;

/// What a controller watches, read straight from the states.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Measured {
    /// Largest armature current magnitude, A.
    pub main_current: f64,
    /// Vehicle speed, m/s.
    pub speed: f64,
    /// Vehicle chainage, m.
    pub position: f64,
}

/// What a controller did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ControlEvent {
    /// It moved to another position or field step.
    Notch,
    /// The overload relay tripped: the controller dropped to off and stays there.
    OverloadTrip,
    /// The automatic start reached its target speed and stopped notching.
    TargetSpeed,
}

/// A decision: what happened, and whether the circuit must be switched.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Decision {
    pub event: ControlEvent,
    /// The controller state changed (the circuit follows `Controller::setting`).
    pub switched: bool,
}

/// A controller of the resistance circuit.
///
/// The run asks it, before each integration, which event functions to watch (`watch`), and
/// calls `on_event` with the index of the one that fired, or `at_time` when a time it asked for
/// (`next_time`) is reached. Event function k fires where it rises through zero.
pub trait Controller {
    /// Where the controller stands.
    fn state(&self) -> ControllerState;

    /// The positions and shunts it switches.
    fn table(&self) -> &PositionTable;

    /// The circuit of the current state; `None` when off.
    fn setting(&self) -> Option<CircuitSetting> {
        self.table().setting(self.state())
    }

    /// The first decision, at t = 0.
    fn start(&mut self) -> Option<Decision>;

    /// The next time after t at which the controller acts on its own, s.
    fn next_time(&self, t: f64) -> Option<f64>;

    /// Act at a time it asked for.
    fn at_time(&mut self, t: f64) -> Option<Decision>;

    /// Choose the event functions of the next integration, from time t on.
    fn watch(&mut self, t: f64);

    /// Number of watched event functions.
    fn event_count(&self) -> usize;

    /// The watched event functions g_k(t, measured).
    fn event_functions(&self, t: f64, measured: &Measured, out: &mut [f64]);

    /// Act on watched event k, fired at time t.
    fn on_event(&mut self, k: usize, t: f64) -> Option<Decision>;
}
