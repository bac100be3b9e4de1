//! One start-up with scenario overrides given as arguments, printing the solver statistics: the
//! program the README's instruction counts come from.
//!
//! `cargo run --release -p tractive --example solver_stats -- vehicle.model=longitudinal
//! drive.flexible=false`; under `valgrind --tool=callgrind` for the counts. The embedded EU07
//! scenario (the multibody vehicle) unless the environment variable `SCENARIO` names a scenario
//! file.

use tractive::scenario::Scenario;
use tractive::sim::simulate;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let overrides: Vec<String> = std::env::args().skip(1).collect();
    let file = match std::env::var("SCENARIO") {
        Ok(path) => Some((path.clone(), std::fs::read_to_string(path)?)),
        Err(_) => None,
    };
    let source = file.as_ref().map(|(p, t)| (p.into(), t.as_str()));
    let scenario = Scenario::from_sources(source, &overrides)?;
    let s = simulate(&scenario, &mut |_| {})?.stats;
    println!(
        "{} steps, {} rejected, {} RHS, {} Jacobians, {} LU",
        s.steps, s.rejected_steps, s.rhs_evaluations, s.jacobian_evaluations, s.lu_decompositions
    );
    Ok(())
}
