//! The examples in `examples/` run as tests, so they keep working as the library changes.

#[path = "../examples/startup.rs"]
mod startup;

#[path = "../examples/contact_patch.rs"]
mod contact_patch;

use contact_patch::{evaluate, Wheel, LATERAL, WHEEL_LOAD};
use tractive::contact::geometry::Side;

#[test]
fn startup_example_runs() {
    startup::main().expect("the start-up example runs");
}

#[test]
fn contact_patch_example_runs() {
    contact_patch::main().expect("the contact patch example runs");
}

fn wheels(lateral: f64) -> [Wheel; 2] {
    let wheels: [Wheel; 2] = evaluate(lateral)
        .expect("the wheelset is evaluated")
        .try_into()
        .unwrap_or_else(|w: Vec<Wheel>| panic!("{} wheels, not 2", w.len()));
    assert_eq!(wheels.each_ref().map(|w| w.side), [Side::Left, Side::Right]);
    for wheel in &wheels {
        assert!(
            !wheel.patches.is_empty(),
            "{:?} wheel has no patch",
            wheel.side
        );
    }
    wheels
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn normal_forces_carry_each_wheel_load() {
    for lateral in [0.0, LATERAL] {
        for wheel in wheels(lateral) {
            // Vertical part of the normal forces alone: the equilibrium balances Σ N cos δ = Q;
            // the creep forces lie in the inclined contact planes and add their own vertical part.
            let vertical: f64 = wheel
                .patches
                .iter()
                .map(|p| (p.loaded.wrench.force - p.loaded.wrench.creep_force).z)
                .sum();
            let error = relative(vertical, WHEEL_LOAD);
            assert!(error < 1e-6, "{:?} at y = {lateral}: {error:e}", wheel.side);
        }
    }
}

#[test]
fn centred_wheelset_mirrors_left_and_right() {
    let [left, right] = wheels(0.0);
    assert_eq!(left.patches.len(), right.patches.len());
    for (l, r) in left.patches.iter().zip(&right.patches) {
        let pairs = [
            (l.point.contact_angle, r.point.contact_angle),
            (l.point.rolling_radius, r.point.rolling_radius),
            (l.loaded.normal_force, r.loaded.normal_force),
            (l.loaded.creep_forces.fx, r.loaded.creep_forces.fx),
            (l.loaded.creep_forces.fy, -r.loaded.creep_forces.fy),
            (l.loaded.creep_forces.mz, -r.loaded.creep_forces.mz),
        ];
        for (k, (a, b)) in pairs.into_iter().enumerate() {
            assert!(relative(a, b) < 1e-9, "quantity {k}: left {a}, right {b}");
        }
    }
}

#[test]
fn displaced_wheelset_rolls_on_a_larger_radius_on_the_left() {
    let [left, right] = wheels(LATERAL);
    let radii = |w: &Wheel| {
        w.patches
            .iter()
            .map(|p| p.point.rolling_radius)
            .collect::<Vec<_>>()
    };
    let (l, r) = (radii(&left), radii(&right));
    let smallest_left = l.iter().copied().fold(f64::INFINITY, f64::min);
    let largest_right = r.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert!(smallest_left > largest_right, "left {l:?}, right {r:?}");
}
