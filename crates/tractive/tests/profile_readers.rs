//! Property tests of the profile readers (two-column text and SIMPACK `.prw`/`.prr`): any input
//! gives a profile or an error, never a panic; a smooth profile written out reads back; a point
//! far off its neighbours is refused at its line.

use std::path::Path;

use proptest::prelude::*;
use tractive::contact::profile::import::{parse_text, TextOptions};
use tractive::contact::profile::{simpack, Problem, ProfileError, ProfileKind};

/// Lines made of the tokens profile files hold, in any order.
fn token_soup() -> impl Strategy<Value = String> {
    let token = prop_oneof![
        Just("header.begin".to_string()),
        Just("header.end".to_string()),
        Just("spline.begin".to_string()),
        Just("spline.end".to_string()),
        Just("point.begin".to_string()),
        Just("point.end".to_string()),
        Just("type = 1".to_string()),
        Just("type = 0".to_string()),
        Just("version = 1".to_string()),
        Just("units.len.f = 1000".to_string()),
        Just("mirror.y = 1".to_string()),
        Just("inversion = 1".to_string()),
        Just("shift.z = 1e308".to_string()),
        Just("! comment".to_string()),
        Just("# comment".to_string()),
        any::<f64>().prop_map(|v| v.to_string()),
        (-100.0..100.0f64, -40.0..40.0f64).prop_map(|(y, z)| format!("{y} {z}")),
        "[ -~]{0,12}",
    ];
    prop::collection::vec(token, 0..60).prop_map(|lines| lines.join("\n"))
}

/// A smooth profile: a circular arc of radius 50–2000 mm sampled every 0.2–5 mm over 20–120 mm
/// (at most 1.6 radii, so the arc stays a graph z(y)).
fn arc_points() -> impl Strategy<Value = Vec<(f64, f64)>> {
    (50.0..2000.0f64, 0.2..5.0f64, 20.0..120.0f64).prop_map(|(radius, step, span)| {
        let span = span.min(1.6 * radius);
        let n = (span / step) as usize;
        (0..=n)
            .map(|i| {
                let y = -0.5 * span + i as f64 * step;
                (y, radius - (radius * radius - y * y).sqrt())
            })
            .collect()
    })
}

fn as_text(points: &[(f64, f64)]) -> String {
    let mut text = String::from("y_mm z_mm\n");
    for (y, z) in points {
        text.push_str(&format!("{y} {z}\n"));
    }
    text
}

fn as_simpack(points: &[(f64, f64)]) -> String {
    let mut text = String::from(
        "header.begin\n version = 1\n type = 1\nheader.end\nspline.begin\n units.len.f = 1000\n point.begin\n",
    );
    for (y, z) in points {
        text.push_str(&format!("  {y} {z}\n"));
    }
    text.push_str(" point.end\nspline.end\n");
    text
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn any_text_gives_a_profile_or_an_error(content in token_soup()) {
        let path = Path::new("soup.txt");
        for kind in [ProfileKind::Wheel, ProfileKind::Rail] {
            let _ = parse_text(path, &content, TextOptions::mm(kind));
            let _ = simpack::parse(Path::new("soup.prw"), &content, Some(kind));
        }
    }

    #[test]
    fn a_smooth_profile_reads_back_in_both_formats(points in arc_points()) {
        let text = parse_text(Path::new("arc.txt"), &as_text(&points), TextOptions::mm(ProfileKind::Wheel))
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        let prw = simpack::parse(Path::new("arc.prw"), &as_simpack(&points), Some(ProfileKind::Wheel))
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        for profile in [&text, &prw] {
            for &(y, z) in &points {
                prop_assert!((profile.value(y * 1e-3) - z * 1e-3).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn a_spike_is_refused_at_its_line(
        points in arc_points(),
        at in 0.05..0.95f64,
        height in prop_oneof![10.0..200.0f64, -200.0..-10.0f64],
    ) {
        let mut points = points;
        let i = 1 + (at * (points.len() - 2) as f64) as usize;
        points[i].1 += height;
        let e = parse_text(Path::new("spike.txt"), &as_text(&points), TextOptions::mm(ProfileKind::Rail))
            .expect_err("a spike was accepted");
        match e {
            // The header is line 1: point i is on line i + 2.
            ProfileError::File { line, problem: Problem::Spike { .. }, .. } => prop_assert_eq!(line, i + 2),
            other => prop_assert!(false, "{}", other),
        }
    }
}
