//! Cost of the traction-circuit model's hot functions (right-hand side, curve lookup, power) and
//! of the steady-state solver used for initial states.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use tractive::electric::circuit::{
    derivatives, power, steady_state, CircuitParams, CircuitSetting, Currents, Field, Grouping,
};
use tractive::scenario::Scenario;

fn settings() -> [(&'static str, CircuitSetting); 2] {
    [
        (
            "series_shunted",
            CircuitSetting {
                grouping: Grouping::Series,
                starting_resistance: 2.025,
                field: Field::Shunted {
                    shunt_resistance: 0.06,
                },
            },
        ),
        (
            "series_parallel_full",
            CircuitSetting {
                grouping: Grouping::SeriesParallel,
                starting_resistance: 0.89,
                field: Field::Full,
            },
        ),
    ]
}

fn bench_circuit(c: &mut Criterion) {
    let eu07 = Scenario::eu07_default()
        .expect("default scenario is valid")
        .circuit_params()
        .expect("default magnetisation is valid");
    let params = CircuitParams {
        supply_resistance: 0.2,
        ..eu07
    };
    let speeds = [60.0, 61.0, 59.0, 60.5];
    let currents = Currents {
        armature: [450.0, 450.0],
        field: [300.0, 305.0],
    };
    for (name, setting) in settings() {
        c.bench_function(&format!("derivatives/{name}"), |b| {
            b.iter(|| derivatives(&params, &setting, black_box(&currents), black_box(&speeds)))
        });
        c.bench_function(&format!("power/{name}"), |b| {
            b.iter(|| power(&params, &setting, black_box(&currents), black_box(&speeds)))
        });
        c.bench_function(&format!("steady_state/{name}"), |b| {
            b.iter(|| steady_state(&params, &setting, black_box(&speeds)))
        });
    }
    let m = &params.magnetisation;
    c.bench_function("magnetisation/k", |b| b.iter(|| m.k(black_box(437.0))));
}

criterion_group!(benches, bench_circuit);
criterion_main!(benches);
