//! Semi-Hertzian normal contact by virtual penetration, strip by strip (Kik & Piotrowski 1996;
//! Piotrowski & Kik, VSD 46 (2008) 27), with the penetration factor and the longitudinal
//! curvature fitted to Hertz's ellipse as Ayasse & Chollet do in STRIPES (VSD 43 (2005) 161).
//!
//! # Input
//! Strips across the contact, side by side along the lateral coordinate η of the contact
//! surface, each with its width w, the undeformed interpenetration h(η) of wheel and rail at the
//! rigid approach (h > 0 overlap, h < 0 gap; the negative separation along the wheel normal) and
//! the wheel's longitudinal radius R(η), so that the separation along a strip is
//! f(x, η) = −h(η) + A(η)x², A = 1/(2R) (the rail is straight along x).
//!
//! # Method
//! 1. **Rigid-overlap spans.** The connected ranges of η with h > 0. The true contact area lies
//!    inside the rigid overlap (outside it the gap f + u_z is positive because the elastic
//!    displacement u_z of a compressive pressure is), so two spans can never be one patch; each
//!    span is one candidate patch ([`overlap_spans`]).
//! 2. **Penetration factor fitted to Hertz.** In a span of half-width w_r with the largest
//!    interpenetration δ, the lateral curvature is B = δ/w_r² (exact for a quadratic h) and the
//!    longitudinal one A = 1/(2R) at the deepest strip. Hertz's ellipse of (A, B) gives the
//!    factors ε_y = B b²/δ and ε_x = A a²/δ by which its semi-axes are smaller than those of the
//!    rigid overlap (both ½ for a sphere). The virtual interpenetration is then
//!    g(x, η) = h(η) − (1 − ε_y)δ − κA(η)x² with κ = ε_y/ε_x, so that g > 0 is exactly Hertz's
//!    ellipse when h is quadratic; Kik and Piotrowski use one ε ≈ 0.55 and κ = 1 instead, which
//!    reproduces Hertz's ellipse only for circular contact (and then with ε = ½).
//! 3. **Combination rule.** A span may hold several lobes (local maxima δ_i of h) with a neck
//!    (the lowest h) between neighbours. Two neighbouring lobes are one patch when the neck lies
//!    within the virtual penetration of the shallower one, h_neck > (1 − ε_y)·min(δ_i, δ_j):
//!    the region that lobe would occupy on its own reaches past the neck into the other. The
//!    virtual level of such a group is (1 − ε_y) times its deepest δ, lowered to just below
//!    (0.99 of) its lowest joined neck, so it is one patch with a narrow neck there. Lobes with
//!    a deeper gap between them are separate patches, each with its own level. Tread and
//!    flange contacts have separate rigid overlaps and are always separate patches. The rule is
//!    a threshold of the method, not of the elastic solution: where a neck's margin
//!    c = h_neck/((1 − ε_y)·min(δ_i, δ_j)) − 1 lies within ±[`NECK_BLEND`] of it, the patches of
//!    both combinations are kept with their pressures scaled by the weights w = smoothstep of
//!    c and 1 − w (ours: the S1002's two-point overlap of an outer wheel in a curve has 18 % of
//!    its normal force more as two patches than as one, and that jump made the integrator
//!    reject half its steps).
//! 4. **Patch shape.** Half-length a(η) = √(g(0, η)/(κA(η))) per strip.
//! 5. **Pressure.** p(x, η) = p₀√(g(x, η)/g_max), i.e. p = p₀√(g(η)/g_max)·√(1 − x²/a(η)²),
//!    Hertz's distribution when h is quadratic (Kik & Piotrowski's form).
//! 6. **Peak pressure** from Boussinesq's displacement at the deepest point (0, η₀): the total
//!    normal displacement of both bodies there equals the interpenetration δ (Kik & Piotrowski);
//!    where another lobe's crest comes within 5 % of the deepest virtual depth, the condition is
//!    taken at the crests, weighted by the square of how far each is above 0.95 of the deepest,
//!    so that a crest enters the blend without a kink in p₀ (ours, so that
//!    p₀ does not jump when the deepest point moves between the lobes of a conformal overlap:
//!    the S1002 on UIC60 1:40 near the centre jumped by 7 % of its normal force at 10 µm of
//!    lateral motion, 0.8 % with it); each crest's condition is taken at the vertex of the
//!    parabola through its strip and their neighbours, interpolated between the two strips
//!    nearest it, so that p₀ does not jump by 0.4 % when the deepest strip passes to its
//!    neighbour;
//!    δ = (1/(πE*)) ∫∫ p/r dA with 1/E* = 2(1 − ν²)/E. The x-integral of each strip is closed,
//!    ∫ √(1 − x²/a²)/√(x² + d²) dx = 2√(a² + d²)(K(k) − E(k))/a with k′ = d/√(a² + d²); the
//!    logarithmic singularity of the deepest strip is integrated over its width,
//!    ∫ over |d| < w/2 of that ≈ 2w ln(8a/w); its neighbours take a 3-point Gauss rule in d.
//! 7. **Normal force** N = Σ w p₀(η)·πa(η)/2, and its stiffness dN/dδ by a central difference of
//!    the approach.
//!
//! The elastic interaction between two separate patches of one span is neglected (each satisfies
//! the displacement condition with its own pressure), as in Kik & Piotrowski's method.

use std::f64::consts::PI;

use super::elliptic::complete_elliptic_integrals;
use super::hertz::{HertzEllipse, HertzError};
use super::Material;

/// One strip of the undeformed separation across a contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeparationStrip {
    /// Lateral coordinate η of the strip centre along the contact surface (m).
    pub lateral: f64,
    /// Strip width along η (m, > 0).
    pub width: f64,
    /// Interpenetration at the rigid approach, h > 0 overlap, h < 0 gap (m).
    pub interpenetration: f64,
    /// Longitudinal radius of the wheel surface at the strip R; A = 1/(2R) (m).
    pub rolling_radius: f64,
}

/// One strip of a semi-Hertzian patch: pressure p(x) = peak·√(1 − x²/a²) on |x| < a.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PatchStrip {
    /// Lateral coordinate η of the strip centre (m).
    pub lateral: f64,
    /// Strip width (m).
    pub width: f64,
    /// Half-length a(η) along the rolling direction (m).
    pub half_length: f64,
    /// Pressure at the strip centre x = 0 (Pa).
    pub peak_pressure: f64,
    /// Index of the strip in the input slice (for its creepage and radius).
    pub source: usize,
}

/// A non-elliptic contact patch from the virtual penetration.
#[derive(Debug, Clone, PartialEq)]
pub struct SemiHertzPatch {
    /// The loaded strips, increasing η.
    pub strips: Vec<PatchStrip>,
    /// Largest interpenetration δ of the patch (m).
    pub approach: f64,
    /// Index into `strips` of the deepest strip (where δ and p_max are).
    pub deepest: usize,
    /// Penetration factor ε_y of the span (virtual level (1 − ε_y)δ_span) (-).
    pub penetration_factor: f64,
    /// Normal force N = ∫∫ p dA (N).
    pub normal_force: f64,
    /// Largest pressure (Pa).
    pub max_pressure: f64,
    /// Lateral extent: where the virtual interpenetration g crosses zero, interpolated (m).
    pub extent: (f64, f64),
    /// Weight of the lobe combination this patch belongs to, in (0, 1]: 1 unless a neck of its
    /// span lies within [`NECK_BLEND`] of the combination threshold, where the patches of
    /// both combinations are kept, their pressures (and so `normal_force` and `max_pressure`)
    /// scaled by their weights (-).
    pub share: f64,
}

/// Why a semi-Hertzian patch cannot be computed.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum SemiHertzError {
    /// A strip has a non-positive or non-finite width or radius, or a NaN interpenetration.
    #[error(
        "separation strip at {lateral} m: width {width} m and radius {radius} m must be positive \
         and finite, interpenetration {interpenetration} m not NaN"
    )]
    InvalidStrip {
        /// Lateral coordinate (m).
        lateral: f64,
        /// Width (m).
        width: f64,
        /// Rolling radius (m).
        radius: f64,
        /// Interpenetration (m).
        interpenetration: f64,
    },
    /// The Hertz fit of the penetration factor failed.
    #[error("semi-Hertzian fit of the penetration factor: {0}")]
    Hertz(#[from] HertzError),
}

/// Virtual level of a closed neck, as a fraction of its interpenetration: just below it, so the
/// neck is a narrow part of one patch.
const NECK_LEVEL: f64 = 0.99;

/// Gauss–Legendre nodes (on [−1, 1]) and weights of the 3-point rule.
const GAUSS3: [(f64, f64); 3] = [
    (-0.774_596_669_241_483_4, 5.0 / 9.0),
    (0.0, 8.0 / 9.0),
    (0.774_596_669_241_483_4, 5.0 / 9.0),
];

fn check(strips: &[SeparationStrip]) -> Result<(), SemiHertzError> {
    for s in strips {
        let ok = s.width > 0.0
            && s.width.is_finite()
            && s.rolling_radius > 0.0
            && s.rolling_radius.is_finite()
            && !s.interpenetration.is_nan()
            && s.lateral.is_finite();
        if !ok {
            return Err(SemiHertzError::InvalidStrip {
                lateral: s.lateral,
                width: s.width,
                radius: s.rolling_radius,
                interpenetration: s.interpenetration,
            });
        }
    }
    Ok(())
}

/// Where h crosses zero between strips `i` and `j` (linear interpolation of h in η) (m).
fn crossing(strips: &[SeparationStrip], inside: usize, outside: usize) -> f64 {
    let (a, b) = (&strips[inside], &strips[outside]);
    let (ha, hb) = (a.interpenetration, b.interpenetration);
    let t = if hb.is_finite() && ha - hb > 0.0 {
        ha / (ha - hb)
    } else {
        0.5
    };
    a.lateral + t * (b.lateral - a.lateral)
}

/// The rigid-overlap spans (h > 0) of `strips`: index ranges and their η edges (m).
pub fn overlap_spans(strips: &[SeparationStrip]) -> Vec<(std::ops::Range<usize>, (f64, f64))> {
    let mut spans = Vec::new();
    let mut i = 0;
    while i < strips.len() {
        if strips[i].interpenetration > 0.0 {
            let start = i;
            while i < strips.len() && strips[i].interpenetration > 0.0 {
                i += 1;
            }
            let first = &strips[start];
            let last = &strips[i - 1];
            let lo = if start > 0 {
                crossing(strips, start, start - 1)
            } else {
                first.lateral - 0.5 * first.width
            };
            let hi = if i < strips.len() {
                crossing(strips, i - 1, i)
            } else {
                last.lateral + 0.5 * last.width
            };
            spans.push((start..i, (lo, hi)));
        } else {
            i += 1;
        }
    }
    spans
}

/// Penetration factors (ε_x, ε_y) = (A a²/δ, B b²/δ) of Hertz's ellipse for curvatures A, B
/// (1/m): the semi-axes over those of the rigid overlap, squared (-).
fn hertz_factors(curv_a: f64, curv_b: f64, material: &Material) -> Result<(f64, f64), HertzError> {
    let e = HertzEllipse::from_curvatures(curv_a, curv_b, 1.0, material)?;
    Ok((
        curv_a * e.a * e.a / e.approach,
        curv_b * e.b * e.b / e.approach,
    ))
}

/// Strip x-integral of Boussinesq's kernel, ∫ √(1 − x²/a²)/√(x² + d²) dx over |x| < a,
/// = 2√(a² + d²)(K − E)/a with k′ = d/√(a² + d²) (m⁰, dimensionless).
fn strip_kernel(half_length: f64, distance: f64) -> f64 {
    let hyp = half_length.hypot(distance);
    let i = complete_elliptic_integrals(distance / hyp);
    2.0 * hyp * i.first_minus_second / half_length
}

/// Boussinesq's compression at the centre of strip `own` of a run of strips,
/// πE*·u_z = Σ w p₀(η′) ∫ √(1 − x²/a²)/r dx (Pa·m).
fn compression(run: &[PatchStrip], own: usize) -> f64 {
    let eta = run[own].lateral;
    run.iter()
        .enumerate()
        .map(|(k, s)| {
            let w = s.width;
            let d = (s.lateral - eta).abs();
            let integral = if k == own {
                2.0 * w * (8.0 * s.half_length / w).ln()
            } else if d <= 2.5 * w {
                GAUSS3
                    .iter()
                    .map(|&(t, weight)| {
                        0.5 * w * weight * strip_kernel(s.half_length, (d + 0.5 * w * t).abs())
                    })
                    .sum()
            } else {
                w * strip_kernel(s.half_length, d)
            };
            s.peak_pressure * integral
        })
        .sum()
}

/// Shape of one span: the longitudinal factor κ, the virtual level and ε_y.
struct SpanFit {
    kappa: f64,
    level: f64,
    eps_y: f64,
}

/// Lobes within this fraction of the deepest share the displacement condition (-).
const LOBE_BLEND: f64 = 0.05;

/// The compression integral of `run` where the displacement condition holds: at its deepest
/// strip, or, where other lobes (local maxima of the virtual depth `g`) come within
/// [`LOBE_BLEND`] of it, the mean over those lobes' crests weighted by
/// (g_i − (1 − LOBE_BLEND)·g_max)², so that the peak pressure does not jump when the deepest
/// point moves from one lobe of a conformal overlap to another, nor its slope when a crest
/// comes within the blend (squared; with linear weights the EU07 held at 60 km/h into the
/// canted R1000 curve, 8 s, rejected 687 of 2436 steps, squared 609 of 2135).
fn lobe_compression(run: &[PatchStrip], g: &[f64], g_max: f64) -> f64 {
    let floor = (1.0 - LOBE_BLEND) * g_max;
    let (mut sum, mut weights) = (0.0, 0.0);
    for i in 0..g.len() {
        let crest = (i == 0 || g[i] >= g[i - 1]) && (i + 1 == g.len() || g[i] > g[i + 1]);
        let weight = (g[i] - floor).max(0.0).powi(2);
        if crest && weight > 0.0 {
            sum += weight * crest_compression(run, g, i);
            weights += weight;
        }
    }
    sum / weights
}

/// The compression integral at the crest of the parabola through the virtual depths g of
/// strips i − 1, i, i + 1, offset t = (g_{i−1} − g_{i+1})/(2(g_{i−1} − 2g_i + g_{i+1})) strip
/// widths from strip i (|t| ≤ ½), interpolated linearly towards the neighbour on that side:
/// C_i + |t|(C_{i±1} − C_i) (Pa·m). Where the deepest strip passes to its neighbour both give
/// the value half-way between them, so p₀ does not jump by the compression's change over one
/// strip (0.4 % of p₀ on the S1002's 19 mm two-point overlap, 100 strips).
fn crest_compression(run: &[PatchStrip], g: &[f64], i: usize) -> f64 {
    let own = compression(run, i);
    if i == 0 || i + 1 == g.len() {
        return own;
    }
    let curvature = g[i - 1] - 2.0 * g[i] + g[i + 1];
    if curvature >= 0.0 {
        return own;
    }
    let t = (0.5 * (g[i - 1] - g[i + 1]) / curvature).clamp(-0.5, 0.5);
    let neighbour = if t > 0.0 { i + 1 } else { i - 1 };
    own + t.abs() * (compression(run, neighbour) - own)
}

/// The contiguous runs of g = h − level > 0 in `strips` (offset `start` in the input) as
/// patches, each with p₀ from Boussinesq's condition at its deepest strip (blended over lobes
/// of nearly equal depth, [`lobe_compression`]); `edges` the span's.
fn runs(
    strips: &[SeparationStrip],
    start: usize,
    edges: (f64, f64),
    fit: &SpanFit,
    e_star: f64,
) -> Vec<SemiHertzPatch> {
    let level = fit.level;
    let mut patches = Vec::new();
    let mut k = 0;
    while k < strips.len() {
        if strips[k].interpenetration - level <= 0.0 {
            k += 1;
            continue;
        }
        let first = k;
        let mut run = Vec::new();
        let mut virtual_depth = Vec::new();
        while k < strips.len() && strips[k].interpenetration - level > 0.0 {
            let s = &strips[k];
            let g = s.interpenetration - level;
            run.push(PatchStrip {
                lateral: s.lateral,
                width: s.width,
                half_length: (2.0 * s.rolling_radius * g / fit.kappa).sqrt(),
                peak_pressure: 0.0,
                source: start + k,
            });
            virtual_depth.push(g);
            k += 1;
        }
        let (deepest, g_max) = virtual_depth
            .iter()
            .copied()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap_or((0, 0.0));
        for (s, g) in run.iter_mut().zip(&virtual_depth) {
            s.peak_pressure = (g / g_max).sqrt();
        }
        let edge = |inside: usize, outside: Option<usize>, limit: f64| {
            let (eta_in, g_in) = (
                strips[inside].lateral,
                strips[inside].interpenetration - level,
            );
            let (eta_out, g_out) = outside.map_or((limit, -level), |o| {
                (strips[o].lateral, strips[o].interpenetration - level)
            });
            eta_in + g_in / (g_in - g_out) * (eta_out - eta_in)
        };
        let extent = (
            edge(first, first.checked_sub(1), edges.0),
            edge(k - 1, (k < strips.len()).then_some(k), edges.1),
        );
        let approach = g_max + level;
        let p0 = PI * e_star * approach / lobe_compression(&run, &virtual_depth, g_max);
        let mut normal_force = 0.0;
        for s in run.iter_mut() {
            s.peak_pressure *= p0;
            normal_force += s.width * s.peak_pressure * 0.5 * PI * s.half_length;
        }
        patches.push(SemiHertzPatch {
            strips: run,
            approach,
            deepest,
            penetration_factor: fit.eps_y,
            normal_force,
            max_pressure: p0,
            extent,
            share: 1.0,
        });
    }
    patches
}

/// The lobes (local maxima of h) of `strips` and the neck (lowest strip) after each but the
/// last, as indices.
fn lobes_and_necks(strips: &[SeparationStrip]) -> (Vec<usize>, Vec<usize>) {
    let h = |k: usize| strips[k].interpenetration;
    let mut lobes: Vec<usize> = Vec::new();
    let mut necks: Vec<usize> = Vec::new();
    for k in 0..strips.len() {
        let rising = k == 0 || h(k) > h(k - 1);
        let falling = k + 1 == strips.len() || h(k) >= h(k + 1);
        if rising && falling {
            if let Some(&last) = lobes.last() {
                let neck = (last..=k)
                    .min_by(|&a, &b| h(a).total_cmp(&h(b)))
                    .unwrap_or(last);
                necks.push(neck);
            }
            lobes.push(k);
        }
    }
    (lobes, necks)
}

/// Half-width of the band of the combination rule's margin c = h_neck/((1 − ε_y)·min(δ_i, δ_j))
/// − 1 over which the patches of the closed and of the open neck are blended (-). The rule
/// is a threshold of the method, not of the elastic solution, which passes continuously from
/// one patch to two. On the S1002's two-point overlap of the outer wheel entering a curve
/// (flange root and tread 10.6 mm apart, δ 65 and 74 µm, ε_y 0.49) the normal force of the two
/// combinations differs by 17.8 kN (100.7 vs 82.9 kN); blended over ±20 % of the threshold,
/// Δh_neck = 0.4·(1 − ε_y)δ_min = 13 µm, the smoothstep's steepest slope adds
/// 1.5·17.8 kN/13 µm = 2.0 GN/m, about the contact's own stiffness there (1.9 GN/m).
pub const NECK_BLEND: f64 = 0.2;

/// Weight of the closed combination of a neck with margin c: the smoothstep 3s² − 2s³ of
/// s = (c + b)/(2b), b = [`NECK_BLEND`], clamped to [0, 1] (-).
fn closed_weight(margin: f64) -> f64 {
    let s = ((margin + NECK_BLEND) / (2.0 * NECK_BLEND)).clamp(0.0, 1.0);
    s * s * (3.0 - 2.0 * s)
}

/// The combinations of the lobes of a span with their weights: each neck closed or open by
/// the rule of the module docs, and where a neck's margin lies within [`NECK_BLEND`] of the
/// threshold (the one nearest it, if several do) both combinations, weighted by
/// [`closed_weight`]. Each combination is its groups: index ranges of `strips` (bounded by
/// the open necks) and the virtual level of each.
fn lobe_combinations(strips: &[SeparationStrip], eps_y: f64) -> Vec<(f64, LobeGroups)> {
    let h = |k: usize| strips[k].interpenetration;
    let (lobes, necks) = lobes_and_necks(strips);
    let weights: Vec<f64> = necks
        .iter()
        .enumerate()
        .map(|(n, &neck)| {
            let threshold = (1.0 - eps_y) * h(lobes[n]).min(h(lobes[n + 1]));
            closed_weight(h(neck) / threshold - 1.0)
        })
        .collect();
    let closed: Vec<bool> = weights.iter().map(|&w| w >= 0.5).collect();
    let blended = weights
        .iter()
        .enumerate()
        .filter(|(_, &w)| w > 0.0 && w < 1.0)
        .min_by(|a, b| (a.1 - 0.5).abs().total_cmp(&(b.1 - 0.5).abs()));
    let groups = |closed: &[bool]| lobe_groups(strips, &lobes, &necks, closed);
    match blended {
        None => vec![(1.0, groups(&closed))],
        Some((n, &w)) => {
            let mut with = closed.clone();
            with[n] = true;
            let mut without = closed;
            without[n] = false;
            vec![(w, groups(&with)), (1.0 - w, groups(&without))]
        }
    }
}

/// Groups of lobes: index ranges of a span's strips, the largest interpenetration δ of each
/// and its lowest closed neck's (infinite without one) (m).
type LobeGroups = Vec<(std::ops::Range<usize>, f64, f64)>;

/// Groups of the `lobes` of a span joined across their `necks` where `closed` says so: index
/// ranges of `strips` (bounded by the open necks), the deepest δ and lowest closed neck of each.
fn lobe_groups(
    strips: &[SeparationStrip],
    lobes: &[usize],
    necks: &[usize],
    closed: &[bool],
) -> LobeGroups {
    let h = |k: usize| strips[k].interpenetration;
    let mut groups = Vec::new();
    let mut start = 0;
    let mut deepest = lobes.first().map_or(0.0, |&k| h(k));
    let mut lowest_closed = f64::INFINITY;
    for (n, &neck) in necks.iter().enumerate() {
        let right = h(lobes[n + 1]);
        if closed[n] {
            lowest_closed = lowest_closed.min(h(neck));
            deepest = deepest.max(right);
        } else {
            groups.push((start..neck, deepest, lowest_closed));
            start = neck + 1;
            deepest = right;
            lowest_closed = f64::INFINITY;
        }
    }
    groups.push((start..strips.len(), deepest, lowest_closed));
    groups
}

/// Virtual level of a group: (1 − ε_y)δ of its deepest lobe, lowered to just below its
/// lowest closed neck so that the group is one patch (m).
fn group_level(deepest: f64, lowest_closed_neck: f64, eps_y: f64) -> f64 {
    ((1.0 - eps_y) * deepest).min(NECK_LEVEL * lowest_closed_neck)
}

/// Penetration factors (ε_x, ε_y) of a group of `strips` with largest interpenetration δ
/// between η `edges`: Hertz's for B = δ/w_r², w_r half the edges' distance, and A = 1/(2R) at
/// its deepest strip (-).
fn group_factors(
    strips: &[SeparationStrip],
    deepest: f64,
    edges: (f64, f64),
    material: &Material,
) -> Result<(f64, f64), SemiHertzError> {
    let half_width = 0.5 * (edges.1 - edges.0);
    let radius = strips
        .iter()
        .max_by(|a, b| a.interpenetration.total_cmp(&b.interpenetration))
        .map_or(f64::INFINITY, |s| s.rolling_radius);
    Ok(hertz_factors(
        0.5 / radius,
        deepest / (half_width * half_width),
        material,
    )?)
}

/// Patches of one rigid-overlap span (`range` of `all`, h > 0, with `edges` its η limits).
fn span_patches(
    all: &[SeparationStrip],
    range: std::ops::Range<usize>,
    edges: (f64, f64),
    material: &Material,
) -> Result<Vec<SemiHertzPatch>, SemiHertzError> {
    let strips = &all[range.clone()];
    let Some((deep_k, deep)) = strips
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.interpenetration.total_cmp(&b.1.interpenetration))
    else {
        return Ok(Vec::new());
    };
    let base = deep.interpenetration;
    let half_width = 0.5 * (edges.1 - edges.0);
    if !(base > 0.0 && half_width > 0.0) {
        return Ok(Vec::new());
    }
    let curv_b = base / (half_width * half_width);
    let curv_a = 0.5 / strips[deep_k].rolling_radius;
    let (eps_x, eps_y) = hertz_factors(curv_a, curv_b, material)?;
    let e_star = material.contact_modulus();
    let mut found = Vec::new();
    for (share, groups) in lobe_combinations(strips, eps_y) {
        for (group, deepest, lowest_closed) in groups {
            // A group bounded by an open neck ends there; the span's own edges bound the rest.
            let group_edges = (
                if group.start == 0 {
                    edges.0
                } else {
                    strips[group.start - 1].lateral
                },
                if group.end == strips.len() {
                    edges.1
                } else {
                    strips[group.end].lateral
                },
            );
            // A group bounded by an open neck has its own rigid width, so that its fit passes
            // into that of its own span when the neck opens rigidly too.
            let (group_eps_x, group_eps_y) = if group == (0..strips.len()) {
                (eps_x, eps_y)
            } else {
                group_factors(&strips[group.clone()], deepest, group_edges, material)?
            };
            let fit = SpanFit {
                kappa: group_eps_y / group_eps_x,
                level: group_level(deepest, lowest_closed, group_eps_y),
                eps_y: group_eps_y,
            };
            for mut patch in runs(
                &strips[group.clone()],
                range.start + group.start,
                group_edges,
                &fit,
                e_star,
            ) {
                if share < 1.0 {
                    for s in patch.strips.iter_mut() {
                        s.peak_pressure *= share;
                    }
                    patch.normal_force *= share;
                    patch.max_pressure *= share;
                    patch.share = share;
                }
                found.push(patch);
            }
        }
    }
    Ok(found)
}

/// The semi-Hertzian patches of `strips` (increasing η) by the method of the module docs:
/// pressure p = p₀√(g/g_max), p₀ from δ = (1/(πE*))∫∫p/r dA (Pa), N = ∫∫p dA (N).
pub fn patches(
    strips: &[SeparationStrip],
    material: &Material,
) -> Result<Vec<SemiHertzPatch>, SemiHertzError> {
    check(strips)?;
    let mut out = Vec::new();
    for (range, edges) in overlap_spans(strips) {
        out.extend(span_patches(strips, range, edges, material)?);
    }
    Ok(out)
}

/// Total normal force of `strips` and its stiffness dN/dδ under a rigid approach along the
/// normal, by a central difference of ±0.1 % of the largest interpenetration (N, N/m).
pub fn force_and_stiffness(
    strips: &[SeparationStrip],
    material: &Material,
) -> Result<(f64, f64), SemiHertzError> {
    let delta = strips
        .iter()
        .map(|s| s.interpenetration)
        .fold(0.0, f64::max);
    if delta <= 0.0 {
        check(strips)?;
        return Ok((0.0, 0.0));
    }
    let total = |shift: f64| -> Result<f64, SemiHertzError> {
        let shifted: Vec<SeparationStrip> = strips
            .iter()
            .map(|s| SeparationStrip {
                interpenetration: s.interpenetration + shift,
                ..*s
            })
            .collect();
        Ok(patches(&shifted, material)?
            .iter()
            .map(|p| p.normal_force)
            .sum())
    };
    let h = 1e-3 * delta;
    Ok((total(0.0)?, (total(h)? - total(-h)?) / (2.0 * h)))
}

impl SemiHertzPatch {
    /// Area Σ 2a(η)w (m²).
    pub fn area(&self) -> f64 {
        self.strips
            .iter()
            .map(|s| 2.0 * s.half_length * s.width)
            .sum()
    }

    /// Longest half-length along the rolling direction (m).
    pub fn max_half_length(&self) -> f64 {
        self.strips
            .iter()
            .map(|s| s.half_length)
            .fold(0.0, f64::max)
    }

    /// Equivalent ellipse of the same area and lateral extent: b = half the extent, a = area/(πb) (m, m).
    pub fn equivalent_ellipse(&self) -> (f64, f64) {
        let (lo, hi) = self.extent;
        let b = 0.5 * (hi - lo);
        if b > 0.0 {
            (self.area() / (PI * b), b)
        } else {
            (0.0, 0.0)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::normal::hertz::hertz_constant;

    /// Strips of a quadratic interpenetration h = δ − Bη² over 1.2 times the rigid overlap.
    fn quadratic(delta: f64, curv_b: f64, radius: f64, count: usize) -> Vec<SeparationStrip> {
        let half = 1.2 * (delta / curv_b).sqrt();
        let width = 2.0 * half / count as f64;
        (0..count)
            .map(|i| {
                let eta = -half + (i as f64 + 0.5) * width;
                SeparationStrip {
                    lateral: eta,
                    width,
                    interpenetration: delta - curv_b * eta * eta,
                    rolling_radius: radius,
                }
            })
            .collect()
    }

    #[test]
    fn hertzian_cases_agree_with_hertz_within_3_percent() {
        let steel = Material::steel();
        // Wheel 0.46 m on a 0.3 m crown; a sphere; an elongated flange-like ellipse; A > B.
        for (radius, curv_b) in [
            (0.46, 1.0 / 0.6),
            (0.46, 0.5 / 0.46),
            (0.46, 40.0),
            (0.3, 0.3),
        ] {
            let curv_a = 0.5 / radius;
            for delta in [2e-5, 8e-5] {
                let strips = quadratic(delta, curv_b, radius, 120);
                let found = patches(&strips, &steel).unwrap();
                assert_eq!(found.len(), 1);
                let p = &found[0];
                let force = hertz_constant(curv_a, curv_b, &steel).unwrap() * delta.powf(1.5);
                let h = HertzEllipse::from_curvatures(curv_a, curv_b, force, &steel).unwrap();
                let (lo, hi) = p.extent;
                let b = 0.5 * (hi - lo);
                let checks = [
                    ("a", p.max_half_length(), h.a),
                    ("b", b, h.b),
                    ("p_max", p.max_pressure, h.max_pressure),
                    ("N", p.normal_force, force),
                ];
                for (name, got, want) in checks {
                    let err = got / want - 1.0;
                    eprintln!("R {radius} B {curv_b} δ {delta}: {name} {got:.4e} Hertz {want:.4e} ({:+.2} %)", 100.0 * err);
                    assert!(err.abs() < 0.03, "{name}: {got} against Hertz {want}");
                }
                let (n, k) = force_and_stiffness(&strips, &steel).unwrap();
                assert!((n / p.normal_force - 1.0).abs() < 1e-12);
                // dN/dδ = (3/2)N/δ for Hertz.
                assert!(
                    (k / (1.5 * force / delta) - 1.0).abs() < 0.03,
                    "stiffness {k}"
                );
            }
        }
    }

    /// Strips of h = max over lobes (δ_k − B_k(η − η_k)²) from η `from` to `to`.
    fn lobes(lobes: &[(f64, f64, f64)], from: f64, to: f64, count: usize) -> Vec<SeparationStrip> {
        let width = (to - from) / count as f64;
        (0..count)
            .map(|i| {
                let eta = from + (i as f64 + 0.5) * width;
                let h = lobes
                    .iter()
                    .map(|&(centre, delta, curv_b)| delta - curv_b * (eta - centre).powi(2))
                    .fold(f64::NEG_INFINITY, f64::max);
                SeparationStrip {
                    lateral: eta,
                    width,
                    interpenetration: h,
                    rolling_radius: 0.46,
                }
            })
            .collect()
    }

    #[test]
    fn tread_and_flange_overlaps_stay_separate_patches_without_interaction() {
        let steel = Material::steel();
        // A tread lobe (δ 30 µm, B 1.5/m) and a flange lobe 30 mm away (δ 20 µm, B 60/m).
        let tread = (0.0, 3e-5, 1.5);
        let flange = (0.03, 2e-5, 60.0);
        let both = patches(&lobes(&[tread, flange], -0.01, 0.04, 2000), &steel).unwrap();
        assert_eq!(both.len(), 2);
        for (patch, lobe) in both.iter().zip([tread, flange]) {
            let alone = patches(&lobes(&[lobe], -0.01, 0.04, 2000), &steel).unwrap();
            assert_eq!(alone.len(), 1);
            assert!((patch.normal_force / alone[0].normal_force - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn close_lobes_combine_when_the_neck_is_within_the_virtual_penetration() {
        let steel = Material::steel();
        // Two conformal lobes 11 mm apart (h 15 and 7 µm, B 0.2/m, a neck of 4.3 µm, as the
        // built-in S1002 on UIC60 has when centred): the neck is above the shallower lobe's
        // virtual level (1 − ε_y)·7 µm: one patch.
        let deep = (0.0, 1.5e-5, 0.2);
        let shallow = (-0.011, 0.7e-5, 0.2);
        let one = patches(&lobes(&[deep, shallow], -0.02, 0.01, 300), &steel).unwrap();
        assert_eq!(
            one.len(),
            1,
            "{:?}",
            one.iter().map(|p| p.extent).collect::<Vec<_>>()
        );
        let (lo, hi) = one[0].extent;
        assert!(lo < -0.011 && hi > 0.0, "{lo} {hi}");
        // With B 0.35/m the rigid overlap still joins them, by a neck of 0.2 µm, below that
        // level: two patches in one span.
        let strips = lobes(
            &[(0.0, 1.5e-5, 0.35), (-0.011, 0.7e-5, 0.35)],
            -0.02,
            0.01,
            300,
        );
        assert_eq!(overlap_spans(&strips).len(), 1);
        let two = patches(&strips, &steel).unwrap();
        assert_eq!(two.len(), 2);
    }
}
