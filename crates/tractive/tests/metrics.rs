//! The summary's metrics held against the run's own time series (sampled every 0.05 s) and
//! against hand arithmetic: each figure must agree with what the recorded signals show.

use tractive::scenario::Scenario;
use tractive::sim::summary::Summary;
use tractive::sim::{simulate, Simulation};

fn run(overrides: &[&str]) -> (Simulation, Summary) {
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let scenario = Scenario::from_sources(None, &overrides).expect("valid scenario");
    let sim = simulate(&scenario, &mut |_| {}).expect("the run finishes");
    let summary = Summary::of(&scenario.name, scenario.simulation.duration_s, &sim);
    (sim, summary)
}

fn column(sim: &Simulation, name: &str) -> Vec<f64> {
    sim.recording
        .column(name)
        .unwrap_or_else(|| panic!("signal {name}"))
}

/// ∫ f dt by the trapezoidal rule over the samples up to time `until`.
fn integral(t: &[f64], f: &[f64], until: f64) -> f64 {
    t.windows(2)
        .zip(f.windows(2))
        .filter(|(t, _)| t[1] <= until)
        .map(|(t, f)| 0.5 * (f[0] + f[1]) * (t[1] - t[0]))
        .sum()
}

fn close(got: f64, want: f64, relative: f64, what: &str) {
    assert!(
        (got - want).abs() <= relative * want.abs(),
        "{what}: {got} vs {want} from the time series"
    );
}

#[test]
fn the_default_start_up_metrics_agree_with_its_time_series() {
    let (sim, s) = run(&[]);
    let t = column(&sim, "t");
    let dt = t[1] - t[0];

    // RMS of the main current: the mean of I_t² over the samples.
    let current = column(&sim, "I_t");
    let squares: Vec<f64> = current.iter().map(|i| i * i).collect();
    let rms = (integral(&t, &squares, s.end_time_s) / s.end_time_s).sqrt();
    close(s.rms_main_current_a, rms, 0.01, "rms main current");

    // Distance to 80 and 100 km/h: ∫ v dt up to the time each speed is first reached.
    let speed: Vec<f64> = column(&sim, "speed").iter().map(|v| v / 3.6).collect();
    for (time, distance) in [
        (s.time_to_80_kmh_s, s.distance_to_80_kmh_m),
        (s.time_to_100_kmh_s, s.distance_to_100_kmh_m),
    ] {
        let (time, distance) = (time.unwrap(), distance.unwrap());
        let travelled = integral(&t, &speed, time);
        // The samples stop up to one interval short of the crossing.
        let last = speed[t.iter().rposition(|&ti| ti <= time).unwrap()];
        assert!(
            (distance - travelled).abs() <= last * dt + 1e-3 * distance,
            "{distance} m vs {travelled} m"
        );
    }
    assert!(s.distance_to_40_kmh_m.unwrap() < s.distance_to_60_kmh_m.unwrap());

    // Peak motor speed: the summary sees every sample and every solver step.
    let peak_sampled = (1..=4)
        .flat_map(|j| column(&sim, &format!("n_m{j}")))
        .fold(0.0, f64::max);
    assert!(s.peak_motor_speed_rpm >= peak_sampled);
    close(
        s.peak_motor_speed_rpm,
        peak_sampled,
        1e-3,
        "peak motor speed",
    );

    // Time on each position: the share of samples at it, within an interval at each end.
    let position = column(&sim, "position");
    let total: f64 = s.time_at_position_s.values().sum();
    close(total, s.end_time_s, 1e-12, "time on all positions");
    assert_eq!(s.time_at_position_s.len(), 44);
    for (key, &time) in &s.time_at_position_s {
        let p: f64 = key.parse().unwrap();
        let samples = position.iter().filter(|&&q| q == p).count() as f64;
        assert!(
            (samples * dt - time).abs() <= 2.0 * dt,
            "position {key}: {time} s vs {} s sampled",
            samples * dt
        );
    }

    // Energy per km and per tonne-km: the line's energy over the distance and 304 t.
    let per_km = s.energy_per_km_kwh.unwrap();
    close(
        per_km * 3.6 * s.final_distance_m / 1000.0,
        s.energy_from_line_mj,
        1e-12,
        "energy per km",
    );
    close(
        s.energy_per_tonne_km_wh.unwrap(),
        per_km * 1000.0 / 304.0,
        1e-12,
        "energy per tonne-km",
    );

    // The dry rail: micro-slip only.
    assert!(s.peak_wheel_creepage < s.slip_creepage);
    assert_eq!(s.slip_time_s, 0.0);
}

#[test]
fn slip_time_on_a_wet_rail_is_the_time_the_creepage_shows_above_the_threshold() {
    let (sim, s) = run(&[
        "simulation.duration_s=40",
        "adhesion.rail=wet",
        "control.overload_current_a=750",
        "control.automatic.notching_current_a=700",
        "control.automatic.min_dwell_s=0.3",
    ]);
    let t = column(&sim, "t");
    let dt = t[1] - t[0];
    let creepages: Vec<Vec<f64>> = (1..=4).map(|j| column(&sim, &format!("s_{j}"))).collect();
    let slipping = (0..t.len())
        .filter(|&k| creepages.iter().any(|c| c[k].abs() > s.slip_creepage))
        .count() as f64;
    assert!(s.slip_time_s > 1.0, "the wheels slip: {}", s.slip_time_s);
    assert!(
        (s.slip_time_s - slipping * dt).abs() <= 0.02 * s.slip_time_s + 4.0 * dt,
        "{} s vs {} s sampled",
        s.slip_time_s,
        slipping * dt
    );
}

#[test]
fn a_long_run_settles_at_the_balancing_speed() {
    // Notching on to the last field step, then 900 s: the speed creeps up to where the last
    // notch's effort meets the resistance (time constant about 140 s at the end).
    for gradient in [0.0, 4.0] {
        let track =
            format!("track.segments=[{{ length_m = 50000.0, gradient_permille = {gradient} }}]");
        let (_, s) = run(&[
            "simulation.duration_s=900",
            "simulation.signals=summary_only",
            "control.automatic.target_speed_kmh=300",
            &track,
        ]);
        let balancing = s.balancing_speed_kmh.unwrap();
        assert!(
            (s.final_speed_kmh - balancing).abs() < 0.5,
            "gradient {gradient} ‰: {} km/h at the end, balancing speed {balancing} km/h",
            s.final_speed_kmh
        );
    }
}

#[test]
fn the_top_speed_follows_the_motor_limit_through_the_gear() {
    let (_, s) = run(&[
        "simulation.duration_s=1",
        "motor.max_speed_rpm=2000",
        "drive.gear_ratio=4.0",
    ]);
    // 2000 rpm = 209.44 rad/s at the motor, 52.36 rad/s at the wheel, · 0.625 m = 32.72 m/s.
    close(
        s.top_speed_kmh.unwrap_or(f64::NAN),
        117.81,
        1e-4,
        "top speed",
    );
}
