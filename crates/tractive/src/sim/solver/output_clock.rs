//! Output sampling at exact multiples of a fixed interval.

use super::error::SolverError;

/// Emits samples at t = k·interval (k integer, computed as a product, so no drift). It remembers
/// the next sample across `integrate` calls: a sample is never emitted twice, also not at an
/// event point where one call stops and the next starts. The first sample is at the start time
/// when that is a multiple of the interval. Use a new clock for a new run that starts earlier.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OutputClock {
    interval: Option<f64>,
    next_index: Option<i64>,
}

impl OutputClock {
    /// A clock with the given sampling interval, s (positive and finite).
    pub fn new(interval: f64) -> Result<Self, SolverError> {
        if interval.is_finite() && interval > 0.0 {
            Ok(Self {
                interval: Some(interval),
                next_index: None,
            })
        } else {
            Err(SolverError::InvalidOption {
                name: "output interval",
                value: interval,
                reason: "must be positive and finite",
            })
        }
    }

    /// A clock that never emits.
    pub fn never() -> Self {
        Self {
            interval: None,
            next_index: None,
        }
    }

    /// The sampling interval, s, or `None` for a clock that never emits.
    pub fn interval(&self) -> Option<f64> {
        self.interval
    }

    /// The time of the next sample, or `None`.
    pub fn next_time(&self) -> Option<f64> {
        match (self.interval, self.next_index) {
            (Some(dt), Some(k)) => Some(k as f64 * dt),
            _ => None,
        }
    }

    /// Positions the clock at the first multiple ≥ t unless it is already past t.
    pub(crate) fn start(&mut self, t: f64) {
        let Some(dt) = self.interval else { return };
        let behind = self.next_index.is_none_or(|k| (k as f64) * dt < t);
        if behind {
            // `as` saturates for out-of-range times; the loops fix the rounding of the quotient.
            let mut k = (t / dt).ceil() as i64;
            while (k as f64) * dt < t {
                k += 1;
            }
            while ((k - 1) as f64) * dt >= t {
                k -= 1;
            }
            self.next_index = Some(k);
        }
    }

    /// Calls `emit(t_k)` for every sample t_k ≤ `t_end` not emitted yet, in increasing order.
    pub(crate) fn emit_until(&mut self, t_end: f64, mut emit: impl FnMut(f64)) {
        let (Some(dt), Some(mut k)) = (self.interval, self.next_index) else {
            return;
        };
        loop {
            let t = k as f64 * dt;
            if t > t_end {
                break;
            }
            emit(t);
            k += 1;
        }
        self.next_index = Some(k);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_are_exact_multiples_without_repeats() {
        let mut clock = OutputClock::new(0.1).expect("valid interval");
        let mut times = Vec::new();
        clock.start(0.0);
        clock.emit_until(0.35, |t| times.push(t));
        clock.start(0.35);
        clock.emit_until(0.75, |t| times.push(t));
        let expected: Vec<f64> = (0..=7).map(|k| f64::from(k) * 0.1).collect();
        assert_eq!(times, expected);
    }

    #[test]
    fn starts_at_the_first_multiple_at_or_after_the_start() {
        let mut clock = OutputClock::new(0.25).expect("valid interval");
        clock.start(0.3);
        assert_eq!(clock.next_time(), Some(0.5));
        let mut exact = OutputClock::new(0.1).expect("valid interval");
        exact.start(0.3);
        assert_eq!(exact.next_time(), Some(3.0 * 0.1));
    }

    #[test]
    fn rejects_a_zero_interval_and_never_emits_when_disabled() {
        assert!(OutputClock::new(0.0).is_err());
        let mut never = OutputClock::never();
        never.start(0.0);
        never.emit_until(10.0, |t| panic!("emitted {t}"));
    }
}
