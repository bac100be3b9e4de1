//! The driver's controller: positions, field-weakening steps, schedules and automatic notching,
//! and the [`Controller`] trait the run drives them through.
//!
//! Positions 1..=S are the series grouping with the series starting resistances, S+1..=S+P the
//! series-parallel grouping with its own; position 0 is off (the line contactor open). A
//! field-weakening step f ≥ 1 closes shunt f across each pair of fields.

mod automatic;
mod controller;
mod relay;
mod timetable;

pub use automatic::AutomaticStart;
pub use controller::{ControlEvent, Controller, Decision, Measured};
pub use relay::OverloadRelay;
pub use timetable::Timetable;

use crate::electric::circuit::{CircuitSetting, Field, Grouping};
use crate::scenario;

/// Where the controller stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ControllerState {
    /// 0 = off, then 1-based positions.
    pub position: u32,
    /// 0 = full field, then 1-based shunt steps.
    pub field_step: u32,
}

/// Resistances of every position and shunt.
#[derive(Debug, Clone, PartialEq)]
pub struct PositionTable {
    series: Vec<f64>,
    series_parallel: Vec<f64>,
    shunts: Vec<f64>,
}

impl PositionTable {
    /// From the scenario's circuit section.
    pub fn from_scenario(c: &scenario::Circuit) -> Self {
        PositionTable {
            series: c.series_resistance_ohm.clone(),
            series_parallel: c.series_parallel_resistance_ohm.clone(),
            shunts: c.field_shunt_ohm.clone(),
        }
    }

    /// Highest position.
    pub fn last_position(&self) -> u32 {
        (self.series.len() + self.series_parallel.len()) as u32
    }

    /// Number of field-weakening steps.
    pub fn field_steps(&self) -> u32 {
        self.shunts.len() as u32
    }

    /// The circuit for a controller state; `None` when off.
    pub fn setting(&self, state: ControllerState) -> Option<CircuitSetting> {
        let p = state.position as usize;
        let (grouping, starting_resistance) = if p == 0 {
            return None;
        } else if p <= self.series.len() {
            (Grouping::Series, self.series[p - 1])
        } else {
            (
                Grouping::SeriesParallel,
                *self.series_parallel.get(p - 1 - self.series.len())?,
            )
        };
        let field = match state.field_step {
            0 => Field::Full,
            f => Field::Shunted {
                shunt_resistance: *self.shunts.get(f as usize - 1)?,
            },
        };
        Some(CircuitSetting {
            grouping,
            starting_resistance,
            field,
        })
    }

    /// Grouping code for recording: 0 off, 1 series, 2 series-parallel.
    pub fn grouping_code(&self, state: ControllerState) -> f64 {
        match self.setting(state).map(|s| s.grouping) {
            None => 0.0,
            Some(Grouping::Series) => 1.0,
            Some(Grouping::SeriesParallel) => 2.0,
        }
    }

    /// The next state of an automatic start: up the positions, then the field steps.
    pub fn next_notch(
        &self,
        state: ControllerState,
        field_weakening: bool,
    ) -> Option<ControllerState> {
        if state.position < self.last_position() {
            Some(ControllerState {
                position: state.position + 1,
                field_step: 0,
            })
        } else if field_weakening && state.field_step < self.field_steps() {
            Some(ControllerState {
                position: state.position,
                field_step: state.field_step + 1,
            })
        } else {
            None
        }
    }
}

/// A driver's timetable: from each time on, the controller holds the given state.
#[derive(Debug, Clone, PartialEq)]
pub struct Schedule {
    entries: Vec<(f64, ControllerState)>,
}

impl Schedule {
    /// From the scenario's (validated, time-ordered) entries.
    pub fn from_scenario(entries: &[scenario::ScheduleEntry]) -> Self {
        Schedule {
            entries: entries
                .iter()
                .map(|e| {
                    (
                        e.t_s,
                        ControllerState {
                            position: e.position,
                            field_step: e.field_step,
                        },
                    )
                })
                .collect(),
        }
    }

    /// The state held at time t (off before the first entry).
    pub fn state_at(&self, t: f64) -> ControllerState {
        self.entries
            .iter()
            .take_while(|(ts, _)| *ts <= t)
            .last()
            .map(|(_, s)| *s)
            .unwrap_or_default()
    }

    /// The first entry time strictly after t.
    pub fn next_change_after(&self, t: f64) -> Option<f64> {
        self.entries.iter().map(|(ts, _)| *ts).find(|&ts| ts > t)
    }
}

/// The controller a scenario asks for; for a vehicle held at speed (no motors), one that
/// stays off.
pub fn from_scenario(s: &scenario::Scenario) -> Box<dyn Controller> {
    let table = PositionTable::from_scenario(&s.circuit);
    let relay = OverloadRelay {
        setting_a: s.control.overload_current_a,
    };
    if s.vehicle.held_speed_kmh.is_some() {
        return Box::new(Timetable::new(table, Schedule::from_scenario(&[]), relay));
    }
    match s.control.mode {
        scenario::ControlMode::Automatic => {
            let a = &s.control.automatic;
            Box::new(AutomaticStart::new(
                table,
                relay,
                a.notching_current_a,
                a.min_dwell_s,
                a.target_speed_kmh / 3.6,
                a.field_weakening,
            ))
        }
        scenario::ControlMode::Schedule => Box::new(Timetable::new(
            table,
            Schedule::from_scenario(&s.control.schedule),
            relay,
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table() -> PositionTable {
        PositionTable::from_scenario(&crate::scenario::Scenario::eu07_default().unwrap().circuit)
    }

    #[test]
    fn positions_map_to_the_eu07_groupings() {
        let t = table();
        assert_eq!(t.last_position(), 43);
        let p1 = t
            .setting(ControllerState {
                position: 1,
                field_step: 0,
            })
            .unwrap();
        assert_eq!(p1.grouping, Grouping::Series);
        assert_eq!(p1.starting_resistance, 24.891);
        let p28 = t
            .setting(ControllerState {
                position: 28,
                field_step: 0,
            })
            .unwrap();
        assert_eq!(
            (p28.grouping, p28.starting_resistance),
            (Grouping::Series, 0.0)
        );
        let p29 = t
            .setting(ControllerState {
                position: 29,
                field_step: 0,
            })
            .unwrap();
        assert_eq!(
            (p29.grouping, p29.starting_resistance),
            (Grouping::SeriesParallel, 5.44)
        );
        assert!(t.setting(ControllerState::default()).is_none());
        let weak = t
            .setting(ControllerState {
                position: 43,
                field_step: 6,
            })
            .unwrap();
        assert_eq!(
            weak.field,
            Field::Shunted {
                shunt_resistance: 0.021
            }
        );
    }

    #[test]
    fn automatic_notching_climbs_positions_then_field_steps_then_stops() {
        let t = table();
        let mut s = ControllerState::default();
        let mut count = 0;
        while let Some(n) = t.next_notch(s, true) {
            s = n;
            count += 1;
        }
        assert_eq!(count, 43 + 6);
        assert_eq!(
            s,
            ControllerState {
                position: 43,
                field_step: 6
            }
        );
        assert_eq!(
            t.next_notch(
                ControllerState {
                    position: 43,
                    field_step: 0
                },
                false
            ),
            None
        );
    }

    #[test]
    fn schedule_holds_each_entry_until_the_next() {
        let entries = [
            scenario::ScheduleEntry {
                t_s: 1.0,
                position: 1,
                field_step: 0,
            },
            scenario::ScheduleEntry {
                t_s: 3.0,
                position: 2,
                field_step: 0,
            },
        ];
        let s = Schedule::from_scenario(&entries);
        assert_eq!(s.state_at(0.5).position, 0);
        assert_eq!(s.state_at(1.0).position, 1);
        assert_eq!(s.state_at(2.9).position, 1);
        assert_eq!(s.state_at(3.0).position, 2);
        assert_eq!(s.next_change_after(1.0), Some(3.0));
        assert_eq!(s.next_change_after(3.0), None);
    }
}
