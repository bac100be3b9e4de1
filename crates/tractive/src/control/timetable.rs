//! A driver's timetable: the controller holds each scheduled state from its time on, until the
//! overload relay trips it to off for the rest of the run.

use super::controller::{ControlEvent, Controller, Decision, Measured};
use super::relay::OverloadRelay;
use super::{ControllerState, PositionTable, Schedule};

/// The timetable and where it stands.
#[derive(Debug, Clone)]
pub struct Timetable {
    table: PositionTable,
    schedule: Schedule,
    relay: OverloadRelay,
    state: ControllerState,
    tripped: bool,
    watching_relay: bool,
}

impl Timetable {
    /// A timetable over `table`.
    pub fn new(table: PositionTable, schedule: Schedule, relay: OverloadRelay) -> Timetable {
        Timetable {
            table,
            schedule,
            relay,
            state: ControllerState::default(),
            tripped: false,
            watching_relay: false,
        }
    }

    fn move_to(&mut self, state: ControllerState) -> Option<Decision> {
        (state != self.state && !self.tripped).then(|| {
            self.state = state;
            Decision {
                event: ControlEvent::Notch,
                switched: true,
            }
        })
    }
}

impl Controller for Timetable {
    fn state(&self) -> ControllerState {
        self.state
    }

    fn table(&self) -> &PositionTable {
        &self.table
    }

    fn start(&mut self) -> Option<Decision> {
        self.move_to(self.schedule.state_at(0.0))
    }

    fn next_time(&self, t: f64) -> Option<f64> {
        (!self.tripped)
            .then(|| self.schedule.next_change_after(t))
            .flatten()
    }

    fn at_time(&mut self, t: f64) -> Option<Decision> {
        self.move_to(self.schedule.state_at(t))
    }

    fn watch(&mut self, _t: f64) {
        self.watching_relay = self.setting().is_some();
    }

    fn event_count(&self) -> usize {
        usize::from(self.watching_relay)
    }

    /// The overload relay only: |I| − I_relay.
    fn event_functions(&self, _t: f64, m: &Measured, out: &mut [f64]) {
        if let Some(g) = out.first_mut() {
            *g = self.relay.event_function(m.main_current);
        }
    }

    fn on_event(&mut self, _k: usize, _t: f64) -> Option<Decision> {
        self.tripped = true;
        self.state = ControllerState::default();
        Some(Decision {
            event: ControlEvent::OverloadTrip,
            switched: true,
        })
    }
}
