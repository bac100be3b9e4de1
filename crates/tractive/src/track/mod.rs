//! The track along its chainage, as the longitudinal model reads it: stretches of constant
//! gradient between the chainages where gradient or curve resistance jumps; along a
//! transition the curvature, and with it the Röckl curve resistance, varies with chainage.
//!
//! The full three-dimensional layout (hand, cant, heading, position) is [`layout`]; with the
//! irregularities of the rails it makes the [`geometry::TrackGeometry`] of a run.

pub mod geometry;
pub mod irregularity;
pub mod layout;

use crate::scenario;
use layout::Layout;

/// Standard gravity, m/s².
pub const GRAVITY: f64 = 9.80665;

/// Radius where Röckl's formula changes branch, m \[pub\].
const ROECKL_BRANCH_RADIUS_M: f64 = 300.0;

/// How the curvature runs along one piece of track, for the curve resistance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Curve {
    /// No curvature.
    Straight,
    /// A circular curve of this radius, m.
    Circular { radius_m: f64 },
    /// Curvature κ(x) = κ0 + κ'·(x − from_m), 1/m (signed; the resistance reads |κ|), on a
    /// piece where Röckl's formula keeps one branch (`wide`: R ≥ 300 m).
    Transition {
        from_m: f64,
        curvature: f64,
        rate: f64,
        wide: bool,
    },
}

impl Curve {
    /// |κ| at chainage `x` and whether the wide-radius branch applies, for comparing ends.
    fn state_at(&self, x: f64) -> (f64, bool) {
        match *self {
            Curve::Straight => (0.0, true),
            Curve::Circular { radius_m } => (1.0 / radius_m, radius_m >= ROECKL_BRANCH_RADIUS_M),
            Curve::Transition {
                from_m,
                curvature,
                rate,
                wide,
            } => ((curvature + rate * (x - from_m)).abs(), wide),
        }
    }
}

/// One piece of track in SI: gradient as rise per length (‰ / 1000) and its curvature.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Chainage where the piece starts, m.
    pub start_m: f64,
    /// Chainage where the piece ends, m.
    pub end_m: f64,
    /// Rise per unit length (positive uphill), -.
    pub gradient: f64,
    /// Curvature along the piece.
    pub curve: Curve,
}

impl Segment {
    /// Röckl curve resistance per unit weight at chainage `x`, held at the piece's ends beyond
    /// them, N/N.
    fn curve_per_weight(&self, x: f64) -> f64 {
        match self.curve {
            Curve::Straight => 0.0,
            Curve::Circular { radius_m } => curve_resistance_per_weight(radius_m),
            Curve::Transition { wide, .. } => {
                let (kappa, _) = self.curve.state_at(x.clamp(self.start_m, self.end_m));
                roeckl_per_weight(1.0 / kappa, wide)
            }
        }
    }
}

/// The run of pieces between two jumps, held by the solver for one integration: the gradient
/// is constant along it and the curve resistance continuous.
#[derive(Debug, Clone, PartialEq)]
pub struct Stretch {
    pieces: Vec<Segment>,
}

impl Stretch {
    /// Rise per unit length along the stretch (positive uphill), -.
    pub fn gradient(&self) -> f64 {
        self.pieces[0].gradient
    }

    /// Chainage where the stretch ends (the next jump, or the end of the track data), m.
    pub fn end_m(&self) -> f64 {
        self.pieces[self.pieces.len() - 1].end_m
    }

    /// Röckl curve resistance per unit weight at chainage `x` (the stretch's end values held
    /// beyond its ends), N/N.
    pub fn curve_per_weight(&self, x: f64) -> f64 {
        let k = self.pieces.partition_point(|s| s.end_m <= x);
        self.pieces[k.min(self.pieces.len() - 1)].curve_per_weight(x)
    }
}

/// The track: pieces in chainage order; the last one is taken to continue beyond its end
/// (the run reports when the vehicle passes it).
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    /// Chainage where the first segment starts, m.
    pub start_m: f64,
    segments: Vec<Segment>,
}

/// The chainages inside (a, b) where |κ0 + κ'(x − a)| = 1/300 m, in order.
fn branch_crossings(a: f64, b: f64, curvature: f64, rate: f64) -> Vec<f64> {
    let limit = 1.0 / ROECKL_BRANCH_RADIUS_M;
    let mut at: Vec<f64> = [-limit, limit]
        .iter()
        .filter(|_| rate != 0.0)
        .map(|k| a + (k - curvature) / rate)
        .filter(|&x| x > a && x < b)
        .collect();
    at.sort_by(f64::total_cmp);
    at
}

impl Track {
    /// Build from the scenario's consecutive segments; a transition is cut where its radius
    /// passes Röckl's branch radius (300 m), where the resistance jumps.
    pub fn from_scenario(track: &scenario::Track) -> Track {
        let layout = Layout::from_scenario(track);
        let mut segments = Vec::new();
        for (seg, (start, length, kappa)) in track.segments.iter().zip(layout.curvatures()) {
            let gradient = seg.gradient_permille / 1000.0;
            let end = start + length;
            if seg.transition.is_none() {
                let curve = seg
                    .curve_radius_m
                    .map_or(Curve::Straight, |radius_m| Curve::Circular { radius_m });
                segments.push(Segment {
                    start_m: start,
                    end_m: end,
                    gradient,
                    curve,
                });
                continue;
            }
            let rate = (kappa[1] - kappa[0]) / length;
            let mut cuts = branch_crossings(start, end, kappa[0], rate);
            cuts.push(end);
            let mut from = start;
            for to in cuts {
                let mid = (kappa[0] + rate * (0.5 * (from + to) - start)).abs();
                segments.push(Segment {
                    start_m: from,
                    end_m: to,
                    gradient,
                    curve: Curve::Transition {
                        from_m: start,
                        curvature: kappa[0],
                        rate,
                        wide: mid <= 1.0 / ROECKL_BRANCH_RADIUS_M,
                    },
                });
                from = to;
            }
        }
        Track {
            start_m: track.start_m,
            segments,
        }
    }

    /// The stretch at chainage `x`: the pieces between the jumps around it (before the start:
    /// the first stretch; beyond the end: the last, continued; a jump belongs to the stretch
    /// it starts).
    pub fn at(&self, x: f64) -> Stretch {
        let last = self.segments.len() - 1;
        let k = self.segments.partition_point(|s| s.end_m <= x).min(last);
        let mut first = k;
        while first > 0 && !jumps(&self.segments[first - 1], &self.segments[first]) {
            first -= 1;
        }
        let mut end = k;
        while end < last && !jumps(&self.segments[end], &self.segments[end + 1]) {
            end += 1;
        }
        Stretch {
            pieces: self.segments[first..=end].to_vec(),
        }
    }

    /// Chainage where the track data end, m.
    pub fn end_m(&self) -> f64 {
        self.segments.last().map_or(self.start_m, |s| s.end_m)
    }

    /// Whether gradient and curvature are the same everywhere (nothing depends on chainage).
    pub fn is_uniform(&self) -> bool {
        !self.reads_chainage() && self.segments.windows(2).all(|w| !jumps(&w[0], &w[1]))
    }

    /// Whether the curve resistance varies along some stretch (a transition), so that the
    /// resistances read the chainage.
    pub fn reads_chainage(&self) -> bool {
        self.segments
            .iter()
            .any(|s| matches!(s.curve, Curve::Transition { .. }))
    }

    /// The first chainage beyond `x` where gradient or curve resistance jumps, m.
    pub fn next_jump_after(&self, x: f64) -> Option<f64> {
        self.segments
            .windows(2)
            .find(|w| w[0].end_m > x && jumps(&w[0], &w[1]))
            .map(|w| w[0].end_m)
    }
}

/// Whether gradient or curve resistance jumps from piece `a` to the next one `b`: a different
/// gradient, curvature or Röckl branch at their common end.
fn jumps(a: &Segment, b: &Segment) -> bool {
    a.gradient != b.gradient || a.curve.state_at(a.end_m) != b.curve.state_at(b.start_m)
}

/// Röckl's curve resistance per unit weight on the branch `wide` (R ≥ 300 m): 650/(R − 55) ‰,
/// else 500/(R − 30) ‰ \[pub\]; 0 on straight track (R = ∞).
fn roeckl_per_weight(radius_m: f64, wide: bool) -> f64 {
    let permille = if wide {
        650.0 / (radius_m - 55.0)
    } else {
        500.0 / (radius_m - 30.0)
    };
    permille / 1000.0
}

/// Curve resistance per unit weight after Röckl \[pub\]: 650/(R − 55) ‰ for R ≥ 300 m, else 500/(R − 30) ‰.
pub fn curve_resistance_per_weight(radius_m: f64) -> f64 {
    roeckl_per_weight(radius_m, radius_m >= ROECKL_BRANCH_RADIUS_M)
}

#[cfg(test)]
mod tests {
    use super::*;
    use scenario::{CurveHand, TrackSegment, TransitionKind};

    fn segment(length_m: f64, gradient_permille: f64, radius: Option<f64>) -> TrackSegment {
        TrackSegment {
            length_m,
            gradient_permille,
            curve_radius_m: radius,
            curve_hand: CurveHand::Left,
            cant_mm: 0.0,
            transition: None,
        }
    }

    fn transition(length_m: f64, gradient_permille: f64) -> TrackSegment {
        TrackSegment {
            transition: Some(TransitionKind::Clothoid),
            ..segment(length_m, gradient_permille, None)
        }
    }

    fn track_of(start_m: f64, segments: Vec<TrackSegment>) -> Track {
        let mut track = scenario::Scenario::eu07_default().unwrap().track;
        track.start_m = start_m;
        track.segments = segments;
        Track::from_scenario(&track)
    }

    fn track() -> Track {
        track_of(
            100.0,
            vec![segment(50.0, 5.0, None), segment(25.0, -2.0, Some(500.0))],
        )
    }

    #[test]
    fn segments_are_found_by_chainage() {
        let t = track();
        assert_eq!(t.at(0.0).end_m(), 150.0);
        assert_eq!(t.at(149.9).end_m(), 150.0);
        assert_eq!(
            t.at(150.0).end_m(),
            175.0,
            "a boundary starts the next segment"
        );
        assert_eq!(t.at(1.0e6).end_m(), 175.0, "the last segment continues");
        assert_eq!(t.next_jump_after(100.0), Some(150.0));
        assert_eq!(t.next_jump_after(150.0), None);
        assert_eq!(t.end_m(), 175.0);
        assert!(!t.is_uniform());
        assert!(!t.reads_chainage());
        assert!((t.at(120.0).gradient() - 0.005).abs() < 1e-15);
        assert_eq!(
            t.at(160.0).curve_per_weight(160.0),
            curve_resistance_per_weight(500.0)
        );
    }

    #[test]
    fn boundaries_without_a_jump_are_not_events() {
        let flat = |length_m| segment(length_m, 1.0, None);
        let t = track_of(0.0, vec![flat(10.0), flat(20.0)]);
        assert!(t.is_uniform());
        assert_eq!(t.next_jump_after(0.0), None);
    }

    #[test]
    fn a_transition_joins_its_neighbours_into_one_stretch_with_varying_resistance() {
        // Straight, clothoid 100 m, R = 600 m, clothoid 100 m, straight: no jump anywhere.
        let t = track_of(
            0.0,
            vec![
                segment(100.0, 2.0, None),
                transition(100.0, 2.0),
                segment(200.0, 2.0, Some(600.0)),
                transition(100.0, 2.0),
                segment(100.0, 2.0, None),
            ],
        );
        assert!(t.reads_chainage() && !t.is_uniform());
        assert_eq!(t.next_jump_after(0.0), None);
        let stretch = t.at(10.0);
        assert_eq!(stretch.end_m(), 600.0, "one stretch over the whole track");
        // Halfway along the clothoid the radius is 1200 m.
        let w = stretch.curve_per_weight(150.0);
        assert!((w - 0.65 / (1200.0 - 55.0)).abs() < 1e-15, "{w}");
        assert_eq!(stretch.curve_per_weight(50.0), 0.0);
        assert_eq!(
            stretch.curve_per_weight(300.0),
            curve_resistance_per_weight(600.0)
        );
        // Continuous where the clothoid meets the curve: 1 nm before it, the resistance is
        // lower by its slope (1.1e-5 per mm, relative) times 1 nm.
        let (a, b) = (
            stretch.curve_per_weight(200.0 - 1e-9),
            stretch.curve_per_weight(200.0),
        );
        assert!((a - b).abs() < 1e-10 * b, "{a} {b}");
    }

    #[test]
    fn a_transition_into_a_tight_curve_jumps_where_roeckl_changes_branch() {
        // Into R = 200 m over 100 m: κ = t/20000, R = 300 m at t = 66.67 m.
        let t = track_of(
            0.0,
            vec![
                segment(50.0, 0.0, None),
                transition(100.0, 0.0),
                segment(100.0, 0.0, Some(200.0)),
            ],
        );
        let jump = t.next_jump_after(0.0).expect("a jump at the branch radius");
        assert!((jump - (50.0 + 200.0 / 3.0)).abs() < 1e-9, "{jump}");
        assert_eq!(t.next_jump_after(jump), None);
        let (before, after) = (t.at(jump - 1e-6), t.at(jump));
        assert!((before.curve_per_weight(jump) - 0.65 / 245.0).abs() < 1e-9);
        assert!((after.curve_per_weight(jump) - 0.5 / 270.0).abs() < 1e-9);
        assert_eq!(
            after.curve_per_weight(200.0),
            curve_resistance_per_weight(200.0)
        );
    }

    #[test]
    fn roeckl_curve_resistance_matches_its_formula_on_both_branches() {
        assert!((curve_resistance_per_weight(655.0) - 650.0 / 600.0 / 1000.0).abs() < 1e-15);
        assert!((curve_resistance_per_weight(280.0) - 500.0 / 250.0 / 1000.0).abs() < 1e-15);
        // Tighter curves resist more.
        assert!(curve_resistance_per_weight(250.0) > curve_resistance_per_weight(1000.0));
    }
}
