//! Output sampling at exact multiples of a fixed interval.

use super::error::SolverError;

/// Emits samples at t = k·interval (k integer, computed as a product, so no drift; an interval
/// with a short decimal form, such as 0.05 s = 5/100, gives t = (5k)/100, the correctly rounded
/// decimal, so times print as 0.15 rather than 0.15000000000000002). It remembers
/// the next sample across `integrate` calls: a sample is never emitted twice, also not at an
/// event point where one call stops and the next starts. The first sample is at the start time
/// when that is a multiple of the interval. Use a new clock for a new run that starts earlier.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OutputClock {
    interval: Option<f64>,
    /// The interval as an integer m over a power of ten 10^d, when it has such a short form.
    decimal: Option<(f64, f64)>,
    next_index: Option<i64>,
}

/// The interval as (m, 10^d) with m an integer below 2^31 and d ≤ 9, if it is m/10^d to 1e-12.
fn decimal_form(interval: f64) -> Option<(f64, f64)> {
    (0..=9).find_map(|d| {
        let scale = 10f64.powi(d);
        let m = (interval * scale).round();
        let exact = (m / scale - interval).abs() <= 1e-12 * interval;
        ((1.0..2_147_483_648.0).contains(&m) && exact).then_some((m, scale))
    })
}

impl OutputClock {
    /// A clock with the given sampling interval, s (positive and finite).
    pub fn new(interval: f64) -> Result<Self, SolverError> {
        if interval.is_finite() && interval > 0.0 {
            Ok(Self {
                interval: Some(interval),
                decimal: decimal_form(interval),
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
            decimal: None,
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
            (Some(dt), Some(k)) => Some(self.time_of(k, dt)),
            _ => None,
        }
    }

    /// Time of sample k: (k·m)/10^d for a decimal interval, else k·interval (s).
    fn time_of(&self, k: i64, dt: f64) -> f64 {
        match self.decimal {
            Some((m, scale)) if (k.unsigned_abs() as f64) * m < 9.0e15 => k as f64 * m / scale,
            _ => k as f64 * dt,
        }
    }

    /// Positions the clock at the first multiple ≥ t unless it is already past t.
    pub(crate) fn start(&mut self, t: f64) {
        let Some(dt) = self.interval else { return };
        let behind = self.next_index.is_none_or(|k| self.time_of(k, dt) < t);
        if behind {
            // `as` saturates for out-of-range times; the loops fix the rounding of the quotient.
            let mut k = (t / dt).ceil() as i64;
            while self.time_of(k, dt) < t {
                k += 1;
            }
            while self.time_of(k - 1, dt) >= t {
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
            let t = self.time_of(k, dt);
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
    fn decimal_intervals_give_correctly_rounded_decimal_times() {
        let mut clock = OutputClock::new(0.05).expect("valid interval");
        let mut times = Vec::new();
        clock.start(0.0);
        clock.emit_until(1.0, |t| times.push(t));
        assert_eq!(times.len(), 21);
        assert_eq!(times[3], 0.15);
        assert_eq!(times[7].to_string(), "0.35");
        let mut clock = OutputClock::new(0.3).expect("valid interval");
        let mut times = Vec::new();
        clock.start(0.0);
        clock.emit_until(1.0, |t| times.push(t));
        assert_eq!(times, [0.0, 0.3, 0.6, 0.9]);
        // An interval without a short decimal form keeps the plain product.
        assert_eq!(decimal_form(1.0 / 3.0), None);
    }

    #[test]
    fn samples_are_exact_multiples_without_repeats() {
        let mut clock = OutputClock::new(0.1).expect("valid interval");
        let mut times = Vec::new();
        clock.start(0.0);
        clock.emit_until(0.35, |t| times.push(t));
        clock.start(0.35);
        clock.emit_until(0.75, |t| times.push(t));
        let expected: Vec<f64> = (0..=7).map(|k| f64::from(k) / 10.0).collect();
        assert_eq!(times, expected);
    }

    #[test]
    fn starts_at_the_first_multiple_at_or_after_the_start() {
        let mut clock = OutputClock::new(0.25).expect("valid interval");
        clock.start(0.3);
        assert_eq!(clock.next_time(), Some(0.5));
        let mut exact = OutputClock::new(0.1).expect("valid interval");
        exact.start(0.3);
        assert_eq!(exact.next_time(), Some(0.3));
        // Without a short decimal form the clock uses k·interval exactly.
        let mut third = OutputClock::new(1.0 / 3.0).expect("valid interval");
        third.start(0.5);
        assert_eq!(third.next_time(), Some(2.0 * (1.0 / 3.0)));
    }

    #[test]
    fn rejects_a_zero_interval_and_never_emits_when_disabled() {
        assert!(OutputClock::new(0.0).is_err());
        let mut never = OutputClock::never();
        never.start(0.0);
        never.emit_until(10.0, |t| panic!("emitted {t}"));
    }
}
