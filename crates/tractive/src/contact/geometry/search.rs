//! Online contact search: every local minimum of the wheel–rail distance on each wheel.
//!
//! Method. The rail is straight along x, so the distance from any wheel point to the rail
//! depends only on its (y, z). On each wheel circle (profile station s) the only point that can
//! touch the rail is the one whose surface normal has no x-component (the rail's normals have
//! none); for a yawed wheelset this point leads or lags the axle plane, by about −r·tan γ·ψ.
//! Solving that condition per station (closed form, one square root) gives the wheel's potential
//! contact line, whose (y, z) projection is compared with the rail profile in the rail's own
//! inclined frame:
//! 1. coarse scan of the vertical gap over s, step [`COARSE_STEP`], to find its local minima;
//!    a station whose wheel point is not above the rail's data has no rail below it, an infinite
//!    gap, so a minimum next to the end of the data (a flange against a gauge face that ends
//!    within one step, as a measured or pre-inclined rail's may) still counts;
//! 2. at each, minimise the distance d(s) measured along the wheel normal from the wheel point
//!    to the rail (line–curve intersection by Newton). d′(s) = 0 exactly where the rail tangent
//!    is parallel to the wheel tangent, so the minimiser is the common normal and d is the
//!    signed normal gap (Newton on d′ with central differences, safeguarded in the bracket).

use std::borrow::Cow;

use crate::contact::profile::{Profile, TrackGauge, WheelsetDims};

use super::contact_point::{
    ContactPoint, PatchKind, PrincipalCurvatures, Side, WheelContacts, WheelsetContacts,
    WheelsetPose, FLANGE_CONTACT_ANGLE,
};
use super::layout::{check_flanges_fit, check_wheel, GeometryError, RailPlacement};

/// Station spacing of the coarse scan along the wheel profile (m).
pub const COARSE_STEP: f64 = 2e-3;
/// Contact points with a larger normal gap are not reported (m).
pub const REPORT_GAP: f64 = 0.010;
/// Finite-difference step for d′ and d″ (m).
const FD_STEP: f64 = 1e-6;
/// Furthest the refinement may move from its coarse start, in coarse steps.
const MAX_WALK: f64 = 20.0;
/// Coarse candidates examined per wheel.
const MAX_CANDIDATES: usize = 4;

/// Sampling step of the wheel profile in the search for its flange crest (m).
const CREST_STEP: f64 = 1e-5;

/// The steepest point of a wheel's flange flank.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlangeCrest {
    /// Its wheel profile y (m; negative, towards the track centre).
    pub wheel_y: f64,
    /// Its flank angle from the horizontal (rad).
    pub angle: f64,
    /// Wheel profile y of the flange tip, the largest radius (m).
    pub tip_y: f64,
}

impl FlangeCrest {
    /// Whether a contact at wheel profile y `wheel_y` lies past the crest, towards the tip.
    pub fn passed_by(&self, wheel_y: f64) -> bool {
        wheel_y < self.wheel_y
    }
}

/// The undeformed wheel–rail separation at one wheel profile station.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeparationSample {
    /// Wheel profile y of the station (m).
    pub wheel_y: f64,
    /// Distance along the wheel normal to the rail, < 0 interpenetration, infinite where the
    /// rail has no point below the station (m).
    pub separation: f64,
    /// Rolling radius of the station (m).
    pub rolling_radius: f64,
    /// Wheel profile slope dz/dy at the station (-).
    pub slope: f64,
    /// The wheel point, track axes (m).
    pub position: [f64; 3],
    /// Angle of the wheel's normal there from the vertical, signed like
    /// [`ContactPoint::contact_angle`] (rad).
    pub contact_angle: f64,
}

/// Wheel and rail profiles placed in the track, ready for repeated searches; the profiles
/// borrowed, or owned after [`ContactGeometry::into_owned`].
#[derive(Debug, Clone)]
pub struct ContactGeometry<'a> {
    wheel: Cow<'a, Profile>,
    rail: Cow<'a, Profile>,
    placement: RailPlacement,
    half_tape_distance: f64,
    nominal_radius: f64,
    rail_range: (f64, f64),
    rail_lateral: (f64, f64),
}

/// Wheelset orientation for one side, in that side's (possibly mirrored) track axes.
pub(crate) struct Frame {
    centre: [f64; 3],
    axle: [f64; 3],
    forward: [f64; 3],
    up: [f64; 3],
    /// Coefficients of A cos θ + B sin θ = k·a_x, normalised: (A, B)/|(A, B)| and 1/|(A, B)|.
    cos_beta: f64,
    sin_beta: f64,
    inv_norm: f64,
}

/// The potential contact point of one wheel station, in the rail profile frame.
struct Station {
    /// Wheel point (u, v) and unit normal (towards the rail) in the rail profile frame.
    q: (f64, f64),
    m: (f64, f64),
    /// Wheel point in track axes and its outward normal's (y, z) there.
    track: [f64; 3],
    normal: (f64, f64),
    /// Wheel point x in track axes, rolling radius, profile slope and second derivative.
    x: f64,
    radius: f64,
    slope: f64,
    second: f64,
}

impl Frame {
    pub(crate) fn new(pose: &WheelsetPose, r0: f64) -> Self {
        let (sp, cp) = pose.roll.sin_cos();
        let (sy, cy) = pose.yaw.sin_cos();
        let axle = [-sy * cp, cy * cp, sp];
        let forward = [cy, sy, 0.0];
        let up = [sy * sp, -cy * sp, cp];
        let (a, b) = (-up[0], forward[0]);
        let norm = a.hypot(b);
        Self {
            centre: [0.0, pose.lateral, r0 + pose.vertical],
            axle,
            forward,
            up,
            cos_beta: a / norm,
            sin_beta: b / norm,
            inv_norm: 1.0 / norm,
        }
    }
}

impl<'a> ContactGeometry<'a> {
    /// Places the profiles: rail inclined and gauged by `track`, wheels by `wheelset`.
    pub fn new(
        wheel: &'a Profile,
        rail: &'a Profile,
        track: &TrackGauge,
        wheelset: &WheelsetDims,
    ) -> Result<Self, GeometryError> {
        check_wheel(wheel, wheelset)?;
        let placement = RailPlacement::new(rail, track)?;
        check_flanges_fit(wheel, wheelset, track)?;
        let rail_range = rail.y_range();
        let ends = [rail_range.0, rail_range.1].map(|u| placement.to_track(u, rail.value(u)).0);
        Ok(Self {
            wheel: Cow::Borrowed(wheel),
            rail: Cow::Borrowed(rail),
            placement,
            half_tape_distance: 0.5 * wheelset.tape_circle_distance(),
            nominal_radius: wheelset.nominal_rolling_radius,
            rail_range,
            rail_lateral: (ends[0].min(ends[1]), ends[0].max(ends[1])),
        })
    }

    /// The same geometry owning copies of its profiles, free of the borrowed ones.
    pub fn into_owned(self) -> ContactGeometry<'static> {
        ContactGeometry {
            wheel: Cow::Owned(self.wheel.into_owned()),
            rail: Cow::Owned(self.rail.into_owned()),
            placement: self.placement,
            half_tape_distance: self.half_tape_distance,
            nominal_radius: self.nominal_radius,
            rail_range: self.rail_range,
            rail_lateral: self.rail_lateral,
        }
    }

    /// The steepest point of the wheel's flange flank (the far end of its steepest stretch),
    /// between the tread (y = 0) and the flange tip (the largest radius, towards the track
    /// centre): past it the flange's contact angle falls again and nothing holds the flange
    /// from riding up its rail. `None` for a wheel without a flange steeper than
    /// [`FLANGE_CONTACT_ANGLE`].
    pub fn flange_crest(&self) -> Option<FlangeCrest> {
        let (w_lo, _) = self.wheel.y_range();
        let stations = ((0.0 - w_lo) / CREST_STEP) as usize;
        let at = |i: usize| -(i as f64) * CREST_STEP;
        let tip = (0..=stations).max_by(|&a, &b| {
            self.wheel
                .sample(at(a))
                .z
                .total_cmp(&self.wheel.sample(at(b)).z)
        })?;
        let steep = |i: usize| self.wheel.sample(at(i)).slope.abs();
        let steepest = (0..tip).map(steep).fold(0.0, f64::max);
        // The far end of the steepest stretch (a straight flank is steepest all along).
        let crest = (0..tip)
            .rev()
            .find(|&i| steep(i) >= steepest * (1.0 - 1e-9))?;
        let slope = self.wheel.sample(at(crest)).slope;
        (slope.abs() > FLANGE_CONTACT_ANGLE.tan()).then(|| FlangeCrest {
            wheel_y: at(crest),
            angle: slope.abs().atan(),
            tip_y: at(tip),
        })
    }

    /// The left rail's placement (the right one is its mirror image).
    pub fn placement(&self) -> &RailPlacement {
        &self.placement
    }

    /// Half the lateral distance between the tape circles, e₀ (m).
    pub fn half_tape_distance(&self) -> f64 {
        self.half_tape_distance
    }

    /// Nominal rolling radius r₀ (m).
    pub fn nominal_radius(&self) -> f64 {
        self.nominal_radius
    }

    /// All contact points (local distance minima with gap below [`REPORT_GAP`]) of both wheels.
    pub fn search(&self, pose: &WheelsetPose) -> WheelsetContacts {
        WheelsetContacts {
            left: self.search_wheel(pose, Side::Left),
            right: self.search_wheel(pose, Side::Right),
        }
    }

    /// The contact points of one wheel, as [`ContactGeometry::search`] finds them.
    pub fn search_wheel(&self, pose: &WheelsetPose, side: Side) -> WheelContacts {
        match side {
            Side::Left => self.side(&Frame::new(pose, self.nominal_radius)),
            Side::Right => {
                let mut right = self.side(&Frame::new(&pose.mirrored(), self.nominal_radius));
                right.map(|p| {
                    p.side = Side::Right;
                    p.position[1] = -p.position[1];
                });
                right
            }
        }
    }

    /// The undeformed separation of `side`'s wheel from its rail at any wheel profile y
    /// (clamped to the profile), as [`ContactGeometry::separation`] gives it, the wheel placed
    /// in `pose` once for all the stations asked.
    pub fn separation_along(
        &self,
        pose: &WheelsetPose,
        side: Side,
    ) -> impl Fn(f64) -> SeparationSample + '_ {
        let frame = match side {
            Side::Left => Frame::new(pose, self.nominal_radius),
            Side::Right => Frame::new(&pose.mirrored(), self.nominal_radius),
        };
        move |s| self.sample(&frame, side, s)
    }

    fn sample(&self, frame: &Frame, side: Side, s: f64) -> SeparationSample {
        let (w_lo, w_hi) = self.wheel.y_range();
        let (r_lo, r_hi) = self.rail_range;
        let s = s.clamp(w_lo, w_hi);
        let st = self.station(frame, s);
        let (d, u) = self.normal_distance(&st);
        let above = u >= r_lo && u <= r_hi && d.is_finite();
        SeparationSample {
            wheel_y: s,
            separation: if above { d } else { f64::INFINITY },
            rolling_radius: st.radius,
            slope: st.slope,
            position: [st.track[0], side.sign() * st.track[1], st.track[2]],
            contact_angle: st.normal.0.atan2(-st.normal.1),
        }
    }

    /// The undeformed separation of `side`'s wheel from its rail at `count` (≥ 2) stations evenly
    /// spaced over the wheel profile y from `from` to `to`: the distance along each station's
    /// wheel normal to the rail (the same d(s) the search minimises; < 0 interpenetration) (m).
    /// A station with no rail below it (or a failed ray) gets an infinite separation.
    pub fn separation(
        &self,
        pose: &WheelsetPose,
        side: Side,
        from: f64,
        to: f64,
        count: usize,
    ) -> Vec<SeparationSample> {
        let frame = match side {
            Side::Left => Frame::new(pose, self.nominal_radius),
            Side::Right => Frame::new(&pose.mirrored(), self.nominal_radius),
        };
        let count = count.max(2);
        let step = (to - from) / (count - 1) as f64;
        (0..count)
            .map(|i| self.sample(&frame, side, from + i as f64 * step))
            .collect()
    }

    /// Potential contact point of wheel station `s` (left wheel in `frame`).
    #[inline]
    fn station(&self, frame: &Frame, s: f64) -> Station {
        let w = self.wheel.sample(s);
        let radius = self.nominal_radius + w.z;
        let k = w.slope;
        // Point of the circle whose normal ρ − k·a has no x-component: A cos θ + B sin θ = k a_x.
        let q = (k * frame.axle[0] * frame.inv_norm).clamp(-1.0, 1.0);
        let root = (1.0 - q * q).sqrt();
        let cos_t = q * frame.cos_beta + root * frame.sin_beta;
        let sin_t = q * frame.sin_beta - root * frame.cos_beta;
        let rho = [
            -cos_t * frame.up[0] + sin_t * frame.forward[0],
            -cos_t * frame.up[1] + sin_t * frame.forward[1],
            -cos_t * frame.up[2] + sin_t * frame.forward[2],
        ];
        let along = self.half_tape_distance + s;
        let p = [
            frame.centre[0] + along * frame.axle[0] + radius * rho[0],
            frame.centre[1] + along * frame.axle[1] + radius * rho[1],
            frame.centre[2] + along * frame.axle[2] + radius * rho[2],
        ];
        let (ny, nz) = (rho[1] - k * frame.axle[1], rho[2] - k * frame.axle[2]);
        let inv = 1.0 / ny.hypot(nz);
        Station {
            track: p,
            normal: (ny * inv, nz * inv),
            q: self.placement.to_profile(p[1], p[2]),
            m: self.placement.dir_to_profile(ny * inv, nz * inv),
            x: p[0],
            radius,
            slope: k,
            second: w.second,
        }
    }

    /// Signed distance from the station's wheel point along its normal to the rail, and the
    /// rail profile y where the normal meets the rail.
    #[inline]
    fn normal_distance(&self, st: &Station) -> (f64, f64) {
        self.ray(st.q, st.m, 0.0)
    }

    /// Distance t from point `q` along unit direction `m` (rail profile frame) to the rail
    /// curve, by Newton on v(q + t m) − z_rail(u(q + t m)) = 0 from `t0`; returns t and the
    /// rail y.
    #[inline]
    fn ray(&self, q: (f64, f64), m: (f64, f64), t0: f64) -> (f64, f64) {
        let mut t = t0;
        let mut u = q.0;
        for _ in 0..12 {
            u = q.0 + t * m.0;
            let r = self.rail.sample(u);
            let f = q.1 + t * m.1 - r.z;
            let df = m.1 - r.slope * m.0;
            let dt = -f / df;
            t += dt;
            if dt.abs() < 1e-14 {
                break;
            }
        }
        (t, u)
    }

    fn distance(&self, frame: &Frame, s: f64, t0: f64) -> f64 {
        let st = self.station(frame, s);
        self.ray(st.q, st.m, t0).0
    }

    /// Stations of the coarse scan for `frame`: first station, spacing and count.
    fn stations(&self, frame: &Frame) -> Option<(f64, f64, usize)> {
        let (w_lo, w_hi) = self.wheel.y_range();
        // Stations whose wheel point can lie above the rail head (lateral ≈ C_y + e₀ + s + r₀φ).
        let offset =
            frame.centre[1] + self.half_tape_distance + self.nominal_radius * frame.axle[2];
        let margin = 5.0 * COARSE_STEP;
        let s_lo = (self.rail_lateral.0 - offset - margin).max(w_lo);
        let s_hi = (self.rail_lateral.1 - offset + margin).min(w_hi);
        if s_hi - s_lo < 3.0 * COARSE_STEP {
            return None;
        }
        let n = ((s_hi - s_lo) / COARSE_STEP).ceil() as usize;
        Some((s_lo, (s_hi - s_lo) / n as f64, n))
    }

    /// Coarse local minima of the vertical gap (rail frame): up to [`MAX_CANDIDATES`] pairs
    /// (gap, s), unused slots with an infinite gap.
    fn candidates(&self, frame: &Frame) -> Option<([(f64, f64); MAX_CANDIDATES], f64)> {
        let (s_lo, step, n) = self.stations(frame)?;
        let mut candidates = [(f64::INFINITY, 0.0f64); MAX_CANDIDATES];
        let (mut g2, mut g1) = (f64::NAN, f64::NAN);
        for i in 0..=n {
            let s = s_lo + i as f64 * step;
            let st = self.station(frame, s);
            let g = if st.q.0 >= self.rail_range.0 && st.q.0 <= self.rail_range.1 {
                st.q.1 - self.rail.value(st.q.0)
            } else {
                f64::INFINITY
            };
            // g1 is a local minimum if it is below both neighbours (NaN, before the first
            // station, compares false).
            if g1 < g2 && g1 <= g {
                let worst = candidates
                    .iter_mut()
                    .max_by(|a, b| a.0.total_cmp(&b.0))
                    .filter(|c| c.0 > g1);
                if let Some(slot) = worst {
                    *slot = (g1, s - step);
                }
            }
            g2 = g1;
            g1 = g;
        }
        Some((candidates, step))
    }

    /// Smallest distance of the left wheel (in `frame`) to its rail measured straight down in
    /// track axes: how far the wheelset may be lowered before it touches (m).
    pub(crate) fn vertical_clearance(&self, frame: &Frame) -> Option<f64> {
        let (candidates, step) = self.candidates(frame)?;
        let down = self.placement.dir_to_profile(0.0, -1.0);
        let dist = |s: f64, t0: f64| self.ray(self.station(frame, s).q, down, t0).0;
        let mut best: Option<f64> = None;
        for &(g, s0) in &candidates {
            if g.is_finite() {
                if let Some(s) = self.minimise(&dist, s0, step) {
                    let d = dist(s, 0.0);
                    best = Some(best.map_or(d, |b: f64| b.min(d)));
                }
            }
        }
        best
    }

    /// Contact points of the left wheel for `frame`.
    fn side(&self, frame: &Frame) -> WheelContacts {
        let mut out = WheelContacts::default();
        let Some((candidates, step)) = self.candidates(frame) else {
            return out;
        };
        let dist = |s: f64, t0: f64| self.distance(frame, s, t0);
        for &(g, s0) in &candidates {
            if !g.is_finite() {
                continue;
            }
            let Some(s) = self.minimise(&dist, s0, step) else {
                continue;
            };
            let st = self.station(frame, s);
            let (d, u) = self.normal_distance(&st);
            let (r_lo, r_hi) = self.rail_range;
            if d < REPORT_GAP && u >= r_lo && u <= r_hi {
                out.push(self.contact(&st, s, u, d));
            }
        }
        out
    }

    /// Local minimiser of `dist(s, t_guess)` from the coarse minimum `s0`: safeguarded Newton
    /// on the derivative, d′ by central differences and d″ by a three-point difference at the
    /// start then by secant updates of d′; steps of at most one coarse `step`, within
    /// [`MAX_WALK`] steps of `s0` (the normal-distance minimum lies away from the vertical-gap
    /// one when the gap is large and the contact conformal). `None` if it runs to that limit.
    fn minimise(&self, dist: &impl Fn(f64, f64) -> f64, s0: f64, step: f64) -> Option<f64> {
        let (w_lo, w_hi) = self.wheel.y_range();
        let lo = (s0 - MAX_WALK * step).max(w_lo + FD_STEP);
        let hi = (s0 + MAX_WALK * step).min(w_hi - FD_STEP);
        let h = FD_STEP;
        let mut s = s0;
        let d0 = dist(s, 0.0);
        let (dm, dp) = (dist(s - h, d0), dist(s + h, d0));
        let mut g1 = (dp - dm) / (2.0 * h);
        let mut g2 = (dp - 2.0 * d0 + dm) / (h * h);
        let mut t = d0;
        for _ in 0..60 {
            let delta = if g2 > 0.0 {
                (-g1 / g2).clamp(-step, step)
            } else {
                -g1.signum() * 0.25 * step
            };
            let next = (s + delta).clamp(lo, hi);
            if (next - s).abs() < 1e-11 {
                break;
            }
            let (dm, dp) = (dist(next - h, t), dist(next + h, t));
            t = 0.5 * (dm + dp);
            let g_next = (dp - dm) / (2.0 * h);
            // Secant curvature; a three-point one when the step was too small to tell.
            g2 = if (next - s).abs() > 10.0 * h {
                (g_next - g1) / (next - s)
            } else {
                (dp - 2.0 * dist(next, t) + dm) / (h * h)
            };
            g1 = g_next;
            s = next;
        }
        (s > lo + 1e-9 && s < hi - 1e-9).then_some(s)
    }

    fn contact(&self, st: &Station, s: f64, u: f64, d: f64) -> ContactPoint {
        let r = self.rail.sample(u);
        let norm_r = (1.0 + r.slope * r.slope).sqrt();
        let (ny, nz) = self.placement.dir_to_track(-r.slope / norm_r, 1.0 / norm_r);
        let contact_angle = (-ny).atan2(nz);
        let (y, z) = self.placement.to_track(u, r.z);
        let wk = 1.0 + st.slope * st.slope;
        ContactPoint {
            side: Side::Left,
            kind: if contact_angle >= FLANGE_CONTACT_ANGLE {
                PatchKind::Flange
            } else {
                PatchKind::Tread
            },
            wheel_y: s,
            rail_y: u,
            position: [st.x, y, z],
            contact_angle,
            rolling_radius: st.radius,
            curvatures: PrincipalCurvatures {
                wheel_rolling: 1.0 / (st.radius * wk.sqrt()),
                wheel_transverse: -st.second / (wk * wk.sqrt()),
                rail_transverse: -r.second / (norm_r * norm_r * norm_r),
            },
            penetration: -d,
        }
    }
}

/// Contact points of both wheels of a wheelset in `pose` (sets up a [`ContactGeometry`] first;
/// for repeated calls build one and call [`ContactGeometry::search`]).
pub fn search(
    wheel: &Profile,
    rail: &Profile,
    track: &TrackGauge,
    wheelset: &WheelsetDims,
    pose: &WheelsetPose,
) -> Result<WheelsetContacts, GeometryError> {
    Ok(ContactGeometry::new(wheel, rail, track, wheelset)?.search(pose))
}
