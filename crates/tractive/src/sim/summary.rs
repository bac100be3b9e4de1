//! Key results of a run, for `summary.json` and the command line.

use super::run::{EventKind, Simulation};
use super::solver::SolverStats;
use serde::Serialize;

/// Key results of a run. Units are in the field names.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    pub scenario: String,
    pub duration_s: f64,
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

/// First time the series `speed` reaches `level`, interpolated between samples.
pub fn first_crossing(time: &[f64], values: &[f64], level: f64) -> Option<f64> {
    let k = values.iter().position(|&v| v >= level)?;
    if k == 0 {
        return Some(time[0]);
    }
    let (t0, t1, v0, v1) = (time[k - 1], time[k], values[k - 1], values[k]);
    Some(t0 + (level - v0) / (v1 - v0) * (t1 - t0))
}

fn peak_abs(values: &[f64]) -> f64 {
    values.iter().fold(0.0_f64, |m, v| m.max(v.abs()))
}

const MJ: f64 = 1.0e6;

impl Summary {
    /// Summarise a finished run.
    pub fn of(name: &str, duration_s: f64, sim: &Simulation) -> Summary {
        let rec = &sim.recording;
        let col = |name: &str| rec.column(name).unwrap_or_default();
        let t = col("t");
        let speed = col("speed");
        let creep = ["s_1", "s_2", "s_3", "s_4"]
            .iter()
            .map(|s| peak_abs(&col(s)))
            .fold(0.0, f64::max);
        let last = |name: &str| col(name).last().copied().unwrap_or(0.0);
        let x = col("x_w1");
        let trips: Vec<f64> = sim
            .events
            .iter()
            .filter(|e| e.kind == EventKind::OverloadTrip)
            .map(|e| e.t)
            .collect();
        let e = &sim.energy;
        Summary {
            scenario: name.to_string(),
            duration_s,
            peak_main_current_a: peak_abs(&col("I_t")).max(peak_abs(&col("I_t34"))),
            peak_line_current_a: peak_abs(&col("I_line")),
            time_to_40_kmh_s: first_crossing(&t, &speed, 40.0),
            time_to_60_kmh_s: first_crossing(&t, &speed, 60.0),
            time_to_80_kmh_s: first_crossing(&t, &speed, 80.0),
            final_speed_kmh: last("speed"),
            final_distance_m: x.last().copied().unwrap_or(0.0) - x.first().copied().unwrap_or(0.0),
            energy_from_line_mj: e.from_line / MJ,
            energy_in_starting_resistors_mj: e.starting_resistor_losses / MJ,
            peak_tractive_effort_kn: col("F_t").iter().fold(0.0_f64, |m, &v| m.max(v)) / 1000.0,
            peak_wheel_creepage: creep,
            notches: sim
                .events
                .iter()
                .filter(|e| e.kind == EventKind::Notch)
                .count(),
            overload_trips: trips.len(),
            first_overload_trip_s: trips.first().copied(),
            final_position: sim.events.last().map_or(0, |e| e.controller.position),
            final_field_step: sim.events.last().map_or(0, |e| e.controller.field_step),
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
            output_rows: rec.len(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::first_crossing;

    #[test]
    fn crossing_is_interpolated_between_samples() {
        let t = [0.0, 1.0, 2.0];
        let v = [0.0, 30.0, 50.0];
        assert_eq!(first_crossing(&t, &v, 40.0), Some(1.5));
        assert_eq!(first_crossing(&t, &v, 60.0), None);
    }
}
