//! Kinematics of a moving wheelset at one of its contact points: the contact frame, the slip
//! velocity of the wheel over the rail and the creepages (Kalker's definition, with the
//! regularised reference speed of [`crate::contact::tangential::creepage`]).
//!
//! # Conventions
//! Track axes x forward, y left, z up (those of [`crate::contact::geometry`]). A wheelset in
//! [`WheelsetPose`] (lateral y, height z, roll φ, yaw ψ) turns about its axle
//! a = (−sin ψ cos φ, cos ψ cos φ, sin φ) at ω (positive rolling forward) while yawing at ψ̇; its
//! centre C = (0, y, r₀ + z) moves at (V, ẏ, ż) while rolling at φ̇. The wheel's material point
//! at a contact point P slides over the fixed rail at w = (V, ẏ, ż) + Ω × (P − C) with
//! Ω = ω a + φ̇ e_x + ψ̇ e_z.
//! Contact frame: n the rail's surface normal into the wheel (it leans by the contact angle δ
//! towards the track centre), x = a × n/|a × n| the wheel's rolling direction, y = n × x (lateral
//! in the contact plane, up a flange); then ξ = w·x/V_ref, η = w·y/V_ref, φ = Ω·n/V_ref.

use nalgebra::{Matrix3, Rotation3, Vector3};

use crate::contact::geometry::{ContactPoint, Side, WheelsetPose};
use crate::contact::tangential::creepage::{reference_speed, Creepage};

/// Velocities of a wheelset, track axes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelsetVelocity {
    /// Forward speed V of the wheelset centre (m/s).
    pub forward: f64,
    /// Lateral velocity ẏ of the wheelset centre, positive to the left (m/s).
    pub lateral: f64,
    /// Angular velocity ω about the axle, positive rolling forward (rad/s).
    pub rolling: f64,
    /// Yaw rate ψ̇ about the vertical, positive turning the front to the left (rad/s).
    pub yaw_rate: f64,
    /// Vertical velocity ż of the wheelset centre, positive up (m/s).
    pub vertical: f64,
    /// Roll rate φ̇ about x, positive lifting the left wheel (rad/s).
    pub roll_rate: f64,
}

/// Unit axle direction a = (−sin ψ cos φ, cos ψ cos φ, sin φ), pointing to the left wheel (-).
pub fn axle_direction(pose: &WheelsetPose) -> Vector3<f64> {
    let (sr, cr) = pose.roll.sin_cos();
    let (sy, cy) = pose.yaw.sin_cos();
    Vector3::new(-sy * cr, cy * cr, sr)
}

/// Wheelset centre C = (0, y, r₀ + z) in track axes (m).
pub fn wheelset_centre(pose: &WheelsetPose, nominal_radius: f64) -> Vector3<f64> {
    Vector3::new(0.0, pose.lateral, nominal_radius + pose.vertical)
}

/// Angular velocity of the wheelset Ω = ω a + φ̇ e_x + ψ̇ e_z (rad/s).
pub fn angular_velocity(pose: &WheelsetPose, velocity: &WheelsetVelocity) -> Vector3<f64> {
    let mut omega = axle_direction(pose) * velocity.rolling;
    omega.x += velocity.roll_rate;
    omega.z += velocity.yaw_rate;
    omega
}

/// Orthonormal contact frame: rolling direction x, lateral y = n × x, rail normal n into the
/// wheel, as unit vectors in track axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactFrame {
    /// Rolling direction x of the wheel (-).
    pub x: Vector3<f64>,
    /// Lateral direction y = n × x in the contact plane (-).
    pub y: Vector3<f64>,
    /// Normal n of the rail surface, pointing into the wheel (-).
    pub n: Vector3<f64>,
}

impl ContactFrame {
    /// Frame at `point` of a wheelset in `pose`: n leaning by δ to the track centre, x = a × n/|a × n|.
    pub fn at(point: &ContactPoint, pose: &WheelsetPose) -> Self {
        let (s, c) = point.contact_angle.sin_cos();
        let lean = match point.side {
            Side::Left => -s,
            Side::Right => s,
        };
        let n = Vector3::new(0.0, lean, c);
        let x = axle_direction(pose).cross(&n).normalize();
        Self {
            x,
            y: n.cross(&x),
            n,
        }
    }

    /// Rotation from contact-frame to track-axis components, columns (x, y, n) (-).
    pub fn rotation(&self) -> Rotation3<f64> {
        Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[self.x, self.y, self.n]))
    }

    /// Track-axis vector of contact-frame components (along x, y, n): v_x x + v_y y + v_n n.
    pub fn to_track(&self, along: &Vector3<f64>) -> Vector3<f64> {
        self.x * along.x + self.y * along.y + self.n * along.z
    }
}

/// How the wheel moves over the rail at one contact point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactKinematics {
    /// The contact frame.
    pub frame: ContactFrame,
    /// Slip velocity w of the wheel over the rail at the contact, track axes (m/s).
    pub slip_velocity: Vector3<f64>,
    /// Angular velocity of the wheel about the contact normal, Ω·n (rad/s).
    pub spin_velocity: f64,
    /// Reference speed V_ref = √(((V + ωr)/2)² + v_reg²), r the contact's rolling radius (m/s).
    pub reference_speed: f64,
    /// Creepages ξ = w·x/V_ref (-), η = w·y/V_ref (-), φ = Ω·n/V_ref (1/m).
    pub creepage: Creepage,
}

impl ContactKinematics {
    /// Kinematics at `point` of a wheelset in `pose` moving at `velocity`; r₀ places the axle,
    /// v_reg regularises V_ref (see the module docs for the equations) (m/s, 1/m).
    pub fn at(
        point: &ContactPoint,
        pose: &WheelsetPose,
        nominal_radius: f64,
        velocity: &WheelsetVelocity,
        regularisation_speed: f64,
    ) -> Self {
        let frame = ContactFrame::at(point, pose);
        let omega = angular_velocity(pose, velocity);
        let arm = Vector3::from(point.position) - wheelset_centre(pose, nominal_radius);
        let slip_velocity =
            Vector3::new(velocity.forward, velocity.lateral, velocity.vertical) + omega.cross(&arm);
        let spin_velocity = omega.dot(&frame.n);
        let v_ref = reference_speed(
            velocity.forward,
            velocity.rolling * point.rolling_radius,
            regularisation_speed,
        );
        Self {
            frame,
            slip_velocity,
            spin_velocity,
            reference_speed: v_ref,
            creepage: Creepage::from_contact_velocities(
                slip_velocity.dot(&frame.x),
                slip_velocity.dot(&frame.y),
                spin_velocity,
                v_ref,
            ),
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::contact::geometry::{PatchKind, PrincipalCurvatures};

    /// Nominal rolling radius of the test wheelset (m).
    pub(crate) const R0: f64 = 0.625;
    /// Half the distance between the test contact points (m).
    const HALF_DISTANCE: f64 = 0.75;

    /// A contact point straight below the axle of the centred wheelset, on `side`, with
    /// contact angle `angle` and rolling radius `radius`.
    pub(crate) fn point_below_axle(side: Side, angle: f64, radius: f64) -> ContactPoint {
        ContactPoint {
            side,
            kind: PatchKind::Tread,
            wheel_y: 0.0,
            rail_y: 0.0,
            position: [0.0, HALF_DISTANCE * side.sign(), R0 - radius],
            contact_angle: angle,
            rolling_radius: radius,
            curvatures: PrincipalCurvatures {
                wheel_rolling: 1.0 / radius,
                wheel_transverse: 0.0,
                rail_transverse: 1.0 / 0.3,
            },
            penetration: 1e-4,
        }
    }

    /// Pure rolling at the nominal radius.
    pub(crate) fn rolling(speed: f64) -> WheelsetVelocity {
        WheelsetVelocity {
            forward: speed,
            rolling: speed / R0,
            ..WheelsetVelocity::default()
        }
    }

    const V_REG: f64 = 1e-3;

    fn creep(p: &ContactPoint, pose: &WheelsetPose, v: &WheelsetVelocity) -> Creepage {
        ContactKinematics::at(p, pose, R0, v, V_REG).creepage
    }

    #[test]
    fn frame_is_a_proper_rotation_with_x_forward() {
        let pose = WheelsetPose {
            yaw: 0.01,
            roll: 0.004,
            ..WheelsetPose::default()
        };
        for side in [Side::Left, Side::Right] {
            let frame = ContactFrame::at(&point_below_axle(side, 0.9, R0), &pose);
            let r = frame.rotation().into_inner();
            assert!((r.transpose() * r - Matrix3::identity()).norm() < 1e-14);
            assert!((r.determinant() - 1.0).abs() < 1e-14);
            assert!(frame.x.x > 0.99, "x points forward");
            let local = Vector3::new(0.3, -0.2, 1.1);
            assert!((frame.to_track(&local) - frame.rotation() * local).norm() < 1e-15);
        }
    }

    #[test]
    fn pure_rolling_gives_zero_creepage_and_the_conical_spin() {
        // Classical result: ξ = η = 0 and φ = ∓ sin δ / r₀ on the left/right wheel.
        let pose = WheelsetPose::default();
        let delta = 0.05;
        for side in [Side::Left, Side::Right] {
            let c = creep(&point_below_axle(side, delta, R0), &pose, &rolling(20.0));
            assert!(c.longitudinal.abs() < 1e-12 && c.lateral.abs() < 1e-12);
            let want = -side.sign() * delta.sin() / R0;
            assert!((c.spin / want - 1.0).abs() < 1e-6, "{side:?}: {}", c.spin);
        }
    }

    #[test]
    fn rolling_radius_above_nominal_gives_the_longitudinal_creepage() {
        // Same ω on a larger radius: ξ = (V − ωr)/V_ref.
        let v = rolling(20.0);
        let r = R0 + 0.005;
        let c = creep(
            &point_below_axle(Side::Left, 0.0, r),
            &WheelsetPose::default(),
            &v,
        );
        let wr = v.rolling * r;
        let want = (v.forward - wr) / (0.5 * (v.forward + wr)).hypot(V_REG);
        assert!((c.longitudinal / want - 1.0).abs() < 1e-12);
    }

    #[test]
    fn yaw_angle_and_lateral_velocity_give_the_lateral_creepage() {
        // Kalker: η = ẏ/V − ψ (to first order in ψ), the same on both wheels.
        let v = rolling(20.0);
        let psi: f64 = 0.003;
        let yawed = WheelsetPose {
            yaw: psi,
            ..WheelsetPose::default()
        };
        let drifting = WheelsetVelocity { lateral: 0.1, ..v };
        for side in [Side::Left, Side::Right] {
            let p = point_below_axle(side, 0.0, R0);
            let eta = creep(&p, &yawed, &v).lateral;
            assert!((eta + psi.sin()).abs() < 1e-9, "{side:?}: η = {eta}");
            let eta = creep(&p, &WheelsetPose::default(), &drifting).lateral;
            assert!((eta - 0.1 / 20.0).abs() < 1e-9, "{side:?}: η = {eta}");
        }
    }

    #[test]
    fn yaw_rate_gives_opposite_longitudinal_creepages_and_spin() {
        // A yaw rate moves the left contact (at +e) backwards and the right one forwards:
        // ξ = ∓ψ̇e/V_ref; it adds ψ̇ cos δ/V_ref to the spin of both.
        let v = WheelsetVelocity {
            yaw_rate: 0.02,
            ..rolling(20.0)
        };
        let pose = WheelsetPose::default();
        let v_ref = 20.0_f64.hypot(V_REG);
        for side in [Side::Left, Side::Right] {
            let c = creep(&point_below_axle(side, 0.0, R0), &pose, &v);
            let want = -side.sign() * 0.02 * HALF_DISTANCE / v_ref;
            assert!((c.longitudinal - want).abs() < 1e-12, "{side:?}: ξ = {c:?}");
            assert!((c.spin - 0.02 / v_ref).abs() < 1e-12);
        }
    }

    #[test]
    fn mirrored_wheelset_mirrors_the_creepages() {
        // Mirroring the track about its centre line swaps the wheels, keeps ξ and flips η, φ.
        let pose = WheelsetPose {
            lateral: 0.004,
            vertical: -1e-4,
            roll: 0.002,
            yaw: 0.005,
        };
        let v = WheelsetVelocity {
            forward: 25.0,
            lateral: 0.2,
            rolling: 25.3 / R0,
            yaw_rate: 0.01,
            ..WheelsetVelocity::default()
        };
        let mirrored_v = WheelsetVelocity {
            lateral: -v.lateral,
            yaw_rate: -v.yaw_rate,
            ..v
        };
        let mut left = point_below_axle(Side::Left, 0.2, R0 + 0.002);
        left.position[1] += pose.lateral;
        let mut right = left;
        right.side = Side::Right;
        right.position[1] = -left.position[1];
        let a = creep(&left, &pose, &v);
        let b = creep(&right, &pose.mirrored(), &mirrored_v);
        assert!((a.longitudinal - b.longitudinal).abs() < 1e-15);
        assert!((a.lateral + b.lateral).abs() < 1e-15);
        assert!((a.spin + b.spin).abs() < 1e-15);
    }
}
