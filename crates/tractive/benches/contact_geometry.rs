//! Contact geometry speed: online search of both wheels at a two-point-contact pose, table
//! build over ±15 mm at 0.1 mm, table lookup, one wheel's contact from the table with Hertz
//! and Polach, and one wheel's semi-Hertzian patch with FASTSIM strip by strip (S1002 on
//! UIC60 1:40, standard gauge).

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use tractive::contact::geometry::{ContactGeometry, ContactTable, Side, WheelLoads, WheelsetPose};
use tractive::contact::kinematics::WheelsetVelocity;
use tractive::contact::non_elliptic::wheel_patches;
use tractive::contact::normal::choice::DEFAULT_SEMI_HERTZ_STRIPS;
use tractive::contact::normal::{HertzEllipse, Material};
use tractive::contact::patch::WheelsetContactModel;
use tractive::contact::profile::{s1002, uic60, S1002Params, TrackGauge, WheelsetDims};
use tractive::contact::tangential::fastsim::{Fastsim, TractionBound};
use tractive::contact::tangential::polach::{Polach, PolachParams};
use tractive::contact::tangential::{ContactPatch, CreepForceLaw, Creepage};

fn bench(c: &mut Criterion) {
    let wheel = s1002::wheel(&S1002Params::default()).expect("S1002");
    let rail = uic60::rail();
    let track = TrackGauge::default();
    let dims = WheelsetDims::default();
    let geometry = ContactGeometry::new(&wheel, &rail, &track, &dims).expect("geometry");
    // Two-point pose: the rigid-contact table point whose left wheel has two contacts closest
    // to touching together.
    let table = ContactTable::from_geometry(&geometry, 0.0, 0.008, 1e-4).expect("table");
    let (i, _) = table
        .contacts()
        .iter()
        .enumerate()
        .filter(|(_, c)| c.left.len() >= 2)
        .map(|(i, c)| {
            let worst = c
                .left
                .iter()
                .map(|p| -p.penetration)
                .fold(f64::MIN, f64::max);
            (i, worst)
        })
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .expect("two-point pose");
    let s = table.samples()[i];
    let pose = WheelsetPose {
        lateral: s.lateral,
        vertical: s.vertical,
        roll: s.roll,
        yaw: 0.002,
    };
    c.bench_function("search_both_wheels_two_point", |b| {
        b.iter(|| geometry.search(black_box(&pose)))
    });
    c.bench_function("table_build_15mm_0.1mm", |b| {
        b.iter(|| ContactTable::from_geometry(&geometry, -0.015, 0.015, 1e-4).expect("table"))
    });
    let full = ContactTable::from_geometry(&geometry, -0.015, 0.015, 1e-4).expect("table");
    c.bench_function("table_lookup", |b| b.iter(|| full.at(black_box(0.00437))));
    // One wheel's contact from the table: lookup, Hertz ellipse, Polach creep forces.
    let material = Material::steel();
    let law = Polach {
        params: PolachParams::dry(),
        material,
    };
    let creepage = Creepage::new(-0.002, 0.0005, 0.1);
    c.bench_function("table_hertz_polach_one_wheel", |b| {
        b.iter(|| {
            let sample = full.at(black_box(0.00437)).expect("inside the table");
            let (curv_a, curv_b) = sample.curvatures[0].relative();
            let load = black_box(98_000.0);
            let ellipse =
                HertzEllipse::from_curvatures(curv_a, curv_b, load, &material).expect("Hertzian");
            law.forces(&ContactPatch::from_ellipse(&ellipse, load), &creepage, 20.0)
        })
    });
    // One wheel's semi-Hertzian patch (the centred wheelset's two tread points at 10 kN, one
    // combined patch) and its FASTSIM forces strip by strip, 20 elements per strip.
    let loads = WheelLoads {
        left: 10e3,
        right: 10e3,
    };
    let centred = geometry
        .vertical_equilibrium(0.0, 0.0, loads, &material)
        .expect("equilibrium");
    let fastsim = Fastsim {
        material,
        friction_coefficient: 0.3,
        grid_x: 20,
        grid_y: 20,
        bound: TractionBound::Elliptic,
    };
    let r0 = dims.nominal_rolling_radius;
    let model = WheelsetContactModel {
        pose: centred.pose,
        nominal_radius: r0,
        velocity: WheelsetVelocity {
            forward: 2.0,
            rolling: 2.0 / r0,
            ..WheelsetVelocity::default()
        },
        regularisation_speed: 0.1,
        material,
        law: &fastsim,
    };
    c.bench_function("semi_hertz_fastsim_one_wheel", |b| {
        b.iter(|| {
            let patches = wheel_patches(
                &geometry,
                black_box(&centred.pose),
                Side::Left,
                &centred.contacts.left,
                DEFAULT_SEMI_HERTZ_STRIPS,
                &material,
            )
            .expect("patches");
            patches
                .iter()
                .map(|p| model.evaluate_non_elliptic(p).creep_forces.fx)
                .sum::<f64>()
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
