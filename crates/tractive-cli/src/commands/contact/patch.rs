//! One contact patch evaluated: Hertz ellipse, creepages and creep forces, in the contact plane
//! and in track axes. Field names carry their SI unit.

use serde::Serialize;
use tractive::contact::geometry::{ContactPoint, PatchKind, Side, WheelsetPose};
use tractive::contact::normal::hertz::hertz_constant;
use tractive::contact::normal::{HertzEllipse, HertzError, Material};
use tractive::contact::tangential::{ContactPatch, CreepForceLaw};

use super::kinematics::{combine, creepage, ContactFrame, Motion, Vec3};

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

/// Everything a patch evaluation needs besides the contact point.
pub struct PatchContext<'a> {
    /// Wheelset pose.
    pub pose: WheelsetPose,
    /// Nominal rolling radius r₀ (m).
    pub nominal_radius: f64,
    /// Wheelset motion.
    pub motion: Motion,
    /// Wheel and rail material.
    pub material: Material,
    /// Creep-force law.
    pub law: &'a dyn CreepForceLaw,
}

/// Relative curvatures (A, B) of a wheel on a straight rail (Hertz 1882): A = ½κ_w,x,
/// B = ½(κ_w,y + κ_r,y) (1/m).
pub fn relative_curvatures(point: &ContactPoint) -> (f64, f64) {
    let c = &point.curvatures;
    (
        0.5 * c.wheel_rolling,
        0.5 * (c.wheel_transverse + c.rail_transverse),
    )
}

/// Normal force from the penetration, N = K_H δ^(3/2) (Hertz 1882) (N); zero for a gap.
pub fn force_from_penetration(
    point: &ContactPoint,
    material: &Material,
) -> Result<f64, HertzError> {
    if point.penetration <= 0.0 {
        return Ok(0.0);
    }
    let (a, b) = relative_curvatures(point);
    Ok(hertz_constant(a, b, material)? * point.penetration.powf(1.5))
}

impl PatchContext<'_> {
    /// Evaluates `point` carrying `normal_force` (N), or the Hertz force of its penetration
    /// when `None`.
    pub fn evaluate(&self, point: &ContactPoint, normal_force: Option<f64>) -> PatchReport {
        let frame = ContactFrame::at(point, &self.pose);
        let (creep, v_ref) = creepage(point, &self.pose, self.nominal_radius, &self.motion, &frame);
        let (curv_a, curv_b) = relative_curvatures(point);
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
            reference_speed_m_s: v_ref,
            creepage: CreepageReport {
                longitudinal: creep.longitudinal,
                lateral: creep.lateral,
                spin_per_m: creep.spin,
            },
            contact_plane: None,
            track: None,
            contact_frame: FrameReport {
                x: frame.x,
                y: frame.y,
                n: frame.n,
            },
            message: None,
        };
        if point.penetration <= 0.0 {
            return report;
        }
        let ellipse = normal_force
            .map_or_else(|| force_from_penetration(point, &self.material), Ok)
            .and_then(|n| {
                HertzEllipse::from_curvatures(curv_a, curv_b, n, &self.material).map(|e| (n, e))
            });
        let (n, ellipse) = match ellipse {
            Ok(ok) => ok,
            Err(e) => {
                report.status = Status::NonHertzian;
                report.message = Some(e.to_string());
                return report;
            }
        };
        if n <= 0.0 {
            return report;
        }
        let forces = self
            .law
            .forces(&ContactPatch::from_ellipse(&ellipse, n), &creep, v_ref);
        let creep_force = combine(frame.x, forces.fx, frame.y, forces.fy, frame.n, 0.0);
        report.status = Status::Contact;
        report.semi_axis_a_m = Some(ellipse.a);
        report.semi_axis_b_m = Some(ellipse.b);
        report.max_pressure_pa = Some(ellipse.max_pressure);
        report.normal_force_n = n;
        report.contact_plane = Some(PlaneForces {
            fx_n: forces.fx,
            fy_n: forces.fy,
            mz_nm: forces.mz,
        });
        report.track = Some(TrackForces {
            creep_force_n: creep_force,
            force_n: combine(frame.x, forces.fx, frame.y, forces.fy, frame.n, n),
            moment_nm: combine(frame.x, 0.0, frame.y, 0.0, frame.n, forces.mz),
        });
        report
    }
}

#[cfg(test)]
mod tests {
    use super::super::kinematics::tests::{point_below_axle, R0};
    use super::*;
    use tractive::contact::tangential::kalker::KalkerLinear;

    fn context(law: &dyn CreepForceLaw, omega: f64) -> PatchContext<'_> {
        PatchContext {
            pose: WheelsetPose::default(),
            nominal_radius: R0,
            motion: Motion {
                speed: 20.0,
                angular_velocity: omega,
                lateral_velocity: 0.0,
                regularisation_speed: 0.1,
            },
            material: Material::steel(),
            law,
        }
    }

    #[test]
    fn force_from_penetration_is_the_hertz_force_of_that_approach() {
        let law = KalkerLinear {
            material: Material::steel(),
        };
        let p = point_below_axle(Side::Left, 0.0, R0);
        let r = context(&law, 20.0 / R0).evaluate(&p, None);
        assert_eq!(r.status, Status::Contact);
        // The Hertz approach of the computed force is the penetration again.
        let (a, b) = relative_curvatures(&p);
        let e = HertzEllipse::from_curvatures(a, b, r.normal_force_n, &Material::steel()).unwrap();
        assert!((e.approach / p.penetration - 1.0).abs() < 1e-9);
        // Pure rolling on a flat contact: no creep force; the track force is N straight up.
        let t = r.track.unwrap();
        assert!(t.creep_force_n.iter().all(|f| f.abs() < 1e-6));
        assert!((t.force_n[2] - r.normal_force_n).abs() < 1e-6);
    }

    #[test]
    fn braking_wheel_gets_a_backward_force_in_both_frames() {
        let law = KalkerLinear {
            material: Material::steel(),
        };
        let p = point_below_axle(Side::Right, 0.0, R0);
        let r = context(&law, 0.99 * 20.0 / R0).evaluate(&p, Some(80e3));
        assert!(r.creepage.longitudinal > 0.0);
        let plane = r.contact_plane.unwrap();
        assert!(plane.fx_n < 0.0);
        assert!((r.track.unwrap().force_n[0] - plane.fx_n).abs() < 1e-9 * plane.fx_n.abs());
        assert_eq!(r.normal_force_n, 80e3);
    }

    #[test]
    fn non_hertzian_patch_is_reported_without_forces() {
        let law = KalkerLinear {
            material: Material::steel(),
        };
        let mut p = point_below_axle(Side::Left, 0.2, R0);
        // Hollow wheel more curved than the rail crown: B < 0.
        p.curvatures.wheel_transverse = -8.0;
        p.curvatures.rail_transverse = 3.0;
        for force in [None, Some(50e3)] {
            let r = context(&law, 20.0 / R0).evaluate(&p, force);
            assert_eq!(r.status, Status::NonHertzian);
            assert!(r.contact_plane.is_none() && r.track.is_none() && r.semi_axis_a_m.is_none());
            let message = r.message.unwrap();
            assert!(message.contains("non-Hertzian"), "{message}");
        }
    }

    #[test]
    fn gap_has_creepages_but_no_forces() {
        let law = KalkerLinear {
            material: Material::steel(),
        };
        let mut p = point_below_axle(Side::Left, 0.0, R0);
        p.penetration = -2e-4;
        let r = context(&law, 1.02 * 20.0 / R0).evaluate(&p, None);
        assert_eq!(r.status, Status::Gap);
        assert!(r.creepage.longitudinal < 0.0 && r.normal_force_n == 0.0);
        assert!(r.contact_plane.is_none());
    }
}
