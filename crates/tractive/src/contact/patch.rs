//! One contact patch of a moving wheelset evaluated: its kinematics, its normal force (given, or
//! Hertz's from the penetration), the Hertz ellipse, the creep forces of a creep-force law, and
//! the resulting wrench of the rail on the wheel in track axes.
//!
//! A patch that is not Hertzian (a relative curvature ≤ 0) gets no ellipse and no forces, never
//! an approximation; a gap or an unloaded patch carries nothing but still has its creepages.

use nalgebra::Vector3;

use crate::contact::geometry::{ContactPoint, WheelsetPose};
use crate::contact::kinematics::{ContactKinematics, WheelsetVelocity};
use crate::contact::normal::hertz::{HertzShape, HertzShapeMemo};
use crate::contact::normal::{HertzEllipse, HertzError, Material};
use crate::contact::tangential::{ContactPatch, CreepForceLaw, CreepForces};

/// Force and moment of the rail on the wheel at one patch, track axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackWrench {
    /// Creep force F_x x + F_y y (N).
    pub creep_force: Vector3<f64>,
    /// Whole contact force: the creep force plus the normal force N n (N).
    pub force: Vector3<f64>,
    /// Spin moment M_z n (N·m).
    pub moment: Vector3<f64>,
}

/// A patch carrying load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadedPatch {
    /// Hertz ellipse under the normal force.
    pub ellipse: HertzEllipse,
    /// Normal force (N, > 0).
    pub normal_force: f64,
    /// Creep forces in the contact frame (N, N, N·m).
    pub creep_forces: CreepForces,
    /// The same forces and the normal force in track axes.
    pub wrench: TrackWrench,
}

/// What a patch carries.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PatchLoad {
    /// Not penetrating, or a zero normal force: no forces.
    Unloaded,
    /// Penetrating but not Hertzian: no ellipse, no forces, and why.
    NonHertzian(HertzError),
    /// Penetrating and Hertzian: ellipse and forces.
    Loaded(LoadedPatch),
}

/// One evaluated patch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PatchEvaluation {
    /// Contact frame, slip and creepages.
    pub kinematics: ContactKinematics,
    /// Load and forces.
    pub load: PatchLoad,
}

/// A moving wheelset with the models that turn its contact points into forces.
pub struct WheelsetContactModel<'a> {
    /// Wheelset pose.
    pub pose: WheelsetPose,
    /// Nominal rolling radius r₀, placing the axle (m).
    pub nominal_radius: f64,
    /// Wheelset velocities.
    pub velocity: WheelsetVelocity,
    /// Regularisation speed v_reg of the creepages' reference speed (m/s).
    pub regularisation_speed: f64,
    /// Wheel and rail material.
    pub material: Material,
    /// Creep-force law.
    pub law: &'a dyn CreepForceLaw,
}

impl WheelsetContactModel<'_> {
    /// Evaluates `point` carrying `normal_force` (N), or Hertz's N = K_H δ^(3/2) of its
    /// penetration when `None`; creep forces F = law(patch, ξ, η, φ, V_ref) (N, N, N·m).
    pub fn evaluate(&self, point: &ContactPoint, normal_force: Option<f64>) -> PatchEvaluation {
        let kinematics = self.kinematics(point);
        let shape = || point.hertz_shape(&self.material);
        PatchEvaluation {
            kinematics,
            load: self.load(point, normal_force, shape, &kinematics),
        }
    }

    /// [`Self::evaluate`] of `point` carrying Hertz's N = K_H δ^(3/2) (N), its Hertz shape
    /// taken from `shapes` when it was solved there before.
    pub fn evaluate_memoised(
        &self,
        point: &ContactPoint,
        shapes: &mut HertzShapeMemo,
    ) -> PatchEvaluation {
        let kinematics = self.kinematics(point);
        let (curv_a, curv_b) = point.curvatures.relative();
        let shape = || shapes.shape(curv_a, curv_b, &self.material);
        PatchEvaluation {
            kinematics,
            load: self.load(point, None, shape, &kinematics),
        }
    }

    /// Contact frame, slip and creepages of `point` on the moving wheelset.
    fn kinematics(&self, point: &ContactPoint) -> ContactKinematics {
        ContactKinematics::at(
            point,
            &self.pose,
            self.nominal_radius,
            &self.velocity,
            self.regularisation_speed,
        )
    }

    /// Load of `point` under `normal_force` or Hertz's N = K_H δ^(3/2) (N), the Hertz shape
    /// from `shape` (solved only for a penetrating point), creep forces at `kinematics`.
    fn load(
        &self,
        point: &ContactPoint,
        normal_force: Option<f64>,
        shape: impl FnOnce() -> Result<HertzShape, HertzError>,
        kinematics: &ContactKinematics,
    ) -> PatchLoad {
        if point.penetration <= 0.0 {
            return PatchLoad::Unloaded;
        }
        // One shape for both Hertz's force and the ellipse under it.
        let loaded = shape().and_then(|shape| {
            let n = normal_force.unwrap_or_else(|| shape.force_and_stiffness(point.penetration).0);
            shape.ellipse(n).map(|e| (n, e))
        });
        let (normal_force, ellipse) = match loaded {
            Ok(ok) => ok,
            Err(e) => return PatchLoad::NonHertzian(e),
        };
        if normal_force <= 0.0 {
            return PatchLoad::Unloaded;
        }
        let creep_forces = self.law.forces(
            &ContactPatch::from_ellipse(&ellipse, normal_force),
            &kinematics.creepage,
            kinematics.reference_speed,
        );
        let frame = &kinematics.frame;
        let (fx, fy, mz) = (creep_forces.fx, creep_forces.fy, creep_forces.mz);
        PatchLoad::Loaded(LoadedPatch {
            ellipse,
            normal_force,
            creep_forces,
            wrench: TrackWrench {
                creep_force: frame.to_track(&Vector3::new(fx, fy, 0.0)),
                force: frame.to_track(&Vector3::new(fx, fy, normal_force)),
                moment: frame.to_track(&Vector3::new(0.0, 0.0, mz)),
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::geometry::Side;
    use crate::contact::kinematics::tests::{point_below_axle, rolling, R0};
    use crate::contact::tangential::kalker::KalkerLinear;

    const LAW: KalkerLinear = KalkerLinear {
        material: Material::steel(),
    };

    fn model(rolling_speed_ratio: f64) -> WheelsetContactModel<'static> {
        let mut velocity = rolling(20.0);
        velocity.rolling *= rolling_speed_ratio;
        WheelsetContactModel {
            pose: WheelsetPose::default(),
            nominal_radius: R0,
            velocity,
            regularisation_speed: 0.1,
            material: Material::steel(),
            law: &LAW,
        }
    }

    fn loaded(e: &PatchEvaluation) -> LoadedPatch {
        match e.load {
            PatchLoad::Loaded(p) => p,
            other => panic!("not loaded: {other:?}"),
        }
    }

    #[test]
    fn penetration_gives_the_hertz_force_of_that_approach_and_pure_rolling_no_creep_force() {
        let p = point_below_axle(Side::Left, 0.0, R0);
        let patch = loaded(&model(1.0).evaluate(&p, None));
        // The Hertz approach of the computed force is the penetration again.
        assert!((patch.ellipse.approach / p.penetration - 1.0).abs() < 1e-9);
        assert!(patch.wrench.creep_force.norm() < 1e-6);
        assert!((patch.wrench.force.z - patch.normal_force).abs() < 1e-6);
    }

    #[test]
    fn memoised_evaluation_is_the_evaluation_with_hertz_force() {
        let mut shapes = HertzShapeMemo::default();
        let mut hollow = point_below_axle(Side::Left, 0.2, R0);
        hollow.curvatures.wheel_transverse = -8.0;
        hollow.curvatures.rail_transverse = 3.0;
        let points = [point_below_axle(Side::Right, 0.1, R0), hollow];
        // Twice: solved the first time, from the memo the second.
        for p in points.iter().chain(&points) {
            let m = model(0.99);
            assert_eq!(m.evaluate_memoised(p, &mut shapes), m.evaluate(p, None));
        }
    }

    #[test]
    fn braking_wheel_gets_a_backward_force_in_both_frames() {
        let p = point_below_axle(Side::Right, 0.0, R0);
        let e = model(0.99).evaluate(&p, Some(80e3));
        assert!(e.kinematics.creepage.longitudinal > 0.0);
        let patch = loaded(&e);
        assert!(patch.creep_forces.fx < 0.0);
        let fx = patch.creep_forces.fx;
        assert!((patch.wrench.force.x - fx).abs() < 1e-9 * fx.abs());
        assert_eq!(patch.normal_force, 80e3);
    }

    #[test]
    fn flange_contact_force_splits_into_lift_and_a_push_to_the_centre() {
        // The normal of a flange contact at δ on the left rail leans to −y: N(0, −sin δ, cos δ).
        let delta = 1.0;
        let p = point_below_axle(Side::Left, delta, R0);
        let patch = loaded(&model(1.0).evaluate(&p, Some(50e3)));
        let n = patch.wrench.force - patch.wrench.creep_force;
        assert!((n - Vector3::new(0.0, -delta.sin(), delta.cos()) * 50e3).norm() < 1e-6);
        let moment = patch.wrench.moment;
        assert!((moment.normalize() - Vector3::new(0.0, -delta.sin(), delta.cos())).norm() < 1e-9);
    }

    #[test]
    fn non_hertzian_patch_has_no_forces_and_says_why() {
        let mut p = point_below_axle(Side::Left, 0.2, R0);
        // A hollow wheel more curved than the rail crown: B < 0.
        p.curvatures.wheel_transverse = -8.0;
        p.curvatures.rail_transverse = 3.0;
        for force in [None, Some(50e3)] {
            let e = model(1.0).evaluate(&p, force);
            let PatchLoad::NonHertzian(why) = e.load else {
                panic!("{:?}", e.load)
            };
            assert!(why.to_string().contains("non-Hertzian"), "{why}");
        }
    }

    #[test]
    fn gap_has_creepages_but_no_forces() {
        let mut p = point_below_axle(Side::Left, 0.0, R0);
        p.penetration = -2e-4;
        let e = model(1.02).evaluate(&p, None);
        assert_eq!(e.load, PatchLoad::Unloaded);
        assert!(e.kinematics.creepage.longitudinal < 0.0);
    }
}
