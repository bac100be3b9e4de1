//! Contact tables over the lateral displacement (zero yaw, rigid contact) and the wheelset
//! geometry functions derived from them.

use crate::contact::profile::{Profile, TrackGauge, WheelsetDims};

use super::contact_point::{
    PrincipalCurvatures, Side, WheelContacts, WheelsetContacts, WheelsetPose,
};
use super::layout::GeometryError;
use super::rigid::active;
use super::search::ContactGeometry;

/// Rigid-contact geometry of the wheelset at one lateral displacement, interpolated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TableSample {
    /// Lateral displacement (m).
    pub lateral: f64,
    /// Vertical position of the axle centre (m).
    pub vertical: f64,
    /// Roll angle keeping both wheels on their rails (rad).
    pub roll: f64,
    /// Rolling radii of the active (deepest) contacts, left and right (m).
    pub rolling_radius: [f64; 2],
    /// Contact angles of the active contacts, left and right (rad).
    pub contact_angle: [f64; 2],
    /// Track x of the active contact points, left and right (m): under yaw ψ each wheel centre
    /// moves by ∓e·sin ψ along x and its contact point leads or lags that centre.
    pub contact_x: [f64; 2],
    /// Track y of the active contact points, left and right (m).
    pub contact_y: [f64; 2],
    /// Wheel profile y of the active contacts, left and right (m).
    pub wheel_y: [f64; 2],
    /// Rail profile y of the active contacts, left and right (m).
    pub rail_y: [f64; 2],
    /// Principal curvatures at the active contacts, left and right (1/m).
    pub curvatures: [PrincipalCurvatures; 2],
}

impl TableSample {
    /// Rolling-radius difference Δr = r_left − r_right (m).
    pub fn rolling_radius_difference(&self) -> f64 {
        self.rolling_radius[0] - self.rolling_radius[1]
    }

    /// Contact-angle difference δ_left − δ_right (rad).
    pub fn contact_angle_difference(&self) -> f64 {
        self.contact_angle[0] - self.contact_angle[1]
    }

    pub(super) fn lerp(a: &Self, b: &Self, t: f64) -> Self {
        let f = |x: f64, y: f64| x + t * (y - x);
        let f2 = |x: [f64; 2], y: [f64; 2]| [f(x[0], y[0]), f(x[1], y[1])];
        Self {
            lateral: f(a.lateral, b.lateral),
            vertical: f(a.vertical, b.vertical),
            roll: f(a.roll, b.roll),
            rolling_radius: f2(a.rolling_radius, b.rolling_radius),
            contact_angle: f2(a.contact_angle, b.contact_angle),
            contact_x: f2(a.contact_x, b.contact_x),
            contact_y: f2(a.contact_y, b.contact_y),
            wheel_y: f2(a.wheel_y, b.wheel_y),
            rail_y: f2(a.rail_y, b.rail_y),
            curvatures: [0, 1].map(|k| {
                let (p, q) = (&a.curvatures[k], &b.curvatures[k]);
                PrincipalCurvatures {
                    wheel_rolling: f(p.wheel_rolling, q.wheel_rolling),
                    wheel_transverse: f(p.wheel_transverse, q.wheel_transverse),
                    rail_transverse: f(p.rail_transverse, q.rail_transverse),
                }
            }),
        }
    }
}

/// Steepest rise of the rigid pose's height (the axle centre's) with the lateral displacement
/// that rolling contact can give (-): a flange at γ lifts its wheel by tan γ and the axle centre
/// by half that, 1.4 at 70° and 1.9 at 75°; 5 is well beyond any flange.
pub const FOLD_SLOPE: f64 = 5.0;

/// Rigid-contact table over a uniform grid of lateral displacements at one yaw angle. Between grid
/// points every quantity is interpolated linearly, so a jump of the contact (tread to flange)
/// is resolved to one grid step.
#[derive(Debug, Clone)]
pub struct ContactTable {
    y_min: f64,
    step: f64,
    samples: Vec<TableSample>,
    contacts: Vec<WheelsetContacts>,
}

impl ContactTable {
    /// Builds the table from `y_min` to `y_max` (m) every `step` (m).
    pub fn build(
        wheel: &Profile,
        rail: &Profile,
        track: &TrackGauge,
        wheelset: &WheelsetDims,
        y_min: f64,
        y_max: f64,
        step: f64,
    ) -> Result<Self, GeometryError> {
        let geometry = ContactGeometry::new(wheel, rail, track, wheelset)?;
        Self::from_geometry(&geometry, y_min, y_max, step)
    }

    /// Builds the table with an already placed geometry (zero yaw).
    pub fn from_geometry(
        geometry: &ContactGeometry<'_>,
        y_min: f64,
        y_max: f64,
        step: f64,
    ) -> Result<Self, GeometryError> {
        Self::from_geometry_at_yaw(geometry, 0.0, y_min, y_max, step)
    }

    /// Builds the table at yaw angle `yaw` (rad) with an already placed geometry.
    pub fn from_geometry_at_yaw(
        geometry: &ContactGeometry<'_>,
        yaw: f64,
        y_min: f64,
        y_max: f64,
        step: f64,
    ) -> Result<Self, GeometryError> {
        if !(step.is_finite() && step > 0.0 && y_min.is_finite() && y_max > y_min) {
            return Err(GeometryError::Dimension {
                name: "table step or range",
                value: step,
            });
        }
        let n = ((y_max - y_min) / step).round() as usize;
        // March outwards from the grid point nearest zero, each solve starting from its neighbour.
        let centre = ((-y_min / step).round().max(0.0) as usize).min(n);
        let mut samples: Vec<Option<TableSample>> = vec![None; n + 1];
        let mut contacts = vec![WheelsetContacts::default(); n + 1];
        let mut solve =
            |i: usize, start: Option<(f64, f64)>| -> Result<(f64, f64), GeometryError> {
                let y = y_min + i as f64 * step;
                let (pose, c) = geometry.rigid_contact(y, yaw, start)?;
                samples[i] = Some(sample(&pose, &c, y)?);
                contacts[i] = c;
                Ok((pose.vertical, pose.roll))
            };
        let at_centre = solve(centre, None)?;
        let mut start = at_centre;
        for i in centre + 1..=n {
            start = solve(i, Some(start))?;
        }
        start = at_centre;
        for i in (0..centre).rev() {
            start = solve(i, Some(start))?;
        }
        Ok(Self {
            y_min,
            step,
            samples: samples.into_iter().flatten().collect(),
            contacts,
        })
    }

    /// Lateral range covered (m).
    pub fn range(&self) -> (f64, f64) {
        (
            self.y_min,
            self.y_min + (self.samples.len() - 1) as f64 * self.step,
        )
    }

    /// Grid samples, increasing lateral displacement.
    pub fn samples(&self) -> &[TableSample] {
        &self.samples
    }

    /// All contact points found at each grid sample (including non-touching local minima).
    pub fn contacts(&self) -> &[WheelsetContacts] {
        &self.contacts
    }

    /// The lateral displacements (m) nearest the centre on each side (below, above) at which the
    /// rigid contact folds: the height of the rigid pose rises between two grid points by more
    /// than [`FOLD_SLOPE`] times their spacing, as when the wheel's only overlap-free pose past
    /// a flange contact has the wheelset lifted onto its flange. Each is the outer grid point of
    /// the first such step from the centre; `None` on a side without a fold.
    pub fn folds(&self) -> (Option<f64>, Option<f64>) {
        let jumps = |a: &TableSample, b: &TableSample| {
            (b.vertical - a.vertical).abs() > FOLD_SLOPE * (b.lateral - a.lateral).abs()
        };
        let s = &self.samples;
        let above = s
            .windows(2)
            .find(|w| w[0].lateral >= 0.0 && jumps(&w[0], &w[1]))
            .map(|w| w[1].lateral);
        let below = s
            .windows(2)
            .rev()
            .find(|w| w[1].lateral <= 0.0 && jumps(&w[1], &w[0]))
            .map(|w| w[0].lateral);
        (below, above)
    }

    /// The lateral displacements (m) nearest the centre on each side (below, above) at which the
    /// wheel towards whose flange the wheelset has moved (the right one below, the left one
    /// above) has a second contact point within `gap` (m) of touching, towards its flange from
    /// the deepest point and leaning more steeply than it by more than `angle_step` (rad):
    /// where a loaded wheel begins to bear on its tread and its flange root at once, as the
    /// S1002 does on the UIC60. `None` on a side without one.
    pub fn second_contacts(&self, gap: f64, angle_step: f64) -> (Option<f64>, Option<f64>) {
        let second = |wheel: &WheelContacts| {
            wheel.deepest().is_some_and(|deepest| {
                wheel.iter().any(|p| {
                    p.wheel_y < deepest.wheel_y
                        && p.contact_angle - deepest.contact_angle > angle_step
                        && deepest.penetration - p.penetration < gap
                })
            })
        };
        let lateral = |i: usize| self.samples[i].lateral;
        let nodes = 0..self.samples.len();
        let above = nodes
            .clone()
            .filter(|&i| lateral(i) >= 0.0 && second(&self.contacts[i].left))
            .map(lateral)
            .reduce(f64::min);
        let below = nodes
            .filter(|&i| lateral(i) <= 0.0 && second(&self.contacts[i].right))
            .map(lateral)
            .reduce(f64::max);
        (below, above)
    }

    /// The interpolated sample at lateral displacement `y` (m), `None` outside the range.
    pub fn at(&self, y: f64) -> Option<TableSample> {
        let (lo, hi) = self.range();
        if !(lo..=hi).contains(&y) {
            return None;
        }
        let x = (y - self.y_min) / self.step;
        let i = (x.floor() as usize).min(self.samples.len() - 2);
        let t = x - i as f64;
        Some(TableSample::lerp(&self.samples[i], &self.samples[i + 1], t))
    }
}

fn sample(pose: &WheelsetPose, c: &WheelsetContacts, y: f64) -> Result<TableSample, GeometryError> {
    let (Some(l), Some(r)) = (active(c, Side::Left), active(c, Side::Right)) else {
        return Err(GeometryError::NoEquilibrium { lateral: y });
    };
    Ok(TableSample {
        lateral: y,
        vertical: pose.vertical,
        roll: pose.roll,
        rolling_radius: [l.rolling_radius, r.rolling_radius],
        contact_angle: [l.contact_angle, r.contact_angle],
        contact_x: [l.position[0], r.position[0]],
        contact_y: [l.position[1], r.position[1]],
        wheel_y: [l.wheel_y, r.wheel_y],
        rail_y: [l.rail_y, r.rail_y],
        curvatures: [l.curvatures, r.curvatures],
    })
}
