//! Time the controller spent on each position during a run, from the event log.

use super::run::LoggedEvent;

/// Time at each controller position 0..=`last_position` over [0, `end_time`], s: the run
/// starts at position 0 (off), and each logged event holds the controller's state from its
/// time on, so the times add up to `end_time`.
pub fn time_at_positions(events: &[LoggedEvent], last_position: u32, end_time: f64) -> Vec<f64> {
    let mut times = vec![0.0; last_position as usize + 1];
    let (mut since, mut position) = (0.0, 0);
    for event in events {
        add(&mut times, position, event.t - since);
        (since, position) = (event.t, event.controller.position);
    }
    add(&mut times, position, end_time - since);
    times
}

/// Book `dt` (s) on `position`; a position beyond the table is not booked.
fn add(times: &mut [f64], position: u32, dt: f64) {
    if let Some(time) = times.get_mut(position as usize) {
        *time += dt;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::ControllerState;
    use crate::sim::EventKind;

    fn event(t: f64, position: u32) -> LoggedEvent {
        LoggedEvent {
            t,
            kind: EventKind::Notch,
            controller: ControllerState {
                position,
                field_step: 0,
            },
            current: 0.0,
        }
    }

    #[test]
    fn each_position_gets_the_time_until_the_next_event() {
        let events = [event(1.0, 1), event(4.0, 2), event(4.0, 3), event(9.5, 0)];
        let times = time_at_positions(&events, 4, 12.0);
        assert_eq!(times, [1.0 + 2.5, 3.0, 0.0, 5.5, 0.0]);
        assert_eq!(times.iter().sum::<f64>(), 12.0);
    }
}
