//! Checks of the assembled system at arbitrary states: the instantaneous power balance of the
//! components closes to rounding, every loss is ≥ 0, the stored-energy rate is the derivative of
//! the stored energy, the declared sparsity covers every dependency a finite difference sees,
//! and the components' analytic partials are the derivatives that finite differences approach.

use super::ledger::EnergyTerm;
use super::system::System;
use crate::control::{ControllerState, PositionTable};
use crate::scenario::Scenario;
use proptest::prelude::*;

/// Scenario variants that assemble different components, each over [`LONGITUDINAL`].
const VARIANTS: [&[&str]; 9] = [
    &[],
    &["drive.flexible=false"],
    &["adhesion.model=ideal"],
    &["adhesion.model=ideal", "drive.flexible=false"],
    &[
        "train.coupling=drawbar",
        "train.coaches=3",
        "line.supply_resistance_ohm=0.3",
        "track.segments=[{length_m = 300.0, gradient_permille = 5.0}, {length_m = 5000.0, gradient_permille = -2.0, curve_radius_m = 400.0}]",
    ],
    &["locomotive.wheelsets=6", "locomotive.mass_t=120"],
    // The states sit at x = 200 m, on the clothoid: the curve resistance reads the chainage.
    &[TRANSITION_TRACK],
    &["train.coupling=drawbar", "train.coaches=2", TRANSITION_TRACK],
    &["vehicle.model=multibody"],
];

/// The vehicle the variants start from, whatever the default: the one-body longitudinal
/// vehicle, on which the states below are set by name.
const LONGITUDINAL: &str = "vehicle.model=longitudinal";

/// A straight, a clothoid from 100 m to 300 m and a curve of 400 m radius.
const TRANSITION_TRACK: &str = "track.segments=[{length_m = 100.0, gradient_permille = 1.0}, \
    {length_m = 200.0, gradient_permille = 1.0, transition = \"clothoid\"}, \
    {length_m = 5000.0, gradient_permille = 1.0, curve_radius_m = 400.0, cant_mm = 80.0}]";

fn system(variant: usize, position: u32, field_step: u32) -> (System, Scenario) {
    let overrides: Vec<String> = std::iter::once(&LONGITUDINAL)
        .chain(VARIANTS[variant])
        .map(|s| s.to_string())
        .collect();
    let scenario = Scenario::from_sources(None, &overrides).expect("valid variant");
    let mut system = System::from_scenario(&scenario).expect("assembles");
    let table = PositionTable::from_scenario(&scenario.circuit);
    let mut y = system.initial_state();
    let setting = table.setting(ControllerState {
        position,
        field_step,
    });
    system.switch_circuit(&mut y, setting);
    (system, scenario)
}

/// A motoring state near the operating range: currents (none when the circuit is open, as the
/// switch to off leaves it), speeds with small slip, small twists; a multibody vehicle's bodies
/// at rest relative to their track frames (moving, the ledger misses the model's stated
/// second-order terms: the elements' work against their energy, the Hertz springs' energy).
fn state(system: &System, scenario: &Scenario, seed: &[f64], closed: bool) -> Vec<f64> {
    let layout = system.layout();
    let mut y = system.initial_state();
    let v = 1.0 + 35.0 * seed[0];
    let r = scenario.locomotive.wheel_diameter_m / 2.0;
    let gear = scenario.drive.gear_ratio;
    for (k, spec) in layout.specs().iter().enumerate() {
        let u = seed[1 + k % (seed.len() - 1)];
        let name = spec.name.as_str();
        y[k] = if name.starts_with("I_") {
            if closed {
                50.0 + 700.0 * u
            } else {
                0.0
            }
        } else if name.starts_with("omega_w") {
            v / r * (1.0 + 0.004 * u)
        } else if name.starts_with("omega_m") {
            gear * v / r * (1.0 + 0.004 * u)
        } else if name.starts_with("twist") {
            1e-3 * (u - 0.5)
        } else if name == "v" {
            v
        } else if name.starts_with("v_train") {
            v * (1.0 + 0.01 * (u - 0.5))
        } else if name == "x" {
            200.0
        } else if name.starts_with("x_train") {
            200.0 - 0.05 * u
        } else {
            y[k]
        };
    }
    y
}

/// A system at a random state of `seed`, evaluated there: the system, the state, its derivative.
fn evaluated(
    variant: usize,
    position: u32,
    field_step: u32,
    seed: &[f64],
) -> (System, Vec<f64>, Vec<f64>) {
    let (mut system, scenario) = system(variant, position, field_step);
    let y = state(&system, &scenario, seed, position > 0);
    let mut dy = vec![0.0; y.len()];
    system.evaluate(&y, &mut dy);
    (system, y, dy)
}

fn settings() -> impl Strategy<Value = (u32, u32)> {
    prop_oneof![
        Just((1, 0)),
        Just((20, 0)),
        Just((30, 0)),
        Just((43, 0)),
        Just((43, 3)),
        Just((0, 0)),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn power_flows_balance_and_no_loss_is_negative(
        variant in 0..VARIANTS.len(),
        (position, field_step) in settings(),
        seed in prop::collection::vec(0.0..1.0_f64, 8),
    ) {
        let (system, _, _) = evaluated(variant, position, field_step, &seed);
        let ledger = *system.ledger();
        let scale = ledger.magnitude().max(1.0);
        prop_assert!(
            ledger.imbalance().abs() <= 1e-11 * scale,
            "imbalance {} W of {} W", ledger.imbalance(), scale
        );
        for term in EnergyTerm::ALL.iter().filter(|t| t.never_negative()) {
            prop_assert!(ledger.rate(*term) >= -1e-12 * scale, "{term:?}: {}", ledger.rate(*term));
        }
    }

    #[test]
    fn storage_rate_is_the_derivative_of_the_stored_energy(
        variant in 0..VARIANTS.len(),
        (position, field_step) in settings(),
        seed in prop::collection::vec(0.0..1.0_f64, 8),
    ) {
        let (mut system, y, dy) = evaluated(variant, position, field_step, &seed);
        let rate = system.ledger().storage_rate();
        let h = 1e-4;
        let along = |s: f64| -> Vec<f64> { y.iter().zip(&dy).map(|(a, d)| a + s * d).collect() };
        let numeric = (system.stored_energy(&along(h)) - system.stored_energy(&along(-h))) / (2.0 * h);
        let scale = system.ledger().magnitude().max(1.0);
        prop_assert!((numeric - rate).abs() <= 1e-6 * scale, "{numeric} vs {rate} W");
    }

    #[test]
    fn declared_sparsity_covers_every_dependency(
        variant in 0..VARIANTS.len(),
        (position, field_step) in settings(),
        seed in prop::collection::vec(0.0..1.0_f64, 8),
    ) {
        use crate::sim::solver::OdeSystem;
        let (mut system, scenario) = system(variant, position, field_step);
        let pattern = system.sparsity().expect("declared");
        let quadratures = system.layout().quadratures();
        let y = state(&system, &scenario, &seed, position > 0);
        let n = y.len();
        let mut f0 = vec![0.0; n];
        system.evaluate(&y, &mut f0);
        let mut f1 = vec![0.0; n];
        for column in 0..n {
            let mut yp = y.clone();
            yp[column] += 1e-6 * y[column].abs().max(1.0);
            system.evaluate(&yp, &mut f1);
            for row in 0..n - quadratures {
                if f1[row] != f0[row] {
                    prop_assert!(
                        pattern.contains(row, column),
                        "{} reads {} but does not declare it",
                        system.layout().specs()[row].name,
                        system.layout().specs()[column].name
                    );
                }
            }
            if column >= n - quadratures {
                prop_assert!(f1 == f0, "quadrature {} is read", system.layout().specs()[column].name);
            }
        }
    }

    /// Every declared kinematic pair (q, u) has q′ = y_u exactly, and the pairs keep the
    /// solver's rules (it refuses them otherwise): the multibody vehicle declares its bodies'
    /// positions and the reference chainage.
    #[test]
    fn declared_kinematic_pairs_are_positions_and_their_velocities(
        variant in 0..VARIANTS.len(),
        (position, field_step) in settings(),
        seed in prop::collection::vec(0.0..1.0_f64, 8),
    ) {
        use crate::sim::solver::OdeSystem;
        let (system, y, dy) = evaluated(variant, position, field_step, &seed);
        let pairs = system.kinematic_pairs();
        let multibody = variant == VARIANTS.len() - 1;
        prop_assert_eq!(pairs.is_empty(), !multibody);
        let pattern = system.sparsity().expect("declared");
        for (q, u) in pairs {
            prop_assert_eq!(dy[q], y[u], "{}", system.layout().specs()[q].name);
            prop_assert_eq!(pattern.rows_of(u).contains(&q), true);
        }
    }

    /// The Jacobian assembled from the components' analytic partials and finite differences for
    /// the rest equals finite differences throughout: each analytic entry matches a central
    /// difference to its accuracy, and no other entry is written. The multibody vehicle, the
    /// last variant, gives no analytic partials.
    #[test]
    fn analytic_partials_equal_finite_differences(
        variant in 0..VARIANTS.len() - 1,
        (position, field_step) in settings(),
        seed in prop::collection::vec(0.0..1.0_f64, 8),
    ) {
        use crate::sim::solver::OdeSystem;
        let (mut system, scenario) = system(variant, position, field_step);
        let analytic = system.analytic_pattern().expect("the body's dx/dt = v at least");
        let y = state(&system, &scenario, &seed, position > 0);
        let n = y.len();
        let mut jac = nalgebra::DMatrix::from_element(n, n, f64::NAN);
        system.analytic_jacobian(0.0, &y, &mut jac);
        let (mut up, mut down) = (vec![0.0; n], vec![0.0; n]);
        for column in 0..n {
            let mut shifted = y.clone();
            shifted[column] = y[column] + 1e-6 * y[column].abs().max(1.0);
            let h = shifted[column] - y[column];
            system.evaluate(&shifted, &mut up);
            shifted[column] = y[column] - h;
            system.evaluate(&shifted, &mut down);
            for row in 0..n {
                let entry = jac[(row, column)];
                let name = |k: usize| system.layout().specs()[k].name.clone();
                if analytic.contains(row, column) {
                    let difference = (up[row] - down[row]) / (2.0 * h);
                    prop_assert!(
                        (entry - difference).abs() <= 1e-6 * difference.abs().max(1.0),
                        "d{}/dt by {}: {entry} analytic, {difference} by differences",
                        name(row), name(column)
                    );
                } else {
                    prop_assert!(entry.is_nan(), "{} by {} written", name(row), name(column));
                }
            }
        }
    }
}
