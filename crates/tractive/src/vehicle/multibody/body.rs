//! The rigid bodies of a vehicle and their coordinates in their track-following frames.

use nalgebra::Vector3;

/// What a body is: the kind fixes which of its coordinates are free.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BodyKind {
    /// The carbody: its chainage and speed are the vehicle's reference, so its longitudinal
    /// coordinate relative to its frame is zero by definition.
    Carbody,
    /// A bogie frame: all six coordinates free.
    Frame,
    /// A traction motor's housing, on its axle or in its frame: all six coordinates free.
    Motor,
    /// A wheelset: five coordinates and its spin; its pitch angle is the spin angle, which no
    /// force depends on, so it is not a state.
    Wheelset,
    /// A body guided along the track at the reference speed, without coordinates of its own
    /// (a test rig's frame, or a vehicle body held on its path).
    Guided,
}

/// One rigid body, at rest in its nominal position.
#[derive(Debug, Clone, PartialEq)]
pub struct RigidBody {
    /// Name, for signals and messages.
    pub name: String,
    /// Kind of body.
    pub kind: BodyKind,
    /// Mass m (kg).
    pub mass: f64,
    /// Principal moments of inertia about the centre of gravity (I_x roll, I_y pitch, I_z yaw) (kg·m²).
    pub inertia: Vector3<f64>,
    /// Nominal centre of gravity: x forward from the vehicle centre, y left, z above the rail (m).
    pub centre: Vector3<f64>,
}

/// Index of the longitudinal coordinate x in a body's coordinates.
pub const X: usize = 0;
/// Index of the lateral coordinate y (+ left).
pub const Y: usize = 1;
/// Index of the vertical coordinate z (+ up).
pub const Z: usize = 2;
/// Index of the roll angle φ about x (+ lifting the left side).
pub const ROLL: usize = 3;
/// Index of the pitch angle θ about y (+ lowering the front); for a wheelset, its spin.
pub const PITCH: usize = 4;
/// Index of the yaw angle ψ about z (+ turning the front to the left).
pub const YAW: usize = 5;

impl BodyKind {
    /// Whether coordinate `k` (0..6) is a state of a body of this kind; a wheelset's pitch
    /// entry is its spin velocity ω only (no angle), the carbody's x is the reference.
    pub fn is_free(self, k: usize) -> bool {
        match self {
            BodyKind::Carbody => k != X,
            BodyKind::Frame | BodyKind::Motor | BodyKind::Wheelset => true,
            BodyKind::Guided => false,
        }
    }

    /// Whether the position coordinate `k` is a state (a wheelset's spin angle is not).
    pub fn has_position(self, k: usize) -> bool {
        self.is_free(k) && !(self == BodyKind::Wheelset && k == PITCH)
    }
}

/// Position and velocity of one body relative to its frame: q = (x, y, z, φ, θ, ψ) (m, rad),
/// u = q̇ (m/s, rad/s); for a wheelset u[PITCH] is its spin ω (rad/s, + rolling forward).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyState {
    /// Coordinates q.
    pub q: [f64; 6],
    /// Velocities u.
    pub u: [f64; 6],
}

impl BodyState {
    /// Translation r = (x, y, z) (m).
    pub fn translation(&self) -> Vector3<f64> {
        Vector3::new(self.q[X], self.q[Y], self.q[Z])
    }

    /// Small rotation angles (φ, θ, ψ) (rad), the spin of a wheelset excluded.
    pub fn rotation(&self, kind: BodyKind) -> Vector3<f64> {
        Vector3::new(self.q[ROLL], pitch_angle(kind, self.q[PITCH]), self.q[YAW])
    }

    /// Translational velocity ṙ (m/s).
    pub fn velocity(&self) -> Vector3<f64> {
        Vector3::new(self.u[X], self.u[Y], self.u[Z])
    }

    /// Angular velocity of the body's attachment points (φ̇, θ̇, ψ̇) (rad/s), without a
    /// wheelset's spin (its axleboxes do not turn with it).
    pub fn angular_velocity(&self, kind: BodyKind) -> Vector3<f64> {
        Vector3::new(self.u[ROLL], pitch_angle(kind, self.u[PITCH]), self.u[YAW])
    }
}

fn pitch_angle(kind: BodyKind, value: f64) -> f64 {
    if kind == BodyKind::Wheelset {
        0.0
    } else {
        value
    }
}
