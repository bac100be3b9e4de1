//! Key results of a run, for `summary.json` and the command line.

use super::run::{EventKind, Simulation};
use super::solver::SolverStats;
use serde::Serialize;

/// Key results of a run. Units are in the field names.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    pub scenario: String,
    pub duration_s: f64,
    /// Time the run ended: `duration_s`, or earlier when it stopped at the end of the track.
    pub end_time_s: f64,
    /// Why the run's numbers cannot be trusted, one sentence each; empty for a sound run.
    pub problems: Vec<String>,
    /// What the user should know about the run that is no failure, one sentence each.
    pub warnings: Vec<String>,
    pub peak_main_current_a: f64,
    pub peak_line_current_a: f64,
    pub time_to_40_kmh_s: Option<f64>,
    pub time_to_60_kmh_s: Option<f64>,
    pub time_to_80_kmh_s: Option<f64>,
    pub final_speed_kmh: f64,
    pub final_distance_m: f64,
    pub energy_from_line_mj: f64,
    pub energy_in_starting_resistors_mj: f64,
    pub peak_tractive_effort_kn: f64,
    pub peak_wheel_creepage: f64,
    pub notches: usize,
    pub overload_trips: usize,
    /// Time of the first overload trip, if any.
    pub first_overload_trip_s: Option<f64>,
    pub final_position: u32,
    pub final_field_step: u32,
    pub energy_balance: EnergyBalance,
    pub solver: SolverStats,
    pub output_rows: usize,
}

/// Where the line's energy went, MJ, and the relative residual of the balance.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EnergyBalance {
    pub from_line_mj: f64,
    pub circuit_resistive_mj: f64,
    pub switching_mj: f64,
    pub stored_kinetic_spring_magnetic_mj: f64,
    pub running_resistance_mj: f64,
    pub gradient_mj: f64,
    pub curve_resistance_mj: f64,
    pub creep_mj: f64,
    pub gear_mj: f64,
    pub damping_mj: f64,
    pub relative_residual: f64,
}

const MJ: f64 = 1.0e6;

impl Summary {
    /// Summarise a finished run.
    pub fn of<S>(name: &str, duration_s: f64, sim: &Simulation<S>) -> Summary {
        let tracked = &sim.tracked;
        let trips: Vec<f64> = sim
            .events
            .iter()
            .filter(|e| e.kind == EventKind::OverloadTrip)
            .map(|e| e.t)
            .collect();
        let e = &sim.energy;
        let [t40, t60, t80] = tracked.milestones_s;
        Summary {
            scenario: name.to_string(),
            duration_s,
            end_time_s: sim.end_time,
            problems: sim.findings.problems.clone(),
            warnings: sim.findings.warnings.clone(),
            peak_main_current_a: tracked.peak_main_current_a,
            peak_line_current_a: tracked.peak_line_current_a,
            time_to_40_kmh_s: t40,
            time_to_60_kmh_s: t60,
            time_to_80_kmh_s: t80,
            final_speed_kmh: sim.end.speed * 3.6,
            final_distance_m: sim.end.position - sim.start_position,
            energy_from_line_mj: e.from_line / MJ,
            energy_in_starting_resistors_mj: e.starting_resistor_losses / MJ,
            peak_tractive_effort_kn: tracked.peak_tractive_effort_n / 1000.0,
            peak_wheel_creepage: tracked.peak_creepage,
            notches: sim
                .events
                .iter()
                .filter(|e| e.kind == EventKind::Notch)
                .count(),
            overload_trips: trips.len(),
            first_overload_trip_s: trips.first().copied(),
            final_position: sim.final_controller.position,
            final_field_step: sim.final_controller.field_step,
            energy_balance: EnergyBalance {
                from_line_mj: e.from_line / MJ,
                circuit_resistive_mj: e.circuit_losses / MJ,
                switching_mj: e.switching_losses / MJ,
                stored_kinetic_spring_magnetic_mj: e.stored / MJ,
                running_resistance_mj: e.running_resistance_work / MJ,
                gradient_mj: e.gradient_work / MJ,
                curve_resistance_mj: e.curve_resistance_work / MJ,
                creep_mj: e.creep_losses / MJ,
                gear_mj: e.gear_losses / MJ,
                damping_mj: e.damping_losses / MJ,
                relative_residual: e.relative_residual(),
            },
            solver: sim.stats,
            output_rows: sim.output_rows,
        }
    }
}
