//! The embedded EU07 start-up run from Rust: build the scenario, change it in code, simulate,
//! and read the summary and one recorded signal.
//!
//! `cargo run --release -p tractive --example startup`

use tractive::scenario::Scenario;
use tractive::sim::simulate;
use tractive::sim::summary::Summary;

pub fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut scenario = Scenario::eu07_default()?;
    scenario.train.mass_t = 300.0;
    scenario.name = "EU07 start-up, 300 t train".into();
    let sim = simulate(&scenario, &mut |_| {})?;
    let summary = Summary::of(&scenario.name, scenario.simulation.duration_s, &sim);
    println!("{}", summary.scenario);
    println!(
        "  peak main current   {:7.1} A",
        summary.peak_main_current_a
    );
    println!(
        "  after {:.0} s         {:7.1} km/h",
        summary.duration_s, summary.final_speed_kmh
    );
    println!(
        "  energy from line    {:7.1} MJ",
        summary.energy_from_line_mj
    );
    let current = sim.recording.column("I_t").ok_or("no I_t column")?;
    println!("  {} samples of the main current I_t", current.len());
    Ok(())
}
