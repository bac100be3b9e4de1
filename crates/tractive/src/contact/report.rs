//! The report of one evaluated contact patch ([`super::patch`]): Hertz ellipse, creepages and
//! creep forces, in the contact plane and in track axes; and that of a semi-Hertzian patch
//! ([`super::non_elliptic`]). Field names carry their SI unit, as `tractive contact point
//! --json` prints them.

use super::geometry::{ContactPoint, PatchKind, Side};
use super::non_elliptic::{NonEllipticEvaluation, WheelPatch};
use super::patch::{PatchEvaluation, PatchLoad};
use serde::Serialize;

/// A vector in track axes, as printed.
pub type Vec3 = [f64; 3];

/// Whether the patch carries load.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Status {
    /// Penetrating, Hertzian: ellipse and forces computed.
    Contact,
    /// Not penetrating (a gap): no forces.
    Gap,
    /// Penetrating but not Hertzian (a relative curvature ≤ 0): no ellipse, no forces.
    NonHertzian,
}

/// Creepages of the wheel relative to the rail.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CreepageReport {
    /// ξ, along the rolling direction (-).
    pub longitudinal: f64,
    /// η, lateral in the contact plane (-).
    pub lateral: f64,
    /// φ, about the contact normal (1/m).
    pub spin_per_m: f64,
}

/// Creep forces of the rail on the wheel in the contact frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PlaneForces {
    /// Along the rolling direction x (N).
    pub fx_n: f64,
    /// Lateral in the contact plane, y (N).
    pub fy_n: f64,
    /// Spin moment about the normal (N·m).
    pub mz_nm: f64,
}

/// Forces of the rail on the wheel in track axes (x forward, y left, z up).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TrackForces {
    /// Creep force F_x·x + F_y·y (N).
    pub creep_force_n: Vec3,
    /// Whole contact force: creep force plus the normal force N·n (N).
    pub force_n: Vec3,
    /// Spin moment M_z·n (N·m).
    pub moment_nm: Vec3,
}

/// Contact frame axes in track axes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FrameReport {
    /// Rolling direction x.
    pub x: Vec3,
    /// Lateral direction y = n × x.
    pub y: Vec3,
    /// Rail surface normal n, into the wheel.
    pub n: Vec3,
}

/// One contact patch.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PatchReport {
    /// `left` or `right`.
    pub side: &'static str,
    /// `tread` or `flange` (contact angle ≥ 30°).
    pub kind: &'static str,
    /// Load state.
    pub status: Status,
    /// Position on the wheel profile, its own y from the tape circle, + to the field side (m).
    pub wheel_profile_y_m: f64,
    /// Position on the rail profile, its own upright y from the head centre, + to the field side (m).
    pub rail_profile_y_m: f64,
    /// Contact point on the rail surface in track axes (m).
    pub position_m: Vec3,
    /// Angle of the normal from the vertical, + leaning towards the track centre (rad).
    pub contact_angle_rad: f64,
    /// Distance from the axle to the wheel's contact point (m).
    pub rolling_radius_m: f64,
    /// Overlap along the normal, + penetration, − gap (m).
    pub penetration_m: f64,
    /// Relative curvature A in the rolling direction, ½κ_wheel (1/m).
    pub curvature_a_per_m: f64,
    /// Relative curvature B lateral, ½(κ_wheel + κ_rail) (1/m).
    pub curvature_b_per_m: f64,
    /// Hertz semi-axis along the rolling direction (m).
    pub semi_axis_a_m: Option<f64>,
    /// Hertz semi-axis lateral (m).
    pub semi_axis_b_m: Option<f64>,
    /// Maximum Hertz pressure (Pa).
    pub max_pressure_pa: Option<f64>,
    /// Normal force (N).
    pub normal_force_n: f64,
    /// Reference speed of the creepages (m/s).
    pub reference_speed_m_s: f64,
    /// Creepages from the wheelset kinematics.
    pub creepage: CreepageReport,
    /// Creep forces in the contact frame.
    pub contact_plane: Option<PlaneForces>,
    /// Forces in track axes.
    pub track: Option<TrackForces>,
    /// Contact frame.
    pub contact_frame: FrameReport,
    /// Why no forces were computed (non-Hertzian patches).
    pub message: Option<String>,
}

impl PatchReport {
    /// The report of `point` evaluated as `evaluation`.
    pub fn new(point: &ContactPoint, evaluation: &PatchEvaluation) -> Self {
        let kinematics = &evaluation.kinematics;
        let (creep, frame) = (&kinematics.creepage, &kinematics.frame);
        let (curv_a, curv_b) = point.curvatures.relative();
        let mut report = PatchReport {
            side: match point.side {
                Side::Left => "left",
                Side::Right => "right",
            },
            kind: match point.kind {
                PatchKind::Tread => "tread",
                PatchKind::Flange => "flange",
            },
            status: Status::Gap,
            wheel_profile_y_m: point.wheel_y,
            rail_profile_y_m: point.rail_y,
            position_m: point.position,
            contact_angle_rad: point.contact_angle,
            rolling_radius_m: point.rolling_radius,
            penetration_m: point.penetration,
            curvature_a_per_m: curv_a,
            curvature_b_per_m: curv_b,
            semi_axis_a_m: None,
            semi_axis_b_m: None,
            max_pressure_pa: None,
            normal_force_n: 0.0,
            reference_speed_m_s: kinematics.reference_speed,
            creepage: CreepageReport {
                longitudinal: creep.longitudinal,
                lateral: creep.lateral,
                spin_per_m: creep.spin,
            },
            contact_plane: None,
            track: None,
            contact_frame: FrameReport {
                x: frame.x.into(),
                y: frame.y.into(),
                n: frame.n.into(),
            },
            message: None,
        };
        match &evaluation.load {
            PatchLoad::Unloaded => {}
            PatchLoad::NonHertzian(why) => {
                report.status = Status::NonHertzian;
                report.message = Some(why.to_string());
            }
            PatchLoad::Loaded(patch) => {
                report.status = Status::Contact;
                report.semi_axis_a_m = Some(patch.ellipse.a);
                report.semi_axis_b_m = Some(patch.ellipse.b);
                report.max_pressure_pa = Some(patch.ellipse.max_pressure);
                report.normal_force_n = patch.normal_force;
                let forces = &patch.creep_forces;
                report.contact_plane = Some(PlaneForces {
                    fx_n: forces.fx,
                    fy_n: forces.fy,
                    mz_nm: forces.mz,
                });
                report.track = Some(TrackForces {
                    creep_force_n: patch.wrench.creep_force.into(),
                    force_n: patch.wrench.force.into(),
                    moment_nm: patch.wrench.moment.into(),
                });
            }
        }
        report
    }
}

/// One semi-Hertzian patch (`--normal semi-hertzian`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SemiHertzReport {
    /// `left` or `right`.
    pub side: &'static str,
    /// `tread` or `flange`, that of the reference contact point.
    pub kind: &'static str,
    /// Wheel profile y of the patch's edges, from the tape circle, + to the field side (m).
    pub wheel_profile_y_from_m: f64,
    /// See `wheel_profile_y_from_m` (m).
    pub wheel_profile_y_to_m: f64,
    /// Lateral width along the wheel profile (m).
    pub width_m: f64,
    /// Longest half-length along the rolling direction (m).
    pub max_half_length_m: f64,
    /// Area (m²).
    pub area_m2: f64,
    /// Equivalent ellipse of the same area and width: semi-axis along x (m).
    pub equivalent_semi_axis_a_m: f64,
    /// Equivalent ellipse: lateral semi-axis (m).
    pub equivalent_semi_axis_b_m: f64,
    /// Largest pressure (Pa).
    pub max_pressure_pa: f64,
    /// Largest undeformed interpenetration of the patch (m).
    pub approach_m: f64,
    /// Normal force (N).
    pub normal_force_n: f64,
    /// Rolling radius, the strips' weighted with their normal forces (m).
    pub rolling_radius_m: f64,
    /// Strips carrying pressure.
    pub strips: usize,
    /// Wheel profile y of the reference contact point (its frame and kinematics) (m).
    pub reference_wheel_profile_y_m: f64,
    /// Contact angle of the reference point (rad).
    pub contact_angle_rad: f64,
    /// Creepages at the reference point.
    pub creepage: CreepageReport,
    /// Creep forces in the reference contact frame.
    pub contact_plane: PlaneForces,
    /// Forces in track axes.
    pub track: TrackForces,
}

impl SemiHertzReport {
    /// The report of `patch` evaluated as `evaluation`.
    pub fn new(patch: &WheelPatch, evaluation: &NonEllipticEvaluation) -> Self {
        let (from, to) = patch.wheel_y_extent();
        let point = &patch.reference;
        let creep = &evaluation.kinematics.creepage;
        let forces = &evaluation.creep_forces;
        let wrench = &evaluation.wrench;
        SemiHertzReport {
            side: match point.side {
                Side::Left => "left",
                Side::Right => "right",
            },
            kind: match point.kind {
                PatchKind::Tread => "tread",
                PatchKind::Flange => "flange",
            },
            wheel_profile_y_from_m: from,
            wheel_profile_y_to_m: to,
            width_m: patch.patch.extent.1 - patch.patch.extent.0,
            max_half_length_m: patch.patch.max_half_length(),
            area_m2: patch.patch.area(),
            equivalent_semi_axis_a_m: evaluation.equivalent.0,
            equivalent_semi_axis_b_m: evaluation.equivalent.1,
            max_pressure_pa: patch.patch.max_pressure,
            approach_m: patch.patch.approach,
            normal_force_n: evaluation.normal_force,
            rolling_radius_m: patch.rolling_radius(),
            strips: patch.patch.strips.len(),
            reference_wheel_profile_y_m: point.wheel_y,
            contact_angle_rad: point.contact_angle,
            creepage: CreepageReport {
                longitudinal: creep.longitudinal,
                lateral: creep.lateral,
                spin_per_m: creep.spin,
            },
            contact_plane: PlaneForces {
                fx_n: forces.fx,
                fy_n: forces.fy,
                mz_nm: forces.mz,
            },
            track: TrackForces {
                creep_force_n: wrench.creep_force.into(),
                force_n: wrench.force.into(),
                moment_nm: wrench.moment.into(),
            },
        }
    }
}
