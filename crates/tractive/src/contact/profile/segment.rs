//! Analytic pieces of a generated profile: straight lines, circular arcs and polynomials in y.

/// Value and first two derivatives of a profile z(y) at one lateral station (m, –, 1/m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProfileSample {
    /// Height z (m).
    pub z: f64,
    /// Slope dz/dy (dimensionless).
    pub slope: f64,
    /// Second derivative d²z/dy² (1/m).
    pub second: f64,
}

impl ProfileSample {
    /// Signed curvature of the graph z(y): κ = z''/(1 + z'²)^(3/2) (1/m; > 0 where the curve is
    /// convex seen from below, i.e. bends towards +z).
    pub fn curvature(&self) -> f64 {
        self.second / (1.0 + self.slope * self.slope).powf(1.5)
    }
}

/// Smallest value of R² − u² used in an arc's slope, relative to R², so that a vertical tangent
/// at an arc's end gives a large but finite slope (about 10⁶) rather than an infinity.
const ARC_VERTICAL_GUARD: f64 = 1e-12;

/// One analytic piece of a profile, valid on `[y_lo, y_hi]` (m).
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Segment {
    /// Straight line z = z0 + slope·(y − y0).
    Line { y0: f64, z0: f64, slope: f64 },
    /// Circular arc about (yc, zc) of radius r; `upper` picks the half above the centre.
    Arc {
        yc: f64,
        zc: f64,
        r: f64,
        upper: bool,
    },
    /// Polynomial z = Σ cᵢ yⁱ (coefficients in SI units, lowest power first).
    Polynomial { coeffs: Vec<f64> },
}

impl Segment {
    /// Value, slope and second derivative at `y` (m).
    pub(crate) fn sample(&self, y: f64) -> ProfileSample {
        match self {
            Segment::Line { y0, z0, slope } => ProfileSample {
                z: z0 + slope * (y - y0),
                slope: *slope,
                second: 0.0,
            },
            Segment::Arc { yc, zc, r, upper } => {
                let u = y - yc;
                let r2 = r * r;
                let w2 = (r2 - u * u).max(ARC_VERTICAL_GUARD * r2);
                let w = w2.sqrt();
                let s = if *upper { 1.0 } else { -1.0 };
                ProfileSample {
                    z: zc + s * (r2 - u * u).max(0.0).sqrt(),
                    slope: -s * u / w,
                    second: -s * r2 / (w2 * w),
                }
            }
            Segment::Polynomial { coeffs } => {
                let mut z = 0.0;
                let mut d1 = 0.0;
                let mut d2 = 0.0;
                for &c in coeffs.iter().rev() {
                    d2 = d2 * y + 2.0 * d1;
                    d1 = d1 * y + z;
                    z = z * y + c;
                }
                ProfileSample {
                    z,
                    slope: d1,
                    second: d2,
                }
            }
        }
    }
}

/// A profile made of analytic segments joined at increasing breakpoints (m).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Piecewise {
    /// Segment ends in increasing y: segment i covers `[bounds[i], bounds[i + 1]]`.
    bounds: Vec<f64>,
    segments: Vec<Segment>,
}

impl Piecewise {
    /// Builds from segments and their `segments.len() + 1` increasing bounds (m).
    pub(crate) fn new(bounds: Vec<f64>, segments: Vec<Segment>) -> Self {
        debug_assert_eq!(bounds.len(), segments.len() + 1);
        debug_assert!(bounds.windows(2).all(|w| w[0] < w[1]));
        Self { bounds, segments }
    }

    /// The segment bounds, increasing (m).
    pub(crate) fn bounds(&self) -> &[f64] {
        &self.bounds
    }

    /// Value and derivatives at `y` (m); outside the range the end segment's formula continues.
    pub(crate) fn sample(&self, y: f64) -> ProfileSample {
        let inner = &self.bounds[1..self.bounds.len() - 1];
        let i = inner.partition_point(|&b| b < y);
        self.segments[i].sample(y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polynomial_derivatives_match_the_power_rule() {
        let p = Segment::Polynomial {
            coeffs: vec![1.0, -2.0, 3.0, 0.5],
        };
        let y = 0.7;
        let s = p.sample(y);
        assert!((s.z - (1.0 - 2.0 * y + 3.0 * y * y + 0.5 * y * y * y)).abs() < 1e-14);
        assert!((s.slope - (-2.0 + 6.0 * y + 1.5 * y * y)).abs() < 1e-14);
        assert!((s.second - (6.0 + 3.0 * y)).abs() < 1e-14);
    }

    #[test]
    fn arc_has_curvature_one_over_radius() {
        let r = 0.013;
        let arc = Segment::Arc {
            yc: 0.0,
            zc: 0.0,
            r,
            upper: false,
        };
        for &y in &[-0.012, -0.005, 0.0, 0.004, 0.0125] {
            let k = arc.sample(y).curvature();
            assert!((k - 1.0 / r).abs() < 1e-9 / r, "y = {y}: κ = {k}");
        }
    }
}
