//! What a run finds about itself at its end: `problems`, which make its numbers untrustworthy
//! (a run with one fails), and `warnings`, which the user should know but which are no failure.

use super::ledger::EnergyTerm;
use super::run::EnergyAccount;

/// Largest magnitude of the energy balance's relative residual a run may end with.
///
/// The residual is the solver's accumulated error on the energy quadratures: the ready scenarios
/// end within 4.1e-6 at the default relative tolerance 1e-4, and on the default run it grows
/// with the tolerance (6e-7 at 1e-5, 2e-5 at 1e-3, 4.6e-4 at 1e-2, 3e-3 at 3e-2). 1e-3 passes
/// every tolerance up to 1e-2, a hundred times the default, and fails a run whose energies are
/// off by more than a thousandth, as a power flow booked on no account or with the wrong sign
/// leaves them.
pub const MAX_ENERGY_RESIDUAL: f64 = 1e-3;

/// How far below zero, relative to the run's energy scale, an account that can only grow may
/// end by rounding: a few hundred roundings of the quadrature sums.
const ROUNDING: f64 = 1e-12;

/// Smallest energy scale the rounding is measured against, J: a run that moved less than a
/// joule has no account worth judging below it.
const SCALE_FLOOR_J: f64 = 1.0;

/// The findings of one run, each a readable sentence.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Findings {
    /// Failures: the run's numbers cannot be trusted.
    pub problems: Vec<String>,
    /// Things to know that are no failure.
    pub warnings: Vec<String>,
}

impl Findings {
    /// Warn when a wheel's Y/Q passed Nadal's flange-climb limit (`ratio` its largest Y/Q over
    /// that limit): the criterion is a conservative one, so it is a warning, not a failure.
    pub fn check_flange_climb(&mut self, ratio: f64) {
        if ratio > 1.0 {
            self.warnings.push(format!(
                "a wheel's Y/Q reached {ratio:.2} times Nadal's flange-climb limit at its \
                 contact angle: its flange may climb the rail (see the YQ_ signals)"
            ));
        }
    }

    /// Check the energy accounts at the end of a run: the balance closes within
    /// [`MAX_ENERGY_RESIDUAL`], and no loss or work against a resistance is negative.
    pub fn check_energy(&mut self, energy: &EnergyAccount) {
        let residual = energy.relative_residual();
        // A NaN residual fails too.
        if residual.is_nan() || residual.abs() > MAX_ENERGY_RESIDUAL {
            self.problems.push(format!(
                "the energy balance does not close: {residual:.3e} of the energy put in (from \
                 the line, by a holding force, by the rails' irregularities) is unaccounted for (at most ±{MAX_ENERGY_RESIDUAL:e} is allowed)"
            ));
        }
        let scale = energy.magnitude().max(SCALE_FLOOR_J);
        let growing = EnergyTerm::ALL
            .into_iter()
            .filter(|t| t.never_negative())
            .map(|t| (t.meaning(), energy.term(t)))
            .chain([("energy destroyed by switching", energy.switching_losses)]);
        for (meaning, value) in growing {
            if value.is_nan() || value < -ROUNDING * scale {
                self.problems.push(format!(
                    "the {meaning} ends negative ({value:.6e} J): it can only grow"
                ));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A balance that closes: 10 MJ from the line into heat, motion and the gradient.
    fn closing() -> EnergyAccount {
        EnergyAccount {
            from_line: 10e6,
            circuit_losses: 3e6,
            starting_resistor_losses: 2e6,
            switching_losses: 1e3,
            creep_losses: 1e5,
            gear_losses: 2e5,
            damping_losses: 1e3,
            running_resistance_work: 5e5,
            gradient_work: -2e5,
            curve_resistance_work: 0.0,
            holding_work: 0.0,
            track_work: 0.0,
            stored: 10e6 - 3e6 - 1e3 - 1e5 - 2e5 - 1e3 - 5e5 + 2e5,
        }
    }

    fn findings(energy: &EnergyAccount) -> Findings {
        let mut f = Findings::default();
        f.check_energy(energy);
        f
    }

    #[test]
    fn a_closing_balance_with_a_downhill_gain_is_no_problem() {
        assert_eq!(findings(&closing()), Findings::default());
    }

    #[test]
    fn a_residual_beyond_the_bar_is_a_problem_naming_it() {
        let mut energy = closing();
        energy.stored -= 2.0 * MAX_ENERGY_RESIDUAL * energy.from_line;
        let f = findings(&energy);
        assert_eq!(f.problems.len(), 1, "{f:?}");
        assert!(
            f.problems[0].starts_with("the energy balance does not close: 2.000e-3"),
            "{f:?}"
        );
        energy.stored += 1.5 * MAX_ENERGY_RESIDUAL * energy.from_line;
        assert!(findings(&energy).problems.is_empty());
    }

    #[test]
    fn a_negative_loss_is_a_problem_and_rounding_is_not() {
        let mut energy = closing();
        energy.creep_losses = -1.8e8;
        energy.stored += 1e5 + 1.8e8;
        let f = findings(&energy);
        assert_eq!(
            f.problems,
            ["the heat of the wheel–rail creep ends negative (-1.800000e8 J): it can only grow"]
        );
        let mut energy = closing();
        energy.switching_losses = -1e-9;
        energy.stored += 1e3 + 1e-9;
        assert!(findings(&energy).problems.is_empty());
        energy.switching_losses = -1.0;
        energy.stored += 1.0;
        assert_eq!(findings(&energy).problems.len(), 1);
    }

    #[test]
    fn a_vehicle_held_at_speed_balances_the_holding_work_instead_of_the_line() {
        let held = EnergyAccount {
            holding_work: 2e6,
            creep_losses: 0.5e6,
            damping_losses: 0.1e6,
            running_resistance_work: 1.4e6,
            ..EnergyAccount::default()
        };
        assert_eq!(findings(&held), Findings::default());
        let unbalanced = EnergyAccount {
            creep_losses: 0.6e6,
            ..held
        };
        assert!(findings(&unbalanced).problems[0].contains("5.000e-2"));
    }

    #[test]
    fn a_non_finite_balance_is_a_problem() {
        let mut energy = closing();
        energy.stored = f64::NAN;
        assert_eq!(findings(&energy).problems.len(), 1);
    }
}
