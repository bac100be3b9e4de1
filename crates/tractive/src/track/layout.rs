//! The track's layout by chainage: straights, circular curves and clothoid transitions, each
//! with its cant and gradient, and the planar centre line they trace.
//!
//! Conventions (track axes x forward, y left, z up): curvature κ is positive for a curve to the
//! left; the heading θ is the angle of the centre line from the planar X axis, positive turning
//! left, θ = ∫κ ds from the start of the track (θ = 0, X = Y = 0 at `start_m`); the signed
//! superelevation u is the height of the left rail over the right one, so that a left curve,
//! whose outer rail is the right one, has u < 0, and the cant angle φ = asin(u/e) over the
//! rail-centre distance e is the roll of the track plane about x, positive lifting the left rail.
//!
//! A transition runs κ and u linearly in chainage from the end of the segment before it to the
//! start of the one after it (a clothoid with a straight cant ramp), so κ and u are continuous
//! along the whole track; only their rates jump, at the ends of transitions. Before the start
//! and beyond the end the track goes on with the curvature, cant and gradient of its end.

use crate::scenario;

/// Gauss–Legendre nodes on [−1, 1] and weights, 5 points (exact for degree 9).
fn gauss_legendre_5() -> ([f64; 5], [f64; 5]) {
    let a = 2.0 * (10.0_f64 / 7.0).sqrt();
    let inner = (5.0 - a).sqrt() / 3.0;
    let outer = (5.0 + a).sqrt() / 3.0;
    let w_inner = (322.0 + 13.0 * 70.0_f64.sqrt()) / 900.0;
    let w_outer = (322.0 - 13.0 * 70.0_f64.sqrt()) / 900.0;
    (
        [-outer, -inner, 0.0, inner, outer],
        [w_outer, w_inner, 128.0 / 225.0, w_inner, w_outer],
    )
}

/// Largest heading change over one integration panel of a clothoid, rad: the 5-point rule
/// integrates cos θ and sin θ over it to round-off.
const PANEL_HEADING_CHANGE: f64 = 0.25;

/// Most integration panels of one clothoid (a transition turning by 2500 rad): beyond it, as
/// on a transition longer than validation allows, the panels get longer.
const MAX_PANELS: f64 = 1.0e4;

/// sin(x)/x, 1 at x = 0 (series below 1e-4, where the quotient loses digits).
fn sinc(x: f64) -> f64 {
    if x.abs() < 1.0e-4 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

/// Point at arc length t along a circle of curvature κ from (p, θ): chord t·sinc(κt/2) at
/// heading θ + κt/2 (κ = 0 a straight line), m; t may be negative.
fn arc(p: [f64; 2], heading: f64, kappa: f64, t: f64) -> [f64; 2] {
    let chord = t * sinc(0.5 * kappa * t);
    let mid = heading + 0.5 * kappa * t;
    [p[0] + chord * mid.cos(), p[1] + chord * mid.sin()]
}

/// One element of the layout, in SI.
#[derive(Debug, Clone, PartialEq)]
struct Element {
    /// Chainage where it starts, m.
    start: f64,
    /// Length, m.
    length: f64,
    /// Curvature at its start and end, 1/m (+ left).
    kappa: [f64; 2],
    /// Signed superelevation (left rail over right) at its start and end, m.
    cant: [f64; 2],
    /// Rise per length.
    gradient: f64,
    /// Heading at its start, rad.
    heading: f64,
    /// Centre line at its start, m.
    position: [f64; 2],
    /// Centre line at the start of each integration panel of a clothoid (empty for an arc).
    panels: Vec<[f64; 2]>,
}

impl Element {
    /// Curvature change per length, 1/m².
    fn kappa_rate(&self) -> f64 {
        (self.kappa[1] - self.kappa[0]) / self.length
    }

    /// Superelevation change per length, m/m.
    fn cant_rate(&self) -> f64 {
        (self.cant[1] - self.cant[0]) / self.length
    }

    /// Heading at local arc length t: θ0 + κ0·t + κ'·t²/2, rad.
    fn heading_at(&self, t: f64) -> f64 {
        self.heading + self.kappa[0] * t + 0.5 * self.kappa_rate() * t * t
    }

    /// Length of each integration panel, m.
    fn panel_length(&self) -> f64 {
        self.length / self.panels.len() as f64
    }

    /// Centre line at local arc length t in [0, length]: closed form on an arc, else the
    /// panel start plus ∫(cos θ, sin θ) dτ by 5-point Gauss–Legendre, m.
    fn position_at(&self, t: f64) -> [f64; 2] {
        if self.panels.is_empty() {
            return arc(self.position, self.heading, self.kappa[0], t);
        }
        let width = self.panel_length();
        let k = ((t / width).floor().max(0.0) as usize).min(self.panels.len() - 1);
        let from = k as f64 * width;
        let p = self.panels[k];
        let [dx, dy] = self.integrate(from, t);
        [p[0] + dx, p[1] + dy]
    }

    /// ∫ from a to b of (cos θ(τ), sin θ(τ)) dτ by 5-point Gauss–Legendre, m.
    fn integrate(&self, a: f64, b: f64) -> [f64; 2] {
        let (nodes, weights) = gauss_legendre_5();
        let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
        let mut sum = [0.0, 0.0];
        for (x, w) in nodes.iter().zip(weights) {
            let theta = self.heading_at(mid + half * x);
            sum[0] += w * theta.cos();
            sum[1] += w * theta.sin();
        }
        [half * sum[0], half * sum[1]]
    }

    /// The panel starts of a clothoid (none for constant curvature).
    fn with_panels(mut self) -> Element {
        if self.kappa[0] == self.kappa[1] {
            return self;
        }
        let turn = self.kappa[0].abs().max(self.kappa[1].abs()) * self.length;
        let count = (turn / PANEL_HEADING_CHANGE).ceil().clamp(1.0, MAX_PANELS) as usize;
        let width = self.length / count as f64;
        let mut p = self.position;
        self.panels.push(p);
        for k in 1..count {
            let [dx, dy] = self.integrate((k - 1) as f64 * width, k as f64 * width);
            p = [p[0] + dx, p[1] + dy];
            self.panels.push(p);
        }
        self
    }
}

/// The layout's values at one chainage.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LayoutPoint {
    /// Curvature κ, 1/m, positive to the left.
    pub curvature: f64,
    /// dκ/ds, 1/m².
    pub curvature_rate: f64,
    /// Signed superelevation u, height of the left rail over the right one, m.
    pub superelevation: f64,
    /// du/ds, m/m.
    pub superelevation_rate: f64,
    /// Cant angle φ = asin(u/e), roll of the track plane about x, rad (+ lifts the left rail).
    pub cant_angle: f64,
    /// dφ/ds = u'/√(e² − u²), rad/m.
    pub cant_rate: f64,
    /// Rise per length (positive uphill).
    pub gradient: f64,
    /// Heading θ = ∫κ ds from the start, rad.
    pub heading: f64,
    /// Planar X, Y of the centre line, m.
    pub position: [f64; 2],
}

/// The elements of the track in chainage order, with their cumulative heading and position.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    elements: Vec<Element>,
    /// Distance between the rail centres, m.
    rail_centre_distance: f64,
}

/// Curvature (1/m, + left) and signed superelevation (m) of a non-transition segment.
fn own_curvature_and_cant(seg: &scenario::TrackSegment) -> (f64, f64) {
    match seg.curve_radius_m {
        Some(r) => {
            let sign = seg.curve_hand.sign();
            (sign / r, -sign * seg.cant_mm / 1000.0)
        }
        None => (0.0, 0.0),
    }
}

impl Layout {
    /// The layout of the scenario's segments. A transition ramps from the end of the segment
    /// before it (straight without cant at the start of the track) to the next segment that is
    /// not a transition (straight without cant beyond the end); validation refuses transitions
    /// at the ends or side by side, so these fall-backs only keep κ and u continuous.
    pub fn from_scenario(track: &scenario::Track) -> Layout {
        let segments = &track.segments;
        let mut elements: Vec<Element> = Vec::with_capacity(segments.len());
        let (mut start, mut heading, mut position) = (track.start_m, 0.0, [0.0, 0.0]);
        let mut before = (0.0, 0.0);
        for (i, seg) in segments.iter().enumerate() {
            let (kappa, cant) = if seg.transition.is_some() {
                let after = segments[i + 1..]
                    .iter()
                    .find(|s| s.transition.is_none())
                    .map_or((0.0, 0.0), own_curvature_and_cant);
                ([before.0, after.0], [before.1, after.1])
            } else {
                let own = own_curvature_and_cant(seg);
                ([own.0; 2], [own.1; 2])
            };
            let element = Element {
                start,
                length: seg.length_m,
                kappa,
                cant,
                gradient: seg.gradient_permille / 1000.0,
                heading,
                position,
                panels: Vec::new(),
            }
            .with_panels();
            start += seg.length_m;
            heading = element.heading_at(seg.length_m);
            position = element.position_at(seg.length_m);
            before = (kappa[1], cant[1]);
            elements.push(element);
        }
        Layout {
            elements,
            rail_centre_distance: track.rail_centre_distance_mm / 1000.0,
        }
    }

    /// Chainage where the layout starts, m.
    pub fn start_m(&self) -> f64 {
        self.elements.first().map_or(0.0, |e| e.start)
    }

    /// Chainage where the layout ends, m.
    pub fn end_m(&self) -> f64 {
        self.elements.last().map_or(0.0, |e| e.start + e.length)
    }

    /// Start (m), length (m) and the curvature at both ends (1/m) of each element, in order.
    pub(crate) fn curvatures(&self) -> impl Iterator<Item = (f64, f64, [f64; 2])> + '_ {
        self.elements.iter().map(|e| (e.start, e.length, e.kappa))
    }

    /// Distance between the rail centres, m.
    pub fn rail_centre_distance(&self) -> f64 {
        self.rail_centre_distance
    }

    /// The layout at chainage `s`, m (a boundary belongs to the element it starts; beyond the
    /// ends, the end's curvature, cant and gradient go on).
    pub fn at(&self, s: f64) -> LayoutPoint {
        let Some(first) = self.elements.first() else {
            return self.point(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, [0.0, 0.0]);
        };
        if s.is_nan() || s < first.start {
            let t = s - first.start;
            let k = first.kappa[0];
            let p = arc(first.position, first.heading, k, t);
            return self.point(
                k,
                0.0,
                first.cant[0],
                0.0,
                first.gradient,
                first.heading + k * t,
                p,
            );
        }
        let k = self.elements.partition_point(|e| e.start <= s) - 1;
        let e = &self.elements[k];
        let t = s - e.start;
        if t > e.length {
            let (kappa, heading) = (e.kappa[1], e.heading_at(e.length));
            let end = e.position_at(e.length);
            let over = t - e.length;
            let p = arc(end, heading, kappa, over);
            return self.point(
                kappa,
                0.0,
                e.cant[1],
                0.0,
                e.gradient,
                heading + kappa * over,
                p,
            );
        }
        let (kr, ur) = (e.kappa_rate(), e.cant_rate());
        self.point(
            e.kappa[0] + kr * t,
            kr,
            e.cant[0] + ur * t,
            ur,
            e.gradient,
            e.heading_at(t),
            e.position_at(t),
        )
    }

    /// A point from its curvature (κ, κ'), superelevation (u, u'), gradient, heading, position.
    #[allow(clippy::too_many_arguments)]
    fn point(
        &self,
        curvature: f64,
        curvature_rate: f64,
        superelevation: f64,
        superelevation_rate: f64,
        gradient: f64,
        heading: f64,
        position: [f64; 2],
    ) -> LayoutPoint {
        let e = self.rail_centre_distance;
        let sine = (superelevation / e).clamp(-1.0, 1.0);
        let cosine = (1.0 - sine * sine).sqrt();
        LayoutPoint {
            curvature,
            curvature_rate,
            superelevation,
            superelevation_rate,
            cant_angle: sine.asin(),
            cant_rate: superelevation_rate / (e * cosine),
            gradient,
            heading,
            position,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::{CurveHand, TrackSegment, TransitionKind};

    fn straight(length_m: f64) -> TrackSegment {
        TrackSegment {
            length_m,
            gradient_permille: 0.0,
            curve_radius_m: None,
            curve_hand: CurveHand::Left,
            cant_mm: 0.0,
            transition: None,
        }
    }

    fn curve(length_m: f64, radius: f64, hand: CurveHand, cant_mm: f64) -> TrackSegment {
        TrackSegment {
            curve_radius_m: Some(radius),
            curve_hand: hand,
            cant_mm,
            ..straight(length_m)
        }
    }

    fn clothoid(length_m: f64) -> TrackSegment {
        TrackSegment {
            transition: Some(TransitionKind::Clothoid),
            ..straight(length_m)
        }
    }

    fn layout(segments: Vec<TrackSegment>) -> Layout {
        let mut track = scenario::Scenario::eu07_default().unwrap().track;
        track.start_m = 50.0;
        track.segments = segments;
        Layout::from_scenario(&track)
    }

    /// Straight 100 m, clothoid 120 m, R = 600 m left with 100 mm cant for 300 m, clothoid
    /// 120 m, straight 100 m.
    fn curve_with_transitions(hand: CurveHand) -> Layout {
        layout(vec![
            straight(100.0),
            clothoid(120.0),
            curve(300.0, 600.0, hand, 100.0),
            clothoid(120.0),
            straight(100.0),
        ])
    }

    /// Fresnel-type series of a clothoid from a straight, κ = t/A² (A² = R·L), heading 0:
    /// x = Σ (−1)ⁿ t^(4n+1) / ((4n+1)(2n)!(2A²)^(2n)), y = Σ (−1)ⁿ t^(4n+3) / ((4n+3)(2n+1)!(2A²)^(2n+1)).
    fn clothoid_series(t: f64, a2: f64) -> [f64; 2] {
        let (mut x, mut y) = (0.0, 0.0);
        let u = t * t / (2.0 * a2);
        // term_k = u^k / k!, the k-th power of the phase over its factorial.
        let mut term = 1.0;
        for k in 0..30 {
            let sign = if (k / 2) % 2 == 0 { 1.0 } else { -1.0 };
            if k % 2 == 0 {
                x += sign * t * term / (2 * k + 1) as f64;
            } else {
                y += sign * t * term / (2 * k + 1) as f64;
            }
            term *= u / (k + 1) as f64;
        }
        [x, y]
    }

    #[test]
    fn a_clothoid_traces_the_fresnel_series() {
        let l = layout(vec![
            straight(100.0),
            clothoid(120.0),
            curve(300.0, 600.0, CurveHand::Left, 0.0),
        ]);
        let a2 = 600.0 * 120.0;
        let mut worst = 0.0_f64;
        for k in 0..=24 {
            let t = 5.0 * k as f64;
            let p = l.at(150.0 + t).position;
            let [x, y] = clothoid_series(t, a2);
            worst = worst.max((p[0] - 100.0 - x).abs()).max((p[1] - y).abs());
        }
        assert!(worst < 1e-10, "clothoid against its series: {worst:e} m");
        // The end of the clothoid: y = L²/(6R) to first order, 4.0 m.
        let end = l.at(270.0).position;
        assert!((end[1] - 120.0 * 120.0 / 3600.0).abs() < 0.01, "{end:?}");
    }

    #[test]
    fn a_long_sharp_clothoid_matches_a_fine_numerical_reference() {
        // From straight into R = 100 m over 400 m: the heading turns by 2 rad.
        let l = layout(vec![
            straight(10.0),
            clothoid(400.0),
            curve(50.0, 100.0, CurveHand::Right, 0.0),
        ]);
        let n = 400_000;
        let h = 400.0 / n as f64;
        let (mut x, mut y) = (0.0, 0.0);
        // Midpoint rule on θ(τ) = −τ²/(2·100·400), error O(h²) ≈ 1e-9 m.
        for k in 0..n {
            let tau = (k as f64 + 0.5) * h;
            let theta = -tau * tau / (2.0 * 100.0 * 400.0);
            x += h * theta.cos();
            y += h * theta.sin();
        }
        let p = l.at(50.0 + 410.0).position;
        let err = (p[0] - 10.0 - x).abs().max((p[1] - y).abs());
        assert!(err < 1e-7, "clothoid against the midpoint sum: {err:e} m");
        assert!((l.at(460.0).heading + 2.0).abs() < 1e-12);
    }

    #[test]
    fn heading_is_the_integral_of_curvature() {
        let l = curve_with_transitions(CurveHand::Left);
        // Trapezoid rule on κ (piecewise linear: exact when the nodes hit the element ends).
        let h = 0.5;
        let mut integral = 0.0;
        let mut s = 50.0;
        while s < 790.0 {
            integral += 0.5 * h * (l.at(s).curvature + l.at(s + h).curvature);
            s += h;
            let theta = l.at(s).heading;
            assert!(
                (theta - integral).abs() < 1e-12,
                "at {s}: {theta} against {integral}"
            );
        }
    }

    #[test]
    fn a_whole_curve_turns_the_heading_by_its_angle() {
        // The curve turns 300/600 rad, each clothoid half its length over R.
        let expected = 300.0 / 600.0 + 120.0 / 600.0;
        for (hand, sign) in [(CurveHand::Left, 1.0), (CurveHand::Right, -1.0)] {
            let l = curve_with_transitions(hand);
            let turned = l.at(800.0).heading - l.at(0.0).heading;
            assert!(
                (turned - sign * expected).abs() < 1e-14,
                "{hand:?}: {turned}"
            );
            // The last straight runs along the final heading.
            let (a, b) = (l.at(720.0), l.at(790.0));
            let dir = (b.position[1] - a.position[1]).atan2(b.position[0] - a.position[0]);
            assert!((dir - sign * expected).abs() < 1e-12, "{dir}");
        }
        // A circle of R = 100 m closes on itself.
        let l = layout(vec![curve(
            std::f64::consts::TAU * 100.0,
            100.0,
            CurveHand::Left,
            0.0,
        )]);
        let end = l.at(50.0 + std::f64::consts::TAU * 100.0).position;
        assert!(end[0].abs() < 1e-10 && end[1].abs() < 1e-10, "{end:?}");
    }

    #[test]
    fn cant_ramps_linearly_and_continuously_along_the_transitions() {
        let l = curve_with_transitions(CurveHand::Left);
        // Left curve: the right rail is raised, u = −100 mm; the ramp runs 0 → −0.1 m over 120 m.
        for k in 0..=12 {
            let s = 150.0 + 10.0 * k as f64;
            let u = l.at(s).superelevation;
            assert!((u + 0.1 * (s - 150.0) / 120.0).abs() < 1e-15, "at {s}: {u}");
        }
        let p = l.at(400.0);
        assert!((p.cant_angle + (0.1_f64 / 1.5).asin()).abs() < 1e-15);
        assert!(
            p.cant_angle < 0.0,
            "a left curve's cant lifts the right rail"
        );
        assert_eq!(
            curve_with_transitions(CurveHand::Right)
                .at(400.0)
                .cant_angle,
            -p.cant_angle
        );
        // Continuous at every element boundary: a micrometre apart, the values differ by no
        // more than their rates allow (κ' ≤ 1.4e-5 1/m², φ' ≤ 5.6e-4 rad/m, θ' ≤ 1.7e-3 rad/m).
        for s in [150.0, 270.0, 570.0, 690.0] {
            let (a, b) = (l.at(s - 1e-6), l.at(s));
            assert!((a.cant_angle - b.cant_angle).abs() < 1e-9, "cant at {s}");
            assert!(
                (a.curvature - b.curvature).abs() < 1e-10,
                "curvature at {s}"
            );
            assert!((a.position[0] - b.position[0]).abs() < 2e-6, "X at {s}");
            assert!((a.position[1] - b.position[1]).abs() < 2e-6, "Y at {s}");
            assert!((a.heading - b.heading).abs() < 1e-8, "heading at {s}");
        }
        // The rate is the ramp's slope, and dφ/ds agrees with a central difference.
        let q = l.at(200.0);
        assert!((q.superelevation_rate + 0.1 / 120.0).abs() < 1e-17);
        assert!((q.curvature_rate - 1.0 / 600.0 / 120.0).abs() < 1e-18);
        let fd = (l.at(200.001).cant_angle - l.at(199.999).cant_angle) / 0.002;
        assert!(
            (q.cant_rate - fd).abs() < 1e-9 * q.cant_rate.abs(),
            "{} {fd}",
            q.cant_rate
        );
    }

    #[test]
    fn a_nan_chainage_gives_nan_values_not_a_panic() {
        let p = curve_with_transitions(CurveHand::Left).at(f64::NAN);
        assert!(p.position[0].is_nan() && p.heading.is_nan());
    }

    #[test]
    fn beyond_the_ends_the_track_goes_on_with_its_end_values() {
        let l = curve_with_transitions(CurveHand::Left);
        let before = l.at(40.0);
        assert_eq!((before.curvature, before.heading), (0.0, 0.0));
        assert!((before.position[0] + 10.0).abs() < 1e-12);
        let end = l.at(790.0);
        let beyond = l.at(800.0);
        assert_eq!(beyond.heading, end.heading);
        assert!((beyond.position[0] - end.position[0] - 10.0 * end.heading.cos()).abs() < 1e-9);
    }
}
