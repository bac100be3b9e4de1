//! Whole-run checks of the EU07 start-up: energy balance, relays, adhesion, the paper's comparison.

use tractive::scenario::Scenario;
use tractive::sim::summary::Summary;
use tractive::sim::{simulate, EventKind, Simulation};

/// Largest relative residual of the energy balance the runs may leave: the ready scenarios reach
/// 2.6e-6 to 6.6e-6 at the default relative tolerance 1e-4, and the smallest account that must
/// not go missing, the creep loss of a dry start, is 3e-4 of the line energy.
const ENERGY_BALANCE_BAR: f64 = 2e-5;

/// The default scenario (the multibody vehicle) with `overrides`.
fn run(overrides: &[&str]) -> Simulation {
    let owned: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let scenario = Scenario::from_sources(None, &owned).expect("valid scenario");
    simulate(&scenario, &mut |_| {}).expect("run succeeds")
}

/// The default scenario with `overrides` on the longitudinal vehicle, the paper's one-body
/// model: for the checks of that model's own accounts, references and derived values.
fn run_longitudinal(overrides: &[&str]) -> Simulation {
    let mut owned = vec!["vehicle.model=longitudinal"];
    owned.extend_from_slice(overrides);
    run(&owned)
}

fn run_file(text: &str) -> (Scenario, Simulation) {
    run_file_with(text, &[])
}

fn run_file_with(text: &str, overrides: &[String]) -> (Scenario, Simulation) {
    let scenario =
        Scenario::from_sources(Some(("example".into(), text)), overrides).expect("valid");
    let sim = simulate(&scenario, &mut |_| {}).expect("run succeeds");
    (scenario, sim)
}

fn column(sim: &Simulation, name: &str) -> Vec<f64> {
    sim.recording.column(name).expect("known signal")
}

#[test]
fn energy_balance_of_the_default_run_closes_within_its_bar() {
    let sim = run(&[]);
    let e = sim.energy;
    assert!(e.from_line > 1.0e7, "the run draws energy: {e:?}");
    assert!(e.creep_losses > 0.0 && e.gear_losses > 0.0 && e.circuit_losses > 0.0);
    let residual = e.relative_residual();
    assert!(
        residual.abs() < ENERGY_BALANCE_BAR,
        "residual {residual:e}: {e:?}"
    );
    assert!(
        e.creep_losses / e.from_line > 10.0 * ENERGY_BALANCE_BAR,
        "the bar would catch a missing creep loss: {e:?}"
    );
}

#[test]
fn energy_balance_closes_with_drawbar_gradient_curve_rigid_drive_and_supply_resistance() {
    // The longitudinal model's accounts: its curve resistance is Röckl's (the multibody
    // vehicle's comes out of the contact forces, in R = 400 m on its flanges).
    let sim = run_longitudinal(&[
        "line.supply_resistance_ohm=0.3",
        "train.coupling=drawbar",
        "drive.flexible=false",
        "track.segments=[{length_m = 300.0, gradient_permille = 5.0}, {length_m = 5000.0, gradient_permille = -2.0, curve_radius_m = 400.0}]",
        "simulation.duration_s=60",
    ]);
    let e = sim.energy;
    assert!(
        e.gradient_work != 0.0 && e.curve_resistance_work > 0.0,
        "{e:?}"
    );
    assert!(sim
        .events
        .iter()
        .any(|ev| ev.kind == EventKind::TrackSegment));
    assert!(e.relative_residual().abs() < ENERGY_BALANCE_BAR, "{e:?}");
}

#[test]
fn automatic_start_never_exceeds_the_overload_setting() {
    let sim = run(&[]);
    let overload = 600.0;
    let peak = column(&sim, "I_t")
        .iter()
        .chain(column(&sim, "I_t34").iter())
        .fold(0.0_f64, |m, v| m.max(v.abs()));
    assert!(peak < overload, "peak {peak} A");
    assert!(
        peak > 300.0,
        "the start is current-limited near the notching current: {peak} A"
    );
    assert!(sim.events.iter().all(|e| e.kind != EventKind::OverloadTrip));
    // It went through series, the transition, series-parallel and field weakening.
    let grouping = column(&sim, "grouping");
    assert!(grouping.contains(&1.0) && grouping.contains(&2.0));
    assert!(column(&sim, "field_step").iter().any(|&f| f > 0.0));
}

#[test]
fn grouping_transition_keeps_the_current_within_the_relay_limits() {
    let sim = run(&[]);
    let t = column(&sim, "t");
    let grouping = column(&sim, "grouping");
    let current = column(&sim, "I_t");
    let k = grouping
        .iter()
        .position(|&g| g == 2.0)
        .expect("a transition happens");
    // The two seconds after the transition: no overload, and the motors keep pulling.
    let window: Vec<f64> = (k..current.len())
        .take_while(|&i| t[i] < t[k] + 2.0)
        .map(|i| current[i])
        .collect();
    assert!(window.iter().all(|&i| i > 0.0 && i < 600.0), "{window:?}");
}

#[test]
fn overload_relay_trips_the_controller_and_the_run_records_it() {
    // Notching up to 590 A every 0.3 s with a 600 A relay: a notch overshoots the relay.
    let sim = run(&[
        "control.automatic.notching_current_a=590",
        "control.automatic.min_dwell_s=0.3",
        "simulation.duration_s=40",
    ]);
    let trip = sim
        .events
        .iter()
        .find(|e| e.kind == EventKind::OverloadTrip)
        .expect("a trip");
    assert_eq!(trip.controller.position, 0);
    let t = column(&sim, "t");
    let position = column(&sim, "position");
    let after: Vec<f64> = t
        .iter()
        .zip(&position)
        .filter(|(ts, _)| **ts > trip.t)
        .map(|(_, p)| *p)
        .collect();
    assert!(after.iter().all(|&p| p == 0.0));
}

#[test]
fn ideal_adhesion_and_dry_polach_agree_while_no_wheel_slips() {
    // Ideal adhesion exists for the longitudinal vehicle only (the multibody one creeps).
    let polach = run_longitudinal(&[]);
    let ideal = run_longitudinal(&["adhesion.model=ideal"]);
    let (vp, vi) = (column(&polach, "speed"), column(&ideal, "speed"));
    let creep = column(&polach, "s_1");
    assert!(
        creep.iter().all(|s| s.abs() < 0.02),
        "no slip on a dry rail"
    );
    for k in (0..vp.len()).step_by(20) {
        if vi[k] > 5.0 {
            assert!(
                (vp[k] - vi[k]).abs() < 0.01 * vi[k],
                "row {k}: {} vs {}",
                vp[k],
                vi[k]
            );
        }
    }
}

#[test]
fn wet_rail_with_a_high_start_up_current_makes_the_wheels_slip() {
    // The longitudinal vehicle, whose axles carry equal loads: with the multibody vehicle's
    // load transfer the leading wheelset creeps to 0.09 at these settings on the dry rail too.
    let longitudinal = ["vehicle.model=longitudinal".to_string()];
    let (scenario, sim) = run_file_with(
        include_str!("../../../scenarios/wet_rail_wheel_slip.toml"),
        &longitudinal,
    );
    let peak_creep = column(&sim, "s_1")
        .iter()
        .fold(0.0_f64, |m, s| m.max(s.abs()));
    assert!(
        peak_creep > 0.05,
        "the wheels slip: peak creepage {peak_creep}"
    );
    let summary = Summary::of(&scenario.name, scenario.simulation.duration_s, &sim);
    assert!(summary.peak_wheel_creepage >= peak_creep);
    // The same start on a dry rail does not slip.
    let dry = run_longitudinal(&[
        "control.automatic.notching_current_a=700",
        "control.overload_current_a=750",
        "control.automatic.min_dwell_s=0.3",
        "simulation.duration_s=40",
    ]);
    let dry_creep = column(&dry, "s_1")
        .iter()
        .fold(0.0_f64, |m, s| m.max(s.abs()));
    assert!(dry_creep < 0.02, "dry rail: {dry_creep}");
}

#[test]
fn on_a_wet_rail_the_leading_wheelset_of_each_bogie_slips_first() {
    // The multibody vehicle (the default): the start-up unloads the leading axle of each bogie,
    // so its wheelset is the first of the bogie to slip.
    let (_, sim) = run_file(include_str!("../../../scenarios/wet_rail_wheel_slip.toml"));
    let t = column(&sim, "t");
    let slips_at = |k: usize| {
        column(&sim, &format!("s_{k}"))
            .iter()
            .position(|s| s.abs() > 0.05)
            .map_or(f64::INFINITY, |i| t[i])
    };
    let (first, second, third, fourth) = (slips_at(1), slips_at(2), slips_at(3), slips_at(4));
    assert!(
        first.is_finite() && third.is_finite(),
        "{first} s, {third} s"
    );
    assert!(first < second, "bogie 1: {first} s against {second} s");
    assert!(third < fourth, "bogie 2: {third} s against {fourth} s");
}

#[test]
fn drawbar_gradient_and_curve_example_closes_its_energy_balance() {
    let (_, sim) = run_file(include_str!(
        "../../../scenarios/drawbar_gradient_curve.toml"
    ));
    let e = sim.energy;
    assert!(
        e.gradient_work > 0.0 && e.curve_resistance_work > 0.0,
        "{e:?}"
    );
    assert_eq!(
        sim.events
            .iter()
            .filter(|ev| ev.kind == EventKind::TrackSegment)
            .count(),
        2
    );
    assert!(column(&sim, "F_drawbar").iter().any(|&f| f > 10.0e3));
    assert!(e.relative_residual().abs() < ENERGY_BALANCE_BAR, "{e:?}");
}

#[test]
fn along_clothoid_transitions_the_curve_work_is_the_integral_of_roeckl_over_chainage() {
    let (scenario, sim) = run_file(include_str!("../../../scenarios/curve_transition.toml"));
    // Curvature linear from 0 to 1/R over L: R(t) = A/t with A = R·L, and Röckl's wide branch
    // 0.65/(R − 55) integrates to 0.65·(−L/55 − A/55²·ln(1 − 55·L/A)) along each transition.
    let (r, l, curve): (f64, f64, f64) = (600.0, 100.0, 300.0);
    let a = r * l;
    let transition = 0.65 * (-l / 55.0 - a / 3025.0 * (1.0 - 55.0 * l / a).ln());
    let per_weight = 2.0 * transition + curve * 0.65 / (r - 55.0);
    let mass = (scenario.locomotive.mass_t + scenario.train.mass_t) * 1000.0;
    let expected = mass * tractive::track::GRAVITY * per_weight;
    let travelled = sim.end.position - sim.start_position;
    assert!(
        travelled > 700.0,
        "the train passes the whole curve: {travelled} m"
    );
    let got = sim.energy.curve_resistance_work;
    // The resistance fades in below 0.01 m/s only (tanh), long before the curve.
    assert!(
        (got / expected - 1.0).abs() < 1e-3,
        "{got} J against {expected} J"
    );
    assert!(
        !sim.events
            .iter()
            .any(|ev| ev.kind == EventKind::TrackSegment),
        "nothing jumps along the transitions"
    );
    let e = sim.energy;
    assert!(e.relative_residual().abs() < ENERGY_BALANCE_BAR, "{e:?}");
}

#[test]
fn tractive_effort_stays_below_the_published_maximum() {
    let sim = run(&[]);
    let peak = column(&sim, "F_t").iter().fold(0.0_f64, |m, &f| m.max(f));
    assert!(peak < 280.0e3, "peak {peak} N");
    assert!(peak > 100.0e3, "a real start-up: {peak} N");
}

#[test]
fn faster_resistance_control_gives_more_torque_and_reaches_40_kmh_sooner() {
    let (_, slow) = run_file(include_str!("../../../scenarios/paper_slow_control.toml"));
    let (_, fast) = run_file(include_str!("../../../scenarios/paper_fast_control.toml"));
    let peak = |s: &Simulation, n: &str| column(s, n).iter().fold(0.0_f64, |m, &v| m.max(v));
    assert!(peak(&fast, "M_e1") > peak(&slow, "M_e1"));
    assert!(peak(&fast, "F_t") > peak(&slow, "F_t"));
    let t40 = |s: &Simulation| {
        Summary::of("", 0.0, s)
            .time_to_40_kmh_s
            .expect("reaches 40 km/h")
    };
    assert!(t40(&fast) < t40(&slow), "{} vs {}", t40(&fast), t40(&slow));
}

#[test]
fn the_same_scenario_gives_bit_identical_output() {
    let a = run(&["simulation.duration_s=20"]);
    let b = run(&["simulation.duration_s=20"]);
    assert_eq!(a.recording, b.recording);
}

#[test]
fn tractive_effort_at_600_a_series_full_field_no_resistance_is_the_derived_272_kn() {
    use tractive::control::{ControllerState, PositionTable};
    use tractive::electric::circuit;
    use tractive::sim::System;
    // A train of the heaviest plausible mass keeps the acceleration negligible, so the effort
    // is the steady one.
    // The longitudinal vehicle: ideal adhesion and the one body whose effort the 272 kN is.
    let overrides = [
        "vehicle.model=longitudinal",
        "adhesion.model=ideal",
        "drive.flexible=false",
        "train.mass_t=1e5",
    ]
    .map(String::from);
    let scenario = Scenario::from_sources(None, &overrides).unwrap();
    let params = scenario.circuit_params().unwrap();
    let mut system = System::from_scenario(&scenario).unwrap();
    let table = PositionTable::from_scenario(&scenario.circuit);
    let setting = table
        .setting(ControllerState {
            position: 28,
            field_step: 0,
        })
        .unwrap();
    assert_eq!(setting.starting_resistance, 0.0);
    // Find the speed at which the steady main current is 600 A (bisection on the wheel speed).
    let r = scenario.locomotive.wheel_diameter_m / 2.0;
    let gear = scenario.drive.gear_ratio;
    let current_at = |v: f64| {
        let omega = gear * v / r;
        circuit::steady_state(&params, &setting, &[omega; 4])
            .unwrap()
            .armature[0]
    };
    let (mut lo, mut hi) = (0.1, 40.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if current_at(mid) > 600.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    let v = 0.5 * (lo + hi);
    let currents = circuit::steady_state(&params, &setting, &[gear * v / r; 4]).unwrap();
    let mut y = system.initial_state();
    system.switch_circuit(&mut y, Some(setting));
    let layout = system.layout();
    let at = |name: &str| layout.find(name).expect("state");
    for (g, label) in ["12", "34"].iter().enumerate() {
        y[at(&format!("I_a{label}"))] = currents.armature[g];
        y[at(&format!("I_sz{label}"))] = currents.field[g];
    }
    y[at("v")] = v;
    let mut dy = vec![0.0; y.len()];
    system.evaluate(&y, &mut dy);
    let effort_kn: f64 = system
        .ports()
        .wheelsets
        .iter()
        .map(|w| w.contact_force)
        .sum::<f64>()
        / 1000.0;
    assert!(
        (effort_kn / 272.0 - 1.0).abs() < 0.03,
        "{effort_kn} kN at {} km/h",
        v * 3.6
    );
    assert!(
        effort_kn < 280.0,
        "the published maximum is not exceeded: {effort_kn} kN"
    );
    assert!(
        (v * 3.6 / 18.0 - 1.0).abs() < 0.03,
        "about 18 km/h: {}",
        v * 3.6
    );
}

/// Solver work of the default start-up on the longitudinal model, pinned in a ±5 % band: a
/// performance regression (or a model change that makes the problem harder) shows here as a
/// changed count.
#[test]
fn default_run_solver_work_is_pinned() {
    let stats = run_longitudinal(&[]).stats;
    assert!((2537..=2805).contains(&stats.steps), "{stats:?}");
    assert!(stats.rejected_steps <= 480, "{stats:?}");
    assert!(
        (553..=611).contains(&stats.jacobian_evaluations),
        "{stats:?}"
    );
}

/// The same start-up with diffsol's BDF (builds with `--features diffsol`): the same physics to
/// the solvers' tolerance, and the work each needs, printed for the record.
#[cfg(feature = "diffsol")]
#[test]
fn bdf_and_ros34pw2_agree_on_the_default_start_up() {
    // The longitudinal start-up, whose solver work the README compares.
    let ours = run_longitudinal(&[]);
    let bdf = run_longitudinal(&["simulation.solver=bdf"]);
    let speed = |s: &Simulation| {
        let v = column(s, "speed");
        v[v.len() - 1]
    };
    let relative = |a: f64, b: f64| (a - b).abs() / b.abs();
    assert!(
        relative(speed(&bdf), speed(&ours)) < 1e-3,
        "{} vs {} km/h",
        speed(&bdf),
        speed(&ours)
    );
    assert!(relative(bdf.energy.from_line, ours.energy.from_line) < 1e-3);
    assert_eq!(
        bdf.events
            .iter()
            .filter(|e| e.kind == EventKind::Notch)
            .count(),
        ours.events
            .iter()
            .filter(|e| e.kind == EventKind::Notch)
            .count()
    );
    println!("ROS34PW2 {:?}\nBDF      {:?}", ours.stats, bdf.stats);
}
