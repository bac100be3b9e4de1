//! The semi-Hertzian (non-elliptic) patches of one wheel and their forces: the undeformed
//! separation sampled across the wheel's contact points, cut into patches by
//! [`crate::contact::normal::semi_hertz`], each evaluated with the creepages of its own strips.
//!
//! Sampling. From each penetrating contact point of the search (every rigid-overlap span holds
//! a local minimum of the separation, which the search reports) the separation is stepped
//! outwards along the wheel profile every [`COARSE_SPACING`] until it opens, at most
//! [`WINDOW`] far; points whose steps meet share one span. The span ends where the overlap
//! does, g = 0 located between the last overlapping and the first open station, so that it
//! moves with the pose continuously and not in coarse steps. Each span is then resampled with
//! the chosen number of strips from one end to the other. The strip coordinate η is the arc
//! length along the wheel profile,
//! the strip's longitudinal radius R = r√(1 + z′²) (Meusnier), its interpenetration the negative
//! separation along the wheel normal ([`ContactGeometry::separation`]).
//!
//! Forces. Each patch takes its frame, reference speed and normal direction from the search's
//! contact point nearest to its deepest strip. Every strip gets the slip of its own wheel point
//! P_j, w_j = w_ref + Ω × (P_j − P_ref), so the longitudinal creepage follows the rolling radius
//! across a wide patch: ξ_j, η_j are w_j along the reference frame's x, y over the strip's own
//! V_ref (of its rolling radius), φ_j = Ω·n_j/V_ref with the strip's own normal n_j; the strips'
//! forces are summed in the reference frame (the frames of the strips differ by their
//! contact-angle difference, neglected). The creep law sees the
//! strips through [`StripPatch`]: FASTSIM strip by strip, Polach and Kalker's linear law on the
//! equivalent ellipse. The spin moment is taken about the deepest strip.

use nalgebra::Vector3;

use crate::contact::geometry::{
    ContactGeometry, ContactPoint, GeometryError, SeparationSample, Side, WheelContacts,
    WheelsetPose,
};
use crate::contact::kinematics::{angular_velocity, ContactKinematics};
use crate::contact::normal::semi_hertz::{
    patches, PatchStrip, SemiHertzError, SemiHertzPatch, SeparationStrip,
};
use crate::contact::normal::Material;
use crate::contact::patch::{TrackWrench, WheelsetContactModel};
use crate::contact::tangential::creepage::reference_speed;
use crate::contact::tangential::{ContactPatch, CreepForces, Creepage, StripPatch};

/// Step along the wheel profile from a contact point to the edge of its rigid overlap (m).
pub const COARSE_SPACING: f64 = 1e-3;
/// Farthest a rigid overlap is followed from its contact point on the wheel profile (m).
pub const WINDOW: f64 = 0.04;

/// Relative tolerance of a vertical balance with semi-Hertzian forces: the strips move with the
/// pose, so N is smooth only to about 1e−7 of itself.
pub const LOAD_TOLERANCE: f64 = 1e-6;

/// One semi-Hertzian patch of a wheel with the samples its strips come from.
#[derive(Debug, Clone, PartialEq)]
pub struct WheelPatch {
    /// The patch; `strips[k].source` indexes `samples`.
    pub patch: SemiHertzPatch,
    /// The separation samples of the span the patch lies in.
    pub samples: Vec<SeparationSample>,
    /// The search's contact point nearest to the deepest strip (frame and kinematics).
    pub reference: ContactPoint,
}

impl WheelPatch {
    /// Wheel profile y of the patch's lateral edges, interpolated between strips (m).
    pub fn wheel_y_extent(&self) -> (f64, f64) {
        let strips = &self.patch.strips;
        let (Some(first), Some(last)) = (strips.first(), strips.last()) else {
            return (self.reference.wheel_y, self.reference.wheel_y);
        };
        let at = |strip: &PatchStrip, eta: f64| {
            let s = &self.samples[strip.source];
            s.wheel_y + (eta - strip.lateral) / s.slope.hypot(1.0)
        };
        (
            at(first, self.patch.extent.0),
            at(last, self.patch.extent.1),
        )
    }

    /// Rolling radius of the patch, the strips' radii weighted with their normal forces,
    /// Σ N_j r_j / Σ N_j with N_j = w_j p_j πa_j/2 (m).
    pub fn rolling_radius(&self) -> f64 {
        let (mut sum, mut weighted) = (0.0, 0.0);
        for s in &self.patch.strips {
            let n = s.width * s.peak_pressure * s.half_length;
            sum += n;
            weighted += n * self.samples[s.source].rolling_radius;
        }
        if sum > 0.0 {
            weighted / sum
        } else {
            self.reference.rolling_radius
        }
    }

    /// The normal force strip by strip, each strip's N_j = w_j p_j πa_j/2 along its own rail
    /// normal n_j = (0, ∓sin γ_j, cos γ_j) at its own wheel point P_j: Σ N_j n_j and
    /// Σ (P_j − C) × N_j n_j about `centre`, track axes (N, N·m). Across a conformal patch the
    /// contact angle turns, so this differs from N along the reference normal.
    pub fn normal_wrench(&self, centre: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let sign = self.reference.side.sign();
        let (mut force, mut moment) = (Vector3::zeros(), Vector3::zeros());
        for s in &self.patch.strips {
            let sample = &self.samples[s.source];
            let n = s.width * s.peak_pressure * 0.5 * std::f64::consts::PI * s.half_length;
            let (sin, cos) = sample.contact_angle.sin_cos();
            let f = Vector3::new(0.0, -sign * sin, cos) * n;
            force += f;
            moment += (Vector3::from(sample.position) - centre).cross(&f);
        }
        (force, moment)
    }

    /// Wheel profile y of the deepest strip (m).
    pub fn deepest_wheel_y(&self) -> f64 {
        self.deepest_sample()
            .map_or(self.reference.wheel_y, |s| s.wheel_y)
    }

    /// The separation sample of the deepest strip, `None` for a patch without strips.
    pub fn deepest_sample(&self) -> Option<&SeparationSample> {
        let strip = self.patch.strips.get(self.patch.deepest)?;
        self.samples.get(strip.source)
    }
}

/// Strips of `samples` (increasing wheel y): arc-length η, width, h = −separation, R = r√(1 + z′²).
fn strips_of(samples: &[SeparationSample]) -> Vec<SeparationStrip> {
    let mut eta = 0.0;
    let n = samples.len();
    samples
        .iter()
        .enumerate()
        .map(|(i, s)| {
            let arc = s.slope.hypot(1.0);
            if i > 0 {
                let prev = &samples[i - 1];
                eta += (s.wheel_y - prev.wheel_y) * 0.5 * (arc + prev.slope.hypot(1.0));
            }
            let spacing = match (i.checked_sub(1), (i + 1 < n).then_some(i + 1)) {
                (Some(a), Some(b)) => 0.5 * (samples[b].wheel_y - samples[a].wheel_y),
                (Some(a), None) => s.wheel_y - samples[a].wheel_y,
                (None, Some(b)) => samples[b].wheel_y - s.wheel_y,
                (None, None) => 0.0,
            };
            SeparationStrip {
                lateral: eta,
                width: spacing * arc,
                interpenetration: -s.separation,
                rolling_radius: s.rolling_radius * arc,
            }
        })
        .collect()
}

/// The semi-Hertzian patches of `side`'s wheel in `pose`, whose contact points (of
/// [`ContactGeometry::search`]) are `contacts`, with `strips` strips per rigid-overlap span;
/// none when no point penetrates.
pub fn wheel_patches(
    geometry: &ContactGeometry,
    pose: &WheelsetPose,
    side: Side,
    contacts: &WheelContacts,
    strips: usize,
    material: &Material,
) -> Result<Vec<WheelPatch>, SemiHertzError> {
    let mut out = Vec::new();
    let separation = geometry.separation_along(pose, side);
    let gap = |y: f64| separation(y).separation;
    let open = |g: f64| g.is_nan() || g >= 0.0;
    let steps = (WINDOW / COARSE_SPACING) as usize;
    // Wheel profile y of the open stations bounding each span, in order.
    let mut spans: Vec<(f64, f64)> = Vec::new();
    for point in contacts.iter().filter(|p| p.penetration > 0.0) {
        let y = point.wheel_y;
        if spans.iter().any(|&(lo, hi)| lo < y && y < hi) {
            continue;
        }
        let edge = |direction: f64| {
            let mut inside = (y, -point.penetration);
            for k in 1..=steps {
                let s = y + direction * k as f64 * COARSE_SPACING;
                let g = gap(s);
                if open(g) {
                    return overlap_edge(&gap, inside, (s, g));
                }
                inside = (s, g);
            }
            y + direction * WINDOW
        };
        let (lo, hi) = (edge(-1.0), edge(1.0));
        spans.retain(|&(a, b)| b <= lo || a >= hi);
        spans.push((lo, hi));
    }
    spans.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (from, to) in spans {
        let samples = geometry.separation(pose, side, from, to, strips);
        for patch in patches(&strips_of(&samples), material)? {
            let Some(deep) = patch.strips.get(patch.deepest) else {
                continue;
            };
            let deep_y = samples[deep.source].wheel_y;
            let nearest = contacts.iter().min_by(|a, b| {
                (a.wheel_y - deep_y)
                    .abs()
                    .total_cmp(&(b.wheel_y - deep_y).abs())
            });
            if let Some(reference) = nearest {
                out.push(WheelPatch {
                    patch,
                    samples: samples.clone(),
                    reference: *reference,
                });
            }
        }
    }
    Ok(out)
}

/// Iterations locating the edge of a rigid overlap between two coarse stations.
const EDGE_ITERATIONS: usize = 30;
/// Width to which the edge of a rigid overlap is located (m).
const EDGE_TOLERANCE: f64 = 1e-8;

/// Wheel profile y where the rigid overlap ends, g(y) = 0, between the station `inside`
/// (y, g < 0) and the open station `outside` (y, g ≥ 0, or no rail below: g infinite or NaN),
/// by regula falsi (Illinois) where both gaps are finite and by bisection otherwise; so the
/// patch's sampled span moves with the pose as smoothly as the separation does, not in
/// coarse steps.
fn overlap_edge(gap: &impl Fn(f64) -> f64, inside: (f64, f64), outside: (f64, f64)) -> f64 {
    let ((mut a, mut ga), (mut b, mut gb)) = (inside, outside);
    let mut kept = 0;
    for _ in 0..EDGE_ITERATIONS {
        if (b - a).abs() < EDGE_TOLERANCE {
            break;
        }
        let s = if gb.is_finite() {
            (a * gb - b * ga) / (gb - ga)
        } else {
            0.5 * (a + b)
        };
        let g = gap(s);
        if g.is_nan() || g >= 0.0 {
            (b, gb) = (s, g);
            // The same end kept twice: halve its weight (Illinois).
            kept = if kept < 0 { -2 } else { -1 };
            if kept == -2 {
                ga *= 0.5;
            }
        } else {
            (a, ga) = (s, g);
            kept = if kept > 0 { 2 } else { 1 };
            if kept == 2 && gb.is_finite() {
                gb *= 0.5;
            }
        }
    }
    b
}

/// Why the semi-Hertzian patches of a wheelset cannot be found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NonEllipticError {
    /// The contact geometry failed (search, rigid contact or the vertical balance).
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    /// A patch could not be computed.
    #[error(transparent)]
    SemiHertz(#[from] SemiHertzError),
}

/// The semi-Hertzian patches of both wheels (left, right) in `pose`, `strips` per span.
pub fn wheelset_patches(
    geometry: &ContactGeometry,
    pose: &WheelsetPose,
    strips: usize,
    material: &Material,
) -> Result<[Vec<WheelPatch>; 2], SemiHertzError> {
    let contacts = geometry.search(pose);
    Ok([
        wheel_patches(geometry, pose, Side::Left, &contacts.left, strips, material)?,
        wheel_patches(
            geometry,
            pose,
            Side::Right,
            &contacts.right,
            strips,
            material,
        )?,
    ])
}

/// Vertical component of a patch's normal force, N cos δ with δ the reference contact angle (N).
pub fn normal_vertical(patch: &WheelPatch) -> f64 {
    patch.patch.normal_force * patch.reference.contact_angle.cos()
}

/// A semi-Hertzian patch evaluated.
#[derive(Debug, Clone, PartialEq)]
pub struct NonEllipticEvaluation {
    /// Kinematics at the reference contact point.
    pub kinematics: ContactKinematics,
    /// Normal force (N).
    pub normal_force: f64,
    /// Equivalent ellipse (same area and lateral extent): semi-axes a, b (m).
    pub equivalent: (f64, f64),
    /// Creep forces in the reference contact frame (N, N, N·m).
    pub creep_forces: CreepForces,
    /// The same forces and the normal force in track axes.
    pub wrench: TrackWrench,
}

/// A semi-Hertzian patch as a creep law sees it: the reference kinematics, the strips in the
/// reference contact frame (y from the deepest strip), their creepages and the equivalent
/// ellipse carrying the normal force.
#[derive(Debug, Clone, PartialEq)]
pub struct PatchStrips {
    /// Kinematics at the reference contact point.
    pub kinematics: ContactKinematics,
    /// The strips; `lateral` is the contact-frame y from the deepest strip (m).
    pub strips: Vec<PatchStrip>,
    /// Creepages of each strip (-, -, 1/m).
    pub creepages: Vec<Creepage>,
    /// Equivalent ellipse (same area and width) carrying the normal force.
    pub equivalent: ContactPatch,
}

impl PatchStrips {
    /// The strips borrowed as a creep law takes them.
    pub fn as_strip_patch(&self) -> StripPatch<'_> {
        StripPatch {
            strips: &self.strips,
            creepages: &self.creepages,
            equivalent: self.equivalent,
        }
    }
}

impl WheelsetContactModel<'_> {
    /// The strips of a semi-Hertzian patch with their creepages: strip j gets the slip
    /// w_j = w_ref + Ω × (P_j − P_ref) and ξ_j, η_j = w_j·x, w_j·y over its own V_ref,
    /// φ_j = Ω·n_j/V_ref (-, -, 1/m).
    pub fn patch_strips(&self, patch: &WheelPatch) -> PatchStrips {
        let kinematics = ContactKinematics::at(
            &patch.reference,
            &self.pose,
            self.nominal_radius,
            &self.velocity,
            self.regularisation_speed,
        );
        let sign = patch.reference.side.sign();
        let centre = patch
            .patch
            .strips
            .get(patch.patch.deepest)
            .map_or(0.0, |s| s.lateral);
        let omega = angular_velocity(&self.pose, &self.velocity);
        let reference = Vector3::from(patch.reference.position);
        let frame = &kinematics.frame;
        let (strips, creepages): (Vec<PatchStrip>, Vec<Creepage>) = patch
            .patch
            .strips
            .iter()
            .map(|s| {
                let sample = &patch.samples[s.source];
                let slip = kinematics.slip_velocity
                    + omega.cross(&(Vector3::from(sample.position) - reference));
                let (sin, cos) = sample.contact_angle.sin_cos();
                let normal = Vector3::new(0.0, -sign * sin, cos);
                let v_ref = reference_speed(
                    self.velocity.forward,
                    self.velocity.rolling * sample.rolling_radius,
                    self.regularisation_speed,
                );
                let creepage = Creepage::from_contact_velocities(
                    slip.dot(&frame.x),
                    slip.dot(&frame.y),
                    omega.dot(&normal),
                    v_ref,
                );
                let strip = PatchStrip {
                    lateral: sign * (s.lateral - centre),
                    ..*s
                };
                (strip, creepage)
            })
            .unzip();
        let normal_force = patch.patch.normal_force;
        let (a, b) = patch.patch.equivalent_ellipse();
        PatchStrips {
            kinematics,
            strips,
            creepages,
            equivalent: ContactPatch { a, b, normal_force },
        }
    }

    /// Evaluates a semi-Hertzian patch: creepages per strip ([`Self::patch_strips`]), then the
    /// law's [`crate::contact::tangential::CreepForceLaw::strip_forces`] (N, N, N·m). A patch
    /// of a blend of two lobe combinations (share w < 1, its pressures scaled by w) gets w
    /// times the forces of its whole pressure, F = w·F(p/w), so that the blend's creep forces
    /// are the weighted mean of the two combinations' and not those of patches saturating
    /// under a fraction of their load.
    pub fn evaluate_non_elliptic(&self, patch: &WheelPatch) -> NonEllipticEvaluation {
        let mut strips = self.patch_strips(patch);
        let share = patch.patch.share;
        let normal_force = strips.equivalent.normal_force;
        if share < 1.0 {
            for s in strips.strips.iter_mut() {
                s.peak_pressure /= share;
            }
            strips.equivalent.normal_force /= share;
        }
        let whole = self
            .law
            .strip_forces(&strips.as_strip_patch(), strips.kinematics.reference_speed);
        let creep_forces = CreepForces {
            fx: share * whole.fx,
            fy: share * whole.fy,
            mz: share * whole.mz,
        };
        let (fx, fy, mz) = (creep_forces.fx, creep_forces.fy, creep_forces.mz);
        let frame = &strips.kinematics.frame;
        let wrench = TrackWrench {
            creep_force: frame.to_track(&Vector3::new(fx, fy, 0.0)),
            force: frame.to_track(&Vector3::new(fx, fy, normal_force)),
            moment: frame.to_track(&Vector3::new(0.0, 0.0, mz)),
        };
        NonEllipticEvaluation {
            kinematics: strips.kinematics,
            normal_force,
            equivalent: (strips.equivalent.a, strips.equivalent.b),
            creep_forces,
            wrench,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::geometry::WheelLoads;
    use crate::contact::kinematics::WheelsetVelocity;
    use crate::contact::normal::HertzEllipse;
    use crate::contact::patch::PatchLoad;
    use crate::contact::profile::{s1002, uic60, Profile, S1002Params, TrackGauge, WheelsetDims};
    use crate::contact::tangential::exact::ExactTangential;
    use crate::contact::tangential::fastsim::{Fastsim, TractionBound};

    const MU: f64 = 0.3;
    const STRIPS: usize = crate::contact::normal::choice::DEFAULT_SEMI_HERTZ_STRIPS;
    const LAW: Fastsim = Fastsim {
        material: Material::steel(),
        friction_coefficient: MU,
        grid_x: 30,
        grid_y: 30,
        bound: TractionBound::Elliptic,
    };

    fn profiles() -> (Profile, Profile) {
        (
            s1002::wheel(&S1002Params::default()).unwrap(),
            uic60::rail(),
        )
    }

    /// Pose carrying 10 kN per wheel with Hertz contact at `lateral`, and its contacts.
    fn loaded(g: &ContactGeometry, lateral: f64) -> (WheelsetPose, WheelContacts) {
        let loads = WheelLoads {
            left: 10e3,
            right: 10e3,
        };
        let eq = g
            .vertical_equilibrium(lateral, 0.0, loads, &Material::steel())
            .unwrap();
        (eq.pose, eq.contacts.left)
    }

    /// Pose carrying 10 kN per wheel with semi-Hertzian contact at `lateral`, and its patches.
    fn semi_loaded(g: &ContactGeometry, lateral: f64) -> (WheelsetPose, [Vec<WheelPatch>; 2]) {
        let loads = WheelLoads {
            left: 10e3,
            right: 10e3,
        };
        let steel = Material::steel();
        let pose = g
            .balance_vertical(loaded(g, lateral).0, loads, LOAD_TOLERANCE, |pose| {
                let [l, r] = wheelset_patches(g, pose, STRIPS, &steel)?;
                Ok::<_, NonEllipticError>((
                    l.iter().map(normal_vertical).sum(),
                    r.iter().map(normal_vertical).sum(),
                ))
            })
            .unwrap();
        (pose, wheelset_patches(g, &pose, STRIPS, &steel).unwrap())
    }

    /// The wheelset in `pose` at 2 m/s rolling freely on radius `rolling`.
    fn model(pose: WheelsetPose, rolling: f64) -> WheelsetContactModel<'static> {
        let r0 = WheelsetDims::default().nominal_rolling_radius;
        WheelsetContactModel {
            pose,
            nominal_radius: r0,
            velocity: WheelsetVelocity {
                forward: 2.0,
                rolling: 2.0 / rolling,
                ..WheelsetVelocity::default()
            },
            regularisation_speed: 0.1,
            material: Material::steel(),
            law: &LAW,
        }
    }

    #[test]
    fn the_overlap_edge_is_the_separations_zero_between_its_stations() {
        // g(y) = y² − 1 mm²: the overlap ends at 1 mm, found from stations 0.4 mm and 1.4 mm.
        let gap = |y: f64| y * y - 1e-6;
        let edge = overlap_edge(&gap, (0.4e-3, gap(0.4e-3)), (1.4e-3, gap(1.4e-3)));
        assert!((edge - 1e-3).abs() < EDGE_TOLERANCE, "{edge}");
        assert!(gap(edge) >= 0.0);
        // No rail below the outer station: bisection to the same edge.
        let cut = |y: f64| if y > 1.2e-3 { f64::INFINITY } else { gap(y) };
        let edge = overlap_edge(&cut, (0.4e-3, cut(0.4e-3)), (1.4e-3, f64::INFINITY));
        assert!((edge - 1e-3).abs() < EDGE_TOLERANCE, "{edge}");
    }

    #[test]
    fn two_tread_points_of_the_centred_wheelset_are_one_patch_whose_strips_cancel_when_linear() {
        // Pure rolling of the patch: ω = V/r with r its load-weighted rolling radius. In the
        // linear limit (no saturation, μ = 10) the strips' opposite longitudinal forces cancel
        // to 1e-4 of μN; at μ = 0.3 the lightly loaded strips of the shallow lobe and the neck
        // slide partly and the net is 2.2 % of μN (FASTSIM's partial slip), above the 1 % that
        // issue 8 asks; the exact reference nets +1.25 % here (see
        // fastsim_strips_on_the_combined_patch_against_the_exact_reference).
        let (w, r) = profiles();
        let g =
            ContactGeometry::new(&w, &r, &TrackGauge::default(), &WheelsetDims::default()).unwrap();
        let (pose, [found, _]) = semi_loaded(&g, 0.0);
        let contacts = g.search(&pose).left;
        assert_eq!(
            contacts.len(),
            2,
            "the built-in pair has two tread points here"
        );
        assert_eq!(found.len(), 1, "{found:?}");
        let p = &found[0];
        let (lo, hi) = p.wheel_y_extent();
        // The patch spans both points (their wheel y −7.7 and 3.3 mm).
        for c in contacts.iter() {
            assert!(
                c.wheel_y > lo && c.wheel_y < hi,
                "{} outside {lo}..{hi}",
                c.wheel_y
            );
        }
        let rolling = p.rolling_radius();
        let e = model(pose, rolling).evaluate_non_elliptic(p);
        let hertz_net: f64 = contacts
            .iter()
            .map(|c| model(pose, rolling).evaluate(c, None))
            .filter_map(|e| match e.load {
                crate::contact::patch::PatchLoad::Loaded(l) => Some(l.creep_forces.fx),
                _ => None,
            })
            .sum();
        eprintln!(
            "patch {:.2}..{:.2} mm, r {:.3} mm, N {:.0} N, p_max {:.0} MPa, a_max {:.2} mm, Fx {:.1} N \
             (two Hertz ellipses: {hertz_net:.1} N), Fy {:.1} N",
            lo * 1e3,
            hi * 1e3,
            rolling * 1e3,
            e.normal_force,
            p.patch.max_pressure * 1e-6,
            p.patch.max_half_length() * 1e3,
            e.creep_forces.fx,
            e.creep_forces.fy
        );
        assert!(
            e.creep_forces.fx.abs() < 0.03 * MU * e.normal_force,
            "net Fx {} N against μN {} N",
            e.creep_forces.fx,
            MU * e.normal_force
        );
        let mut linear = LAW;
        linear.friction_coefficient = 10.0;
        let mut unsaturated = model(pose, rolling);
        unsaturated.law = &linear;
        let fx = unsaturated.evaluate_non_elliptic(p).creep_forces.fx;
        assert!(
            fx.abs() < 0.01 * MU * e.normal_force,
            "linear net Fx {fx} N"
        );
    }

    #[test]
    fn flange_root_and_tread_contacts_stay_separate_patches() {
        // S1002 on UIC60 inclined 1:20, y = 6 mm, 50 kN: the left wheel touches at its flange
        // root (23°), the inner tread and the tread, 14 and 22 mm apart, each with its own
        // rigid overlap: three patches, each around one contact point.
        let (w, r) = profiles();
        let track = TrackGauge {
            inclination: crate::contact::profile::Inclination::OneIn20,
            ..TrackGauge::default()
        };
        let g = ContactGeometry::new(&w, &r, &track, &WheelsetDims::default()).unwrap();
        let loads = WheelLoads {
            left: 50e3,
            right: 50e3,
        };
        let eq = g
            .vertical_equilibrium(0.006, 0.0, loads, &Material::steel())
            .unwrap();
        let contacts = eq.contacts.left;
        assert_eq!(contacts.len(), 3);
        let found = wheel_patches(
            &g,
            &eq.pose,
            Side::Left,
            &contacts,
            STRIPS,
            &Material::steel(),
        )
        .unwrap();
        assert_eq!(found.len(), 3);
        for (p, c) in found.iter().zip(contacts.iter()) {
            let (lo, hi) = p.wheel_y_extent();
            assert!(
                lo < c.wheel_y && c.wheel_y < hi,
                "{} outside {lo}..{hi}",
                c.wheel_y
            );
            assert_eq!(p.reference.wheel_y, c.wheel_y);
        }
        assert!(contacts.iter().next().unwrap().contact_angle > 0.35);
    }

    #[test]
    fn a_single_tread_contact_agrees_with_hertz_within_3_percent() {
        let (w, r) = profiles();
        let g =
            ContactGeometry::new(&w, &r, &TrackGauge::default(), &WheelsetDims::default()).unwrap();
        for lateral in [-0.003, 0.002] {
            let (pose, contacts) = loaded(&g, lateral);
            assert_eq!(contacts.len(), 1, "at {lateral}");
            let c = contacts.iter().next().unwrap();
            let (n, _) = c.hertz_force(&Material::steel()).unwrap();
            let (ca, cb) = c.curvatures.relative();
            let h = HertzEllipse::from_curvatures(ca, cb, n, &Material::steel()).unwrap();
            let found = wheel_patches(&g, &pose, Side::Left, &contacts, STRIPS, &Material::steel())
                .unwrap();
            assert_eq!(found.len(), 1);
            let p = &found[0].patch;
            let (lo, hi) = p.extent;
            for (name, got, want) in [
                ("a", p.max_half_length(), h.a),
                ("b", 0.5 * (hi - lo), h.b),
                ("p_max", p.max_pressure, h.max_pressure),
                ("N", p.normal_force, n),
            ] {
                let err = got / want - 1.0;
                eprintln!(
                    "y {lateral}: {name} {got:.4e} Hertz {want:.4e} ({:+.2} %)",
                    100.0 * err
                );
                assert!(
                    err.abs() < 0.03,
                    "y {lateral}: {name} {got} against Hertz {want}"
                );
            }
        }
    }

    /// The combined left patch of the centred wheelset carrying 10 kN (semi-Hertzian balance).
    fn centred_patch(g: &ContactGeometry) -> (WheelsetPose, WheelPatch) {
        let (pose, [mut found, _]) = semi_loaded(g, 0.0);
        assert_eq!(found.len(), 1, "{found:?}");
        (pose, found.remove(0))
    }

    /// Exact forces on the combined patch rolling freely on `rolling`, on a `grid` (x, y) grid.
    fn exact_on_patch(
        pose: WheelsetPose,
        p: &WheelPatch,
        rolling: f64,
        grid: (usize, usize),
    ) -> CreepForces {
        let strips = model(pose, rolling).patch_strips(p);
        ExactTangential::new(Material::steel(), MU, grid.0, grid.1)
            .solve_strips(&strips.as_strip_patch())
            .unwrap()
            .forces
    }

    /// FASTSIM strip by strip on the combined patch rolling freely on `rolling`.
    fn fastsim_on_patch(pose: WheelsetPose, p: &WheelPatch, rolling: f64) -> CreepForces {
        model(pose, rolling).evaluate_non_elliptic(p).creep_forces
    }

    /// Net Fx of the Hertz contacts at the Hertz balance, rolling on `rolling`: FASTSIM, and
    /// exact on a `grid` × `grid` ellipse, with their normal forces.
    fn hertz_net(g: &ContactGeometry, rolling: f64, grid: usize) -> (f64, f64, Vec<f64>) {
        let (pose, contacts) = loaded(g, 0.0);
        let exact = ExactTangential::new(Material::steel(), MU, grid, grid);
        let (mut fastsim, mut reference, mut loads) = (0.0, 0.0, Vec::new());
        for c in contacts.iter() {
            let e = model(pose, rolling).evaluate(c, None);
            if let PatchLoad::Loaded(l) = e.load {
                fastsim += l.creep_forces.fx;
                let ellipse = ContactPatch::from_ellipse(&l.ellipse, l.normal_force);
                reference += exact
                    .solve(&ellipse, &e.kinematics.creepage)
                    .unwrap()
                    .forces
                    .fx;
                loads.push(l.normal_force);
            }
        }
        (fastsim, reference, loads)
    }

    /// Radius of free rolling at which `net(r)` vanishes, by the secant method from `r1`, `r2`
    /// to |net| < `tolerance` (m).
    fn free_rolling_radius(
        mut net: impl FnMut(f64) -> f64,
        (mut r1, mut r2): (f64, f64),
        tolerance: f64,
    ) -> f64 {
        let (mut f1, mut f2) = (net(r1), net(r2));
        for _ in 0..8 {
            if f2.abs() < tolerance {
                break;
            }
            let r = r2 - f2 * (r2 - r1) / (f2 - f1);
            (r1, f1) = (r2, f2);
            (r2, f2) = (r, net(r));
        }
        r2
    }

    #[test]
    fn fastsim_strips_on_the_combined_patch_against_the_exact_reference() {
        // The centred two-point wheel rolling on its load-weighted radius, exact on 12 × (one
        // column per strip). Measured (exact_net_force_on_the_combined_patch_table): exact Fx
        // +33.4 N on this grid, +37.4 to +38.1 N (1.24–1.27 % of μN) on 24–48 × 84 and
        // 32 × 168, so this grid is 0.16 % of μN low; FASTSIM −65.2 N, below the exact by
        // 3.28 % of μN here and 3.44 % converged. Fy: FASTSIM 265.0 N, exact 214.6 N here,
        // 216.9–218.0 N converged (FASTSIM 22–23.5 % high: the spin of the wide patch).
        let (w, r) = profiles();
        let g =
            ContactGeometry::new(&w, &r, &TrackGauge::default(), &WheelsetDims::default()).unwrap();
        let (pose, p) = centred_patch(&g);
        let rolling = p.rolling_radius();
        let mu_n = MU * p.patch.normal_force;
        let fastsim = fastsim_on_patch(pose, &p, rolling);
        let exact = exact_on_patch(pose, &p, rolling, (12, p.patch.strips.len()));
        // Even the exact solution nets more than issue 8's 1 % of μN at this radius.
        let net = exact.fx / mu_n;
        assert!(
            net > 0.010 && net < 0.014,
            "exact net Fx {:.3} % of μN",
            100.0 * net
        );
        // FASTSIM's strips against it: 3.3–3.45 % of μN apart, grid error 0.16 %.
        let gap = (fastsim.fx - exact.fx) / mu_n;
        assert!(
            gap.abs() < 0.036,
            "FASTSIM {} N against exact {} N: {:.3} % of μN",
            fastsim.fx,
            exact.fx,
            100.0 * gap
        );
        let lateral = fastsim.fy / exact.fy - 1.0;
        assert!(
            lateral.abs() < 0.25,
            "Fy: FASTSIM {} N against exact {} N",
            fastsim.fy,
            exact.fy
        );
    }

    /// Measurement of issue 8's check on the combined patch: exact against FASTSIM against two
    /// Hertz ellipses, rolling on the patch's load-weighted radius and on r0, with a grid
    /// study (δx = 2a_max/n_x; one grid column per strip, or two), and the radii of free
    /// rolling where the exact and FASTSIM net Fx vanish. Three to six minutes in release;
    /// `cargo test -p tractive --release --lib exact_net -- --ignored --nocapture`. Measured
    /// (Fx, N): load-weighted FASTSIM −65.2, exact 12/24/32/48 × 84 +33.4/+37.5/+37.4/+38.1,
    /// 32 × 168 +37.2, Hertz ellipses FASTSIM −23.9, exact 20 × 20 +3.2; r0 FASTSIM −466.8,
    /// exact −312.2/−300.6/−299.1/−296.1, 32 × 168 −299.6, Hertz FASTSIM −343.6, exact −314.0;
    /// exact free rolling at r_w + 5.4 µm, FASTSIM's at r_w − 7.7 µm. Halving the columns
    /// (32 × 42, every other strip) moves Fx by 20 N: the grid needs a column per strip.
    #[test]
    #[ignore]
    fn exact_net_force_on_the_combined_patch_table() {
        let (w, r) = profiles();
        let g =
            ContactGeometry::new(&w, &r, &TrackGauge::default(), &WheelsetDims::default()).unwrap();
        let (pose, p) = centred_patch(&g);
        let weighted = p.rolling_radius();
        let r0 = WheelsetDims::default().nominal_rolling_radius;
        let n = p.patch.normal_force;
        let columns = p.patch.strips.len();
        eprintln!(
            "N {n:.1} N, μN {:.1} N, a_max {:.3} mm, width {:.2} mm, {columns} strips, r_w {:.4} mm, r0 {:.4} mm",
            MU * n,
            p.patch.max_half_length() * 1e3,
            (p.patch.extent.1 - p.patch.extent.0) * 1e3,
            weighted * 1e3,
            r0 * 1e3
        );
        for (name, rolling) in [("load-weighted", weighted), ("nominal r0", r0)] {
            let f = fastsim_on_patch(pose, &p, rolling);
            eprintln!(
                "{name}: FASTSIM strips Fx {:+.2} N ({:+.3} % μN) Fy {:+.2} N",
                f.fx,
                100.0 * f.fx / (MU * n),
                f.fy
            );
            for grid in [(12, columns), (24, columns), (32, columns)] {
                let t = std::time::Instant::now();
                let e = exact_on_patch(pose, &p, rolling, grid);
                eprintln!(
                    "{name}: exact {:>2} × {:>3}: Fx {:+.2} N ({:+.3} % μN) Fy {:+.2} N Mz {:+.4} N·m ({:.1} s)",
                    grid.0,
                    grid.1,
                    e.fx,
                    100.0 * e.fx / (MU * n),
                    e.fy,
                    e.mz,
                    t.elapsed().as_secs_f64()
                );
            }
            for grid in [10, 20] {
                let (fastsim, exact, loads) = hertz_net(&g, rolling, grid);
                eprintln!(
                    "{name}: two Hertz ellipses ({loads:.0?} N): FASTSIM Fx {fastsim:+.2} N, exact {grid} × {grid} Fx {exact:+.2} N"
                );
            }
        }
        let exact_free = free_rolling_radius(
            |rolling| exact_on_patch(pose, &p, rolling, (24, columns)).fx,
            (weighted, r0),
            0.3,
        );
        let fastsim_free = free_rolling_radius(
            |rolling| fastsim_on_patch(pose, &p, rolling).fx,
            (weighted, r0),
            1e-3,
        );
        let at = exact_on_patch(pose, &p, exact_free, (24, columns));
        eprintln!(
            "free rolling: exact (24 × {columns}) r {:.4} mm (r_w {:+.2} µm), Fx {:+.2} N, Fy {:+.2} N; \
             FASTSIM r {:.4} mm (r_w {:+.2} µm)",
            exact_free * 1e3,
            (exact_free - weighted) * 1e6,
            at.fx,
            at.fy,
            fastsim_free * 1e3,
            (fastsim_free - weighted) * 1e6
        );
    }
}
