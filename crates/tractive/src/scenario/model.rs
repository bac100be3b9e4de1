//! Scenario types: one struct per section of the scenario file. Units are in the field names.

use serde::{Deserialize, Serialize};

use crate::contact::tangential::choice::{CreepLawError, PolachChoice, PolachSet};
use crate::contact::tangential::polach::PolachParams;

use super::track_layout::{
    is_standard_gauge, is_standard_rail_centre_distance, is_zero, standard_gauge_mm,
    standard_rail_centre_distance_mm, CurveHand, IrregularitySource, RailInclination,
    TransitionKind,
};

/// Every input of a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// A readable title shown in outputs.
    pub name: String,
    pub simulation: Simulation,
    pub line: Line,
    pub motor: Motor,
    pub circuit: Circuit,
    pub control: Control,
    pub drive: Drive,
    pub locomotive: Locomotive,
    pub adhesion: Adhesion,
    pub train: Train,
    pub track: Track,
    /// The vehicle model; the longitudinal one when the section is absent.
    #[serde(default)]
    pub vehicle: super::Vehicle,
}

/// Time span, output sampling and solver tolerances.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Simulation {
    pub duration_s: f64,
    pub output_interval_s: f64,
    pub relative_tolerance: f64,
    pub absolute_tolerance: f64,
    pub max_step_s: f64,
    /// Most solver step attempts (accepted and rejected) of the whole run.
    pub max_steps: usize,
    /// Which signals the time series holds.
    #[serde(default)]
    pub signals: SignalSet,
    /// How the solver forms the Jacobian.
    #[serde(default)]
    pub jacobian: JacobianMethod,
    /// Which integration method runs.
    #[serde(default)]
    pub solver: SolverChoice,
}

/// The integration method (`simulation.solver`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SolverChoice {
    /// Our Rosenbrock-W method ROS34PW2 (order 3, L-stable), with exact event location.
    #[default]
    Ros34pw2,
    /// diffsol's BDF method, in builds with the `diffsol` feature; it takes no largest step,
    /// so `max_step_s` does not apply.
    Bdf,
}

/// How the solver forms the Jacobian by finite differences (`simulation.jacobian`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum JacobianMethod {
    /// One evaluation per group of states that no derivative reads together (Curtis, Powell &
    /// Reid), from the dependencies the components declare.
    #[default]
    Coloured,
    /// One evaluation per state.
    Dense,
}

/// The supply.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Line {
    pub voltage_v: f64,
    pub supply_resistance_ohm: f64,
}

/// One traction motor (all motors are alike).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Motor {
    pub armature_resistance_ohm: f64,
    pub field_resistance_ohm: f64,
    pub armature_inductance_h: f64,
    pub field_inductance_h: f64,
    pub rotor_inertia_kgm2: f64,
    /// Highest speed the motor may run at, rpm: with the gear ratio and the wheel diameter it
    /// sets the top speed the motors allow.
    pub max_speed_rpm: f64,
    pub magnetisation: MagnetisationTable,
}

/// k(I) = e/ω per motor at full field, as a table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MagnetisationTable {
    pub current_a: Vec<f64>,
    pub k_vs_per_rad: Vec<f64>,
}

/// Resistances of the controller positions and the field shunts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Circuit {
    pub fixed_resistance_ohm: f64,
    pub series_resistance_ohm: Vec<f64>,
    pub series_parallel_resistance_ohm: Vec<f64>,
    pub field_shunt_ohm: Vec<f64>,
}

/// How the controller is moved.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ControlMode {
    /// Current-limited automatic notching.
    Automatic,
    /// A driver's timetable of positions.
    Schedule,
}

/// The controller and its relays.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Control {
    pub mode: ControlMode,
    pub overload_current_a: f64,
    pub automatic: AutomaticNotching,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub schedule: Vec<ScheduleEntry>,
}

/// Settings of the automatic current-limited start.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AutomaticNotching {
    pub notching_current_a: f64,
    pub min_dwell_s: f64,
    pub target_speed_kmh: f64,
    pub field_weakening: bool,
}

/// From `t_s` on, the controller is at `position` with field-weakening step `field_step`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScheduleEntry {
    pub t_s: f64,
    pub position: u32,
    #[serde(default)]
    pub field_step: u32,
}

/// Gear and drive between motor and wheelset.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Drive {
    pub gear_ratio: f64,
    pub gear_efficiency: f64,
    pub wheelset_inertia_kgm2: f64,
    pub flexible: bool,
    pub torsional_stiffness_nm_per_rad: f64,
    pub damping_ratio: f64,
}

/// The locomotive body.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Locomotive {
    pub mass_t: f64,
    /// One traction motor per wheelset; the motors form two equal groups.
    pub wheelsets: usize,
    pub wheel_diameter_m: f64,
}

/// Wheel–rail adhesion model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AdhesionModel {
    /// Polach's creep-force law: the wheels may slip.
    Polach,
    /// Rolling without slip.
    Ideal,
}

/// Adhesion settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Adhesion {
    pub model: AdhesionModel,
    /// Polach parameter set (`dry`, `wet`, `wet_linear_fit`).
    pub rail: PolachSet,
    /// Static friction μ0 replacing the set's own.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub friction_coefficient: Option<f64>,
    pub regularisation_speed_m_s: f64,
    pub rail_crown_radius_m: f64,
}

impl Adhesion {
    /// Polach's law as `rail` and `friction_coefficient` choose it.
    pub fn polach(&self) -> PolachChoice {
        PolachChoice {
            rail: self.rail,
            friction_coefficient: self.friction_coefficient,
        }
    }

    /// Validated Polach parameters of `model = "polach"`, `None` for `ideal` (the error's
    /// field lies under `adhesion.`).
    pub fn creep_law(&self) -> Result<Option<PolachParams>, CreepLawError> {
        match self.model {
            AdhesionModel::Ideal => Ok(None),
            AdhesionModel::Polach => self.polach().validate().map(Some),
        }
    }
}

/// How the trailing load is attached.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Coupling {
    /// Added to the locomotive's mass (the paper's simplification).
    Lumped,
    /// A separate mass behind a drawbar spring–damper.
    Drawbar,
}

/// The trailing load.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Train {
    pub coupling: Coupling,
    pub mass_t: f64,
    pub rotating_mass_factor: f64,
    /// Number of coaches behind the drawbar, each of mass_t / coaches (drawbar coupling only).
    #[serde(default = "one_coach")]
    pub coaches: usize,
    pub drawbar_stiffness_n_per_m: f64,
    pub drawbar_damping_n_s_per_m: f64,
    pub resistance: RunningResistance,
}

/// r(v) = a + b·v + c·v² in N per tonne, v in km/h.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunningResistance {
    pub a_n_per_t: f64,
    pub b_n_per_t_per_kmh: f64,
    pub c_n_per_t_per_kmh2: f64,
}

/// The track as consecutive segments from `start_m`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Track {
    pub start_m: f64,
    /// What the run does when the vehicle passes the end of the last segment.
    pub beyond_end: BeyondEnd,
    pub segments: Vec<TrackSegment>,
    /// Track gauge, mm.
    #[serde(
        default = "standard_gauge_mm",
        skip_serializing_if = "is_standard_gauge"
    )]
    pub gauge_mm: f64,
    /// Distance between the rail centres, over which cant is measured, mm.
    #[serde(
        default = "standard_rail_centre_distance_mm",
        skip_serializing_if = "is_standard_rail_centre_distance"
    )]
    pub rail_centre_distance_mm: f64,
    /// Inclination of the rails towards the track centre.
    #[serde(default, skip_serializing_if = "RailInclination::is_default")]
    pub rail_inclination: RailInclination,
    /// Irregularities of the rails, measured or drawn from a spectrum; none when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub irregularities: Option<IrregularitySource>,
}

/// What happens when the vehicle passes the end of the track data (`track.beyond_end`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BeyondEnd {
    /// The last segment's gradient and curvature go on; the summary warns of it.
    Continue,
    /// The run ends where the track data end; the summary says so.
    Stop,
}

/// A stretch of constant gradient: straight, a circular curve, or a transition whose
/// curvature and cant run linearly from the previous segment's to the next one's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrackSegment {
    pub length_m: f64,
    pub gradient_permille: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub curve_radius_m: Option<f64>,
    /// Which way the curve turns (a curve only).
    #[serde(default, skip_serializing_if = "CurveHand::is_default")]
    pub curve_hand: CurveHand,
    /// Superelevation of the outer rail over the inner one, mm (a curve only).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub cant_mm: f64,
    /// A transition between its neighbours instead of a segment of its own curvature.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub transition: Option<TransitionKind>,
}

/// Which signals a run records (`simulation.signals`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SignalSet {
    /// Every signal of every component.
    #[default]
    All,
    /// The signals the paper's figures and the standard plots need.
    Figures,
    /// No time series: the summary only (for sweeps).
    SummaryOnly,
}

fn one_coach() -> usize {
    1
}
