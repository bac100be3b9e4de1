//! The automatic current-limited start: notch up whenever the main current has fallen below the
//! notching current and the minimum dwell has passed; stop notching at the target speed.

use super::controller::{ControlEvent, Controller, Decision, Measured};
use super::relay::OverloadRelay;
use super::{ControllerState, PositionTable};

/// What the automatic start watches.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Watch {
    Overload,
    NotchCurrent,
    TargetSpeed,
}

/// Settings and state of the automatic start.
#[derive(Debug, Clone)]
pub struct AutomaticStart {
    table: PositionTable,
    relay: OverloadRelay,
    /// Notch up below this main current, A.
    notching_current: f64,
    /// Shortest time on a position, s.
    min_dwell: f64,
    /// Stop notching at this speed, m/s.
    target_speed: f64,
    field_weakening: bool,
    state: ControllerState,
    notching: bool,
    last_change: f64,
    watched: Vec<Watch>,
}

impl AutomaticStart {
    /// A start from off over `table`.
    pub fn new(
        table: PositionTable,
        relay: OverloadRelay,
        notching_current: f64,
        min_dwell: f64,
        target_speed: f64,
        field_weakening: bool,
    ) -> AutomaticStart {
        AutomaticStart {
            table,
            relay,
            notching_current,
            min_dwell,
            target_speed,
            field_weakening,
            state: ControllerState::default(),
            notching: true,
            last_change: 0.0,
            watched: Vec::new(),
        }
    }

    fn notch_up(&mut self, t: f64) -> Option<Decision> {
        match self.table.next_notch(self.state, self.field_weakening) {
            Some(next) => {
                self.state = next;
                self.last_change = t;
                Some(Decision {
                    event: ControlEvent::Notch,
                    switched: true,
                })
            }
            None => {
                self.notching = false;
                None
            }
        }
    }
}

impl Controller for AutomaticStart {
    fn state(&self) -> ControllerState {
        self.state
    }

    fn table(&self) -> &PositionTable {
        &self.table
    }

    fn start(&mut self) -> Option<Decision> {
        self.notch_up(0.0)
    }

    fn next_time(&self, _t: f64) -> Option<f64> {
        None
    }

    fn at_time(&mut self, _t: f64) -> Option<Decision> {
        None
    }

    fn watch(&mut self, _t: f64) {
        self.watched.clear();
        if self.setting().is_some() {
            self.watched.push(Watch::Overload);
        }
        if self.notching {
            self.watched
                .extend([Watch::NotchCurrent, Watch::TargetSpeed]);
        }
    }

    fn event_count(&self) -> usize {
        self.watched.len()
    }

    /// Overload: |I| − I_relay; notch: min(I_n − |I|, t − t_dwell_end); target: v − v_target.
    fn event_functions(&self, t: f64, m: &Measured, out: &mut [f64]) {
        for (g, watch) in out.iter_mut().zip(&self.watched) {
            *g = match watch {
                Watch::Overload => self.relay.event_function(m.main_current),
                Watch::NotchCurrent => (self.notching_current - m.main_current)
                    .min(t - (self.last_change + self.min_dwell)),
                Watch::TargetSpeed => m.speed - self.target_speed,
            };
        }
    }

    fn on_event(&mut self, k: usize, t: f64) -> Option<Decision> {
        match self.watched[k] {
            Watch::Overload => {
                self.notching = false;
                self.state = ControllerState::default();
                self.last_change = t;
                Some(Decision {
                    event: ControlEvent::OverloadTrip,
                    switched: true,
                })
            }
            Watch::NotchCurrent => self.notch_up(t),
            Watch::TargetSpeed => {
                self.notching = false;
                Some(Decision {
                    event: ControlEvent::TargetSpeed,
                    switched: false,
                })
            }
        }
    }
}
