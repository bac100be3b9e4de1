//! The Manchester benchmark coach (a vehicle without motors) held at its speed: weight,
//! symmetry and the energy balance with the holding force's and the rails' work.

#[path = "support/curve_entry.rs"]
mod curve_entry;
use curve_entry::curve_entry;
use tractive::scenario::Scenario;
use tractive::sim::summary::Summary;
use tractive::sim::{simulate, Simulation};
use tractive::track::GRAVITY;

/// The shipped coach scenario, run for `seconds`; on smooth rails when `smooth`.
fn coach(seconds: f64, smooth: bool) -> Simulation {
    let text = include_str!("../../../scenarios/coach_mbench_straight.toml");
    let duration = format!("simulation.duration_s={seconds}");
    let mut s = Scenario::from_sources(
        Some(("coach_mbench_straight.toml".into(), text)),
        &[duration],
    )
    .expect("valid");
    if smooth {
        s.track.irregularities = None;
    }
    simulate(&s, &mut |_| {}).expect("runs")
}

fn column(sim: &Simulation, name: &str) -> Vec<f64> {
    sim.recording
        .column(name)
        .unwrap_or_else(|| panic!("signal {name}"))
}

#[test]
fn held_on_smooth_straight_track_the_coach_carries_its_weight_evenly_and_stays_centred() {
    let sim = coach(2.0, true);
    assert!(sim.findings.problems.is_empty(), "{:?}", sim.findings);
    // Carbody 32 t, two frames of 2.615 t, four wheelsets of 1.813 t [pub].
    let weight = (32.0 + 2.0 * 2.615 + 4.0 * 1.813) * 1000.0 * GRAVITY;
    let last = |name: &str| *column(&sim, name).last().unwrap();
    let mut total = 0.0;
    for j in 1..=4 {
        let (left, right) = (last(&format!("Q_{j}L")), last(&format!("Q_{j}R")));
        assert!(
            (left - right).abs() < 1e-6 * left,
            "wheelset {j}: {left} / {right}"
        );
        // Fore and aft alike: the holding force and the running resistance act together at
        // the carbody's centre, so only the wheels' rolling loss pitches the coach.
        assert!(
            (left / (weight / 8.0) - 1.0).abs() < 1e-3,
            "wheelset {j}: Q = {left:.1} N against W/8 = {:.1} N",
            weight / 8.0
        );
        assert!(column(&sim, &format!("y_w{j}"))
            .iter()
            .all(|y| y.abs() < 1e-6));
        total += left + right;
    }
    assert!(
        (total / weight - 1.0).abs() < 1e-6,
        "Σ Q = {total} N, W = {weight} N"
    );
    assert!(column(&sim, "speed")
        .iter()
        .all(|v| (v - 160.0).abs() < 1e-9));
    let e = &sim.energy;
    assert_eq!(e.from_line, 0.0);
    assert!(e.holding_work > 0.0);
    assert!(e.relative_residual().abs() < 1e-5, "{e:?}");
}

#[test]
fn on_irregular_track_the_held_coach_balances_the_holding_and_the_rails_work() {
    let sim = coach(2.0, false);
    assert!(sim.findings.problems.is_empty(), "{:?}", sim.findings);
    let e = &sim.energy;
    // The rails moving under the wheels put in work the suspension dampers take out.
    assert!(e.track_work.abs() > 1e-3 * e.holding_work, "{e:?}");
    assert!(e.damping_losses > 0.0);
    let lateral = column(&sim, "F_y1L");
    assert!(lateral.iter().any(|f| f.abs() > 100.0), "no lateral force");
    let summary = Summary::of("coach", 2.0, &sim);
    assert_eq!(summary.top_speed_kmh, None);
    assert_eq!(summary.time_to_40_kmh_s, None);
    assert!(summary.time_at_position_s.is_empty());
    assert_eq!(summary.peak_main_current_a, 0.0);
    assert!(summary.energy_balance.holding_mj > 0.0);
}

/// The coach held at `kmh` for `seconds` through a 40 m clothoid with its cant ramp into
/// R300 with 100 mm of cant, `settings` set on top.
fn coach_in_r300(kmh: f64, seconds: f64, settings: &[&str]) -> Simulation {
    let text = include_str!("../../../scenarios/coach_mbench_straight.toml");
    let vehicle = &text[..text.find("[[track.segments]]").expect("a track")];
    let curve = curve_entry(50.0, 40.0, 300.0, 100.0);
    let mut set = vec![
        format!("vehicle.held_speed_kmh={kmh}"),
        format!("simulation.duration_s={seconds}"),
    ];
    set.extend(settings.iter().map(|s| s.to_string()));
    let s = Scenario::from_sources(
        Some(("r300.toml".into(), &format!("{vehicle}{curve}"))),
        &set,
    )
    .expect("valid");
    simulate(&s, &mut |_| {}).expect("runs")
}

#[test]
fn past_the_fold_the_tables_flange_patches_carry_the_coach_as_the_online_search_does() {
    // The shipped scenario: 110 km/h into R300 with 100 mm of cant, 2.1 m/s² uncompensated,
    // the leading wheelsets pressed past the fold of the rigid contact of S1002 on UIC60 1:40
    // (6.30 mm for the coach's wheels). The table carries each leading outer wheel on its
    // semi-Hertzian flange patches there; the online search puts every wheel on such patches.
    // Both carry the flanges below Nadal's limit, the holding work pays for the creep and the
    // rails' lift within the run's own 1e-3, and they agree.
    let text = include_str!("../../../scenarios/coach_mbench_r300.toml");
    let run = |set: &[&str]| {
        let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
        let s = Scenario::from_sources(Some(("coach_mbench_r300.toml".into(), text)), &set)
            .expect("valid");
        simulate(&s, &mut |_| {}).expect("runs")
    };
    let table = run(&[]);
    let online = run(&[
        "vehicle.multibody.contact_search=online",
        "vehicle.multibody.contact_normal=semi_hertzian",
    ]);
    let mut flange_means = Vec::new();
    for sim in [&table, &online] {
        assert_eq!(sim.end_time, 12.0);
        assert!(
            sim.findings.problems.is_empty(),
            "{:?}",
            sim.findings.problems
        );
        for j in [1, 3] {
            let flange = column(sim, &format!("N_flange_{j}R"));
            let last_second = &flange[flange.len() - 100..];
            assert!(
                last_second.iter().all(|&n| n > 30e3),
                "wheelset {j}: flange normal force down to {:.0} N",
                last_second
                    .iter()
                    .fold(f64::INFINITY, |m: f64, n| m.min(*n))
            );
            flange_means.push(last_second.iter().sum::<f64>() / last_second.len() as f64);
        }
        let climb = Summary::of("coach", 12.0, sim).peak_flange_climb_ratio;
        assert!(climb > 0.0 && climb < 1.0, "Y/Q over Nadal's limit {climb}");
        let residual = sim.energy.relative_residual();
        assert!(residual.abs() < 1e-3, "{residual:.2e}: {:?}", sim.energy);
    }
    // The leading outer flanges' mean normal forces over the last second, and the peak Y/Q,
    // agree within 1 %: every wheel from the onset of its tread and root contact on rides on
    // the same patches as online, the others on their table points (measured: 0.02 % and
    // 0.002 % in flange force, 0.2 % in Y/Q; 0.06 %, 4.2 % and 0.1 % while the patches took
    // over only short of the fold).
    for j in 0..2 {
        let (a, b) = (flange_means[j], flange_means[j + 2]);
        println!(
            "wheelset {}: flange {a:.0} N on the table, {b:.0} N online",
            2 * j + 1
        );
        assert!(
            (a / b - 1.0).abs() < 0.01,
            "flange {a:.0} N on the table, {b:.0} N online"
        );
    }
    let climb = |sim: &Simulation| Summary::of("coach", 12.0, sim).peak_flange_climb_ratio;
    let (a, b) = (climb(&table), climb(&online));
    println!("Y/Q over Nadal's limit {a:.3} on the table, {b:.3} online");
    assert!(
        (a / b - 1.0).abs() < 0.01,
        "Y/Q ratio {a:.3} on the table, {b:.3} online"
    );
}

#[test]
fn where_the_solver_fails_the_run_stops_with_its_results_so_far() {
    // Online Hertz points lose the solver its step in the flange root (README: not yet for
    // curves): at 200 km/h into R300 the step underflows after 0.88 s. The run ends there,
    // with its time series up to that point and the failure named among its problems.
    let sim = coach_in_r300(
        200.0,
        3.0,
        &[
            "vehicle.multibody.contact_search=online",
            "vehicle.multibody.contact_normal=hertz",
        ],
    );
    let stop = sim
        .solver_stop
        .as_ref()
        .expect("the solver stopped the run");
    assert!(stop.is_during_run(), "{stop}");
    assert!(sim.end_time > 0.5 && sim.end_time < 3.0, "{}", sim.end_time);
    let problem = sim.findings.problems.join("; ");
    assert!(problem.contains("the solver failed at t = "), "{problem}");
    assert!(
        problem.contains("its results end at that point"),
        "{problem}"
    );
    let t = column(&sim, "t");
    assert!(*t.last().unwrap() > 0.5 && *t.last().unwrap() <= sim.end_time);
}
