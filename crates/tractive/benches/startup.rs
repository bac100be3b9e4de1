//! The default 120 s EU07 start-up, end to end (model build, integration, recording).

use criterion::{criterion_group, criterion_main, Criterion};
use tractive::scenario::Scenario;
use tractive::sim::simulate;

fn startup(c: &mut Criterion) {
    let variants: [(&str, Vec<String>); 3] = [
        ("default_120s", vec![]),
        ("rigid_drive_120s", vec!["drive.flexible=false".into()]),
        (
            "rigid_drive_ideal_adhesion_120s",
            vec!["drive.flexible=false".into(), "adhesion.model=ideal".into()],
        ),
    ];
    let mut group = c.benchmark_group("startup");
    group.sample_size(20);
    for (name, overrides) in variants {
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

criterion_group!(benches, startup);
criterion_main!(benches);
