//! Physics checks of the contact geometry: symmetry, Δr, two-point contact, Klingel, conicity.

use super::*;
use crate::contact::profile::{
    s1002, uic60, Inclination, Profile, ProfileKind, S1002Params, TrackGauge, WheelsetDims,
};

fn s1002_uic60() -> (Profile, Profile) {
    (
        s1002::wheel(&S1002Params::default()).unwrap(),
        uic60::rail(),
    )
}

/// The rigid-contact table of S1002 on UIC60 1:40, standard gauge, over ±`half_range` every
/// `step` (m).
fn s1002_table(dims: &WheelsetDims, half_range: f64, step: f64) -> ContactTable {
    let (w, r) = s1002_uic60();
    ContactTable::build(
        &w,
        &r,
        &TrackGauge::default(),
        dims,
        -half_range,
        half_range,
        step,
    )
    .unwrap()
}

/// The built-in UIC60 head already inclined, as a measured rail file holds it: its exact points,
/// every 0.02 mm along the curve (the steep gauge face stays resolved), turned by 1:40 about the
/// rail's own origin, top towards the gauge side, and splined as a point profile.
fn uic60_inclined_1_in_40() -> Profile {
    let upright = uic60::rail();
    let (lo, hi) = upright.y_range();
    let (sin, cos) = Inclination::OneIn40.angle().sin_cos();
    let mut points = Vec::new();
    let mut y = lo;
    while y < hi {
        let z = upright.value(y);
        points.push([y * cos - z * sin, y * sin + z * cos]);
        y += 2e-5 / upright.slope(y).hypot(1.0);
    }
    Profile::from_points(ProfileKind::Rail, &points).unwrap()
}

/// Straight-line wheel of conicity γ and a rail whose head is one circle of radius R.
fn cone_on_circle(gamma: f64, radius: f64) -> (Profile, Profile, TrackGauge) {
    let w: Vec<[f64; 2]> = (0..=120)
        .map(|i| {
            let s = -0.06 + 0.001 * i as f64;
            [s, -gamma * s]
        })
        .collect();
    let half = 0.03f64.min(0.9 * radius);
    let r: Vec<[f64; 2]> = (0..=600)
        .map(|i| {
            let u = -half + 2.0 * half * i as f64 / 600.0;
            [u, (radius * radius - u * u).sqrt() - radius]
        })
        .collect();
    let depth = 0.5 * (radius - (radius * radius - half * half).sqrt());
    let track = TrackGauge {
        gauge: 1.435,
        measuring_depth: depth,
        inclination: Inclination::None,
    };
    (
        Profile::from_points(ProfileKind::Wheel, &w).unwrap(),
        Profile::from_points(ProfileKind::Rail, &r).unwrap(),
        track,
    )
}

/// The rigid-contact table of `cone_on_circle(gamma, radius)` over ±4 mm every 0.1 mm.
fn cone_table(gamma: f64, radius: f64) -> ContactTable {
    let (w, r, track) = cone_on_circle(gamma, radius);
    ContactTable::build(
        &w,
        &r,
        &track,
        &WheelsetDims::default(),
        -0.004,
        0.004,
        1e-4,
    )
    .unwrap()
}

#[test]
fn centred_wheelset_contacts_mirror_each_other() {
    let (w, r) = s1002_uic60();
    let g = ContactGeometry::new(&w, &r, &TrackGauge::default(), &WheelsetDims::default()).unwrap();
    for pose in [
        WheelsetPose::default(),
        WheelsetPose {
            vertical: -0.0003,
            ..WheelsetPose::default()
        },
    ] {
        let c = g.search(&pose);
        assert!(!c.left.is_empty());
        assert_eq!(c.left.len(), c.right.len());
        for (l, rr) in c.left.iter().zip(c.right.iter()) {
            assert_eq!((l.side, rr.side), (Side::Left, Side::Right));
            assert_eq!(l.wheel_y, rr.wheel_y);
            assert_eq!(l.rail_y, rr.rail_y);
            assert_eq!(l.position[1], -rr.position[1]);
            assert_eq!(l.position[2], rr.position[2]);
            assert_eq!(l.contact_angle, rr.contact_angle);
            assert_eq!(l.penetration, rr.penetration);
        }
    }
}

#[test]
fn rolling_radius_difference_is_odd_grows_and_jumps_to_the_flange() {
    let t = s1002_table(&WheelsetDims::default(), 0.008, 1e-4);
    assert_eq!(t.rolling_radius_difference(0.0), Some(0.0));
    for i in 1..=80 {
        let y = i as f64 * 1e-4;
        let (p, m) = (
            t.rolling_radius_difference(y).unwrap(),
            t.rolling_radius_difference(-y).unwrap(),
        );
        assert!((p + m).abs() < 1e-9, "Δr not odd at {y}: {p} vs {m}");
        assert!(
            t.roll(y).unwrap() > 0.0 && (t.roll(y).unwrap() + t.roll(-y).unwrap()).abs() < 1e-9
        );
    }
    // Non-decreasing in y; the largest single-step increase is where the contact jumps onto
    // the flange (contact angle above 45° after the step, wheel_y moving by > 5 mm).
    let s = t.samples();
    let mut jump = (0.0, 0);
    for i in 1..s.len() {
        let inc = s[i].rolling_radius_difference() - s[i - 1].rolling_radius_difference();
        assert!(inc > -1e-9, "Δr decreases at {}", s[i].lateral);
        if s[i].lateral > 0.0 && inc > jump.0 {
            jump = (inc, i);
        }
    }
    let (inc, i) = jump;
    assert!(
        s[i].contact_angle[0] > 45f64.to_radians(),
        "after the jump δ = {}",
        s[i].contact_angle[0]
    );
    assert!((s[i].wheel_y[0] - s[i - 1].wheel_y[0]).abs() > 0.005);
    assert!(inc > 0.005, "flange jump only {inc} m");
}

#[test]
fn two_point_contact_appears_before_flange_climb() {
    let (w, r) = s1002_uic60();
    let g = ContactGeometry::new(&w, &r, &TrackGauge::default(), &WheelsetDims::default()).unwrap();
    // Gap of the left wheel's second (non-active) contact in rigid contact at lateral y.
    let second_gap = |y: f64| -> Option<(f64, ContactPoint, ContactPoint)> {
        let (_, c) = g.rigid_contact(y, 0.0, None).ok()?;
        let pts: Vec<ContactPoint> = c.left.iter().copied().collect();
        if pts.len() < 2 {
            return None;
        }
        let (a, b) = (pts[0], pts[1]);
        Some((-(a.penetration.min(b.penetration)), a, b))
    };
    // Scan outwards until a second contact exists and its gap changes sign (the other becomes
    // the non-touching one): bisect for the lateral position where both touch.
    let mut lo = None;
    let mut y = 0.001;
    let mut prev: Option<(f64, f64)> = None;
    while y < 0.0065 {
        if let Some((gap, a, b)) = second_gap(y) {
            let which = if a.penetration < b.penetration {
                a.wheel_y
            } else {
                b.wheel_y
            };
            if let Some((py, pw)) = prev {
                if (pw - which).abs() > 0.005 {
                    lo = Some((py, y));
                    break;
                }
            }
            prev = Some((y, which));
            assert!(gap >= -1e-9);
        } else {
            prev = None;
        }
        y += 1e-4;
    }
    let (mut a, mut b) = lo.expect("no switch between two contacts found");
    let side_of = |y: f64| {
        second_gap(y).map(|(_, p, q)| {
            if p.penetration < q.penetration {
                p.wheel_y
            } else {
                q.wheel_y
            }
        })
    };
    let w_a = side_of(a).unwrap();
    for _ in 0..40 {
        let m = 0.5 * (a + b);
        match side_of(m) {
            Some(wm) if (wm - w_a).abs() < 0.005 => a = m,
            _ => b = m,
        }
    }
    let (gap, p, q) = second_gap(a).unwrap();
    assert!(
        gap.abs() < 1e-7,
        "both contacts should touch at the switch: gap {gap}"
    );
    assert!((p.wheel_y - q.wheel_y).abs() > 0.005);
    // Flange climb: the rigid wheelset rises steeply once the flange carries; the two-point
    // contact comes first.
    let t = ContactTable::from_geometry(&g, 0.0, 0.008, 1e-4).unwrap();
    let climb = t
        .samples()
        .windows(2)
        .find(|s| s[1].vertical - s[0].vertical > 0.001)
        .map(|s| s[1].lateral)
        .expect("no flange climb found");
    assert!(a < climb, "two-point contact at {a}, climb at {climb}");
}

#[test]
fn klingel_conical_wheelset_conicity_and_wavelength() {
    // A cone on a circular rail head, rigid contact with roll: first-order theory [der] gives
    // Δr = 2γy·(e + γR)/(e − γr₀) (the roll moves the contacts by r₀φ on the wheels and Rφ on
    // the rails); Klingel's linear theory is its γ → 0 limit.
    for (gamma, radius) in [(0.05, 0.3), (0.02, 0.05), (0.01, 0.3)] {
        let t = cone_table(gamma, radius);
        let (e, r0) = t.centred_contact().unwrap();
        let want = gamma * (e + gamma * radius) / (e - gamma * r0);
        let ge = t.equivalent_conicity(0.003).unwrap();
        assert!(
            (ge / want - 1.0).abs() < 1e-4,
            "γ = {gamma}, R = {radius}: γe = {ge}, theory {want}"
        );
        let lambda = t.kinematic_wavelength(0.003).unwrap();
        let klingel = std::f64::consts::TAU * (r0 * e / ge).sqrt();
        assert!(
            (lambda / klingel - 1.0).abs() < 1e-6,
            "λ = {lambda}, Klingel {klingel}"
        );
    }
}

#[test]
fn s1002_on_uic60_1_in_40_conicity_is_in_the_published_range() {
    let (w, r) = s1002_uic60();
    let t = ContactTable::build(
        &w,
        &r,
        &TrackGauge::default(),
        &WheelsetDims::default(),
        -0.005,
        0.005,
        1e-4,
    )
    .unwrap();
    let ge = t.equivalent_conicity(0.003).unwrap();
    assert!((0.1..=0.2).contains(&ge), "tan γe(3 mm) = {ge}");
}

#[test]
fn yawed_contact_leads_by_r_tan_delta_sin_psi() {
    let (w, r) = s1002_uic60();
    let dims = WheelsetDims::default();
    let g = ContactGeometry::new(&w, &r, &TrackGauge::default(), &dims).unwrap();
    let psi = 0.01;
    let pose = WheelsetPose {
        lateral: 0.008,
        vertical: 0.0,
        roll: 0.0,
        yaw: psi,
    };
    let c = g.search(&pose);
    let p = c
        .left
        .iter()
        .find(|p| p.kind == PatchKind::Flange)
        .expect("flange contact");
    // Without roll, n_x = 0 on the circle gives sin θ = −z′ tan ψ, and the circle's forward
    // axis has x-component cos ψ: the point leads the wheel centre by −r z′ sin ψ = r tan δ sin ψ.
    // The wheel plane itself sits at x = −(e₀ + s) sin ψ.
    let slope = w.slope(p.wheel_y);
    let plane_x = -(g.half_tape_distance() + p.wheel_y) * psi.sin();
    let lead = p.position[0] - plane_x;
    let want = -p.rolling_radius * slope * psi.sin();
    assert!((lead - want).abs() < 1e-12, "lead {lead} vs {want}");
    assert!(lead > 0.01, "a flange contact leads by centimetres: {lead}");
    // The right wheel's tread contact (small δ) stays within a centimetre of the axle plane.
    let q = c.right.deepest().unwrap();
    assert!(q.position[0].abs() < 0.01);
}

#[test]
fn table_interpolates_linearly_between_grid_points() {
    let (w, r) = s1002_uic60();
    let t = ContactTable::build(
        &w,
        &r,
        &TrackGauge::default(),
        &WheelsetDims::default(),
        -0.002,
        0.002,
        5e-4,
    )
    .unwrap();
    let s = t.samples();
    assert_eq!(s.len(), 9);
    let mid = t.at(0.5 * (s[5].lateral + s[6].lateral)).unwrap();
    assert!((mid.vertical - 0.5 * (s[5].vertical + s[6].vertical)).abs() < 1e-15);
    assert_eq!(t.at(s[3].lateral).unwrap().roll, s[3].roll);
    assert!(t.at(0.0021).is_none());
}

#[test]
fn vertical_equilibrium_carries_the_wheel_loads() {
    use crate::contact::normal::Material;
    let (w, r) = s1002_uic60();
    let g = ContactGeometry::new(&w, &r, &TrackGauge::default(), &WheelsetDims::default()).unwrap();
    // EU07-like static wheel load ≈ 100 kN, unequal to make the roll work.
    let loads = WheelLoads {
        left: 110e3,
        right: 90e3,
    };
    for (lateral, yaw) in [(0.0, 0.0), (0.002, 0.0), (0.003, 0.004)] {
        let e = g
            .vertical_equilibrium(lateral, yaw, loads, &Material::steel())
            .unwrap();
        for (side, q) in [(0, loads.left), (1, loads.right)] {
            let f = e.vertical_force(side);
            assert!(
                (f / q - 1.0).abs() < 1e-6,
                "y = {lateral}: side {side} carries {f} of {q}"
            );
        }
        // The heavier left wheel sinks deeper: its penetration is the larger one.
        let (pl, pr) = (
            e.contacts.left.deepest().unwrap(),
            e.contacts.right.deepest().unwrap(),
        );
        if lateral == 0.0 {
            assert!(pl.penetration > pr.penetration && pr.penetration > 0.0);
            // Hertz approach under ~100 kN on these curvatures: tens of micrometres.
            assert!(
                (2e-5..2e-4).contains(&pl.penetration),
                "δ = {}",
                pl.penetration
            );
        }
    }
}

#[test]
fn an_inclined_rail_file_gives_the_contacts_of_the_upright_rail_inclined_by_the_track() {
    use crate::contact::normal::Material;
    // The set-up of issue 8: 460 mm wheels, 10 kN each; from y ≈ 6.3 mm the left wheel is on
    // its flange, which the search lost on the pre-inclined rail.
    let wheel = s1002::wheel(&S1002Params::default()).unwrap();
    let (upright, inclined) = (uic60::rail(), uic60_inclined_1_in_40());
    let dims = WheelsetDims {
        nominal_rolling_radius: 0.46,
        ..WheelsetDims::default()
    };
    let track = TrackGauge::default();
    let as_data = TrackGauge {
        inclination: Inclination::None,
        ..track
    };
    let reference = ContactGeometry::new(&wheel, &upright, &track, &dims).unwrap();
    let from_data = ContactGeometry::new(&wheel, &inclined, &as_data, &dims).unwrap();
    let loads = WheelLoads {
        left: 10e3,
        right: 10e3,
    };
    let mut flange = 0;
    for i in 0..=36 {
        let lateral = i as f64 * 0.25e-3;
        let solve = |g: &ContactGeometry| {
            g.vertical_equilibrium(lateral, 0.0, loads, &Material::steel())
                .unwrap_or_else(|e| panic!("y = {lateral}: {e}"))
        };
        let (a, b) = (solve(&reference), solve(&from_data));
        for (side, (pa, pb)) in [
            (0, (&a.contacts.left, &b.contacts.left)),
            (1, (&a.contacts.right, &b.contacts.right)),
        ] {
            assert_eq!(pa.len(), pb.len(), "y = {lateral}, side {side}");
            for (k, (p, q)) in pa.iter().zip(pb.iter()).enumerate() {
                assert_eq!(p.kind, q.kind, "y = {lateral}, side {side}");
                for (x, y) in p.position.iter().zip(q.position) {
                    assert!((x - y).abs() < 1e-5, "y = {lateral}: {p:?} vs {q:?}");
                }
                let (na, nb) = (a.normal_forces[side][k], b.normal_forces[side][k]);
                assert!(
                    (na - nb).abs() <= 1e-3 * na.max(nb),
                    "y = {lateral}, side {side}: N {na} vs {nb}"
                );
                flange += usize::from(p.kind == PatchKind::Flange);
            }
        }
    }
    assert!(flange > 5, "flange contact at {flange} positions only");
}

#[test]
fn the_rigid_contact_of_s1002_on_uic60_folds_at_the_flange_and_a_cone_does_not() {
    let t = s1002_table(&WheelsetDims::default(), 0.01, 5e-5);
    let (Some(below), Some(above)) = t.folds() else {
        panic!("no fold on one side: {:?}", t.folds());
    };
    // The wheelset is lifted onto its flange within one step: its height jumps by millimetres.
    assert!((0.005..0.007).contains(&above), "fold at {above}");
    assert!((below + above).abs() < 1e-9, "folds at {below} and {above}");
    let at = |y: f64| t.at(y).unwrap().vertical;
    assert!(at(above) - at(above - 5e-5) > FOLD_SLOPE * 5e-5);
    // The coach's smaller wheels (r₀ = 0.46 m) rise steeply over a few steps instead of one.
    let small = WheelsetDims {
        nominal_rolling_radius: 0.46,
        ..WheelsetDims::default()
    };
    let t = s1002_table(&small, 0.01, 5e-5);
    let (_, Some(above)) = t.folds() else {
        panic!("no fold with r₀ = 0.46 m: {:?}", t.folds());
    };
    assert!((0.005..0.007).contains(&above), "fold at {above}");
    assert_eq!(cone_table(0.05, 0.3).folds(), (None, None));
}

#[test]
fn the_s1002_touches_its_flange_root_from_4_15_mm_and_a_cone_never() {
    // On the UIC60 1:40 the S1002 moved 4.15 mm towards its flange has a second distance
    // minimum on its flange root (wheel y −27.4 mm, 15° against the tread point's 6°) 0.11 mm
    // from touching, where there was none 50 µm closer to the centre; the two tread points of
    // the centred wheelset (2° apart) do not count. At 4.80 mm the root takes over as the
    // deepest point.
    let t = s1002_table(&WheelsetDims::default(), 0.008, 5e-5);
    let (gap, step) = (0.3e-3, 5f64.to_radians());
    let (Some(below), Some(above)) = t.second_contacts(gap, step) else {
        panic!("no second contact: {:?}", t.second_contacts(gap, step));
    };
    assert!(
        (above - 0.00415).abs() < 1e-9,
        "second contact from {above}"
    );
    assert!((below + above).abs() < 1e-9, "from {below} and {above}");
    let centred = t.contacts()[t.samples().len() / 2].left;
    assert!(centred.len() == 2, "{centred:?}");
    // A closer gap moves the onset out to where the root's gap has closed to it.
    let (_, Some(closer)) = t.second_contacts(0.05e-3, step) else {
        panic!("no second contact within 0.05 mm");
    };
    assert!(
        (0.0045..0.0047).contains(&closer),
        "within 0.05 mm from {closer}"
    );
    assert_eq!(
        cone_table(0.05, 0.3).second_contacts(gap, step),
        (None, None)
    );
}

#[test]
fn the_s1002_flange_crest_is_the_far_end_of_its_70_degree_flank() {
    let (w, r) = s1002_uic60();
    let g = ContactGeometry::new(&w, &r, &TrackGauge::default(), &WheelsetDims::default()).unwrap();
    let crest = g.flange_crest().expect("a flange");
    // Section E of the S1002 definition [pub]: z = −93.576667419 − 2.747477419·y from y =
    // −38.426669071 to −39.764473993 mm, atan(2.747477419) = 70.0°; the tip, 28 mm, at −55 mm.
    assert!((crest.angle.to_degrees() - 2.747477419f64.atan().to_degrees()).abs() < 0.01);
    assert!((crest.wheel_y + 0.039764473993).abs() < 2e-5, "{crest:?}");
    assert!((crest.tip_y + 0.055).abs() < 2e-5, "{crest:?}");
    assert!(crest.passed_by(-0.040) && !crest.passed_by(-0.039));
    let (w, r, track) = cone_on_circle(0.05, 0.3);
    let cone = ContactGeometry::new(&w, &r, &track, &WheelsetDims::default()).unwrap();
    assert_eq!(cone.flange_crest(), None);
}
