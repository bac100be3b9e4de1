//! Step-size selection from the local error estimate.

/// Safety factor on the optimal step size.
const SAFETY: f64 = 0.9;
/// Largest step-size growth per step.
const MAX_GROWTH: f64 = 6.0;
/// Largest step-size reduction per rejected step.
const MAX_SHRINK: f64 = 5.0;
/// Step reduction after a non-finite value or a singular iteration matrix.
const FAILURE_SHRINK: f64 = 0.25;
/// Step reduction after a second rejection before any step was accepted.
const FIRST_STEP_SHRINK: f64 = 0.1;
/// Growth factors in [1, KEEP_STEP_BELOW] keep the step, so the LU factors can be reused.
const KEEP_STEP_BELOW: f64 = 1.2;
/// Exponent 1/(q + 1) for an error estimate of order q = 2.
const EXPONENT: f64 = 1.0 / 3.0;

/// Step-size controller with Gustafsson's predictive rule (Gustafsson 1994; Hairer & Wanner
/// 1996, eq. IV.8.21), as used in RODAS. `err` is the scaled error norm, accepted when ≤ 1.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct StepController {
    /// Step and (floored) error of the last accepted step.
    history: Option<(f64, f64)>,
    rejected_last: bool,
}

impl StepController {
    /// The next step after a step of size h with error `err` ≤ 1 was accepted.
    pub(crate) fn accepted(&mut self, h: f64, err: f64) -> f64 {
        let mut quotient = (err.powf(EXPONENT) / SAFETY).clamp(1.0 / MAX_GROWTH, MAX_SHRINK);
        if let Some((h_previous, err_previous)) = self.history {
            let predictive = (h_previous / h) * (err * err / err_previous).powf(EXPONENT) / SAFETY;
            quotient = quotient.max(predictive.clamp(1.0 / MAX_GROWTH, MAX_SHRINK));
        }
        self.history = Some((h, err.max(1e-2)));
        let mut next = h / quotient;
        if self.rejected_last {
            next = next.min(h);
        }
        if (1.0..=KEEP_STEP_BELOW).contains(&(next / h)) {
            next = h;
        }
        self.rejected_last = false;
        next
    }

    /// The retry step after a step of size h was rejected with error `err` > 1.
    pub(crate) fn rejected(&mut self, h: f64, err: f64) -> f64 {
        let next = if self.history.is_none() && self.rejected_last {
            h * FIRST_STEP_SHRINK
        } else {
            h / (err.powf(EXPONENT) / SAFETY).clamp(1.0, MAX_SHRINK)
        };
        self.rejected_last = true;
        next
    }

    /// The retry step after a step of size h failed (non-finite values, singular matrix).
    pub(crate) fn failed(&mut self, h: f64) -> f64 {
        self.rejected_last = true;
        h * FAILURE_SHRINK
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn optimal_step_follows_the_error_law() {
        // Local error ∝ h³: err = 0.5 allows h·(1/0.5)^(1/3)·0.9 = 1.134 h, inside the keep band.
        assert_eq!(StepController::default().accepted(1.0, 0.5), 1.0);
        let grown = StepController::default().accepted(1.0, 0.1);
        assert!((grown - 0.9 * 10f64.powf(1.0 / 3.0)).abs() < 1e-12);
        assert_eq!(StepController::default().accepted(1.0, 1e-12), MAX_GROWTH);
        let shrunk = StepController::default().accepted(1.0, 1.0);
        assert!((shrunk - 0.9).abs() < 1e-12);
    }

    #[test]
    fn rejection_shrinks_and_blocks_growth_of_the_next_step() {
        let mut control = StepController::default();
        control.accepted(1.0, 0.5);
        let retry = control.rejected(1.0, 8.0);
        assert!((retry - 0.9 / 2.0).abs() < 1e-12);
        assert!(control.accepted(retry, 1e-6) <= retry);
        assert_eq!(control.failed(1.0), FAILURE_SHRINK);
    }

    #[test]
    fn repeated_rejection_of_the_first_step_cuts_hard() {
        let mut control = StepController::default();
        control.rejected(1.0, 100.0);
        assert_eq!(control.rejected(1.0, 100.0), FIRST_STEP_SHRINK);
    }
}
