//! The default 120 s EU07 start-up, end to end (model build, integration, recording): on the
//! longitudinal model (the paper's one-body vehicle) and with the multibody vehicle.

use criterion::{criterion_group, criterion_main, Criterion};
use tractive::scenario::Scenario;
use tractive::sim::simulate;

fn startup(c: &mut Criterion) {
    let mut variants: Vec<(&str, Vec<String>)> = vec![
        ("default_120s", vec![]),
        ("rigid_drive_120s", vec!["drive.flexible=false".into()]),
        (
            "rigid_drive_ideal_adhesion_120s",
            vec!["drive.flexible=false".into(), "adhesion.model=ideal".into()],
        ),
    ];
    if cfg!(feature = "diffsol") {
        variants.push(("default_120s_bdf", vec!["simulation.solver=bdf".into()]));
    }
    let mut group = c.benchmark_group("startup");
    group.sample_size(20);
    for (name, mut overrides) in variants {
        overrides.insert(0, "vehicle.model=longitudinal".into());
        let scenario = Scenario::from_sources(None, &overrides).expect("valid scenario");
        let stats = simulate(&scenario, &mut |_| {}).expect("run").stats;
        println!(
            "{name}: {} steps, {} rejected, {} rhs evaluations, {} jacobians, {} LU",
            stats.steps,
            stats.rejected_steps,
            stats.rhs_evaluations,
            stats.jacobian_evaluations,
            stats.lu_decompositions
        );
        group.bench_function(name, |b| {
            b.iter(|| simulate(&scenario, &mut |_| {}).expect("run"))
        });
    }
    group.finish();
}

/// A model with 113 states: the Co'Co' variant (six flexible drives, six creeping wheelsets)
/// pulling 40 coaches on drawbars, with the coloured and the dense finite-difference Jacobian.
fn coloured_jacobian(c: &mut Criterion) {
    let text = include_str!("../../../scenarios/coco_six_motors.toml");
    let mut group = c.benchmark_group("coco_40_coaches_120s");
    group.sample_size(10);
    for method in ["coloured", "dense"] {
        let overrides = [
            "train.coupling=drawbar".to_string(),
            "train.coaches=40".to_string(),
            "simulation.signals=summary_only".to_string(),
            format!("simulation.jacobian={method}"),
        ];
        let scenario =
            Scenario::from_sources(Some(("coco_six_motors.toml".into(), text)), &overrides)
                .expect("valid scenario");
        let stats = simulate(&scenario, &mut |_| {}).expect("run").stats;
        println!(
            "{method}: {} steps, {} rhs evaluations, {} jacobians",
            stats.steps, stats.rhs_evaluations, stats.jacobian_evaluations
        );
        group.bench_function(method, |b| {
            b.iter(|| simulate(&scenario, &mut |_| {}).expect("run"))
        });
    }
    group.finish();
}

/// The 3D start-up: `scenarios/eu07_3d_straight.toml` (multibody vehicle, contact table,
/// Polach dry, five coaches on drawbars), 120 s, without a time series.
fn multibody(c: &mut Criterion) {
    let text = include_str!("../../../scenarios/eu07_3d_straight.toml");
    let overrides = ["simulation.signals=summary_only".to_string()];
    let scenario = Scenario::from_sources(Some(("eu07_3d_straight.toml".into(), text)), &overrides)
        .expect("valid scenario");
    let stats = simulate(&scenario, &mut |_| {}).expect("run").stats;
    println!(
        "multibody: {} steps, {} rejected, {} rhs evaluations, {} jacobians",
        stats.steps, stats.rejected_steps, stats.rhs_evaluations, stats.jacobian_evaluations
    );
    let mut group = c.benchmark_group("multibody_3d_120s");
    group.sample_size(10);
    group.bench_function("eu07_3d_straight", |b| {
        b.iter(|| simulate(&scenario, &mut |_| {}).expect("run"))
    });
    group.finish();
}

criterion_group!(benches, startup, coloured_jacobian, multibody);
criterion_main!(benches);
