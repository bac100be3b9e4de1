//! UIC60 (60E1) rail head generated from its arc geometry \[pub\], upright.
//!
//! Crown radius 300 mm in the middle, then 80 mm, then 13 mm at the corners, then the head sides
//! inclined 1:20; head width 72 mm where the sides meet the 13 mm arcs \[pub\]. The R300–R80
//! tangency at |y| = 10.5 mm is \[der\]: fitted to the Manchester benchmark UIC60 points (the arc
//! centres found there lie within 1 µm of the ones this construction gives). Every join is a
//! tangency, so slope is continuous. The frame: y from the head's centre line, positive towards
//! the field side; z upwards from the crown (z = 0 at y = 0). The profile is symmetric.

use super::curve::{Profile, ProfileKind};
use super::segment::{Piecewise, Segment};

/// Crown radius (m) \[pub\].
pub const CROWN_RADIUS: f64 = 0.300;
/// Intermediate radius (m) \[pub\].
pub const SHOULDER_RADIUS: f64 = 0.080;
/// Gauge-corner radius (m) \[pub\].
pub const CORNER_RADIUS: f64 = 0.013;
/// Head width between the side tangency points (m) \[pub\].
pub const HEAD_WIDTH: f64 = 0.072;
/// Head side inclination dy/dz (1:20) \[pub\].
pub const SIDE_INCLINATION: f64 = 1.0 / 20.0;
/// Half-width where the crown arc meets the 80 mm arc (m) \[der\].
pub const CROWN_HALF_WIDTH: f64 = 0.0105;
/// Depth below the crown to which the head sides are drawn (m) \[est\]: well below the 14 mm
/// gauge measuring depth; the lower head is never in wheel contact.
pub const SIDE_DEPTH: f64 = 0.030;

/// Centres of the arcs and the tangency points of one (field, y > 0) side, upright frame (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeadGeometry {
    /// Centre of the crown arc.
    pub crown_centre: [f64; 2],
    /// Centre of the 80 mm arc.
    pub shoulder_centre: [f64; 2],
    /// Centre of the 13 mm arc.
    pub corner_centre: [f64; 2],
    /// Crown–shoulder tangency point.
    pub crown_shoulder: [f64; 2],
    /// Shoulder–corner tangency point.
    pub shoulder_corner: [f64; 2],
    /// Corner–side tangency point (its y is half the head width).
    pub corner_side: [f64; 2],
    /// Lower end of the side line.
    pub side_end: [f64; 2],
}

/// Constructs the field-side head geometry from the radii, the crown extent, the 1:20 side and
/// the 72 mm head width (tangent circles: centre distances are radius differences).
pub fn head_geometry() -> HeadGeometry {
    let c300 = [0.0, -CROWN_RADIUS];
    let th1 = (CROWN_HALF_WIDTH / CROWN_RADIUS).asin();
    let d1 = CROWN_RADIUS - SHOULDER_RADIUS;
    let c80 = [d1 * th1.sin(), c300[1] + d1 * th1.cos()];
    // The side line y = w/2 + (z_t − z)·(1/20) has outward normal (cos φ, sin φ), φ = atan(1/20).
    let phi = SIDE_INCLINATION.atan();
    let c13y = HEAD_WIDTH / 2.0 - CORNER_RADIUS * phi.cos();
    let d2 = SHOULDER_RADIUS - CORNER_RADIUS;
    let c13 = [c13y, c80[1] + (d2 * d2 - (c13y - c80[0]).powi(2)).sqrt()];
    let along = |from: [f64; 2], to: [f64; 2], dist: f64, len: f64| {
        [
            from[0] + (to[0] - from[0]) * dist / len,
            from[1] + (to[1] - from[1]) * dist / len,
        ]
    };
    let t1 = along(c300, c80, CROWN_RADIUS, d1);
    let t2 = along(c80, c13, SHOULDER_RADIUS, d2);
    let t3 = [
        c13[0] + CORNER_RADIUS * phi.cos(),
        c13[1] + CORNER_RADIUS * phi.sin(),
    ];
    let side_end = [t3[0] + (t3[1] + SIDE_DEPTH) * SIDE_INCLINATION, -SIDE_DEPTH];
    HeadGeometry {
        crown_centre: c300,
        shoulder_centre: c80,
        corner_centre: c13,
        crown_shoulder: t1,
        shoulder_corner: t2,
        corner_side: t3,
        side_end,
    }
}

/// Generates the upright UIC60 head profile (exact arcs and lines; symmetric).
pub fn rail() -> Profile {
    let g = head_geometry();
    let arc = |c: [f64; 2], r: f64, mirror: f64| Segment::Arc {
        yc: mirror * c[0],
        zc: c[1],
        r,
        upper: true,
    };
    let side = |mirror: f64| Segment::Line {
        y0: mirror * g.corner_side[0],
        z0: g.corner_side[1],
        slope: -mirror / SIDE_INCLINATION,
    };
    let bounds = vec![
        -g.side_end[0],
        -g.corner_side[0],
        -g.shoulder_corner[0],
        -g.crown_shoulder[0],
        g.crown_shoulder[0],
        g.shoulder_corner[0],
        g.corner_side[0],
        g.side_end[0],
    ];
    let segments = vec![
        side(-1.0),
        arc(g.corner_centre, CORNER_RADIUS, -1.0),
        arc(g.shoulder_centre, SHOULDER_RADIUS, -1.0),
        arc(g.crown_centre, CROWN_RADIUS, 1.0),
        arc(g.shoulder_centre, SHOULDER_RADIUS, 1.0),
        arc(g.corner_centre, CORNER_RADIUS, 1.0),
        side(1.0),
    ];
    Profile::from_piecewise(ProfileKind::Rail, Piecewise::new(bounds, segments))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
        (a[0] - b[0]).hypot(a[1] - b[1])
    }

    #[test]
    fn arcs_are_tangent_at_every_join() {
        let r = rail();
        let b = r.breakpoints().to_vec();
        for &y in &b[1..b.len() - 1] {
            let (l, rr) = (r.sample(y - 1e-12), r.sample(y + 1e-12));
            assert!(
                (l.z - rr.z).abs() < 1e-12 * (1.0 + 3.0 * l.slope.abs()),
                "value jump at {y}"
            );
            assert!(
                (l.slope - rr.slope).abs() < 1e-6 * (1.0 + l.slope.abs()),
                "kink at {y}: {} vs {}",
                l.slope,
                rr.slope
            );
        }
        // Internal tangency of circles: centre distance equals the radius difference, and the
        // join lies on both circles.
        let g = head_geometry();
        assert!(
            (dist(g.crown_centre, g.shoulder_centre) - (CROWN_RADIUS - SHOULDER_RADIUS)).abs()
                < 1e-15
        );
        assert!(
            (dist(g.shoulder_centre, g.corner_centre) - (SHOULDER_RADIUS - CORNER_RADIUS)).abs()
                < 1e-15
        );
        assert!((dist(g.shoulder_corner, g.corner_centre) - CORNER_RADIUS).abs() < 1e-15);
        assert!((dist(g.crown_shoulder, g.shoulder_centre) - SHOULDER_RADIUS).abs() < 1e-15);
    }

    #[test]
    fn head_is_72_mm_wide_with_1_in_20_sides() {
        let r = rail();
        let g = head_geometry();
        assert!((2.0 * g.corner_side[0] - 0.072).abs() < 1e-15);
        let b = r.breakpoints();
        assert!((b[6] - b[1] - 0.072).abs() < 1e-15);
        // The side's slope dz/dy is ∓20 (1:20 from vertical), and the profile is symmetric.
        assert!((r.slope(0.037) + 20.0).abs() < 1e-9);
        assert!((r.slope(-0.037) - 20.0).abs() < 1e-9);
        for y in [0.005, 0.012, 0.03, 0.0365] {
            assert!((r.value(y) - r.value(-y)).abs() < 1e-15);
        }
    }

    #[test]
    fn radii_are_300_80_13_mm_from_the_crown_outwards() {
        let r = rail();
        for (y, radius) in [
            (0.004, CROWN_RADIUS),
            (0.018, SHOULDER_RADIUS),
            (0.032, CORNER_RADIUS),
        ] {
            let k = r.curvature(y);
            assert!(
                (k + 1.0 / radius).abs() < 1e-9 / radius,
                "at {y}: R = {}",
                -1.0 / k
            );
        }
        assert_eq!(r.value(0.0), 0.0);
    }
}
