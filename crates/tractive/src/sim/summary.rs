//! Key results of a run, for `summary.json` and the command line.

use super::run::{EventKind, Simulation};
use super::solver::SolverStats;
use super::tracker::SLIP_CREEPAGE;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Key results of a run. Units are in the field names.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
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
    pub time_to_100_kmh_s: Option<f64>,
    /// Distance travelled when the speed first reached 40 km/h (and so on), m.
    pub distance_to_40_kmh_m: Option<f64>,
    pub distance_to_60_kmh_m: Option<f64>,
    pub distance_to_80_kmh_m: Option<f64>,
    pub distance_to_100_kmh_m: Option<f64>,
    /// Speed where the steady tractive effort of the last notch meets the train's resistance
    /// on the ruling gradient of the track (see `tractive::sim::running_limits`); `None` when
    /// there is no such speed below 400 km/h.
    pub balancing_speed_kmh: Option<f64>,
    /// Top speed the motors allow: `motor.max_speed_rpm` at the wheels through the gear;
    /// `None` for a vehicle without motors.
    pub top_speed_kmh: Option<f64>,
    /// Largest speed of any motor during the run, rpm.
    pub peak_motor_speed_rpm: f64,
    pub final_speed_kmh: f64,
    pub final_distance_m: f64,
    pub energy_from_line_mj: f64,
    pub energy_in_starting_resistors_mj: f64,
    /// Energy put in (from the line; by the holding force for a vehicle held at speed) per km
    /// travelled, kWh/km; `None` for a train that did not move.
    pub energy_per_km_kwh: Option<f64>,
    /// The same per tonne (locomotive and trailing load) and km, Wh/(t·km).
    pub energy_per_tonne_km_wh: Option<f64>,
    /// Root mean square over the run of the main current (the largest armature current, also
    /// `peak_main_current_a`'s), the motors' thermal load, A.
    pub rms_main_current_a: f64,
    pub peak_tractive_effort_kn: f64,
    pub peak_wheel_creepage: f64,
    /// Time the largest creepage of any wheel spent above `slip_creepage` (macro-slip), s.
    pub slip_time_s: f64,
    /// The creepage threshold of `slip_time_s`, -.
    pub slip_creepage: f64,
    /// Largest Y/Q of any wheel over Nadal's flange-climb limit at its contact angle (above 1 a
    /// flange may climb; zero without flange contact, and for the longitudinal model), -.
    pub peak_flange_climb_ratio: f64,
    pub notches: usize,
    pub overload_trips: usize,
    /// Time of the first overload trip, if any.
    pub first_overload_trip_s: Option<f64>,
    pub final_position: u32,
    pub final_field_step: u32,
    /// Time spent on each controller position, s, keyed by the position, zero-padded to sort
    /// in order (`"00"` is off); the times add up to `end_time_s`.
    pub time_at_position_s: BTreeMap<String, f64>,
    pub energy_balance: EnergyBalance,
    pub solver: SolverStats,
    pub output_rows: usize,
}

/// Where the energy put in (from the line, by a holding force) went, MJ, and the relative
/// residual of the balance.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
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
    /// Work of the force holding a vehicle without motors at its speed.
    #[serde(default)]
    pub holding_mj: f64,
    /// Work of the rails on the wheelsets as their irregularities move under them.
    #[serde(default)]
    pub track_irregularities_mj: f64,
    pub relative_residual: f64,
}

const MJ: f64 = 1.0e6;

/// The key of `position` in `time_at_position_s`: zero-padded to the digits of the `last`.
pub fn position_key(position: usize, last: usize) -> String {
    let digits = last.to_string().len();
    format!("{position:0digits$}")
}

/// One kilowatt-hour, J.
const KWH: f64 = 3.6e6;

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
        let [t40, t60, t80, t100] = tracked.milestones_s;
        let [x40, x60, x80, x100] = tracked
            .milestone_chainages_m
            .map(|x| x.map(|x| x - sim.start_position));
        let distance_m = sim.end.position - sim.start_position;
        let km = (distance_m > 0.0).then_some(distance_m / 1000.0);
        let per_km_kwh = km.map(|km| (e.from_line + e.holding_work) / KWH / km);
        let last = sim.time_at_position_s.len().saturating_sub(1);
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
            time_to_100_kmh_s: t100,
            distance_to_40_kmh_m: x40,
            distance_to_60_kmh_m: x60,
            distance_to_80_kmh_m: x80,
            distance_to_100_kmh_m: x100,
            balancing_speed_kmh: sim.balancing_speed_kmh,
            top_speed_kmh: sim.motor_top_speed_kmh,
            peak_motor_speed_rpm: tracked.peak_motor_speed * 60.0 / std::f64::consts::TAU,
            final_speed_kmh: sim.end.speed * 3.6,
            final_distance_m: distance_m,
            energy_from_line_mj: e.from_line / MJ,
            energy_in_starting_resistors_mj: e.starting_resistor_losses / MJ,
            energy_per_km_kwh: per_km_kwh,
            energy_per_tonne_km_wh: per_km_kwh.map(|kwh| kwh * 1000.0 / sim.gross_mass_t),
            rms_main_current_a: (tracked.main_current_square_integral
                / sim.end_time.max(f64::MIN_POSITIVE))
            .sqrt(),
            peak_tractive_effort_kn: tracked.peak_tractive_effort_n / 1000.0,
            peak_wheel_creepage: tracked.peak_creepage,
            slip_time_s: tracked.slip_time_s,
            slip_creepage: SLIP_CREEPAGE,
            peak_flange_climb_ratio: tracked.peak_flange_climb_ratio,
            notches: sim
                .events
                .iter()
                .filter(|e| e.kind == EventKind::Notch)
                .count(),
            overload_trips: trips.len(),
            first_overload_trip_s: trips.first().copied(),
            final_position: sim.final_controller.position,
            final_field_step: sim.final_controller.field_step,
            time_at_position_s: sim
                .time_at_position_s
                .iter()
                .enumerate()
                .map(|(p, &t)| (position_key(p, last), t))
                .collect(),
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
                holding_mj: e.holding_work / MJ,
                track_irregularities_mj: e.track_work / MJ,
                relative_residual: e.relative_residual(),
            },
            solver: sim.stats,
            output_rows: sim.output_rows,
        }
    }
}
