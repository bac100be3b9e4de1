//! Tolerances and step limits of the integrator.

use super::error::SolverError;

/// How long the integrator keeps a Jacobian (a W-method keeps its order with an old one; only
/// its stability and so the step size suffer when the Jacobian has drifted too far).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum JacobianReuse {
    /// Refreshed after 20 accepted steps, whenever the step has to shrink, and after any
    /// rejected step taken with an old one: for small systems, where a Jacobian is cheap.
    #[default]
    Eager,
    /// Refreshed after 60 accepted steps and after the second rejection in a row only: for
    /// large systems, where a finite-difference Jacobian costs as many evaluations of the
    /// right-hand side as the system has coupled states.
    Lazy,
}

impl JacobianReuse {
    /// Accepted steps after which a Jacobian is refreshed even if the steps went well.
    pub fn max_age(self) -> usize {
        match self {
            JacobianReuse::Eager => 20,
            JacobianReuse::Lazy => 60,
        }
    }

    /// Whether a step that has to shrink refreshes the Jacobian.
    pub fn refresh_on_shrink(self) -> bool {
        self == JacobianReuse::Eager
    }

    /// Rejections in a row, with an old Jacobian, that refresh it.
    pub fn rejections_to_refresh(self) -> usize {
        match self {
            JacobianReuse::Eager => 1,
            JacobianReuse::Lazy => 2,
        }
    }
}

/// Settings of one integrator.
///
/// Defaults: `relative_tolerance = 1e-5`, `absolute_tolerance = 1e-6` (in the state's SI unit),
/// no prescribed initial step (estimated at each start), no step limit, `max_steps = 100_000`
/// per call of `Solver::integrate`, eager Jacobian refreshes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverOptions {
    /// Relative local error tolerance, dimensionless, in (0, 1).
    pub relative_tolerance: f64,
    /// Absolute local error tolerance, the same for every component, > 0.
    pub absolute_tolerance: f64,
    /// First step of every `integrate` call, s; `None` estimates it from the derivatives.
    pub initial_step: Option<f64>,
    /// Largest step, s; `None` for no limit.
    pub max_step: Option<f64>,
    /// Largest number of step attempts (accepted and rejected) in one `integrate` call.
    pub max_steps: usize,
    /// When an old Jacobian is refreshed.
    pub jacobian_reuse: JacobianReuse,
}

impl Default for SolverOptions {
    fn default() -> Self {
        Self {
            relative_tolerance: 1e-5,
            absolute_tolerance: 1e-6,
            initial_step: None,
            max_step: None,
            max_steps: 100_000,
            jacobian_reuse: JacobianReuse::Eager,
        }
    }
}

fn positive_finite(name: &'static str, value: f64) -> Result<(), SolverError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(SolverError::InvalidOption {
            name,
            value,
            reason: "must be positive and finite",
        })
    }
}

impl SolverOptions {
    /// Checks every field: tolerances and steps positive and finite, rtol < 1, max_steps > 0.
    pub fn validate(&self) -> Result<(), SolverError> {
        positive_finite("relative_tolerance", self.relative_tolerance)?;
        if self.relative_tolerance >= 1.0 {
            return Err(SolverError::InvalidOption {
                name: "relative_tolerance",
                value: self.relative_tolerance,
                reason: "must be below 1",
            });
        }
        positive_finite("absolute_tolerance", self.absolute_tolerance)?;
        if let Some(h) = self.initial_step {
            positive_finite("initial_step", h)?;
        }
        if let Some(h) = self.max_step {
            positive_finite("max_step", h)?;
        }
        if self.max_steps == 0 {
            return Err(SolverError::InvalidOption {
                name: "max_steps",
                value: 0.0,
                reason: "must be at least 1",
            });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid() {
        assert_eq!(SolverOptions::default().validate(), Ok(()));
    }

    #[test]
    fn each_bad_value_names_its_option() {
        let base = SolverOptions::default();
        let cases = [
            (
                SolverOptions {
                    relative_tolerance: 1.0,
                    ..base
                },
                "relative_tolerance",
            ),
            (
                SolverOptions {
                    relative_tolerance: -1e-3,
                    ..base
                },
                "relative_tolerance",
            ),
            (
                SolverOptions {
                    absolute_tolerance: f64::NAN,
                    ..base
                },
                "absolute_tolerance",
            ),
            (
                SolverOptions {
                    absolute_tolerance: 0.0,
                    ..base
                },
                "absolute_tolerance",
            ),
            (
                SolverOptions {
                    initial_step: Some(0.0),
                    ..base
                },
                "initial_step",
            ),
            (
                SolverOptions {
                    max_step: Some(f64::INFINITY),
                    ..base
                },
                "max_step",
            ),
            (
                SolverOptions {
                    max_steps: 0,
                    ..base
                },
                "max_steps",
            ),
        ];
        for (options, expected) in cases {
            match options.validate() {
                Err(SolverError::InvalidOption { name, .. }) => assert_eq!(name, expected),
                other => panic!("{expected}: expected InvalidOption, got {other:?}"),
            }
        }
    }
}
