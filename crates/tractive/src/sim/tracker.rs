//! Key figures of a run, tracked on every accepted solver step and at every event, whatever the
//! output interval.

use super::ports::Ports;
use crate::control::Measured;

/// Speeds whose first crossing time the summary reports, km/h.
pub const MILESTONE_SPEEDS_KMH: [f64; 3] = [40.0, 60.0, 80.0];

/// Extremes and milestones seen so far.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Tracked {
    /// Largest armature current magnitude of any branch, A.
    pub peak_main_current_a: f64,
    /// Largest line current magnitude, A.
    pub peak_line_current_a: f64,
    /// Largest tractive effort, N.
    pub peak_tractive_effort_n: f64,
    /// Largest creepage magnitude of any wheel, -.
    pub peak_creepage: f64,
    /// First time the speed reached each of `MILESTONE_SPEEDS_KMH`, interpolated, s.
    pub milestones_s: [Option<f64>; 3],
    /// Last observed time (s), speed (km/h) and chainage (m).
    pub last: Option<(f64, f64, f64)>,
}

impl Tracked {
    /// Take in the state at time t, observed in time order: its watched values and the ports
    /// of an evaluation there.
    pub fn observe(&mut self, t: f64, measured: &Measured, ports: &Ports) {
        self.observe_peaks(ports);
        let speed = measured.speed * 3.6;
        for (milestone, level) in self.milestones_s.iter_mut().zip(MILESTONE_SPEEDS_KMH) {
            if milestone.is_none() && speed >= level {
                *milestone = Some(match self.last {
                    Some((t0, v0, _)) if v0 < level && t > t0 => {
                        t0 + (level - v0) / (speed - v0) * (t - t0)
                    }
                    _ => t,
                });
            }
        }
        self.last = Some((t, speed, measured.position));
    }

    /// These figures with the larger of each peak of `other`.
    pub fn with_peaks_of(&self, other: &Tracked) -> Tracked {
        Tracked {
            peak_main_current_a: self.peak_main_current_a.max(other.peak_main_current_a),
            peak_line_current_a: self.peak_line_current_a.max(other.peak_line_current_a),
            peak_tractive_effort_n: self
                .peak_tractive_effort_n
                .max(other.peak_tractive_effort_n),
            peak_creepage: self.peak_creepage.max(other.peak_creepage),
            ..*self
        }
    }

    /// Take in the peaks of an evaluation at any time (an output sample between steps).
    pub fn observe_peaks(&mut self, ports: &Ports) {
        self.peak_main_current_a = self.peak_main_current_a.max(ports.circuit.main_current);
        self.peak_line_current_a = self
            .peak_line_current_a
            .max(ports.circuit.line_current.abs());
        let effort: f64 = ports.wheelsets.iter().map(|w| w.contact_force).sum();
        self.peak_tractive_effort_n = self.peak_tractive_effort_n.max(effort);
        for w in &ports.wheelsets {
            self.peak_creepage = self.peak_creepage.max(w.creepage.abs());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn milestones_are_interpolated_between_observations_and_peaks_kept() {
        let mut tracked = Tracked::default();
        let mut ports = Ports::new(4, 4);
        let at = |speed_kmh: f64| Measured {
            main_current: 0.0,
            speed: speed_kmh / 3.6,
            position: 0.0,
        };
        ports.circuit.main_current = 300.0;
        tracked.observe(0.0, &at(0.0), &ports);
        ports.circuit.main_current = 100.0;
        tracked.observe(1.0, &at(30.0), &ports);
        tracked.observe(2.0, &at(50.0), &ports);
        let t40 = tracked.milestones_s[0].unwrap();
        assert!((t40 - 1.5).abs() < 1e-12, "{t40}");
        assert_eq!(tracked.milestones_s[1], None);
        assert_eq!(tracked.peak_main_current_a, 300.0);
    }
}
