//! The EU07 start-up with the multibody vehicle on straight track: against the longitudinal
//! model, left–right symmetry, the whole vehicle's pitch balance and the energy balance.

use std::sync::OnceLock;

#[path = "support/curve_entry.rs"]
mod curve_entry;
use curve_entry::curve_entry;

use tractive::scenario::{MountingChoice, Scenario, VehicleModel};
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
fn in_a_steady_pull_the_axle_loads_balance_the_pitch_moments() {
    axle_loads_balance_the_pitch_moments(&runs().0, &scenario());
}

#[test]
fn with_frame_mounted_motors_the_axle_loads_balance_the_pitch_moments() {
    // The whole motor rides on the frame and its reaction goes into the frame alone: the
    // bodies' masses and heights change, the balance of the whole vehicle must still hold.
    let mut s = scenario();
    let m = s.vehicle.multibody.as_mut().unwrap();
    m.motor_mounting = MountingChoice::Frame;
    let run = simulate(&s, &mut |_| {}).expect("runs");
    axle_loads_balance_the_pitch_moments(&run, &s);
}

/// In the steady pull after the last notch, the moments of the axle loads about the rail
/// plane balance those of the weights, the pull, the resistance and the inertia, within 2 %.
fn axle_loads_balance_the_pitch_moments(multibody: &Simulation, s: &Scenario) {
    let m = s.vehicle.multibody.as_ref().unwrap();
    let (half_pivot, half_base) = (0.5 * m.pivot_distance_m, 0.5 * m.bogie_wheelbase_m);
    let axles = [
        half_pivot + half_base,
        half_pivot - half_base,
        half_base - half_pivot,
        -half_pivot - half_base,
    ];
    let radius = s.locomotive.wheel_diameter_m / 2.0;
    let (frame_mass, wheelset_mass, motor_mass) = (
        1000.0 * m.bogie_frame.mass_t,
        1000.0 * m.wheelset.mass_t,
        1000.0 * m.motor_mass_t,
    );
    // Σ m h of the bodies: carbody, two frames, four wheelsets and four motors.
    let heights = 1000.0 * m.carbody.mass_t * m.carbody.cog_height_m
        + 2.0 * frame_mass * m.bogie_frame.cog_height_m
        + 4.0 * wheelset_mass * radius
        + 4.0 * motor_mass * m.motor.cog_height_m;
    let r = &s.train.resistance;
    let resistance = |kmh: f64| {
        (r.a_n_per_t + r.b_n_per_t_per_kmh * kmh + r.c_n_per_t_per_kmh2 * kmh * kmh)
            * s.locomotive.mass_t
    };
    let t = column(multibody, "t");
    let (a, pull, speed) = (
        column(multibody, "a"),
        column(multibody, "F_drawbar"),
        column(multibody, "speed"),
    );
    let shift =
        |name: &str| -> Vec<f64> { column(multibody, name).iter().map(|x| x * 1e-3).collect() };
    let frames = [shift("bogie1_x"), shift("bogie2_x")];
    let wheelsets: Vec<Vec<f64>> = (1..=4).map(|j| shift(&format!("dx_w{j}"))).collect();
    let motor_shifts: Vec<Vec<f64>> = (1..=4).map(|j| shift(&format!("motor{j}_x"))).collect();
    let q: Vec<Vec<f64>> = (1..=4)
        .map(|j| {
            let (l, r) = (
                column(multibody, &format!("Q_{j}L")),
                column(multibody, &format!("Q_{j}R")),
            );
            l.iter().zip(&r).map(|(l, r)| l + r).collect()
        })
        .collect();
    // After the last notch the pull changes slowly: the bodies do not pitch.
    let steady: Vec<usize> = (0..t.len())
        .filter(|&i| t[i] > 75.0 && i % 20 == 0)
        .collect();
    assert!(steady.len() > 20);
    for i in steady {
        // Whole vehicle about the rail plane: Σ x·Q = Σ m g x − P h_c − R h_cb − Σ m a h − Σ I_y ω̇,
        // the rail's longitudinal forces acting in the rail plane, the weights and the axle
        // loads where the bodies and axles now are.
        // The weights' moments from where the bodies moved (at their nominal places they
        // cancel: the motors too hang symmetrically, each towards its bogie's centre).
        let moved: f64 = frames.iter().map(|f| frame_mass * f[i]).sum::<f64>()
            + wheelsets.iter().map(|w| wheelset_mass * w[i]).sum::<f64>()
            + motor_shifts.iter().map(|w| motor_mass * w[i]).sum::<f64>();
        let spin = 4.0 * m.wheelset.inertia_kgm2[1] * a[i] / radius;
        let expected = GRAVITY * moved
            - pull[i] * m.coupler_height_m
            - resistance(speed[i]) * m.carbody.cog_height_m
            - a[i] * heights
            - spin;
        let moment: f64 = (0..4).map(|k| (axles[k] + wheelsets[k][i]) * q[k][i]).sum();
        assert!(
            (moment / expected - 1.0).abs() < 0.02,
            "t {:.1} s: Σ x·Q = {moment:.0} N·m, balance {expected:.0} N·m",
            t[i]
        );
    }
}

#[test]
fn in_a_steady_pull_each_motors_nose_carries_its_torque_reaction() {
    // A nose-suspended motor pivots on its axle: about the axle, the change of its nose's
    // force balances its reaction −T, ΔF = T/l (l the nose's distance ahead of the axle),
    // which stretches the nose's hanger by T/(k_n l).
    let (multibody, _) = runs();
    let s = scenario();
    let m = s.vehicle.multibody.as_ref().unwrap();
    assert_eq!(m.motor_mounting, MountingChoice::Nose);
    let (half_pivot, half_base) = (0.5 * m.pivot_distance_m, 0.5 * m.bogie_wheelbase_m);
    let t = column(multibody, "t");
    for j in 1..=4 {
        let (bogie, centre) = if j <= 2 {
            (1, half_pivot)
        } else {
            (2, -half_pivot)
        };
        let axle = centre + if j % 2 == 1 { half_base } else { -half_base };
        let towards = if axle > centre { -1.0 } else { 1.0 };
        let lever = towards * m.nose_arm_m;
        let (nose, motor) = (axle + lever, axle + towards * m.motor.cog_offset_m);
        let (motor_z, motor_pitch) = (
            column(multibody, &format!("motor{j}_z")),
            column(multibody, &format!("motor{j}_pitch")),
        );
        let (frame_z, frame_pitch) = (
            column(multibody, &format!("bogie{bogie}_z")),
            column(multibody, &format!("bogie{bogie}_pitch")),
        );
        let torque = column(multibody, &format!("T_s{j}"));
        let steady = (0..t.len()).filter(|&i| t[i] > 75.0 && i % 20 == 0);
        for i in steady {
            // Heights of the nose's two ends (mm, mrad → m); pitch lowers points ahead.
            let on_motor = motor_z[i] - motor_pitch[i] * (nose - motor);
            let on_frame = frame_z[i] - frame_pitch[i] * (nose - centre);
            let stretch = 1e-3 * (on_motor - on_frame);
            let expected = torque[i] / (m.motor.nose_stiffness_n_per_m * lever);
            assert!(
                (stretch / expected - 1.0).abs() < 0.02,
                "motor {j} at {:.1} s: nose stretched {:.3} mm, T/(k l) = {:.3} mm",
                t[i],
                stretch * 1e3,
                expected * 1e3
            );
        }
    }
}

#[test]
fn the_3d_start_up_closes_its_energy_balance() {
    let (multibody, _) = runs();
    let residual = multibody.energy.relative_residual();
    assert!(residual.abs() < 1e-4, "{:?}", multibody.energy);
}

#[test]
fn in_its_first_second_the_start_up_pays_for_its_motors_turning_housings() {
    // While the axle loads shift, the frames pitch and move on the primary springs, and the
    // motors' housings turn with them: their reactions do work, −T β̇_h, which the motors pay
    // by turning their axles at ω_w − β̇_h relative to their housings. Taken at ω_w, that work
    // came from nowhere: −1.3e-3 of the first second's 0.42 MJ, and at a gear ratio of 5.5 it
    // fed a spurious vibration that made the wheels slip.
    for mounting in [MountingChoice::Nose, MountingChoice::Frame] {
        let mut s = scenario();
        s.simulation.duration_s = 1.0;
        s.vehicle.multibody.as_mut().unwrap().motor_mounting = mounting;
        let e = simulate(&s, &mut |_| {}).expect("runs").energy;
        assert!(e.relative_residual().abs() < 1e-4, "{mounting:?}: {:?}", e);
    }
}

fn ready(text: &str, name: &str) -> Simulation {
    let s = Scenario::from_sources(Some((name.into(), text)), &[]).expect("valid");
    simulate(&s, &mut |_| {}).expect("runs")
}

#[test]
fn through_a_canted_curve_the_leading_wheelset_runs_out_and_comes_back() {
    let sim = ready(
        include_str!("../../../scenarios/eu07_3d_curve.toml"),
        "eu07_3d_curve.toml",
    );
    let (x, y) = (column(&sim, "x_w1"), column(&sim, "y_w1"));
    let at = |chainage: f64| {
        let i = x.iter().position(|&x| x >= chainage).expect("reached");
        y[i]
    };
    // In the curve (left hand, 360 m to 1160 m) the leading wheelset runs towards the outer
    // (right) rail; on the straights before and after it runs centred.
    assert!(at(250.0).abs() < 1e-3, "before the curve: {} mm", at(250.0));
    assert!(at(700.0) < -2.0, "in the curve: {} mm", at(700.0));
    assert!(at(1400.0).abs() < 0.1, "after the curve: {} mm", at(1400.0));
    // The rails push the wheelset inwards: the outer (right) wheel's lateral force is to the left.
    let fy = column(&sim, "F_y1R");
    let i = x.iter().position(|&x| x >= 700.0).unwrap();
    assert!(fy[i] > 1e3, "F_y1R = {} N", fy[i]);
    assert!(
        sim.energy.relative_residual().abs() < 5e-3,
        "{:?}",
        sim.energy
    );
}

#[test]
fn held_at_speed_into_a_canted_curve_the_holding_work_pays_for_the_creep_and_the_resistance() {
    // At 60 km/h through a 40 m clothoid with its cant ramp into R1000 with 60 mm of cant, the
    // only energy put in is the holding force's, a few hundred kJ over 8 s; it goes to running
    // resistance and to creep (some 5 kW in the curve, the leading wheelsets 5.1 mm out, on
    // tread and flange root). The balance closes to 1e-4 of it: the normal forces do no work
    // on the yawed wheelsets, the spin takes the rails' torque about the axle, the energy is
    // counted in absolute velocities (before those three: 2.8e-2), and along the cant ramp
    // the rails' rising and falling heads lean their normal forces back (without that: 5e-4).
    // On their table points alone the leading wheels closed it to 5e-6; on the semi-Hertzian
    // patches that carry them now it is 3.1e-5 (fully online 8.4e-5), wandering within ±20 J
    // over 4, 8 and 16 s (−1.1e-4, −3.1e-5, +1.4e-5) without drifting: where tread and root
    // share one patch its normal forces have no potential, and a closed cycle of ±0.1 mm by
    // ±0.04 mm gives 0.44 J (test `semi_hertzian_normal_forces_do_no_work_around_a_cycle_…`
    // in the library).
    let text = "\
name = \"EU07 held at 60 km/h into a canted curve\"
[simulation]
duration_s = 8.0
[vehicle]
model = \"multibody\"
held_speed_kmh = 60.0
"
    .to_string()
        + &curve_entry(20.0, 40.0, 1000.0, 60.0);
    let sim = ready(&text, "held_curve.toml");
    let e = &sim.energy;
    assert!(e.creep_losses > 1e4, "{e:?}");
    assert!(
        e.relative_residual().abs() < 1e-4,
        "residual {:.2e}: {e:?}",
        e.relative_residual()
    );
    assert!(
        sim.findings.problems.is_empty(),
        "{:?}",
        sim.findings.problems
    );
}

#[test]
fn on_irregular_track_the_wheelsets_follow_the_rails_and_the_energy_balance_holds() {
    let sim = ready(
        include_str!("../../../scenarios/eu07_3d_irregular.toml"),
        "eu07_3d_irregular.toml",
    );
    let y = column(&sim, "y_w1");
    let spread = y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(spread > 0.5, "largest lateral displacement {spread} mm");
    let (left, right) = (column(&sim, "Q_1L"), column(&sim, "Q_1R"));
    assert!(left.iter().zip(&right).any(|(l, r)| (l - r).abs() > 1e3));
    assert!(
        sim.energy.relative_residual().abs() < 5e-3,
        "{:?}",
        sim.energy
    );
}

#[test]
fn a_wheelset_at_the_edge_of_its_contact_table_stops_the_run_and_says_why() {
    // A table of ±4 mm: in the curve the leading wheelset runs out beyond it.
    let text = include_str!("../../../scenarios/eu07_3d_curve.toml");
    let set = ["vehicle.multibody.contact_range_mm=4".to_string()];
    let s = Scenario::from_sources(Some(("eu07_3d_curve.toml".into(), text)), &set).expect("valid");
    let sim = simulate(&s, &mut |_| {}).expect("runs");
    assert!(
        sim.end_time < s.simulation.duration_s,
        "ran to {} s",
        sim.end_time
    );
    let problem = sim.findings.problems.join("; ");
    assert!(
        problem.contains(
            "wheelset 1 reached the edge of its contact table (4.0 mm from its rails' centre, \
             vehicle.multibody.contact_range_mm)"
        ),
        "{problem}"
    );
    // It stopped where the wheelset met the edge, with the results up to there.
    let y = column(&sim, "y_w1");
    assert!(
        y.last().unwrap().abs() > 3.5 && y.iter().all(|y| y.abs() <= 4.0 + 1e-6),
        "{:?}",
        y.last()
    );
}

#[test]
fn the_online_contact_search_gives_the_tables_start_up_on_straight_track() {
    // The first 8 s of the start-up (standing, then the first notches), with both searches.
    let run = |search: &str| {
        let set = [
            "simulation.duration_s=8".to_string(),
            format!("vehicle.multibody.contact_search=\"{search}\""),
        ];
        let text = include_str!("../../../scenarios/eu07_3d_straight.toml");
        let s = Scenario::from_sources(Some(("eu07_3d_straight.toml".into(), text)), &set)
            .expect("valid");
        simulate(&s, &mut |_| {}).expect("runs")
    };
    let (table, online) = (run("table"), run("online"));
    let last = |sim: &Simulation, name: &str| *column(sim, name).last().unwrap();
    let speed = last(&table, "speed");
    assert!(speed > 5.0, "{speed} km/h");
    assert!((last(&online, "speed") / speed - 1.0).abs() < 1e-3);
    for j in 1..=4 {
        let q = format!("Q_{j}L");
        let (a, b) = (last(&table, &q), last(&online, &q));
        assert!(
            (b / a - 1.0).abs() < 5e-3,
            "{q}: table {a:.0} N, online {b:.0} N"
        );
    }
}

/// The curve scenario with a lateral bump stop and a bogie restraint between carbody and bogies.
fn curve_with_stops(stop_curve: &str) -> Result<Scenario, tractive::scenario::ScenarioError> {
    let set = [
        "vehicle.multibody.lateral_bump_stop={ height_m = 0.8, free_play_mm = 2.0, curve_mm_n = "
            .to_string()
            + stop_curve
            + " }",
        "vehicle.multibody.bogie_restraint={ stiffness_nm_per_rad = [0.0, 0.0, 10500.0], damping_nm_s_per_rad = [0.0, 0.0, 50000.0] }".to_string(),
    ];
    let text = include_str!("../../../scenarios/eu07_3d_curve.toml");
    Scenario::from_sources(Some(("eu07_3d_curve.toml".into(), text)), &set)
}

#[test]
fn a_bump_stop_curve_that_does_not_rise_is_refused_with_its_path() {
    let error = curve_with_stops("[[4.0, 2000.0], [3.0, 20000.0]]").unwrap_err();
    let text = error.to_string();
    assert!(
        text.contains("vehicle.multibody.lateral_bump_stop.curve_mm_n[1][0]")
            && text.contains("must increase"),
        "{text}"
    );
    let error = curve_with_stops("[[1.0, 2000.0]]").unwrap_err().to_string();
    assert!(error.contains("curve_mm_n[0][0]"), "{error}");
}

#[test]
fn with_bump_stops_and_bogie_restraints_the_curve_run_changes_and_closes_its_energy_balance() {
    let plain = ready(
        include_str!("../../../scenarios/eu07_3d_curve.toml"),
        "eu07_3d_curve.toml",
    );
    let s = curve_with_stops("[[4.0, 2000.0], [8.0, 20000.0]]").expect("valid");
    let stopped = simulate(&s, &mut |_| {}).expect("runs");
    let (a, b) = (column(&plain, "carbody_y"), column(&stopped, "carbody_y"));
    let change = a
        .iter()
        .zip(&b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    assert!(
        change > 0.5,
        "largest change of the carbody's lateral displacement {change} mm"
    );
    assert!(
        stopped.energy.relative_residual().abs() < 5e-3,
        "{:?}",
        stopped.energy
    );
}

#[test]
fn in_r600_on_semi_hertzian_flange_patches_the_leading_wheelsets_run_on_their_flanges() {
    // The shipped scenario: the start-up into R = 600 m with 100 mm of cant, whose leading
    // wheelsets press past the fold of the rigid contact, where the table's points no longer
    // hold and each such wheel runs on the semi-Hertzian patches of an online search (the
    // same within 4 % in lateral force and 2 % in Y/Q as with every wheel searched online,
    // README). Through the curve's body the
    // leading wheelset of each bogie runs on its outer (right) flange, the trailing ones on
    // their treads; Y/Q stays below Nadal's limit and the energy balance closes.
    let sim = ready(
        include_str!("../../../scenarios/eu07_3d_r600.toml"),
        "eu07_3d_r600.toml",
    );
    assert!(
        sim.findings.problems.is_empty(),
        "{:?}",
        sim.findings.problems
    );
    let chainage = column(&sim, "x_w1");
    let inside: Vec<usize> = (0..chainage.len())
        .filter(|&i| (350.0..550.0).contains(&chainage[i]))
        .collect();
    assert!(inside.len() > 100, "{} samples in the curve", inside.len());
    for (j, leading) in [(1, true), (2, false), (3, true), (4, false)] {
        let flange = column(&sim, &format!("N_flange_{j}R"));
        let (low, high) = inside.iter().fold((f64::INFINITY, 0.0_f64), |(l, h), &i| {
            (l.min(flange[i]), h.max(flange[i]))
        });
        match leading {
            // 94 to 102 kN measured.
            true => assert!(low > 50e3, "wheelset {j}: flange force down to {low} N"),
            false => assert!(high == 0.0, "wheelset {j}: flange force up to {high} N"),
        }
    }
    // 0.37 measured.
    let climb = tractive::sim::summary::Summary::of("r600", 70.0, &sim).peak_flange_climb_ratio;
    assert!(climb > 0.0 && climb < 1.0, "Y/Q over Nadal's limit {climb}");
    let residual = sim.energy.relative_residual();
    assert!(residual.abs() < 1e-4, "{residual:.2e}: {:?}", sim.energy);
}
