//! Placing the rails in the track: inclination, top of rail and the gauge point.

use super::contact_point::{Side, FLANGE_CONTACT_ANGLE};
use crate::contact::profile::{Profile, ProfileKind, TrackGauge, WheelsetDims};

/// Why a contact geometry cannot be set up.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GeometryError {
    /// A profile of the wrong kind was passed.
    #[error("expected a {expected} profile, got a {found} profile")]
    WrongKind {
        /// Kind required.
        expected: ProfileKind,
        /// Kind given.
        found: ProfileKind,
    },
    /// The rail profile does not reach the gauge measuring depth on its gauge side.
    #[error("rail profile does not reach {depth} m below its top on the gauge side")]
    RailTooShallow {
        /// Measuring depth (m).
        depth: f64,
    },
    /// A dimension is not finite or not positive.
    #[error("invalid dimension {name} = {value}")]
    Dimension {
        /// Which dimension.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// A contact's Hertz constant cannot be computed (e.g. conformal contact, B ≤ 0).
    #[error("Hertz contact: {0}")]
    Hertz(#[from] crate::contact::normal::HertzError),
    /// The wheelset's flanges are wider apart than the rails' gauge faces.
    #[error(
        "the flanges do not fit between the rails: back-to-back {:.1} mm plus two flanges of {:.1} mm \
         at the gauge depth exceed the gauge of {:.1} mm",
        .back_to_back * 1e3, .flange_thickness * 1e3, .gauge * 1e3
    )]
    FlangesDoNotFit {
        /// Back-to-back distance (m).
        back_to_back: f64,
        /// Flange thickness at the gauge measuring depth, from the flange back (m).
        flange_thickness: f64,
        /// Track gauge (m).
        gauge: f64,
    },
    /// The rigid contact equilibrium (both wheels touching) did not converge.
    #[error("rigid contact position not found at lateral {lateral} m")]
    NoEquilibrium {
        /// Lateral displacement (m).
        lateral: f64,
    },
    /// The contact search found no point of a wheel above its rail (the wheel is beside its
    /// rail: a loss of contact, not a solver failure).
    #[error(
        "at lateral {lateral} m and roll {roll} rad the {side} wheel has no point above its \
         rail: it is off its rail"
    )]
    WheelOffRail {
        /// Lateral displacement (m).
        lateral: f64,
        /// Roll at which the wheel was off its rail (rad).
        roll: f64,
        /// Which wheel.
        side: Side,
    },
    /// The rigid contact solver found no roll bracketing equal clearances of the two wheels.
    #[error(
        "the rigid contact solver found no roll up to {max_roll} rad at which both wheels touch \
         their rails at lateral {lateral} m"
    )]
    RollNotBracketed {
        /// Lateral displacement (m).
        lateral: f64,
        /// Widest roll bracket searched (rad).
        max_roll: f64,
    },
    /// The vertical equilibrium under wheel loads did not converge.
    #[error("no height and roll carrying the wheel loads found at lateral {lateral} m")]
    LoadsNotCarried {
        /// Lateral displacement (m).
        lateral: f64,
    },
}

/// Where the left rail's upright profile frame sits in track axes; the right rail is its mirror
/// image about the track centre line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RailPlacement {
    /// Inclination angle α (rad); the profile frame is turned by α, top towards the track centre.
    pub angle: f64,
    /// cos α.
    pub(crate) cos: f64,
    /// sin α.
    pub(crate) sin: f64,
    /// Track y of the profile origin for the left rail (m).
    pub origin_y: f64,
    /// Track z of the profile origin (m), chosen so the top of rail is at z = 0.
    pub origin_z: f64,
    /// Rail profile y of the highest point of the inclined rail (m).
    pub top_rail_y: f64,
    /// Rail profile y of the gauge point (m).
    pub gauge_rail_y: f64,
}

impl RailPlacement {
    /// Track (y, z) of the left rail's profile point (u, v).
    #[inline]
    pub fn to_track(&self, u: f64, v: f64) -> (f64, f64) {
        (
            self.origin_y + u * self.cos - v * self.sin,
            self.origin_z + u * self.sin + v * self.cos,
        )
    }

    /// Left rail's profile (u, v) of the track point (y, z).
    #[inline]
    pub fn to_profile(&self, y: f64, z: f64) -> (f64, f64) {
        let (dy, dz) = (y - self.origin_y, z - self.origin_z);
        (
            dy * self.cos + dz * self.sin,
            -dy * self.sin + dz * self.cos,
        )
    }

    /// Rotates a track direction into the profile frame.
    #[inline]
    pub fn dir_to_profile(&self, y: f64, z: f64) -> (f64, f64) {
        (y * self.cos + z * self.sin, -y * self.sin + z * self.cos)
    }

    /// Rotates a profile-frame direction into track axes.
    #[inline]
    pub fn dir_to_track(&self, u: f64, v: f64) -> (f64, f64) {
        (u * self.cos - v * self.sin, u * self.sin + v * self.cos)
    }

    /// Places an upright rail profile: inclined by the track's inclination, its highest point
    /// at z = 0, its gauge point (at `measuring_depth` below the top, gauge side) at y = gauge/2.
    pub fn new(rail: &Profile, track: &TrackGauge) -> Result<Self, GeometryError> {
        if rail.kind() != ProfileKind::Rail {
            return Err(GeometryError::WrongKind {
                expected: ProfileKind::Rail,
                found: rail.kind(),
            });
        }
        for (name, value) in [
            ("gauge", track.gauge),
            ("measuring_depth", track.measuring_depth),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(GeometryError::Dimension { name, value });
            }
        }
        let angle = track.inclination.angle();
        let (sin, cos) = angle.sin_cos();
        let height = |u: f64| u * sin + rail.value(u) * cos;
        let (lo, hi) = rail.y_range();
        // Highest point: coarse scan, then Newton on d(height)/du = sin + z'·cos = 0.
        let n = 400;
        let step = (hi - lo) / n as f64;
        let mut top = (0..=n)
            .map(|i| lo + i as f64 * step)
            .max_by(|a, b| height(*a).total_cmp(&height(*b)))
            .unwrap_or(lo);
        for _ in 0..20 {
            let s = rail.sample(top);
            let g = sin + s.slope * cos;
            let h = s.second * cos;
            if h >= 0.0 {
                break;
            }
            let next = (top - g / h).clamp(top - step, top + step);
            let done = (next - top).abs() < 1e-13;
            top = next;
            if done {
                break;
            }
        }
        let top_height = height(top);
        // Gauge point: first crossing of top − depth going from the top towards the gauge side.
        let target = top_height - track.measuring_depth;
        let below = |u: f64| height(u) - target;
        let mut a = top;
        let mut b = None;
        let fine = step / 4.0;
        while a - fine >= lo - 1e-15 {
            let next = a - fine;
            if below(next) <= 0.0 {
                b = Some(next);
                break;
            }
            a = next;
        }
        let mut b = b.ok_or(GeometryError::RailTooShallow {
            depth: track.measuring_depth,
        })?;
        for _ in 0..100 {
            let m = 0.5 * (a + b);
            if below(m) > 0.0 {
                a = m;
            } else {
                b = m;
            }
            if (a - b).abs() < 1e-14 {
                break;
            }
        }
        let gauge_u = 0.5 * (a + b);
        let gauge_lateral = gauge_u * cos - rail.value(gauge_u) * sin;
        Ok(Self {
            angle,
            cos,
            sin,
            origin_y: 0.5 * track.gauge - gauge_lateral,
            origin_z: -top_height,
            top_rail_y: top,
            gauge_rail_y: gauge_u,
        })
    }
}

/// Checks the wheel profile kind and wheelset dimensions.
pub(crate) fn check_wheel(wheel: &Profile, dims: &WheelsetDims) -> Result<(), GeometryError> {
    if wheel.kind() != ProfileKind::Wheel {
        return Err(GeometryError::WrongKind {
            expected: ProfileKind::Wheel,
            found: wheel.kind(),
        });
    }
    for (name, value) in [
        ("back_to_back", dims.back_to_back),
        ("nominal_rolling_radius", dims.nominal_rolling_radius),
    ] {
        if !(value.is_finite() && value > 0.0) {
            return Err(GeometryError::Dimension { name, value });
        }
    }
    if !dims.tape_circle_from_flange_back.is_finite() {
        return Err(GeometryError::Dimension {
            name: "tape_circle_from_flange_back",
            value: dims.tape_circle_from_flange_back,
        });
    }
    Ok(())
}

/// Lateral sampling step of the flange search (m).
const FLANGE_SEARCH_STEP: f64 = 1e-4;

/// Checks that the centred wheelset's flanges fit between the rails' gauge faces: back-to-back
/// plus twice the flange thickness ≤ gauge, the thickness taken from the flange back to the flange face
/// where the wheel profile reaches the gauge measuring depth below the tread (EN 13715 measures
/// it at 10 mm) \[est\]. A wheel that reaches that depth on a slope flatter than a flange's
/// ([`FLANGE_CONTACT_ANGLE`]), e.g. a plain cone, or not at all, has no flange to check.
pub(crate) fn check_flanges_fit(
    wheel: &Profile,
    dims: &WheelsetDims,
    track: &TrackGauge,
) -> Result<(), GeometryError> {
    let (lo, hi) = wheel.y_range();
    let steps = ((hi.min(0.0) - lo) / FLANGE_SEARCH_STEP).ceil().max(0.0) as usize;
    let face = (0..=steps)
        .map(|i| hi.min(0.0) - i as f64 * FLANGE_SEARCH_STEP)
        .find(|&y| wheel.value(y) >= track.measuring_depth);
    let Some(face) = face.filter(|&y| wheel.slope(y).abs() >= FLANGE_CONTACT_ANGLE.tan()) else {
        return Ok(());
    };
    let flange_thickness = face + dims.tape_circle_from_flange_back;
    if dims.back_to_back + 2.0 * flange_thickness > track.gauge {
        return Err(GeometryError::FlangesDoNotFit {
            back_to_back: dims.back_to_back,
            flange_thickness,
            gauge: track.gauge,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::profile::{s1002, uic60, Inclination, S1002Params};

    #[test]
    fn s1002_flanges_fit_the_standard_gauge_and_not_a_wider_back_to_back() {
        let wheel = s1002::wheel(&S1002Params::default()).unwrap();
        let track = TrackGauge::default();
        let dims = WheelsetDims::default();
        assert_eq!(check_flanges_fit(&wheel, &dims, &track), Ok(()));
        // S1002's flange is about 31 mm thick 14 mm down: 1360 + 62 fits 1435, 1420 + 62 not.
        let wide = WheelsetDims {
            back_to_back: 1.420,
            ..dims
        };
        let Err(GeometryError::FlangesDoNotFit {
            flange_thickness, ..
        }) = check_flanges_fit(&wheel, &wide, &track)
        else {
            panic!("a 1420 mm back-to-back fits")
        };
        assert!(
            (0.028..0.034).contains(&flange_thickness),
            "{flange_thickness}"
        );
    }

    #[test]
    fn upright_uic60_gauge_point_is_on_the_corner_at_14_mm() {
        let r = uic60::rail();
        let track = TrackGauge {
            inclination: Inclination::None,
            ..TrackGauge::default()
        };
        let p = RailPlacement::new(&r, &track).unwrap();
        assert!(p.top_rail_y.abs() < 1e-9);
        assert!((r.value(p.gauge_rail_y) + 0.014).abs() < 1e-12);
        // 14 mm is just above the corner–side tangency (14.26 mm), so the gauge point lies on
        // the 13 mm arc, inside the 36 mm half-width.
        assert!(p.gauge_rail_y > -0.036 && p.gauge_rail_y < -0.0355);
        let (y, z) = p.to_track(p.gauge_rail_y, r.value(p.gauge_rail_y));
        assert!((y - 0.7175).abs() < 1e-12 && (z + 0.014).abs() < 1e-12);
    }

    #[test]
    fn inclined_rail_top_moves_by_crown_radius_times_angle() {
        let r = uic60::rail();
        let p = RailPlacement::new(&r, &TrackGauge::default()).unwrap();
        // The highest point of the tilted R300 crown is where its slope is −tan α: y = R sin α.
        let want = uic60::CROWN_RADIUS * p.angle.sin();
        assert!(
            (p.top_rail_y - want).abs() < 1e-9,
            "{} vs {want}",
            p.top_rail_y
        );
        let (u, v) = p.to_profile(0.8, -0.01);
        let (y, z) = p.to_track(u, v);
        assert!((y - 0.8).abs() < 1e-15 && (z + 0.01).abs() < 1e-15);
    }
}
