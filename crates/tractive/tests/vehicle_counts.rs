//! The number of wheelsets, motors and groups comes from the scenario: the Co'Co' variant with
//! six motors in two groups of three runs from its file alone.

use tractive::control::{ControllerState, PositionTable};
use tractive::scenario::Scenario;
use tractive::sim::summary::Summary;
use tractive::sim::{simulate, System};

fn coco() -> Scenario {
    let text = include_str!("../../../scenarios/coco_six_motors.toml");
    Scenario::from_sources(Some(("coco_six_motors.toml".into(), text)), &[]).expect("valid")
}

/// At switch-on (no current, no speed) dI/dt = U / L_loop with L_loop = n·(L_t + L_sz) for the
/// n motors of the series loop at full field (paper eq. 2.1 at t = 0+).
fn initial_current_slope(scenario: &Scenario) -> f64 {
    let mut system = System::from_scenario(scenario).expect("assembles");
    let table = PositionTable::from_scenario(&scenario.circuit);
    let first = ControllerState {
        position: 1,
        field_step: 0,
    };
    let mut y = system.initial_state();
    system.switch_circuit(&mut y, table.setting(first));
    let mut dy = vec![0.0; y.len()];
    system.evaluate(&y, &mut dy);
    dy[system
        .layout()
        .find("I_a123")
        .or(system.layout().find("I_a12"))
        .expect("state")]
}

#[test]
fn six_motors_in_series_share_the_line_voltage_at_switch_on() {
    let m = |s: &Scenario| s.motor.armature_inductance_h + s.motor.field_inductance_h;
    let six = coco();
    let expected = six.line.voltage_v / (6.0 * m(&six));
    assert!((initial_current_slope(&six) / expected - 1.0).abs() < 1e-12);
    let four = Scenario::eu07_default().unwrap();
    let expected = four.line.voltage_v / (4.0 * m(&four));
    assert!((initial_current_slope(&four) / expected - 1.0).abs() < 1e-12);
}

#[test]
fn the_coco_variant_runs_with_a_state_and_a_signal_set_for_every_wheelset() {
    let scenario = coco();
    let mut system = System::from_scenario(&scenario).expect("assembles");
    let names: Vec<String> = system
        .layout()
        .specs()
        .iter()
        .map(|s| s.name.clone())
        .collect();
    for j in 1..=6 {
        for state in [
            format!("omega_w{j}"),
            format!("omega_m{j}"),
            format!("twist{j}"),
        ] {
            assert!(names.contains(&state), "{state} in {names:?}");
        }
    }
    assert!(names.contains(&"I_a123".to_string()) && names.contains(&"I_sz456".to_string()));
    let signals = system.signals(tractive::sim::SignalSet::All);
    assert!(signals.iter().any(|s| s.name == "M_e6"));
    assert!(signals.iter().any(|s| s.name == "I_t456"));

    let sim = simulate(&scenario, &mut |_| {}).expect("runs");
    let summary = Summary::of(&scenario.name, scenario.simulation.duration_s, &sim);
    assert_eq!(summary.overload_trips, 0, "{summary:?}");
    assert!(summary.final_speed_kmh > 80.0, "{summary:?}");
    assert!(
        sim.energy.relative_residual().abs() < 2e-5,
        "{:?}",
        sim.energy
    );
    // Each motor carries its group's current: the six torques pair up by group.
    let m1 = sim.recording.column("M_e1").unwrap();
    let m3 = sim.recording.column("M_e3").unwrap();
    assert_eq!(m1, m3, "motors 1 and 3 are in the same group");
}
