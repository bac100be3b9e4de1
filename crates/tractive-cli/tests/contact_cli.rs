//! Integration tests of `tractive contact …`, running the built binary.

use std::path::Path;
use std::process::{Command, Output};

use serde_json::Value;

fn tractive(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tractive"))
        .args(args)
        .output()
        .expect("the tractive binary runs")
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Runs `contact point --json` with `args` and parses the report.
fn point(args: &[&str]) -> Value {
    let mut all = vec!["contact", "point", "--json"];
    all.extend_from_slice(args);
    let out = tractive(&all);
    assert!(out.status.success(), "{all:?}: {}", stderr(&out));
    serde_json::from_slice(&out.stdout).expect("valid JSON")
}

fn num(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} missing in {v}"))
}

fn patches<'a>(report: &'a Value, side: &str) -> &'a Vec<Value> {
    report[side].as_array().expect("patch list")
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1e-30)
}

#[test]
fn centred_wheelset_patches_mirror_and_carry_the_loads() {
    let r = point(&["--load-kn", "98"]);
    let (left, right) = (patches(&r, "left"), patches(&r, "right"));
    assert!(!left.is_empty());
    assert_eq!(left.len(), right.len());
    for (l, rr) in left.iter().zip(right) {
        assert_eq!(
            (l["side"].as_str(), rr["side"].as_str()),
            (Some("left"), Some("right"))
        );
        for key in [
            "semi_axis_a_m",
            "semi_axis_b_m",
            "normal_force_n",
            "wheel_profile_y_m",
            "rail_profile_y_m",
            "rolling_radius_m",
        ] {
            assert!(close(num(l, key), num(rr, key), 1e-9), "{key}: {l} vs {rr}");
        }
        assert!(close(
            num(l, "contact_angle_rad").abs(),
            num(rr, "contact_angle_rad").abs(),
            1e-9
        ));
        let (pl, pr) = (&l["position_m"], &rr["position_m"]);
        assert!(close(
            pl[1].as_f64().unwrap(),
            -pr[1].as_f64().unwrap(),
            1e-12
        ));
        assert!(close(
            pl[2].as_f64().unwrap(),
            pr[2].as_f64().unwrap(),
            1e-9
        ));
        // Mirror image: lateral creep force and spin moment change sign, Fx does not.
        let (fl, fr) = (&l["contact_plane"], &rr["contact_plane"]);
        assert!(close(num(fl, "fx_n"), num(fr, "fx_n"), 1e-9));
        assert!(close(num(fl, "fy_n"), -num(fr, "fy_n"), 1e-9));
    }
    // Vertical equilibrium: the vertical force of normal and creep forces together equals the
    // wheel load on each wheel.
    for side in ["left", "right"] {
        let carried: f64 = patches(&r, side)
            .iter()
            .map(|p| p["track"]["force_n"][2].as_f64().unwrap())
            .sum();
        assert!(close(carried, 98e3, 1e-6), "{side}: {carried} N");
    }
    assert!(r["total_force_n"][1].as_f64().unwrap().abs() < 1e-6);
    // With --normal-load-kn Σ N cos δ equals it instead.
    let n = point(&["--normal-load-kn", "98"]);
    assert_eq!(n["support"]["mode"], "normal-loads");
    for side in ["left", "right"] {
        let carried: f64 = patches(&n, side)
            .iter()
            .map(|p| num(p, "normal_force_n") * num(p, "contact_angle_rad").cos())
            .sum();
        assert!(close(carried, 98e3, 1e-6), "{side}: {carried} N");
    }
}

#[test]
fn load_includes_the_vertical_part_of_the_creep_forces() {
    // Flange contact with lateral creep: the creep forces' vertical parts are large, so the
    // normal forces alone carry a clearly different share than --normal-load-kn gives.
    let args = [
        "--y-mm",
        "8",
        "--lateral-velocity-m-s",
        "0.3",
        "--creep",
        "fastsim",
    ];
    let with = |load: &str| {
        let mut all = args.to_vec();
        all.extend_from_slice(&[load, "98"]);
        point(&all)
    };
    let (total, normal) = (with("--load-kn"), with("--normal-load-kn"));
    let vertical = |r: &Value, key: &str| -> f64 {
        patches(r, "left")
            .iter()
            .map(|p| match key {
                "all" => p["track"]["force_n"][2].as_f64().unwrap(),
                _ => num(p, "normal_force_n") * num(p, "contact_angle_rad").cos(),
            })
            .sum()
    };
    assert!(close(vertical(&total, "all"), 98e3, 1e-6));
    assert!(close(vertical(&normal, "normal"), 98e3, 1e-6));
    let share = vertical(&total, "normal") / 98e3 - 1.0;
    assert!(
        share.abs() > 0.01,
        "normal forces' share differs by {share}"
    );
}

#[test]
fn semi_hertzian_two_point_contact_is_one_patch_carrying_the_load() {
    let r = point(&[
        "--load-kn",
        "10",
        "--speed-kmh",
        "7.2",
        "--creep",
        "fastsim",
        "--normal",
        "semi-hertzian",
    ]);
    assert_eq!(r["model"]["normal_contact"], "semi-hertzian");
    // The search finds two tread points per wheel, the semi-Hertzian method one patch.
    assert_eq!(patches(&r, "left").len(), 2);
    let semi = &r["semi_hertzian"];
    for side in ["left", "right"] {
        let list = semi[side].as_array().expect("patch list");
        assert_eq!(list.len(), 1, "{side}: {list:?}");
        let p = &list[0];
        let (from, to) = (
            num(p, "wheel_profile_y_from_m"),
            num(p, "wheel_profile_y_to_m"),
        );
        for q in patches(&r, side) {
            let y = num(q, "wheel_profile_y_m");
            assert!(from < y && y < to, "{y} outside {from}..{to}");
        }
        assert!(num(p, "width_m") > 0.012, "{p}");
        assert!(close(
            p["track"]["force_n"][2].as_f64().unwrap(),
            10e3,
            1e-5
        ));
        // The combined patch spreads the load: its peak is below both Hertz ellipses'.
        for q in patches(&r, side) {
            assert!(
                num(p, "max_pressure_pa") < num(q, "max_pressure_pa"),
                "{p} {q}"
            );
        }
    }
    assert!(close(
        num(&semi["left"][0], "normal_force_n"),
        num(&semi["right"][0], "normal_force_n"),
        1e-9
    ));
    assert!(close(r["total_force_n"][2].as_f64().unwrap(), 20e3, 1e-5));
}

#[test]
fn longitudinal_force_opposes_the_longitudinal_creepage() {
    // 50 km/h on r0 = 0.625 m: pure rolling at 22.22 rad/s; ±1 % drives or brakes.
    for (omega, driving) in [("22.444", true), ("22.0", false)] {
        let r = point(&["--omega-rad-s", omega, "--creep", "polach-dry"]);
        for side in ["left", "right"] {
            for p in patches(&r, side) {
                let xi = num(&p["creepage"], "longitudinal");
                let fx = num(&p["contact_plane"], "fx_n");
                assert_eq!(xi < 0.0, driving, "{p}");
                assert!(xi * fx < 0.0, "ξ = {xi}, Fx = {fx}");
                // ξ is about ∓1 % and Fx below μN.
                assert!((xi.abs() - 0.01).abs() < 0.003, "ξ = {xi}");
                assert!(fx.abs() < 0.55 * num(p, "normal_force_n"));
            }
        }
    }
}

#[test]
fn large_lateral_shift_brings_the_flange_into_contact() {
    let centred = point(&[]);
    let centred_angle = patches(&centred, "left")
        .iter()
        .map(|p| num(p, "contact_angle_rad"))
        .fold(0.0, f64::max);
    let r = point(&["--y-mm", "8"]);
    let left = patches(&r, "left");
    let flange = left
        .iter()
        .find(|p| p["kind"] == "flange")
        .expect("a flange patch on the left wheel");
    let angle = num(flange, "contact_angle_rad");
    assert!(angle > 0.6 && angle > 5.0 * centred_angle, "δ = {angle}");
    // The flange pushes the wheelset back to the right, and the right wheel stays on its tread.
    assert!(num(flange, "normal_force_n") > 98e3);
    assert!(flange["track"]["force_n"][1].as_f64().unwrap() < -30e3);
    assert!(patches(&r, "right")
        .iter()
        .all(|p| p["kind"] == "tread" && num(p, "contact_angle_rad") < 0.1));
}

/// Reads a `name [unit]` CSV into (titles, columns).
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).expect("csv written");
    let mut lines = text.lines();
    let titles: Vec<String> = lines
        .next()
        .expect("header")
        .split(',')
        .map(str::to_string)
        .collect();
    let mut columns = vec![Vec::new(); titles.len()];
    for line in lines {
        for (c, field) in columns.iter_mut().zip(line.split(',')) {
            c.push(field.parse::<f64>().expect("number"));
        }
    }
    (titles, columns)
}

fn column<'a>(titles: &[String], columns: &'a [Vec<f64>], title: &str) -> &'a [f64] {
    let i = titles
        .iter()
        .position(|t| t == title)
        .unwrap_or_else(|| panic!("no column {title} in {titles:?}"));
    &columns[i]
}

#[test]
fn creep_curves_saturate_below_mu_n_and_polach_dry_peaks() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("creep");
    let run = tractive(&[
        "contact",
        "creep",
        "--models",
        "polach-dry,polach-wet,kalker,fastsim",
        "--max-creepage",
        "0.05",
        "--points",
        "200",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(run.status.success(), "{}", stderr(&run));
    let (titles, columns) = read_csv(&out.join("creep.csv"));
    for t in [
        "xi [-]",
        "slip_velocity [m/s]",
        "F_polach_dry [N]",
        "f_polach_dry [-]",
        "F_polach_wet [N]",
        "F_kalker [N]",
        "F_fastsim [N]",
        "f_fastsim [-]",
    ] {
        assert!(titles.iter().any(|x| x == t), "missing {t} in {titles:?}");
    }
    let xi = column(&titles, &columns, "xi [-]");
    assert_eq!(xi.len(), 200);
    assert_eq!((xi[0], xi[199]), (0.0, 0.05));
    for (name, mu) in [
        ("polach_dry", 0.55),
        ("polach_wet", 0.30),
        ("fastsim", 0.30),
    ] {
        let f = column(&titles, &columns, &format!("f_{name} [-]"));
        let top = f.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        assert!(
            top <= mu * (1.0 + 1e-12),
            "{name}: F/N up to {top} > μ = {mu}"
        );
        assert!(top > 0.5 * mu, "{name}: F/N only {top}");
        assert!(
            f.iter().all(|&v| v >= 0.0),
            "{name}: a force along the creepage"
        );
    }
    // Kalker's linear law does not saturate: its last value exceeds μN many times.
    let kalker = column(&titles, &columns, "f_kalker [-]");
    assert!(kalker[199] > 5.0 && (kalker[199] / kalker[100] - 199.0 / 100.0).abs() < 1e-9);
    // Polach dry: falling friction puts the maximum at a finite creepage, inside the sweep.
    let dry = column(&titles, &columns, "f_polach_dry [-]");
    let (peak, &max) = dry
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .unwrap();
    assert!(peak > 5 && peak < 190, "maximum at index {peak}");
    assert!(dry[199] < 0.97 * max);
    for stem in ["creep_curves.svg", "creep_curves.png"] {
        assert!(out.join("plots").join(stem).is_file(), "{stem}");
    }
}

#[test]
fn the_exact_solution_starts_on_kalkers_line_and_saturates_at_mu_n() {
    // Kalker's complete theory on its default 20 × 20 grid: in the linear limit it is Kalker's linear
    // law (its C11, within the grid's few per cent), at large creepage it carries μN; in
    // between FASTSIM stays within 7 % of it (model error near υ = 0.7, see the README).
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("exact");
    let run = tractive(&[
        "contact",
        "creep",
        "--models",
        "kalker,fastsim",
        "--mu",
        "0.3",
        "--exact",
        "--max-creepage",
        "0.008",
        "--points",
        "17",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(run.status.success(), "{}", stderr(&run));
    let printed = String::from_utf8_lossy(&run.stdout);
    assert!(printed.contains("exact"), "{printed}");
    let (titles, columns) = read_csv(&out.join("creep.csv"));
    let exact = column(&titles, &columns, "f_exact [-]");
    let kalker = column(&titles, &columns, "f_kalker [-]");
    let fastsim = column(&titles, &columns, "f_fastsim [-]");
    assert_eq!(exact[0], 0.0);
    let linear = exact[1] / kalker[1];
    assert!(
        (linear - 1.0).abs() < 0.1,
        "exact/kalker at ξ = 5e-4: {linear}"
    );
    assert!(
        (exact[16] / 0.3 - 1.0).abs() < 5e-3,
        "F/N at ξ = 0.008: {}",
        exact[16]
    );
    for (i, (e, f)) in exact.iter().zip(fastsim).enumerate().skip(1) {
        assert!(
            (f / e - 1.0).abs() < 0.07,
            "point {i}: FASTSIM {f}, exact {e}"
        );
    }
    fails_with(
        &[
            "contact",
            "creep",
            "--exact",
            "--out",
            dir.path().join("never").to_str().unwrap(),
        ],
        &["--exact with --points 200", "use --points 60 or fewer"],
    );
}

/// Asserts a failed run: exit code 2, every needle in the message, no panic.
fn fails_with(args: &[&str], needles: &[&str]) {
    let out = tractive(args);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: `{n}` not in `{err}`");
    }
}

#[test]
fn bad_values_are_named_and_exit_with_code_2_without_output() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("never");
    let out = out.to_str().unwrap();
    fails_with(
        &["contact", "point", "--load-kn", "-5"],
        &["--load-kn", "-5"],
    );
    fails_with(
        &["contact", "point", "--speed-kmh", "fast"],
        &["--speed-kmh", "fast"],
    );
    fails_with(
        &["contact", "point", "--creep", "coulomb"],
        &["--creep", "coulomb"],
    );
    fails_with(
        &[
            "contact",
            "creep",
            "--models",
            "polach-dry,foo",
            "--out",
            out,
        ],
        &["--models", "foo"],
    );
    fails_with(
        &["contact", "creep", "--load-kn", "0", "--out", out],
        &["--load-kn"],
    );
    fails_with(
        &["contact", "point", "--inclination", "1:30"],
        &["--inclination", "1:30"],
    );
    fails_with(
        &["contact", "creep", "--poisson", "0.7", "--out", out],
        &["--poisson", "0.7"],
    );
    assert!(!Path::new(out).exists(), "output left behind");
}

#[test]
fn invalid_profile_file_is_named_with_its_line() {
    let dir = tempfile::tempdir().unwrap();
    let wheel = dir.path().join("worn_wheel.csv");
    std::fs::write(&wheel, "y z\n-30 1.0\n-20 0.5\n-10 0.2x\n0 0\n").unwrap();
    let out = dir.path().join("creep_out");
    let wheel = wheel.to_str().unwrap();
    fails_with(
        &["contact", "point", "--wheel", wheel],
        &["worn_wheel.csv:4", "0.2x"],
    );
    fails_with(
        &[
            "contact",
            "creep",
            "--wheel",
            wheel,
            "--out",
            out.to_str().unwrap(),
        ],
        &["worn_wheel.csv:4"],
    );
    fails_with(
        &["contact", "point", "--rail", "no_such_rail.prr"],
        &["no_such_rail.prr"],
    );
    assert!(!out.exists(), "output left behind");
}

#[test]
fn geometry_rolling_radius_difference_is_odd_grows_and_conicity_is_positive() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("geometry");
    let run = tractive(&[
        "contact",
        "geometry",
        "--y-min-mm",
        "-8",
        "--y-max-mm",
        "8",
        "--step-mm",
        "0.1",
        "--amplitudes-mm",
        "1,2,3,4,5,6",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(run.status.success(), "{}", stderr(&run));
    let (titles, columns) = read_csv(&out.join("geometry.csv"));
    let y = column(&titles, &columns, "y [m]");
    let dr = column(&titles, &columns, "delta_r [m]");
    let angle_diff = column(&titles, &columns, "contact_angle_diff [rad]");
    assert_eq!(y.len(), 161);
    let centre = y.iter().position(|v| v.abs() < 1e-12).expect("y = 0 row");
    assert!(dr[centre].abs() < 1e-6, "Δr(0) = {}", dr[centre]);
    assert!(angle_diff[centre].abs() < 1e-6);
    // Symmetric wheelset and track: Δr is odd in y, and it never decreases as y grows.
    let n = y.len();
    for i in 0..n {
        assert!((y[i] + y[n - 1 - i]).abs() < 1e-12);
        assert!(
            (dr[i] + dr[n - 1 - i]).abs() < 1e-6,
            "Δr not odd at {}",
            y[i]
        );
    }
    for i in 1..n {
        assert!(dr[i] >= dr[i - 1] - 1e-9, "Δr falls at y = {}", y[i]);
    }
    assert!(dr[n - 1] > 1e-3, "Δr(8 mm) = {}", dr[n - 1]);
    // Two-point flags are 0 or 1; the wheel-y columns lie on the profile.
    for side in ["left", "right"] {
        let flags = column(&titles, &columns, &format!("two_point_{side} [-]"));
        assert!(flags.iter().all(|&f| f == 0.0 || f == 1.0));
        let wy = column(&titles, &columns, &format!("wheel_y_{side} [m]"));
        assert!(wy.iter().all(|&w| (-0.070..=0.060).contains(&w)));
    }

    let (titles, columns) = read_csv(&out.join("conicity.csv"));
    let amplitude = column(&titles, &columns, "amplitude [m]");
    let conicity = column(&titles, &columns, "conicity [-]");
    assert_eq!(amplitude, &[0.001, 0.002, 0.003, 0.004, 0.005, 0.006]);
    assert!(conicity.iter().all(|&g| g > 0.0 && g < 1.0), "{conicity:?}");
    for stem in [
        "rolling_radius_difference",
        "contact_angles",
        "equivalent_conicity",
        "contact_points",
    ] {
        for ext in ["svg", "png"] {
            let path = out.join("plots").join(format!("{stem}.{ext}"));
            assert!(path.is_file(), "{}", path.display());
        }
    }
}

#[test]
fn geometry_of_a_cone_on_a_circular_rail_follows_theory() {
    // A straight cone of conicity γ = 1:20 on an upright rail head that is one circle of
    // radius R = 100 mm. With the wheelset's roll the equivalent conicity is
    // γe = γ(e + γR)/(e − γr₀) (e half the contact distance, r₀ the rolling radius, centred),
    // the same at every amplitude while the contact stays on the cone and the circle.
    let (gamma, radius) = (0.05, 0.1);
    let dir = tempfile::tempdir().unwrap();
    let wheel = dir.path().join("cone.txt");
    let mut text = String::from("# y z (mm), conicity 1:20\n");
    for i in 0..=100 {
        let y = -50.0 + i as f64;
        text.push_str(&format!("{y} {}\n", -gamma * y));
    }
    std::fs::write(&wheel, text).unwrap();
    let rail = dir.path().join("circle.csv");
    let mut text = String::from("y_mm,z_mm\n");
    for i in 0..=600 {
        let u: f64 = -30.0 + 0.1 * i as f64;
        let r = radius * 1e3;
        text.push_str(&format!("{u},{}\n", (r * r - u * u).sqrt() - r));
    }
    std::fs::write(&rail, text).unwrap();
    let out = dir.path().join("cone");
    let run = tractive(&[
        "contact",
        "geometry",
        "--wheel",
        wheel.to_str().unwrap(),
        "--rail",
        rail.to_str().unwrap(),
        "--inclination",
        "none",
        "--gauge-depth-mm",
        "2",
        "--y-min-mm",
        "-4",
        "--y-max-mm",
        "4",
        "--amplitudes-mm",
        "1,3",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(run.status.success(), "{}", stderr(&run));
    let (titles, columns) = read_csv(&out.join("geometry.csv"));
    let y = column(&titles, &columns, "y [m]");
    let centre = y.iter().position(|v| v.abs() < 1e-12).expect("y = 0 row");
    let at = |name: &str| column(&titles, &columns, name)[centre];
    let e = 0.5 * (at("contact_y_left [m]") - at("contact_y_right [m]"));
    let r0 = 0.5 * (at("r_left [m]") + at("r_right [m]"));
    let want = gamma * (e + gamma * radius) / (e - gamma * r0);
    // The contact angle is the cone's, atan γ, on both wheels.
    assert!((at("contact_angle_left [rad]") - gamma.atan()).abs() < 1e-6);
    let (titles, columns) = read_csv(&out.join("conicity.csv"));
    for &g in column(&titles, &columns, "conicity [-]") {
        assert!((g / want - 1.0).abs() < 1e-4, "γe = {g}, theory {want}");
    }
}

#[test]
fn bad_geometry_ranges_are_rejected_before_any_output() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("never");
    let out = out.to_str().unwrap();
    fails_with(
        &[
            "contact",
            "geometry",
            "--amplitudes-mm",
            "1,12",
            "--out",
            out,
        ],
        &["--amplitudes-mm", "12"],
    );
    fails_with(
        &["contact", "geometry", "--y-min-mm", "2", "--out", out],
        &["--y-min-mm"],
    );
    fails_with(
        &["contact", "geometry", "--step-mm", "-0.1", "--out", out],
        &["--step-mm", "-0.1"],
    );
    assert!(!Path::new(out).exists(), "output left behind");
}

/// Every key of an object tree, recursively.
fn keys(v: &Value, out: &mut Vec<String>) {
    match v {
        Value::Object(map) => {
            for (k, child) in map {
                out.push(k.clone());
                keys(child, out);
            }
        }
        Value::Array(items) => items.iter().for_each(|i| keys(i, out)),
        _ => {}
    }
}

#[test]
fn every_json_field_is_documented_in_the_help() {
    let help = tractive(&["contact", "point", "--help"]);
    let help = String::from_utf8_lossy(&help.stdout).into_owned();
    let mut all = Vec::new();
    keys(&point(&["--y-mm", "8"]), &mut all);
    keys(
        &point(&["--penetration-mm", "0.05", "--creep", "kalker"]),
        &mut all,
    );
    keys(
        &point(&["--normal", "semi-hertzian", "--normal-load-kn", "50"]),
        &mut all,
    );
    all.sort();
    all.dedup();
    assert!(all.len() > 30, "{all:?}");
    for k in &all {
        assert!(
            help.contains(k.as_str()),
            "`{k}` is not documented in --help"
        );
    }
}

/// A noisy measured wheel (S1002 at 0.5 mm spacing with ±20 µm noise) smoothed by
/// `--smooth-points` gives nearly the contact of the exact S1002; unsmoothed, the noise shows.
#[test]
fn smoothing_a_noisy_measured_profile_recovers_the_contact() {
    use tractive::contact::profile::{s1002, S1002Params};
    let exact = s1002::wheel(&S1002Params::default()).unwrap();
    let mut state = 12_345_u64;
    let mut noise = || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1);
        ((state >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 0.04
    };
    let mut text = String::from("y_mm z_mm\n");
    let mut y = -69.5;
    while y <= 59.5 {
        text.push_str(&format!("{y} {}\n", exact.value(y * 1e-3) * 1e3 + noise()));
        y += 0.5;
    }
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("measured.txt");
    std::fs::write(&file, text).unwrap();
    let file = file.to_str().unwrap();
    let radius = |r: &Value| num(&patches(r, "left")[0], "rolling_radius_m");
    let angle = |r: &Value| num(&patches(r, "left")[0], "contact_angle_rad");
    let reference = point(&["--y-mm", "3"]);
    let smoothed = point(&["--y-mm", "3", "--wheel", file, "--smooth-points", "8"]);
    assert!(
        (radius(&smoothed) - radius(&reference)).abs() < 0.1e-3,
        "{smoothed}"
    );
    assert!(
        (angle(&smoothed) - angle(&reference)).abs() < 0.01,
        "{smoothed}"
    );
    let resampled = point(&[
        "--y-mm",
        "3",
        "--wheel",
        file,
        "--resample-mm",
        "0.25",
        "--smooth-points",
        "16",
    ]);
    assert!(
        (radius(&resampled) - radius(&reference)).abs() < 0.1e-3,
        "{resampled}"
    );
    fails_with(
        &["contact", "point", "--wheel", file, "--smooth-points", "0"],
        &["half-window 0"],
    );
}

/// The exact S1002 wheel written as a two-column mm text file in `dir`, `spike_mm` added to
/// one point on the tread.
fn s1002_file(dir: &Path, spike_mm: f64) -> String {
    use tractive::contact::profile::{s1002, S1002Params};
    let exact = s1002::wheel(&S1002Params::default()).unwrap();
    let mut text = String::from("y_mm z_mm\n");
    for i in 0..=258 {
        let y = -69.5 + 0.5 * i as f64;
        let spike = if i == 150 { spike_mm } else { 0.0 };
        text.push_str(&format!("{y} {}\n", exact.value(y * 1e-3) * 1e3 + spike));
    }
    let file = dir.join(format!("s1002_spike_{spike_mm}.txt"));
    std::fs::write(&file, text).unwrap();
    file.to_str().unwrap().to_string()
}

#[test]
fn sizes_a_user_sets_are_bounded_before_anything_is_allocated() {
    let dir = tempfile::tempdir().unwrap();
    let wheel = s1002_file(dir.path(), 0.0);
    let out = dir.path().join("never");
    let out = out.to_str().unwrap();
    // Issue 7: 1e-7 mm over a 129 mm profile would be 1.3e9 points (11.5 GB).
    fails_with(
        &[
            "contact",
            "point",
            "--wheel",
            &wheel,
            "--resample-mm",
            "1e-7",
        ],
        &["--resample-mm", "more than 100000"],
    );
    fails_with(
        &[
            "contact",
            "point",
            "--wheel",
            &wheel,
            "--smooth-points",
            "1000000000000000000",
        ],
        &["--smooth-points", "1000000000000000000"],
    );
    fails_with(
        &["contact", "creep", "--points", "1000000000", "--out", out],
        &["--points", "1000000000"],
    );
    fails_with(
        &["contact", "geometry", "--step-mm", "1e-9", "--out", out],
        &["--step-mm", "20000000000 steps"],
    );
    let many = vec!["1"; 1001].join(",");
    fails_with(
        &[
            "contact",
            "geometry",
            "--amplitudes-mm",
            &many,
            "--out",
            out,
        ],
        &["--amplitudes-mm", "1001 amplitudes"],
    );
    assert!(!Path::new(out).exists(), "output left behind");
}

#[test]
fn a_creep_sweep_too_large_for_fastsim_is_refused_at_once() {
    // Found while fuzzing: each within its own bound, 100 000 points on a 1000 × 1000 FASTSIM
    // grid computed for about a quarter of an hour.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("never");
    let out = out.to_str().unwrap();
    let started = std::time::Instant::now();
    fails_with(
        &[
            "contact",
            "creep",
            "--models",
            "kalker,fastsim",
            "--fastsim-grid",
            "1000x1000",
            "--points",
            "100000",
            "--out",
            out,
        ],
        &[
            "--points 100000 with --fastsim-grid 1000x1000",
            "100000000000 FASTSIM cells",
            "more than 100000000",
        ],
    );
    assert!(started.elapsed().as_secs() < 5, "{:?}", started.elapsed());
    assert!(!Path::new(out).exists(), "output left behind");
    // Without FASTSIM the same sweep is quick and runs.
    let o = tractive(&[
        "contact",
        "creep",
        "--models",
        "kalker",
        "--fastsim-grid",
        "1000x1000",
        "--points",
        "100000",
        "--out",
        out,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn implausible_values_name_the_option_the_value_and_the_rule() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("never");
    let out = out.to_str().unwrap();
    // Each reported "--y-mm 0: no contact position found" before.
    fails_with(
        &["contact", "point", "--yaw-mrad", "1000"],
        &["--yaw-mrad", "1000", "[0, 100] mrad"],
    );
    fails_with(
        &["contact", "point", "--load-kn", "1e9"],
        &["--load-kn", "1e9", "(0, 500] kN"],
    );
    fails_with(
        &["contact", "point", "--load-kn", "98,600"],
        &["--load-kn", "600"],
    );
    fails_with(
        &["contact", "point", "--normal-load-kn", "0"],
        &["--normal-load-kn", "0"],
    );
    fails_with(
        &[
            "contact",
            "point",
            "--normal",
            "semi-hertzian",
            "--strips",
            "5",
        ],
        &["--strips 5", "from 20 to 1000"],
    );
    fails_with(
        &["contact", "point", "--normal", "kik"],
        &["--normal", "kik"],
    );
    fails_with(
        &[
            "contact",
            "point",
            "--load-kn",
            "50",
            "--normal-load-kn",
            "50",
        ],
        &["--load-kn", "--normal-load-kn"],
    );
    fails_with(
        &["contact", "point", "--gauge-mm", "1000"],
        &["--back-to-back-mm 1360", "--gauge-mm 1000"],
    );
    fails_with(
        &["contact", "point", "--gauge-mm", "100"],
        &["--gauge-mm", "[500, 2000] mm"],
    );
    // Wider than the gauge, and wide enough for the flanges to stand on the rails.
    fails_with(
        &["contact", "point", "--back-to-back-mm", "1500"],
        &["--back-to-back-mm 1500", "--gauge-mm 1435"],
    );
    fails_with(
        &[
            "contact",
            "geometry",
            "--back-to-back-mm",
            "1420",
            "--out",
            out,
        ],
        &["--back-to-back-mm", "flanges do not fit"],
    );
    fails_with(
        &["contact", "point", "--penetration-mm", "50"],
        &["--penetration-mm", "50", "[0, 1] mm"],
    );
    fails_with(
        &["contact", "point", "--creep", "fastsim", "--mu", "5"],
        &["--mu", "5", "(0, 1]"],
    );
    fails_with(
        &["contact", "creep", "--load-kn", "1e9", "--out", out],
        &["--load-kn", "1e9"],
    );
    fails_with(
        &["contact", "point", "--wheel-radius-mm", "6250"],
        &["--wheel-radius-mm", "6250"],
    );
    // Issue 7: k_S = 1.2·0.2 − 0.26 < 0 would push a slipping wheel forward.
    fails_with(
        &[
            "contact",
            "point",
            "--creep",
            "polach-wet-fit",
            "--mu",
            "0.2",
        ],
        &["--mu 0.2", "k_S must be > 0"],
    );
    assert!(!Path::new(out).exists(), "output left behind");
}

#[test]
fn a_wheel_beside_its_rail_is_named_with_the_roll_the_rigid_contact_solver_tried() {
    // Issue 8: the message blamed the profiles where the solver had lost the flange; now a wheel
    // beside its rail is named as such, with the roll the solver tried.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("never");
    let out = out.to_str().unwrap();
    fails_with(
        &["contact", "point", "--y-mm", "100"],
        &[
            "--y-mm 100",
            "tried by the rigid contact solver",
            "the right wheel has no point above its rail",
            "--gauge-mm 1435",
        ],
    );
    fails_with(
        &["contact", "creep", "--y-mm", "-100", "--out", out],
        &["--y-mm -100", "the left wheel has no point above its rail"],
    );
    assert!(!Path::new(out).exists(), "output left behind");
}

#[test]
fn a_profile_with_a_spike_is_refused_at_the_spike() {
    let dir = tempfile::tempdir().unwrap();
    let smooth = s1002_file(dir.path(), 0.0);
    let spiky = s1002_file(dir.path(), 50.0);
    point(&["--wheel", &smooth]);
    // The header is line 1, point i is on line i + 2.
    fails_with(
        &["contact", "point", "--wheel", &spiky],
        &["s1002_spike_50.txt:152", "off the chord"],
    );
}

/// A table range that puts a wheel beside its rail is the range's fault (found by fuzzing: the
/// rigid solver's message named no option).
#[test]
fn a_geometry_range_beyond_the_flange_names_the_range_options() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("geometry");
    let o = tractive(&[
        "contact",
        "geometry",
        "--y-min-mm",
        "-60",
        "--y-max-mm",
        "60",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let message = stderr(&o);
    assert!(
        message.contains("--y-min-mm/--y-max-mm") && message.contains("above its rail"),
        "{message}"
    );
    assert!(!out.exists(), "nothing is written");
}

#[test]
fn a_wheelset_whose_flange_has_climbed_is_named_as_such() {
    let on_rails = point(&["--y-mm", "3"]);
    assert_eq!(on_rails["flange_climbed"], serde_json::json!([]));
    let climbed = point(&["--y-mm", "12"]);
    let climbs = climbed["flange_climbed"].as_array().expect("a list");
    assert_eq!(climbs.len(), 1, "{climbed}");
    assert_eq!(climbs[0]["side"], "left");
    assert!(num(&climbs[0], "wheel_profile_y_m") < num(&climbs[0], "crest_wheel_profile_y_m"));
    let table = tractive(&["contact", "point", "--y-mm", "12"]);
    assert!(table.status.success());
    let text = String::from_utf8_lossy(&table.stdout);
    assert!(text.contains("FLANGE CLIMBED: the left wheel"), "{text}");
}
