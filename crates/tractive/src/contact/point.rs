//! Every contact patch of one wheelset state, as `tractive contact point` reports it: the pose
//! found from the support asked for (wheel loads with or without the creep forces' vertical
//! parts, a penetration, or a given height and roll), each contact point's Hertz patch, or the
//! semi-Hertzian patches, with creepages and creep forces, and the wheelset's total force.

use serde::Serialize;

use super::geometry::{
    ContactGeometry, ContactPoint, FlangeCrest, GeometryError, WheelContacts, WheelLoads,
    WheelsetPose, LOAD_TOLERANCE,
};
use super::kinematics::WheelsetVelocity;
use super::non_elliptic::{
    normal_vertical, wheelset_patches, NonEllipticError, WheelPatch,
    LOAD_TOLERANCE as SEMI_HERTZ_LOAD_TOLERANCE,
};
use super::normal::choice::NormalContact;
use super::normal::semi_hertz::SemiHertzError;
use super::normal::Material;
use super::patch::{PatchLoad, WheelsetContactModel};
use super::report::{PatchReport, SemiHertzReport, Status, Vec3};
use super::tangential::CreepForceLaw;

/// How the vertical position was found.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "mode", rename_all = "kebab-case")]
pub enum Support {
    /// Vertical equilibrium under the wheel loads, normal and creep forces together (N).
    WheelLoads { left_n: f64, right_n: f64 },
    /// Vertical equilibrium under the normal forces' vertical parts alone (N).
    NormalLoads { left_n: f64, right_n: f64 },
    /// Rigid contact lowered by the penetration (m).
    Penetration { penetration_m: f64 },
    /// Height and roll given.
    Pose,
}

/// The wheelset state.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WheelsetReport {
    /// Lateral displacement (m).
    pub lateral_m: f64,
    /// Axle height above r₀ over the top-of-rail plane (m).
    pub vertical_m: f64,
    /// Roll, + lifting the left wheel (rad).
    pub roll_rad: f64,
    /// Yaw, + front to the left (rad).
    pub yaw_rad: f64,
    /// Forward speed (m/s).
    pub speed_m_s: f64,
    /// Angular velocity about the axle (rad/s).
    pub angular_velocity_rad_s: f64,
    /// Lateral velocity (m/s).
    pub lateral_velocity_m_s: f64,
    /// Nominal rolling radius (m).
    pub nominal_radius_m: f64,
}

/// Creep law and material.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModelReport {
    /// Normal-contact model name.
    pub normal_contact: &'static str,
    /// Creep-force law name.
    pub creep_law: &'static str,
    /// Friction coefficient μ0 (null for kalker).
    pub friction_coefficient: Option<f64>,
    /// Shear modulus (Pa).
    pub shear_modulus_pa: f64,
    /// Poisson ratio (-).
    pub poisson_ratio: f64,
}

/// Every patch of one wheelset state.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PointReport {
    /// Wheelset state.
    pub wheelset: WheelsetReport,
    /// How the vertical position was found.
    pub support: Support,
    /// Creep law and material.
    pub model: ModelReport,
    /// Patches of the left wheel, increasing wheel profile y.
    pub left: Vec<PatchReport>,
    /// Patches of the right wheel, increasing wheel profile y.
    pub right: Vec<PatchReport>,
    /// Semi-Hertzian patches (with semi-Hertzian normal contact): they carry the forces then.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub semi_hertzian: Option<SemiHertzPatches>,
    /// Sum of all contact forces on the wheelset in track axes (N).
    pub total_force_n: Vec3,
    /// Wheels whose flange has climbed its rail: a loaded contact past the flange's steepest
    /// point (empty while the wheelset is on its rails).
    pub flange_climbed: Vec<FlangeClimb>,
}

/// A wheel that touches its rail past the steepest point of its flange: beyond Nadal's angle
/// the contact angle falls again and the flange rides up, the wheelset derails.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlangeClimb {
    /// `left` or `right`.
    pub side: &'static str,
    /// Wheel profile y of the contact (m).
    pub wheel_profile_y_m: f64,
    /// Wheel profile y of the flange's steepest point (m).
    pub crest_wheel_profile_y_m: f64,
    /// The flank angle there (rad).
    pub crest_angle_rad: f64,
}

/// The loaded contacts of `patches` past the flange `crest`.
fn climbed(patches: &[PatchReport], crest: &FlangeCrest) -> Vec<FlangeClimb> {
    patches
        .iter()
        .filter(|p| p.status == Status::Contact && crest.passed_by(p.wheel_profile_y_m))
        .map(|p| FlangeClimb {
            side: p.side,
            wheel_profile_y_m: p.wheel_profile_y_m,
            crest_wheel_profile_y_m: crest.wheel_y,
            crest_angle_rad: crest.angle,
        })
        .collect()
}

/// The semi-Hertzian patches of both wheels.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SemiHertzPatches {
    /// Left wheel, increasing wheel profile y.
    pub left: Vec<SemiHertzReport>,
    /// Right wheel.
    pub right: Vec<SemiHertzReport>,
}

/// How to find the wheelset's height and roll.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SupportRequest {
    /// The vertical equilibrium of each wheel's vertical force, normal and creep forces
    /// together (N).
    WheelLoads(WheelLoads),
    /// The vertical equilibrium of the normal forces' vertical parts alone (N).
    NormalLoads(WheelLoads),
    /// Lowered this much below rigid contact (m).
    Penetration(f64),
    /// Height of the axle above r₀ over the top-of-rail plane (m) and roll (rad).
    Pose { vertical: f64, roll: f64 },
}

/// One wheelset state to report on.
pub struct PointQuery<'a> {
    /// The wheel and rail profiles placed on the track.
    pub geometry: &'a ContactGeometry<'a>,
    /// Nominal rolling radius r₀ (m).
    pub nominal_radius: f64,
    /// Lateral displacement, + left (m).
    pub lateral: f64,
    /// Yaw, + front to the left (rad).
    pub yaw: f64,
    /// How the height and roll are found.
    pub support: SupportRequest,
    /// Wheelset velocities.
    pub velocity: WheelsetVelocity,
    /// Regularisation speed v_reg of the creepages' reference speed (m/s).
    pub regularisation_speed: f64,
    /// Wheel and rail material.
    pub material: Material,
    /// Creep-force law.
    pub law: &'a dyn CreepForceLaw,
    /// Normal contact model.
    pub normal: NormalContact,
    /// The names and constants of the models, as reported.
    pub model: ModelReport,
}

/// Why no report could be made.
#[derive(Debug, thiserror::Error)]
pub enum PointError {
    /// The contact geometry failed: no rigid contact, or no height and roll carry the normal
    /// loads.
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    /// No height and roll carry the wheel loads with the vertical parts of the creep forces.
    #[error(
        "no height and roll carry these wheel loads with the vertical parts of the creep forces"
    )]
    CreepLoadsNotCarried,
    /// A semi-Hertzian patch could not be computed.
    #[error("semi-Hertzian patch: {0}")]
    SemiHertz(SemiHertzError),
}

impl From<NonEllipticError> for PointError {
    fn from(e: NonEllipticError) -> PointError {
        match e {
            NonEllipticError::Geometry(g) => PointError::Geometry(g),
            NonEllipticError::SemiHertz(h) => PointError::SemiHertz(h),
        }
    }
}

/// Every patch of the wheelset state `q`.
pub fn point_report(q: &PointQuery<'_>) -> Result<PointReport, PointError> {
    let geometry = q.geometry;
    let model_at = |pose: WheelsetPose| WheelsetContactModel {
        pose,
        nominal_radius: q.nominal_radius,
        velocity: q.velocity,
        regularisation_speed: q.regularisation_speed,
        material: q.material,
        law: q.law,
    };
    let semi_patches = |pose: &WheelsetPose, strips: usize| {
        wheelset_patches(geometry, pose, strips, &q.material).map_err(NonEllipticError::from)
    };
    // Vertical force of each wheel (N): normal forces alone or with the creep forces.
    let vertical =
        |pose: &WheelsetPose, with_creep: bool| -> Result<(f64, f64), NonEllipticError> {
            let model = model_at(*pose);
            match q.normal {
                NormalContact::Hertz => {
                    let contacts = geometry.search(pose);
                    let wheel = |points: &WheelContacts| {
                        points
                            .iter()
                            .try_fold(0.0, |sum, p| match model.evaluate(p, None).load {
                                PatchLoad::Unloaded => Ok(sum),
                                PatchLoad::NonHertzian(h) => {
                                    Err(NonEllipticError::from(GeometryError::Hertz(h)))
                                }
                                PatchLoad::Loaded(l) if with_creep => Ok(sum + l.wrench.force.z),
                                PatchLoad::Loaded(l) => {
                                    Ok(sum + l.normal_force * p.contact_angle.cos())
                                }
                            })
                    };
                    Ok((wheel(&contacts.left)?, wheel(&contacts.right)?))
                }
                NormalContact::SemiHertzian { strips } => {
                    let [left, right] = semi_patches(pose, strips)?;
                    let wheel = |patches: &[WheelPatch]| -> f64 {
                        patches
                            .iter()
                            .map(|p| {
                                if with_creep {
                                    model.evaluate_non_elliptic(p).wrench.force.z
                                } else {
                                    normal_vertical(p)
                                }
                            })
                            .sum()
                    };
                    Ok((wheel(&left), wheel(&right)))
                }
            }
        };

    let (pose, contacts, forces, support) = match q.support {
        SupportRequest::Pose { vertical, roll } => {
            let pose = WheelsetPose {
                lateral: q.lateral,
                vertical,
                roll,
                yaw: q.yaw,
            };
            (pose, geometry.search(&pose), None, Support::Pose)
        }
        SupportRequest::Penetration(depth) => {
            let (mut pose, _) = geometry.rigid_contact(q.lateral, q.yaw, None)?;
            pose.vertical -= depth;
            let support = Support::Penetration {
                penetration_m: depth,
            };
            (pose, geometry.search(&pose), None, support)
        }
        SupportRequest::WheelLoads(loads) | SupportRequest::NormalLoads(loads) => {
            let with_creep = matches!(q.support, SupportRequest::WheelLoads(_));
            let support = if with_creep {
                Support::WheelLoads {
                    left_n: loads.left,
                    right_n: loads.right,
                }
            } else {
                Support::NormalLoads {
                    left_n: loads.left,
                    right_n: loads.right,
                }
            };
            // Hertz's normal-force equilibrium: exact for Hertz without creep, and the start
            // of every other balance.
            let eq = geometry.vertical_equilibrium(q.lateral, q.yaw, loads, &q.material)?;
            if q.normal == NormalContact::Hertz && !with_creep {
                (eq.pose, eq.contacts, Some(eq.normal_forces), support)
            } else {
                let tolerance = match q.normal {
                    NormalContact::Hertz => LOAD_TOLERANCE,
                    NormalContact::SemiHertzian { .. } => SEMI_HERTZ_LOAD_TOLERANCE,
                };
                let pose =
                    geometry
                        .balance_vertical(eq.pose, loads, tolerance, |p| vertical(p, with_creep))
                        .map_err(|e| match e {
                            NonEllipticError::Geometry(GeometryError::LoadsNotCarried {
                                ..
                            }) if with_creep => PointError::CreepLoadsNotCarried,
                            other => PointError::from(other),
                        })?;
                (pose, geometry.search(&pose), None, support)
            }
        }
    };

    let model = model_at(pose);
    let side = |points: &mut dyn Iterator<Item = &ContactPoint>, index: usize| {
        points
            .enumerate()
            .map(|(k, p)| PatchReport::new(p, &model.evaluate(p, forces.map(|f| f[index][k]))))
            .collect::<Vec<_>>()
    };
    let left = side(&mut contacts.left.iter(), 0);
    let right = side(&mut contacts.right.iter(), 1);
    let semi_hertzian = match q.normal {
        NormalContact::Hertz => None,
        NormalContact::SemiHertzian { strips } => {
            let [l, r] = semi_patches(&pose, strips)?;
            let reports = |patches: &[WheelPatch]| {
                patches
                    .iter()
                    .map(|p| SemiHertzReport::new(p, &model.evaluate_non_elliptic(p)))
                    .collect::<Vec<_>>()
            };
            Some(SemiHertzPatches {
                left: reports(&l),
                right: reports(&r),
            })
        }
    };
    // With semi-Hertzian patches these carry the forces; the points then only show Hertz's.
    let forces: Vec<Vec3> = match &semi_hertzian {
        None => left
            .iter()
            .chain(&right)
            .filter_map(|p| p.track.map(|t| t.force_n))
            .collect(),
        Some(s) => s
            .left
            .iter()
            .chain(&s.right)
            .map(|p| p.track.force_n)
            .collect(),
    };
    let mut total = [0.0; 3];
    for force in forces {
        for (t, f) in total.iter_mut().zip(force) {
            *t += f;
        }
    }

    let flange_climbed = geometry.flange_crest().map_or_else(Vec::new, |crest| {
        [climbed(&left, &crest), climbed(&right, &crest)].concat()
    });
    Ok(PointReport {
        wheelset: WheelsetReport {
            lateral_m: pose.lateral,
            vertical_m: pose.vertical,
            roll_rad: pose.roll,
            yaw_rad: pose.yaw,
            speed_m_s: q.velocity.forward,
            angular_velocity_rad_s: q.velocity.rolling,
            lateral_velocity_m_s: q.velocity.lateral,
            nominal_radius_m: q.nominal_radius,
        },
        support,
        model: q.model.clone(),
        left,
        right,
        flange_climbed,
        semi_hertzian,
        total_force_n: total,
    })
}
