//! Contact geometry speed: online search of both wheels at a two-point-contact pose, table
//! build over ±15 mm at 0.1 mm, and table lookup (S1002 on UIC60 1:40, standard gauge).

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use tractive::contact::geometry::{ContactGeometry, ContactTable, WheelsetPose};
use tractive::contact::profile::{s1002, uic60, S1002Params, TrackGauge, WheelsetDims};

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
}

criterion_group!(benches, bench);
criterion_main!(benches);
