//! Cost of the wheel–rail contact laws: Hertz + Polach for one wheel, FASTSIM 20×20, Kalker linear.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use tractive::contact::normal::{HertzEllipse, Material};
use tractive::contact::tangential::fastsim::{Fastsim, TractionBound};
use tractive::contact::tangential::kalker::KalkerLinear;
use tractive::contact::tangential::polach::{Polach, PolachParams};
use tractive::contact::tangential::{ContactPatch, CreepForceLaw, Creepage};

fn contact_laws(c: &mut Criterion) {
    let steel = Material::steel();
    let creepage = Creepage {
        longitudinal: -2.0e-3,
        lateral: 5.0e-4,
        spin: 0.1,
    };
    let normal_force = 1.0e5;
    let polach = Polach {
        params: PolachParams::dry(),
        material: steel,
    };
    c.bench_function("hertz_from_radii_plus_polach", |bench| {
        bench.iter(|| {
            let ellipse = HertzEllipse::from_radii(
                black_box(0.625),
                f64::INFINITY,
                black_box(0.3),
                black_box(normal_force),
                &steel,
            )
            .map(|e| ContactPatch::from_ellipse(&e, normal_force));
            ellipse.map(|patch| polach.forces(&patch, black_box(&creepage), 20.0))
        })
    });

    let patch = HertzEllipse::from_radii(0.625, f64::INFINITY, 0.3, normal_force, &steel)
        .map(|e| ContactPatch::from_ellipse(&e, normal_force))
        .unwrap_or(ContactPatch {
            a: 7.0e-3,
            b: 5.0e-3,
            normal_force,
        });
    let fastsim = Fastsim {
        material: steel,
        friction_coefficient: 0.3,
        grid_x: 20,
        grid_y: 20,
        bound: TractionBound::Elliptic,
    };
    c.bench_function("fastsim_20x20", |bench| {
        bench.iter(|| fastsim.forces(black_box(&patch), black_box(&creepage), 20.0))
    });

    let kalker = KalkerLinear { material: steel };
    c.bench_function("kalker_linear", |bench| {
        bench.iter(|| kalker.forces(black_box(&patch), black_box(&creepage), 20.0))
    });
}

criterion_group!(benches, contact_laws);
criterion_main!(benches);
