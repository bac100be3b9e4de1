//! A 100-case Monte-Carlo study of the default start-up on the longitudinal model (train mass
//! uniform in 150–450 t, no time series) on 1 and 2 worker threads; cases per second = 100 / the
//! time per iteration.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use std::path::Path;
use tractive::study::Study;

/// The study, as a user would write it.
const MONTE_CARLO: &str = "\
set = [\"vehicle.model=longitudinal\"]
[[vary]]
path = \"train.mass_t\"
uniform = [150.0, 450.0]
samples = 100
seed = 2014
";

fn monte_carlo(c: &mut Criterion) {
    let study =
        Study::from_text("monte_carlo.toml", MONTE_CARLO, Path::new(".")).expect("a valid study");
    let mut group = c.benchmark_group("study_monte_carlo_100_cases");
    group.sample_size(10);
    group.throughput(Throughput::Elements(study.cases.len() as u64));
    for jobs in [1, 2] {
        group.bench_function(format!("jobs_{jobs}"), |b| {
            b.iter(|| study.run(jobs, &|_| {}).expect("worker threads"))
        });
    }
    group.finish();
}

criterion_group!(benches, monte_carlo);
criterion_main!(benches);
