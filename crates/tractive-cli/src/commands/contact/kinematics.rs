//! Wheelset kinematics at a contact point: the contact frame, the slip velocities and the
//! creepages (Kalker's definition, with the library's regularised reference speed).
//!
//! Track axes x forward, y left, z up. The wheelset turns about its axle
//! a = (−sin ψ cos φ, cos ψ cos φ, sin φ) (yaw ψ, roll φ) at angular velocity ω (positive when
//! rolling forward); its centre C = (0, y, r₀ + z) moves at (V, ẏ, 0). The wheel's material
//! point at contact point P slides over the (fixed) rail at w = (V, ẏ, 0) + ω a × (P − C).
//! Contact frame: n the rail's outward surface normal (into the wheel), x = a × n/|a × n| the
//! wheel's rolling direction (forward), y = n × x (lateral in the contact plane, upward along a
//! flange); then ξ = w·x/V_ref, η = w·y/V_ref, φ = ω a·n/V_ref.

use tractive::contact::geometry::{ContactPoint, Side, WheelsetPose};
use tractive::contact::tangential::creepage::{reference_speed, Creepage};

/// A vector in track axes.
pub type Vec3 = [f64; 3];

/// How the wheelset moves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion {
    /// Forward speed V of the wheelset centre (m/s).
    pub speed: f64,
    /// Angular velocity ω about the axle (rad/s), positive rolling forward.
    pub angular_velocity: f64,
    /// Lateral velocity ẏ of the wheelset centre (m/s), positive to the left.
    pub lateral_velocity: f64,
    /// Regularisation speed v_reg of the reference speed (m/s).
    pub regularisation_speed: f64,
}

/// Orthonormal contact frame in track axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactFrame {
    /// Rolling direction x.
    pub x: Vec3,
    /// Lateral direction y in the contact plane.
    pub y: Vec3,
    /// Normal n of the rail surface, pointing into the wheel.
    pub n: Vec3,
}

fn cross(a: Vec3, b: Vec3) -> Vec3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: Vec3, b: Vec3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `a·s + b·t + c·u`, a combination of three vectors.
pub fn combine(a: Vec3, s: f64, b: Vec3, t: f64, c: Vec3, u: f64) -> Vec3 {
    [
        a[0] * s + b[0] * t + c[0] * u,
        a[1] * s + b[1] * t + c[1] * u,
        a[2] * s + b[2] * t + c[2] * u,
    ]
}

/// Unit axle direction of the wheelset, pointing left (-).
fn axle(pose: &WheelsetPose) -> Vec3 {
    let (sr, cr) = pose.roll.sin_cos();
    let (sy, cy) = pose.yaw.sin_cos();
    [-sy * cr, cy * cr, sr]
}

impl ContactFrame {
    /// Frame at `point` of a wheelset in `pose` (see the module docs).
    pub fn at(point: &ContactPoint, pose: &WheelsetPose) -> Self {
        let (s, c) = point.contact_angle.sin_cos();
        // The contact angle leans the normal towards the track centre: −y on the left rail.
        let lean = match point.side {
            Side::Left => -s,
            Side::Right => s,
        };
        let n = [0.0, lean, c];
        let along = cross(axle(pose), n);
        let norm = dot(along, along).sqrt();
        let x = [along[0] / norm, along[1] / norm, along[2] / norm];
        Self {
            x,
            y: cross(n, x),
            n,
        }
    }
}

/// Creepages at `point` (Kalker 1990 definition: slip velocity over V_ref) and the reference
/// speed V_ref = √(((V + ωr)/2)² + v_reg²) (m/s) with r the contact's rolling radius.
pub fn creepage(
    point: &ContactPoint,
    pose: &WheelsetPose,
    nominal_radius: f64,
    motion: &Motion,
    frame: &ContactFrame,
) -> (Creepage, f64) {
    let a = axle(pose);
    let omega = [
        motion.angular_velocity * a[0],
        motion.angular_velocity * a[1],
        motion.angular_velocity * a[2],
    ];
    let arm = [
        point.position[0],
        point.position[1] - pose.lateral,
        point.position[2] - (nominal_radius + pose.vertical),
    ];
    let turn = cross(omega, arm);
    let slip = [
        motion.speed + turn[0],
        motion.lateral_velocity + turn[1],
        turn[2],
    ];
    let v_ref = reference_speed(
        motion.speed,
        motion.angular_velocity * point.rolling_radius,
        motion.regularisation_speed,
    );
    let creepage = Creepage::from_contact_velocities(
        dot(slip, frame.x),
        dot(slip, frame.y),
        dot(omega, frame.n),
        v_ref,
    );
    (creepage, v_ref)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use tractive::contact::geometry::{PatchKind, PrincipalCurvatures};

    pub(crate) const R0: f64 = 0.625;

    /// A contact point straight below the axle of the centred wheelset, on `side`, with
    /// contact angle `angle` and rolling radius `radius`.
    pub(crate) fn point_below_axle(side: Side, angle: f64, radius: f64) -> ContactPoint {
        ContactPoint {
            side,
            kind: PatchKind::Tread,
            wheel_y: 0.0,
            rail_y: 0.0,
            position: [0.0, 0.75 * side.sign(), R0 - radius],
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

    fn rolling(speed: f64) -> Motion {
        Motion {
            speed,
            angular_velocity: speed / R0,
            lateral_velocity: 0.0,
            regularisation_speed: 1e-3,
        }
    }

    fn creep(p: &ContactPoint, pose: &WheelsetPose, m: &Motion) -> Creepage {
        creepage(p, pose, R0, m, &ContactFrame::at(p, pose)).0
    }

    #[test]
    fn frame_is_orthonormal_and_right_handed() {
        let pose = WheelsetPose {
            yaw: 0.01,
            roll: 0.004,
            ..WheelsetPose::default()
        };
        for side in [Side::Left, Side::Right] {
            let f = ContactFrame::at(&point_below_axle(side, 0.9, R0), &pose);
            for (a, b, want) in [
                (f.x, f.x, 1.0),
                (f.y, f.y, 1.0),
                (f.n, f.n, 1.0),
                (f.x, f.y, 0.0),
                (f.x, f.n, 0.0),
                (f.y, f.n, 0.0),
            ] {
                assert!((dot(a, b) - want).abs() < 1e-14);
            }
            let z = cross(f.x, f.y);
            assert!((0..3).all(|i| (z[i] - f.n[i]).abs() < 1e-14));
            assert!(f.x[0] > 0.99, "x points forward");
        }
    }

    #[test]
    fn pure_rolling_on_the_tape_circle_has_only_the_conical_spin() {
        // Classical result: φ = ∓ sin δ / r₀ on the left/right wheel, ξ = η = 0.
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
    fn longitudinal_creepage_follows_the_rolling_radius_and_yaw_gives_lateral_creepage() {
        // A larger rolling radius than r₀ at the same ω: ξ = (V − ωr)/V_ref.
        let pose = WheelsetPose::default();
        let m = rolling(20.0);
        let r = R0 + 0.005;
        let c = creep(&point_below_axle(Side::Left, 0.0, r), &pose, &m);
        let wr = m.angular_velocity * r;
        let want = (m.speed - wr) / (0.5 * (m.speed + wr)).hypot(1e-3);
        assert!((c.longitudinal / want - 1.0).abs() < 1e-12);
        // Yaw ψ: η = −V sin ψ / V_ref (Kalker: η = ẏ/V − ψ); lateral velocity adds ẏ/V.
        let yawed = WheelsetPose { yaw: 0.003, ..pose };
        let p = point_below_axle(Side::Right, 0.0, R0);
        let c = creep(&p, &yawed, &m);
        assert!(
            (c.lateral + 0.003f64.sin()).abs() < 1e-9,
            "η = {}",
            c.lateral
        );
        let drifting = Motion {
            lateral_velocity: 0.1,
            ..m
        };
        let c = creep(&p, &pose, &drifting);
        assert!((c.lateral - 0.1 / 20.0).abs() < 1e-9, "η = {}", c.lateral);
    }
}
