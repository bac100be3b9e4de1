//! The wheelset pose and the contact points found for it.

use crate::contact::normal::hertz::{HertzError, HertzShape};
use crate::contact::normal::Material;

/// Wheelset position relative to the track centre line (track axes x forward, y left, z up).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelsetPose {
    /// Lateral displacement of the axle centre, positive to the left (m).
    pub lateral: f64,
    /// Height of the axle centre above its nominal height r₀ over the top-of-rail plane (m).
    pub vertical: f64,
    /// Roll about x, positive lifting the left wheel (rad).
    pub roll: f64,
    /// Yaw about z, positive turning the wheelset's front to the left (rad).
    pub yaw: f64,
}

impl WheelsetPose {
    /// The same pose seen in the track mirrored about its centre line (left ↔ right).
    pub(crate) fn mirrored(&self) -> Self {
        Self {
            lateral: -self.lateral,
            vertical: self.vertical,
            roll: -self.roll,
            yaw: -self.yaw,
        }
    }
}

/// Which wheel and rail.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// Left in the direction of travel (+y).
    Left,
    /// Right in the direction of travel (−y).
    Right,
}

impl std::fmt::Display for Side {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Side::Left => "left",
            Side::Right => "right",
        })
    }
}

impl Side {
    /// +1 for the left side, −1 for the right side (the sign of its field-side y direction).
    pub fn sign(self) -> f64 {
        match self {
            Side::Left => 1.0,
            Side::Right => -1.0,
        }
    }
}

/// Part of the wheel in contact.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PatchKind {
    /// Tread (contact angle below [`FLANGE_CONTACT_ANGLE`]).
    Tread,
    /// Flange or flange root (contact angle at or above [`FLANGE_CONTACT_ANGLE`]).
    Flange,
}

/// Contact angle from which a contact counts as a flange contact (rad), 30° \[est\].
pub const FLANGE_CONTACT_ANGLE: f64 = std::f64::consts::FRAC_PI_6;

/// Principal curvatures at a contact point, positive where the surface is convex towards the
/// other body (1/m).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PrincipalCurvatures {
    /// Wheel, rolling direction: cos(γ)/r by Meusnier's theorem, γ the profile slope angle.
    pub wheel_rolling: f64,
    /// Wheel, transverse (profile) direction; negative on a hollow tread.
    pub wheel_transverse: f64,
    /// Rail, transverse direction (the rail is straight along x).
    pub rail_transverse: f64,
}

impl PrincipalCurvatures {
    /// Hertz's relative curvatures (A, B) = (½κ_wheel,rolling, ½(κ_wheel,transverse + κ_rail,transverse)) (1/m).
    pub fn relative(&self) -> (f64, f64) {
        (
            0.5 * self.wheel_rolling,
            0.5 * (self.wheel_transverse + self.rail_transverse),
        )
    }
}

/// One wheel–rail contact point: a local minimum of the wheel–rail distance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactPoint {
    /// Wheel and rail side.
    pub side: Side,
    /// Tread or flange.
    pub kind: PatchKind,
    /// Position on the wheel profile, its own y (m).
    pub wheel_y: f64,
    /// Position on the rail profile, its own (upright) y (m).
    pub rail_y: f64,
    /// Point on the rail surface at the common normal, track axes (x forward from the axle
    /// centre, y left from the track centre line, z up from the top-of-rail plane) (m).
    pub position: [f64; 3],
    /// Angle of the common normal from the vertical, positive when the rail's normal leans
    /// towards the track centre (flange contact) (rad).
    pub contact_angle: f64,
    /// Distance from the axle to the wheel's contact point (m).
    pub rolling_radius: f64,
    /// Principal curvatures (1/m).
    pub curvatures: PrincipalCurvatures,
    /// Overlap along the common normal: > 0 interpenetration, < 0 gap (m).
    pub penetration: f64,
}

impl ContactPoint {
    /// Hertz normal force N = K_H δ^(3/2) of the penetration δ and its stiffness dN/dδ =
    /// (3/2) K_H δ^(1/2) (Hertz 1882), K_H from the principal curvatures (N, N/m); zero for a gap.
    pub fn hertz_force(&self, material: &Material) -> Result<(f64, f64), HertzError> {
        if self.penetration <= 0.0 {
            return Ok((0.0, 0.0));
        }
        Ok(self
            .hertz_shape(material)?
            .force_and_stiffness(self.penetration))
    }

    /// Hertz shape of the point's principal relative curvatures A, B (1/m) (Hertz 1882).
    pub fn hertz_shape(&self, material: &Material) -> Result<HertzShape, HertzError> {
        let (curv_a, curv_b) = self.curvatures.relative();
        HertzShape::new(curv_a, curv_b, material)
    }
}

/// Most contact points kept per wheel.
pub const MAX_CONTACTS_PER_WHEEL: usize = 3;

/// The contact points of one wheel, in order of increasing wheel_y (fixed capacity, no heap).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelContacts {
    points: [Option<ContactPoint>; MAX_CONTACTS_PER_WHEEL],
    len: usize,
}

impl Default for WheelContacts {
    fn default() -> Self {
        Self {
            points: [None; MAX_CONTACTS_PER_WHEEL],
            len: 0,
        }
    }
}

impl WheelContacts {
    /// Adds a point (unless it duplicates one), keeping the `MAX_CONTACTS_PER_WHEEL` with the largest penetration.
    pub(crate) fn push(&mut self, p: ContactPoint) {
        if self.iter().any(|q| (q.wheel_y - p.wheel_y).abs() < 1e-7) {
            return;
        }
        if self.len < MAX_CONTACTS_PER_WHEEL {
            self.points[self.len] = Some(p);
            self.len += 1;
        } else if let Some((i, _)) = self
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.penetration.total_cmp(&b.1.penetration))
            .filter(|(_, q)| q.penetration < p.penetration)
        {
            self.points[i] = Some(p);
        }
        self.points[..self.len].sort_by(|a, b| {
            let ya = a.map_or(f64::INFINITY, |c| c.wheel_y);
            let yb = b.map_or(f64::INFINITY, |c| c.wheel_y);
            ya.total_cmp(&yb)
        });
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether no point was found.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The points, increasing wheel_y.
    pub fn iter(&self) -> impl Iterator<Item = &ContactPoint> + '_ {
        self.points[..self.len].iter().flatten()
    }

    /// The point with the largest penetration (smallest gap).
    pub fn deepest(&self) -> Option<&ContactPoint> {
        self.iter()
            .max_by(|a, b| a.penetration.total_cmp(&b.penetration))
    }

    /// Applies `f` to every point.
    pub(crate) fn map(&mut self, f: impl Fn(&mut ContactPoint)) {
        for p in self.points[..self.len].iter_mut().flatten() {
            f(p);
        }
    }
}

/// Contact points of both wheels.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelsetContacts {
    /// Left wheel.
    pub left: WheelContacts,
    /// Right wheel.
    pub right: WheelContacts,
}
