//! The EU07 start-up with the multibody vehicle on straight track: against the longitudinal
//! model, left–right symmetry, the whole vehicle's pitch balance and the energy balance.

use std::sync::OnceLock;

use tractive::scenario::{Scenario, VehicleModel};
use tractive::sim::{simulate, Simulation};
use tractive::track::GRAVITY;

fn scenario() -> Scenario {
    let text = include_str!("../../../scenarios/eu07_3d_straight.toml");
    Scenario::from_sources(Some(("eu07_3d_straight.toml".into(), text)), &[]).expect("valid")
}

/// The 3D run and the same scenario with the longitudinal model.
fn runs() -> &'static (Simulation, Simulation) {
    static RUNS: OnceLock<(Simulation, Simulation)> = OnceLock::new();
    RUNS.get_or_init(|| {
        let multibody = scenario();
        let mut longitudinal = multibody.clone();
        longitudinal.vehicle.model = VehicleModel::Longitudinal;
        let run = |s: &Scenario| simulate(s, &mut |_| {}).expect("runs");
        (run(&multibody), run(&longitudinal))
    })
}

fn column(sim: &Simulation, name: &str) -> Vec<f64> {
    sim.recording
        .column(name)
        .unwrap_or_else(|| panic!("signal {name}"))
}

#[test]
fn the_3d_start_up_keeps_the_longitudinal_models_speed_within_1_percent() {
    let (multibody, longitudinal) = runs();
    let (a, b) = (column(multibody, "speed"), column(longitudinal, "speed"));
    let t = column(multibody, "t");
    assert_eq!(a.len(), b.len());
    let worst = a
        .iter()
        .zip(&b)
        .zip(&t)
        .filter(|(_, &t)| t >= 5.0)
        .map(|((x, y), _)| (x / y - 1.0).abs())
        .fold(0.0, f64::max);
    assert!(
        worst < 0.01,
        "largest speed difference after 5 s: {worst:.4}"
    );
    assert!(*a.last().unwrap() > 100.0);
}

#[test]
fn on_straight_track_the_start_up_stays_symmetric() {
    let (multibody, _) = runs();
    for j in 1..=4 {
        let (left, right) = (
            column(multibody, &format!("Q_{j}L")),
            column(multibody, &format!("Q_{j}R")),
        );
        for (l, r) in left.iter().zip(&right) {
            assert!(
                (l - r).abs() < 1e-6 * l,
                "wheelset {j}: Q {l} left, {r} right"
            );
        }
        let lateral = column(multibody, &format!("y_w{j}"));
        assert!(
            lateral.iter().all(|y| y.abs() < 1e-6),
            "wheelset {j} moves sideways"
        );
    }
}

#[test]
fn the_leading_axle_of_each_bogie_unloads_under_traction() {
    let (multibody, _) = runs();
    let q = |j: usize| {
        let (l, r) = (
            column(multibody, &format!("Q_{j}L")),
            column(multibody, &format!("Q_{j}R")),
        );
        l[l.len() - 1] + r[r.len() - 1]
    };
    let weight = 80_000.0 * GRAVITY;
    let total: f64 = (1..=4).map(q).sum();
    assert!(
        (total / weight - 1.0).abs() < 1e-3,
        "Σ Q = {total:.0} N, weight {weight:.0} N"
    );
    // The drawbar pulls above the rail and the tractive effort acts in the rail plane: the
    // front bogie and, in each bogie, its leading axle carry less.
    assert!(q(1) < q(2) && q(3) < q(4) && q(1) + q(2) < q(3) + q(4));
}

#[test]
fn the_3d_start_up_closes_its_energy_balance() {
    let (multibody, _) = runs();
    let residual = multibody.energy.relative_residual();
    assert!(residual.abs() < 1e-4, "{:?}", multibody.energy);
}
