//! Key figures of a run, tracked on every accepted solver step and at every event, whatever the
//! output interval.
//!
//! Peaks are the largest values seen; milestones are interpolated linearly between the two
//! observations around the crossing; integrals over time (the mean square of the main current,
//! the slip time) take the values as varying linearly between consecutive observations.

use super::ports::Ports;
use crate::control::Measured;

/// Speeds whose first crossing time and distance the summary reports, km/h.
pub const MILESTONE_SPEEDS_KMH: [f64; 4] = [40.0, 60.0, 80.0, 100.0];

/// Creepage beyond which a wheel counts as slipping (macro-slip), -. \[est\]: the dry default
/// start-up stays below 0.003 (micro-slip, where Polach's creep force still rises), while a
/// wheel slipping on the wet rail (`scenarios/wet_rail_wheel_slip.toml`) runs far past it.
pub const SLIP_CREEPAGE: f64 = 0.02;

/// What the tracker keeps of its last observation.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Observation {
    /// Time, s.
    pub t: f64,
    /// Speed, km/h.
    pub speed_kmh: f64,
    /// Chainage, m.
    pub chainage_m: f64,
    /// Main current I_t, A.
    pub main_current_a: f64,
    /// Largest creepage magnitude of any wheel, -.
    pub creepage: f64,
}

/// Extremes, milestones and time integrals seen so far.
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
    /// Largest motor speed magnitude of any motor, rad/s.
    pub peak_motor_speed: f64,
    /// Largest Y/Q of any wheel over Nadal's flange-climb limit, -.
    pub peak_flange_climb_ratio: f64,
    /// First time the speed reached each of `MILESTONE_SPEEDS_KMH`, interpolated, s.
    pub milestones_s: [Option<f64>; 4],
    /// Chainage at each of those times, interpolated, m.
    pub milestone_chainages_m: [Option<f64>; 4],
    /// ∫ I_t² dt since the first observation, the square of the linear interpolant, A²·s.
    pub main_current_square_integral: f64,
    /// Time the largest creepage of any wheel spent above [`SLIP_CREEPAGE`], s.
    pub slip_time_s: f64,
    /// The last observation.
    pub last: Option<Observation>,
}

impl Tracked {
    /// Take in the state at time t, observed in time order: its watched values and the ports
    /// of an evaluation there.
    pub fn observe(&mut self, t: f64, measured: &Measured, ports: &Ports) {
        self.observe_peaks(ports);
        let now = Observation {
            t,
            speed_kmh: measured.speed * 3.6,
            chainage_m: measured.position,
            main_current_a: ports.circuit.main_current,
            creepage: largest_creepage(ports),
        };
        let levels = MILESTONE_SPEEDS_KMH.iter();
        let crossings = self
            .milestones_s
            .iter_mut()
            .zip(&mut self.milestone_chainages_m);
        for ((time, chainage), &level) in crossings.zip(levels) {
            if time.is_none() && now.speed_kmh >= level {
                let (at, x) = match self.last {
                    Some(before) if before.speed_kmh < level && t > before.t => {
                        let f = (level - before.speed_kmh) / (now.speed_kmh - before.speed_kmh);
                        (
                            before.t + f * (t - before.t),
                            before.chainage_m + f * (now.chainage_m - before.chainage_m),
                        )
                    }
                    _ => (t, now.chainage_m),
                };
                *time = Some(at);
                *chainage = Some(x);
            }
        }
        if let Some(before) = self.last {
            let dt = t - before.t;
            self.main_current_square_integral +=
                square_integral(before.main_current_a, now.main_current_a, dt);
            self.slip_time_s += time_above(before.creepage, now.creepage, SLIP_CREEPAGE, dt);
        }
        self.last = Some(now);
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
            peak_motor_speed: self.peak_motor_speed.max(other.peak_motor_speed),
            peak_flange_climb_ratio: self
                .peak_flange_climb_ratio
                .max(other.peak_flange_climb_ratio),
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
        self.peak_creepage = self.peak_creepage.max(largest_creepage(ports));
        for m in &ports.motors {
            self.peak_motor_speed = self.peak_motor_speed.max(m.speed.abs());
        }
        for w in &ports.wheelsets {
            self.peak_flange_climb_ratio = self.peak_flange_climb_ratio.max(w.flange_climb_ratio);
        }
    }
}

/// Largest creepage magnitude of any wheel, -.
fn largest_creepage(ports: &Ports) -> f64 {
    ports
        .wheelsets
        .iter()
        .fold(0.0, |c, w| c.max(w.creepage.abs()))
}

/// ∫ x² dt over dt (s) of x running linearly from a to b: dt·(a² + a·b + b²)/3.
fn square_integral(a: f64, b: f64, dt: f64) -> f64 {
    dt * (a * a + a * b + b * b) / 3.0
}

/// Time (s) within dt that x, running linearly from a to b, spends above `level`.
fn time_above(a: f64, b: f64, level: f64, dt: f64) -> f64 {
    match (a > level, b > level) {
        (true, true) => dt,
        (false, false) => 0.0,
        (true, false) => dt * (a - level) / (a - b),
        (false, true) => dt * (b - level) / (b - a),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(speed_kmh: f64, position: f64) -> Measured {
        Measured {
            main_current: 0.0,
            speed: speed_kmh / 3.6,
            position,
        }
    }

    #[test]
    fn milestones_are_interpolated_between_observations_and_peaks_kept() {
        let mut tracked = Tracked::default();
        let mut ports = Ports::new(4, 4);
        ports.circuit.main_current = 300.0;
        tracked.observe(0.0, &at(0.0, 0.0), &ports);
        ports.circuit.main_current = 100.0;
        tracked.observe(1.0, &at(30.0, 10.0), &ports);
        tracked.observe(2.0, &at(50.0, 30.0), &ports);
        let t40 = tracked.milestones_s[0].unwrap();
        assert!((t40 - 1.5).abs() < 1e-12, "{t40}");
        let x40 = tracked.milestone_chainages_m[0].unwrap();
        assert!((x40 - 20.0).abs() < 1e-12, "{x40}");
        assert_eq!(tracked.milestones_s[1], None);
        assert_eq!(tracked.milestone_chainages_m[3], None);
        assert_eq!(tracked.peak_main_current_a, 300.0);
    }

    #[test]
    fn the_mean_square_current_is_exact_for_a_linear_ramp() {
        // I from 0 to 600 A over 3 s, observed at 0, 1 and 3 s: ∫ I² dt = 200² · 27 / 3 A²·s.
        let mut tracked = Tracked::default();
        let mut ports = Ports::new(4, 4);
        for (t, i) in [(0.0, 0.0), (1.0, 200.0), (3.0, 600.0)] {
            ports.circuit.main_current = i;
            tracked.observe(t, &at(0.0, 0.0), &ports);
        }
        let want = 200.0_f64.powi(2) * 27.0 / 3.0;
        let got = tracked.main_current_square_integral;
        assert!((got - want).abs() < 1e-9 * want, "{got} vs {want}");
    }

    #[test]
    fn slip_time_counts_the_interpolated_time_above_the_threshold() {
        // The largest creepage goes 0 → 0.04 over 2 s (above 0.02 for the last second),
        // holds 0.04 for 1 s, then falls to 0.01 over 3 s (above for the first 2 s);
        // the second wheelset's creepage is larger and counts.
        let mut tracked = Tracked::default();
        let mut ports = Ports::new(4, 4);
        for (t, c) in [(0.0, 0.0), (2.0, 0.04), (3.0, 0.04), (6.0, 0.01)] {
            ports.wheelsets[0].creepage = 0.5 * c;
            ports.wheelsets[1].creepage = -c;
            tracked.observe(t, &at(0.0, 0.0), &ports);
        }
        assert!(
            (tracked.slip_time_s - 4.0).abs() < 1e-12,
            "{}",
            tracked.slip_time_s
        );
        assert_eq!(tracked.peak_creepage, 0.04);
    }

    #[test]
    fn the_peak_motor_speed_is_the_largest_of_any_motor() {
        let mut tracked = Tracked::default();
        let mut ports = Ports::new(4, 4);
        ports.motors[2].speed = 120.0;
        ports.motors[3].speed = -130.0;
        tracked.observe_peaks(&ports);
        ports.motors[3].speed = 10.0;
        tracked.observe_peaks(&ports);
        assert_eq!(tracked.peak_motor_speed, 130.0);
    }
}
