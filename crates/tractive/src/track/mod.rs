//! The track along its chainage: consecutive segments of constant gradient and curvature.

use crate::scenario;

/// Standard gravity, m/s².
pub const GRAVITY: f64 = 9.80665;

/// One segment in SI: gradient as rise per length (‰ / 1000), optional curve radius in m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Chainage where the segment ends, m.
    pub end_m: f64,
    /// Rise per unit length (positive uphill), -.
    pub gradient: f64,
    /// Curve radius, m; `None` on straight track.
    pub curve_radius_m: Option<f64>,
}

/// The track: segments in chainage order; the last one is taken to continue beyond its end
/// (the run reports when the vehicle passes it).
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    /// Chainage where the first segment starts, m.
    pub start_m: f64,
    segments: Vec<Segment>,
}

impl Track {
    /// Build from the scenario's consecutive segments.
    pub fn from_scenario(track: &scenario::Track) -> Track {
        let mut end = track.start_m;
        let segments = track
            .segments
            .iter()
            .map(|s| {
                end += s.length_m;
                Segment {
                    end_m: end,
                    gradient: s.gradient_permille / 1000.0,
                    curve_radius_m: s.curve_radius_m,
                }
            })
            .collect();
        Track {
            start_m: track.start_m,
            segments,
        }
    }

    /// The segment at chainage `x` (before the start: the first; beyond the end: the last,
    /// continued; a boundary belongs to the segment it starts).
    pub fn at(&self, x: f64) -> Segment {
        let k = self.segments.partition_point(|s| s.end_m <= x);
        self.segments[k.min(self.segments.len() - 1)]
    }

    /// Chainage where the track data end, m.
    pub fn end_m(&self) -> f64 {
        self.segments.last().map_or(self.start_m, |s| s.end_m)
    }

    /// Whether gradient and curvature are the same everywhere (nothing depends on chainage).
    pub fn is_uniform(&self) -> bool {
        self.segments.windows(2).all(|w| !jumps(&w[0], &w[1]))
    }

    /// The first chainage beyond `x` where gradient or curvature jumps, m.
    pub fn next_jump_after(&self, x: f64) -> Option<f64> {
        self.segments
            .windows(2)
            .find(|w| w[0].end_m > x && jumps(&w[0], &w[1]))
            .map(|w| w[0].end_m)
    }
}

/// Whether gradient or curve radius changes from segment `a` to the next one `b`.
fn jumps(a: &Segment, b: &Segment) -> bool {
    a.gradient != b.gradient || a.curve_radius_m != b.curve_radius_m
}

/// Curve resistance per unit weight after Röckl \[pub\]: 650/(R − 55) ‰ for R ≥ 300 m, else 500/(R − 30) ‰.
pub fn curve_resistance_per_weight(radius_m: f64) -> f64 {
    let permille = if radius_m >= 300.0 {
        650.0 / (radius_m - 55.0)
    } else {
        500.0 / (radius_m - 30.0)
    };
    permille / 1000.0
}

/// Resistance per unit weight of a segment: gradient (sin θ ≈ gradient) plus curve resistance, N/N.
pub fn gradient_and_curve_per_weight(segment: &Segment) -> (f64, f64) {
    let curve = segment
        .curve_radius_m
        .map_or(0.0, curve_resistance_per_weight);
    (segment.gradient, curve)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn track() -> Track {
        let s = scenario::Track {
            start_m: 100.0,
            beyond_end: scenario::BeyondEnd::Continue,
            segments: vec![
                scenario::TrackSegment {
                    length_m: 50.0,
                    gradient_permille: 5.0,
                    curve_radius_m: None,
                },
                scenario::TrackSegment {
                    length_m: 25.0,
                    gradient_permille: -2.0,
                    curve_radius_m: Some(500.0),
                },
            ],
        };
        Track::from_scenario(&s)
    }

    #[test]
    fn segments_are_found_by_chainage() {
        let t = track();
        assert_eq!(t.at(0.0).end_m, 150.0);
        assert_eq!(t.at(149.9).end_m, 150.0);
        assert_eq!(
            t.at(150.0).end_m,
            175.0,
            "a boundary starts the next segment"
        );
        assert_eq!(t.at(1.0e6).end_m, 175.0, "the last segment continues");
        assert_eq!(t.next_jump_after(100.0), Some(150.0));
        assert_eq!(t.next_jump_after(150.0), None);
        assert_eq!(t.end_m(), 175.0);
        assert!(!t.is_uniform());
        assert!((t.at(120.0).gradient - 0.005).abs() < 1e-15);
    }

    #[test]
    fn boundaries_without_a_jump_are_not_events() {
        let flat = |length_m| scenario::TrackSegment {
            length_m,
            gradient_permille: 1.0,
            curve_radius_m: None,
        };
        let t = Track::from_scenario(&scenario::Track {
            start_m: 0.0,
            beyond_end: scenario::BeyondEnd::Continue,
            segments: vec![flat(10.0), flat(20.0)],
        });
        assert!(t.is_uniform());
        assert_eq!(t.next_jump_after(0.0), None);
    }

    #[test]
    fn roeckl_curve_resistance_matches_its_formula_on_both_branches() {
        assert!((curve_resistance_per_weight(655.0) - 650.0 / 600.0 / 1000.0).abs() < 1e-15);
        assert!((curve_resistance_per_weight(280.0) - 500.0 / 250.0 / 1000.0).abs() < 1e-15);
        // Tighter curves resist more.
        assert!(curve_resistance_per_weight(250.0) > curve_resistance_per_weight(1000.0));
    }
}
