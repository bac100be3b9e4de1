//! Rigid contact: the vertical position and roll at which both wheels just touch their rails.

use super::contact_point::{ContactPoint, Side, WheelsetContacts, WheelsetPose};
use super::layout::GeometryError;
use super::search::{ContactGeometry, Frame};

/// Gap tolerance of the rigid contact position (m).
pub const RIGID_TOLERANCE: f64 = 1e-11;
/// Widest roll bracket searched for the rigid contact position (rad).
pub const MAX_ROLL: f64 = 0.2;

impl ContactGeometry<'_> {
    /// Vertical clearances (left, right) of the wheelset in `pose`: how far each wheel may be
    /// lowered before touching its rail (m); [`GeometryError::WheelOffRail`] for a wheel with no
    /// point above its rail.
    fn clearances(&self, pose: &WheelsetPose) -> Result<(f64, f64), GeometryError> {
        let r0 = self.nominal_radius();
        let off = |side| GeometryError::WheelOffRail {
            lateral: pose.lateral,
            roll: pose.roll,
            side,
        };
        let left = self
            .vertical_clearance(&Frame::new(pose, r0))
            .ok_or_else(|| off(Side::Left))?;
        let right = self
            .vertical_clearance(&Frame::new(&pose.mirrored(), r0))
            .ok_or_else(|| off(Side::Right))?;
        Ok((left, right))
    }

    /// Vertical position and roll with both wheels just touching their rails, for the given
    /// lateral displacement and yaw. Touching is a zero vertical clearance, and lifting the
    /// wheelset adds to both clearances equally, so the roll solves the scalar equation
    /// c_left(φ) = c_right(φ) (regula falsi, Illinois variant, on a bracket grown from
    /// `start`); then the height is lowered by the common clearance.
    pub fn rigid_contact(
        &self,
        lateral: f64,
        yaw: f64,
        start: Option<(f64, f64)>,
    ) -> Result<(WheelsetPose, WheelsetContacts), GeometryError> {
        let (z0, phi0) = start.unwrap_or((0.0, 0.0));
        let pose_at = |roll: f64| WheelsetPose {
            lateral,
            vertical: z0,
            roll,
            yaw,
        };
        let f = |roll: f64| self.clearances(&pose_at(roll)).map(|(l, r)| l - r);
        let mut width = 1e-4;
        let (mut a, mut b) = (phi0 - width, phi0 + width);
        let (mut fa, mut fb) = (f(a)?, f(b)?);
        while fa * fb > 0.0 {
            width *= 2.0;
            if width > MAX_ROLL {
                return Err(GeometryError::RollNotBracketed {
                    lateral,
                    max_roll: MAX_ROLL,
                });
            }
            // Lifting the left wheel (roll > 0) raises its clearance: move towards the root.
            if fa > 0.0 {
                a -= width;
                fa = f(a)?;
            } else {
                b += width;
                fb = f(b)?;
            }
        }
        let mut side = 0;
        let mut roll = a;
        for _ in 0..100 {
            roll = (a * fb - b * fa) / (fb - fa);
            let fr = f(roll)?;
            if fr.abs() < RIGID_TOLERANCE || (b - a).abs() < 1e-15 {
                break;
            }
            if fr * fb > 0.0 {
                b = roll;
                fb = fr;
                if side == 1 {
                    fa *= 0.5;
                }
                side = 1;
            } else {
                a = roll;
                fa = fr;
                if side == -1 {
                    fb *= 0.5;
                }
                side = -1;
            }
        }
        let (cl, cr) = self.clearances(&pose_at(roll))?;
        let pose = WheelsetPose {
            vertical: z0 - 0.5 * (cl + cr),
            ..pose_at(roll)
        };
        Ok((pose, self.search(&pose)))
    }
}

/// The deepest contact of a side, or `None`.
pub(crate) fn active(c: &WheelsetContacts, side: Side) -> Option<&ContactPoint> {
    match side {
        Side::Left => c.left.deepest(),
        Side::Right => c.right.deepest(),
    }
}
