//! Both wheels of a wheelset on their rails: contact geometry from a rigid-contact table, the
//! elastic normal force of each wheel and its creep forces, and their wrench on the wheelset.
//!
//! The table gives, at the wheelset's lateral position y relative to the rails, the pose
//! (z_r, φ_r) at which both wheels just touch and each contact point's radius r, angle γ,
//! position and curvatures. The wheelset's own height z and roll φ differ from that pose by
//! (Δz, Δφ); the wheel's contact point then moves by Δr = (0, −Δφ a_z, Δz + Δφ a_y) (a its arm
//! from the axle centre) and presses into the rail by the penetration δ = −n·Δr along the rail
//! normal n = (0, ∓sin γ, cos γ) (left/right). The normal force is Hertz's N = K_H δ^(3/2)
//! (Hertz 1882), the creep forces those of the chosen law at the creepages of the moving
//! wheelset (`contact::kinematics`), and the wrench about the wheelset centre
//! F = Σ F_k, M = Σ (P_k − C) × F_k + M_z,k n_k.

use std::rc::Rc;

use nalgebra::Vector3;

use crate::contact::geometry::{
    ContactPoint, ContactTable, PatchKind, Side, TableSample, WheelsetPose, FLANGE_CONTACT_ANGLE,
};
use crate::contact::kinematics::{axle_direction, wheelset_centre, WheelsetVelocity};
use crate::contact::normal::Material;
use crate::contact::patch::{PatchLoad, WheelsetContactModel};
use crate::contact::tangential::choice::{CreepLawChoice, CreepLawError};
use crate::contact::tangential::{friction_power, CreepForceLaw, Creepage};

/// The contact of one wheelset type with its rails.
#[derive(Clone)]
pub struct WheelRail {
    table: ContactTable,
    nominal_radius: f64,
    material: Material,
    choice: CreepLawChoice,
    law: Rc<dyn CreepForceLaw>,
    regularisation_speed: f64,
}

impl std::fmt::Debug for WheelRail {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("WheelRail")
            .field("range", &self.table.range())
            .field("nominal_radius", &self.nominal_radius)
            .field("law", &self.choice)
            .finish()
    }
}

/// One wheel's contact at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelForce {
    /// Normal force N (N, ≥ 0).
    pub normal_force: f64,
    /// Penetration δ (m; < 0 a gap).
    pub penetration: f64,
    /// Force of the rail on the wheel, track axes (N).
    pub force: Vector3<f64>,
    /// Contact angle γ (rad).
    pub contact_angle: f64,
    /// Rolling radius r (m).
    pub rolling_radius: f64,
    /// Contact point on the wheel profile, its own y (m).
    pub wheel_y: f64,
    /// Contact point on the rail profile, its own y (m).
    pub rail_y: f64,
    /// Semi-axes (a, b) of the contact ellipse (m; zero when unloaded).
    pub semi_axes: [f64; 2],
    /// Creepages (ξ, η, φ).
    pub creepage: Creepage,
    /// Frictional power T·γ dissipated in the patch (W, ≥ 0).
    pub friction_power: f64,
}

/// The wrench of the rails on a wheelset, about its centre, track axes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelsetWrench {
    /// Σ F (N).
    pub force: Vector3<f64>,
    /// Σ (P − C) × F + M_z n (N·m).
    pub moment: Vector3<f64>,
    /// Left and right wheel.
    pub wheels: [WheelForce; 2],
}

/// Why a wheelset's contact cannot be evaluated.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum ContactLoss {
    /// The wheelset moved beyond the lateral range of the contact table.
    #[error("the wheelset's lateral position {lateral_mm:.1} mm relative to the rails is beyond the contact table (±{range_mm:.1} mm): flange climbing or derailment")]
    BeyondTable {
        /// Lateral position (mm).
        lateral_mm: f64,
        /// Half-range of the table (mm).
        range_mm: f64,
    },
}

impl WheelRail {
    /// The contact from its table, nominal rolling radius r₀ (m), material, creep law and
    /// regularisation speed of the creepages (m/s).
    pub fn new(
        table: ContactTable,
        nominal_radius: f64,
        material: Material,
        choice: CreepLawChoice,
        regularisation_speed: f64,
    ) -> Result<Self, CreepLawError> {
        let (law, _) = choice.validate(material)?;
        Ok(Self {
            table,
            nominal_radius,
            material,
            choice,
            law: Rc::from(law),
            regularisation_speed,
        })
    }

    /// Nominal rolling radius r₀ (m).
    pub fn nominal_radius(&self) -> f64 {
        self.nominal_radius
    }

    /// Mean rolling radius of the two wheels in the centred position (m); the nominal radius
    /// if the table does not reach the centre.
    pub fn centred_rolling_radius(&self) -> f64 {
        self.table.at(0.0).map_or(self.nominal_radius, |s| {
            0.5 * (s.rolling_radius[0] + s.rolling_radius[1])
        })
    }

    /// The rigid-contact table.
    pub fn table(&self) -> &ContactTable {
        &self.table
    }

    /// Hertz's K_H (N/m^1.5) of each wheel's contact in the centred position.
    pub fn centred_hertz_constants(&self) -> [f64; 2] {
        let Some(sample) = self.table.at(0.0) else {
            return [0.0; 2];
        };
        [0, 1].map(|k| {
            let (a, b) = sample.curvatures[k].relative();
            crate::contact::normal::hertz::hertz_constant(a, b, &self.material).unwrap_or(0.0)
        })
    }

    /// The wrench of the rails on a wheelset in `pose` moving at `velocity`, both relative to
    /// the rails (see the module docs for the equations).
    pub fn wrench(
        &self,
        pose: &WheelsetPose,
        velocity: &WheelsetVelocity,
    ) -> Result<WheelsetWrench, ContactLoss> {
        let sample = self.table.at(pose.lateral).ok_or_else(|| {
            let (lo, hi) = self.table.range();
            ContactLoss::BeyondTable {
                lateral_mm: pose.lateral * 1e3,
                range_mm: lo.abs().min(hi) * 1e3,
            }
        })?;
        let model = WheelsetContactModel {
            pose: *pose,
            nominal_radius: self.nominal_radius,
            velocity: *velocity,
            regularisation_speed: self.regularisation_speed,
            material: self.material,
            law: self.law.as_ref(),
        };
        let centre = wheelset_centre(pose, self.nominal_radius);
        let mut wrench = WheelsetWrench::default();
        for (k, side) in [Side::Left, Side::Right].into_iter().enumerate() {
            let point = self.contact_point(&sample, k, side, pose);
            let evaluation = model.evaluate(&point, Some(self.normal_force(&point)));
            let mut wheel = WheelForce {
                penetration: point.penetration,
                contact_angle: point.contact_angle,
                rolling_radius: point.rolling_radius,
                wheel_y: point.wheel_y,
                rail_y: point.rail_y,
                creepage: evaluation.kinematics.creepage,
                ..WheelForce::default()
            };
            if let PatchLoad::Loaded(patch) = evaluation.load {
                wheel.normal_force = patch.normal_force;
                wheel.force = patch.wrench.force;
                wheel.semi_axes = [patch.ellipse.a, patch.ellipse.b];
                wheel.friction_power = friction_power(
                    &patch.creep_forces,
                    &wheel.creepage,
                    evaluation.kinematics.reference_speed,
                );
                let arm = Vector3::from(point.position) - centre;
                wrench.force += patch.wrench.force;
                wrench.moment += arm.cross(&patch.wrench.force) + patch.wrench.moment;
            }
            wrench.wheels[k] = wheel;
        }
        Ok(wrench)
    }

    /// Hertz's N = K_H δ^(3/2) of the point (N; zero for a gap or a non-Hertzian point).
    fn normal_force(&self, point: &ContactPoint) -> f64 {
        point.hertz_force(&self.material).map_or(0.0, |(n, _)| n)
    }

    /// The contact point of wheel `k` at the table's sample, on the wheel in `pose`, with its
    /// penetration δ = −n·Δr from the pose's departure from the rigid one.
    fn contact_point(
        &self,
        sample: &TableSample,
        k: usize,
        side: Side,
        pose: &WheelsetPose,
    ) -> ContactPoint {
        let (r, gamma) = (sample.rolling_radius[k], sample.contact_angle[k]);
        let (s_rigid, c_rigid) = sample.roll.sin_cos();
        let reach = sample.contact_y[k] - pose.lateral;
        let along = (reach - r * s_rigid) / c_rigid;
        let arm_z = along * s_rigid - r * c_rigid;
        let (dz, droll) = (pose.vertical - sample.vertical, pose.roll - sample.roll);
        let (sg, cg) = gamma.sin_cos();
        let lean = -side.sign() * sg;
        let penetration = -(lean * (-droll * arm_z) + cg * (dz + droll * reach));
        let (s, c) = pose.roll.sin_cos();
        let centre = wheelset_centre(pose, self.nominal_radius);
        let position = centre
            + axle_direction(pose) * along
            + Vector3::new(sample.contact_x[k], s * r, -c * r);
        ContactPoint {
            side,
            kind: if gamma.abs() >= FLANGE_CONTACT_ANGLE {
                PatchKind::Flange
            } else {
                PatchKind::Tread
            },
            wheel_y: sample.wheel_y[k],
            rail_y: sample.rail_y[k],
            position: position.into(),
            contact_angle: gamma,
            rolling_radius: r,
            curvatures: sample.curvatures[k],
            penetration,
        }
    }
}
