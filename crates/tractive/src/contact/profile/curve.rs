//! The profile curve z(y): a smooth graph over a lateral range with value, slope and curvature.

use super::error::{Problem, ProfileError};
use super::segment::{Piecewise, ProfileSample};
use super::spline::CubicSpline;
use crate::contact::limits::PROFILE_SPIKE;

/// Whether a profile belongs to a wheel or a rail (their z axes differ, see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ProfileKind {
    /// Wheel profile: z is the radius increase over the tape circle.
    Wheel,
    /// Rail profile: z is the height, upwards.
    Rail,
}

impl std::fmt::Display for ProfileKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ProfileKind::Wheel => "wheel",
            ProfileKind::Rail => "rail",
        })
    }
}

/// Fewest points accepted for an imported profile.
pub const MIN_POINTS: usize = 4;
/// Plausible lateral span of a wheel or rail profile (m): narrower suggests metres read as mm.
pub const MIN_SPAN: f64 = 0.005;
/// Plausible lateral span of a wheel or rail profile (m): wider suggests mm read as metres.
pub const MAX_SPAN: f64 = 0.5;

#[derive(Debug, Clone, PartialEq)]
enum Shape {
    Exact(Piecewise),
    Spline(CubicSpline),
}

/// A wheel or rail profile z(y) in metres (conventions in [`super`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    kind: ProfileKind,
    shape: Shape,
    y_min: f64,
    y_max: f64,
}

impl Profile {
    /// Builds a natural cubic spline through `points` = [y, z] (m); y strictly monotone in
    /// either direction, at least [`MIN_POINTS`], span within [`MIN_SPAN`, `MAX_SPAN`].
    pub fn from_points(kind: ProfileKind, points: &[[f64; 2]]) -> Result<Self, ProfileError> {
        let order =
            validate(points).map_err(|(index, problem)| ProfileError::Points { index, problem })?;
        Ok(Self::spline_from_validated(kind, points, order))
    }

    /// Spline through points already checked by [`validate`], in the given direction.
    pub(crate) fn spline_from_validated(
        kind: ProfileKind,
        points: &[[f64; 2]],
        increasing: bool,
    ) -> Self {
        let mut ys: Vec<f64> = points.iter().map(|p| p[0]).collect();
        let mut zs: Vec<f64> = points.iter().map(|p| p[1]).collect();
        if !increasing {
            ys.reverse();
            zs.reverse();
        }
        let (y_min, y_max) = (ys[0], ys[ys.len() - 1]);
        Self {
            kind,
            shape: Shape::Spline(CubicSpline::new(ys, zs)),
            y_min,
            y_max,
        }
    }

    /// Wraps an exact piecewise-analytic curve.
    pub(crate) fn from_piecewise(kind: ProfileKind, curve: Piecewise) -> Self {
        let b = curve.bounds();
        let (y_min, y_max) = (b[0], b[b.len() - 1]);
        Self {
            kind,
            shape: Shape::Exact(curve),
            y_min,
            y_max,
        }
    }

    /// Wheel or rail.
    pub fn kind(&self) -> ProfileKind {
        self.kind
    }

    /// Lateral range [y_min, y_max] (m).
    pub fn y_range(&self) -> (f64, f64) {
        (self.y_min, self.y_max)
    }

    /// Whether the profile is an exact analytic definition (true) or a spline through points.
    pub fn is_exact(&self) -> bool {
        matches!(self.shape, Shape::Exact(_))
    }

    /// Value, slope and second derivative at `y` (m). Outside the range the end piece's formula
    /// (spline: the end tangent) continues.
    #[inline]
    pub fn sample(&self, y: f64) -> ProfileSample {
        match &self.shape {
            Shape::Exact(p) => p.sample(y),
            Shape::Spline(s) => s.sample(y),
        }
    }

    /// z(y) (m).
    pub fn value(&self, y: f64) -> f64 {
        self.sample(y).z
    }

    /// dz/dy (dimensionless).
    pub fn slope(&self, y: f64) -> f64 {
        self.sample(y).slope
    }

    /// d²z/dy² (1/m).
    pub fn second_derivative(&self, y: f64) -> f64 {
        self.sample(y).second
    }

    /// Signed curvature κ = z''/(1 + z'²)^(3/2) of the graph (1/m).
    pub fn curvature(&self, y: f64) -> f64 {
        self.sample(y).curvature()
    }

    /// Joins of the analytic pieces, or the spline knots, increasing (m).
    pub fn breakpoints(&self) -> &[f64] {
        match &self.shape {
            Shape::Exact(p) => p.bounds(),
            Shape::Spline(s) => s.knots().0,
        }
    }

    /// Points describing the curve: the spline knots, or the exact curve sampled every `step`
    /// (m) plus its breakpoints; increasing y.
    pub fn points(&self, step: f64) -> Vec<[f64; 2]> {
        match &self.shape {
            Shape::Spline(s) => {
                let (y, z) = s.knots();
                y.iter().zip(z).map(|(a, b)| [*a, *b]).collect()
            }
            Shape::Exact(p) => {
                let mut ys: Vec<f64> = p.bounds().to_vec();
                let n = ((self.y_max - self.y_min) / step.max(1e-6)).ceil() as usize;
                ys.extend(
                    (1..n).map(|i| self.y_min + i as f64 * (self.y_max - self.y_min) / n as f64),
                );
                ys.sort_by(f64::total_cmp);
                ys.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
                ys.iter().map(|&y| [y, p.sample(y).z]).collect()
            }
        }
    }

    /// This profile rotated by `angle` (rad) about its origin, counter-clockwise in the (y, z)
    /// plane (a positive angle tilts +z towards −y, the gauge side); re-splined through the
    /// rotated [`Profile::points`] at `step` (m).
    pub fn rotated(&self, angle: f64, step: f64) -> Result<Self, ProfileError> {
        let (s, c) = angle.sin_cos();
        let pts: Vec<[f64; 2]> = self
            .points(step)
            .iter()
            .map(|p| [p[0] * c - p[1] * s, p[0] * s + p[1] * c])
            .collect();
        Self::from_points(self.kind, &pts)
    }
}

/// Checks finiteness, count, strict monotonicity of y and the span; returns whether y increases.
/// On failure gives the index of the offending point.
pub(crate) fn validate(points: &[[f64; 2]]) -> Result<bool, (usize, Problem)> {
    if let Some(i) = points
        .iter()
        .position(|p| !p[0].is_finite() || !p[1].is_finite())
    {
        return Err((i, Problem::NotFinite));
    }
    if points.len() < MIN_POINTS {
        return Err((
            points.len().saturating_sub(1),
            Problem::TooFewPoints {
                count: points.len(),
                min: MIN_POINTS,
            },
        ));
    }
    let increasing = points[1][0] > points[0][0];
    for (i, w) in points.windows(2).enumerate() {
        let ok = if increasing {
            w[1][0] > w[0][0]
        } else {
            w[1][0] < w[0][0]
        };
        if !ok {
            return Err((
                i + 1,
                Problem::NonMonotone {
                    previous: w[0][0],
                    value: w[1][0],
                },
            ));
        }
    }
    // A spike also lifts its neighbours off their chords: of the first run of points off their
    // chords, name the one farthest off.
    let off_chord: Vec<(usize, f64)> = points
        .windows(3)
        .map(|w| distance_to_segment(w[1], w[0], w[2]))
        .enumerate()
        .skip_while(|(_, d)| PROFILE_SPIKE.check(*d).is_ok())
        .take_while(|(_, d)| PROFILE_SPIKE.check(*d).is_err())
        .collect();
    if let Some(&(i, distance)) = off_chord.iter().max_by(|a, b| a.1.total_cmp(&b.1)) {
        return Err((
            i + 1,
            Problem::Spike {
                distance_mm: distance * 1e3,
                rule: PROFILE_SPIKE.rule(),
            },
        ));
    }
    let span = (points[points.len() - 1][0] - points[0][0]).abs();
    if !(MIN_SPAN..=MAX_SPAN).contains(&span) {
        return Err((
            0,
            Problem::Units {
                span_m: span,
                min_m: MIN_SPAN,
                max_m: MAX_SPAN,
            },
        ));
    }
    Ok(increasing)
}

/// Distance of point `p` from the segment from `a` to `b` (m).
fn distance_to_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dy, dz) = (b[0] - a[0], b[1] - a[1]);
    let length_squared = dy * dy + dz * dz;
    let t = (((p[0] - a[0]) * dy + (p[1] - a[1]) * dz) / length_squared).clamp(0.0, 1.0);
    (p[0] - a[0] - t * dy).hypot(p[1] - a[1] - t * dz)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_spike_is_named_at_its_point_and_a_smooth_corner_is_not_one() {
        let mut pts = parabola(61);
        pts[20][1] += 0.05;
        let e = Profile::from_points(ProfileKind::Rail, &pts).unwrap_err();
        assert!(
            matches!(
                e,
                ProfileError::Points {
                    index: 20,
                    problem: Problem::Spike { .. }
                }
            ),
            "{e}"
        );
        assert!(e.to_string().contains("49.9"), "{e}");
        // A 13 mm corner radius sampled every 5 mm along y stays well inside the limit.
        let corner: Vec<[f64; 2]> = (0..=5)
            .map(|i| {
                let y = -0.013 + 0.0025 * i as f64;
                [y, -(0.013f64.powi(2) - y * y).sqrt()]
            })
            .collect();
        assert!(Profile::from_points(ProfileKind::Rail, &corner).is_ok());
    }

    fn parabola(n: usize) -> Vec<[f64; 2]> {
        (0..n)
            .map(|i| {
                let y = -0.03 + 0.06 * i as f64 / (n - 1) as f64;
                [y, 5.0 * y * y]
            })
            .collect()
    }

    #[test]
    fn decreasing_input_gives_the_same_curve() {
        let up = Profile::from_points(ProfileKind::Rail, &parabola(61)).unwrap();
        let mut pts = parabola(61);
        pts.reverse();
        let down = Profile::from_points(ProfileKind::Rail, &pts).unwrap();
        assert_eq!(up, down);
        let (lo, hi) = up.y_range();
        assert!((lo + 0.03).abs() < 1e-15 && (hi - 0.03).abs() < 1e-15);
    }

    #[test]
    fn rejects_bad_point_lists_with_the_index() {
        let mut pts = parabola(20);
        pts[7][0] = pts[5][0];
        let e = Profile::from_points(ProfileKind::Rail, &pts).unwrap_err();
        assert!(
            matches!(
                e,
                ProfileError::Points {
                    index: 7,
                    problem: Problem::NonMonotone { .. }
                }
            ),
            "{e}"
        );
        let mut pts = parabola(20);
        pts[3][1] = f64::NAN;
        let e = Profile::from_points(ProfileKind::Rail, &pts).unwrap_err();
        assert!(
            matches!(
                e,
                ProfileError::Points {
                    index: 3,
                    problem: Problem::NotFinite
                }
            ),
            "{e}"
        );
        let e = Profile::from_points(ProfileKind::Wheel, &parabola(3)).unwrap_err();
        assert!(
            matches!(
                e,
                ProfileError::Points {
                    problem: Problem::TooFewPoints { count: 3, .. },
                    ..
                }
            ),
            "{e}"
        );
    }

    #[test]
    fn rotation_turns_a_slope_by_the_angle() {
        let pts: Vec<[f64; 2]> = (0..=60).map(|i| [-0.03 + 0.001 * i as f64, 0.0]).collect();
        let flat = Profile::from_points(ProfileKind::Rail, &pts).unwrap();
        let a = (1.0f64 / 40.0).atan();
        let tilted = flat.rotated(a, 0.001).unwrap();
        assert!((tilted.slope(0.0) - a.tan()).abs() < 1e-12);
        assert!((tilted.value(0.01) - 0.01 * a.tan()).abs() < 1e-12);
    }
}
