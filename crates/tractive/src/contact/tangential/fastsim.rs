//! FASTSIM: Kalker's simplified-theory strip algorithm for rolling contact (Kalker 1982).
//!
//! The ellipse is cut into `grid_y` strips parallel to the rolling direction, each divided into
//! `grid_x` elements of equal length; material enters at the leading edge x = a(y) free of
//! traction. In adhesion the traction grows with the rigid slip through Kalker's three
//! flexibilities L1 = 8a/(3 C11 G), L2 = 8a/(3 C22 G), L3 = πa√(a/b)/(4 C23 G) \[pub\]:
//! ∂q_x/∂x = ξ/L1 − φy/L3, ∂q_y/∂x = η/L2 + φx/L3, so that any combination of creepages
//! reproduces Kalker's linear theory (C11, C22, C23, and C33, which is derived from L3) for
//! small creepage. Where |q| would exceed the traction bound μ·p_z the element slips: it
//! marches from the element before with one flexibility for all creepages,
//! L = (ξ²L1 + η²L2 + c²φ²L3)/(ξ² + η² + c²φ²), c = √(ab), and is scaled back onto the bound,
//! so that in the slip zone the surface compliance is isotropic, the radial scaling is
//! Coulomb's law and full sliding opposes the rigid slip. Tractions are evaluated at element
//! centres (the adhesion values there are exact) and summed by the midpoint rule. The forces
//! and the element-by-element traction of [`Fastsim::traction_grid`] and
//! [`Fastsim::strip_traction_grid`] ([`super::traction_grid`]: position, bound μp, q, stick
//! or slip) come from the one march, so the elements sum to the forces.
//!
//! Kalker's (1982) FASTSIM uses one flexibility everywhere, his mean
//! L = (|ξ|L1 + |η|L2 + c|φ|L3)/√(ξ² + η² + c²φ²). Its weights sum to up to √2, and against
//! the exact reference it was 25–29 % low for combined ξ and η and up to 28 % low for η with
//! spin in the linear limit; with the squared weights alone (no split between adhesion and
//! slip) η with spin was up to 36 % high in the linear limit. The split removes both.
//!
//! The pressure p_z is either Hertz's elliptic or the parabolic one of the simplified theory,
//! both separable on this grid; its peak is normalised so that the discrete pressure sums to
//! exactly the normal force, so full sliding gives |F| = μN on any grid. The parabolic bound
//! permits more traction at the patch edges and overestimates the partial-slip forces; the
//! elliptic bound is the usual advice [pub: CONTACT guide].
//!
//! Against the exact reference ([`super::exact`], 20 × 20, a/b 0.2–5) the elliptic-bound force
//! is within +3.3/−6.4 % for longitudinal, lateral or combined creepage and within ±4.2 % for
//! lateral creepage with spin, at any creepage (measured in `reference_checks`).

use super::kalker::KalkerCoefficients;
use super::traction_grid::{TractionElement, TractionGrid};
use super::{ContactPatch, CreepForceLaw, CreepForces, Creepage, StripPatch};
use crate::contact::normal::Material;

/// Pressure distribution defining the traction bound μ·p_z.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TractionBound {
    /// Hertz pressure p_z ∝ √(1 − x²/a² − y²/b²).
    Elliptic,
    /// Parabolic pressure p_z ∝ 1 − x²/a² − y²/b² (Kalker's original FASTSIM).
    Parabolic,
}

impl TractionBound {
    /// Pressure shape along a strip at normalised position u = x/a(y) ∈ (−1, 1) (-).
    fn along_strip(self, u: f64) -> f64 {
        let r = (1.0 - u) * (1.0 + u);
        match self {
            TractionBound::Elliptic => r.sqrt(),
            TractionBound::Parabolic => r,
        }
    }

    /// Pressure shape across strips at normalised lateral position v = y/b ∈ (−1, 1) (-).
    fn across_strips(self, v: f64) -> f64 {
        let r = (1.0 - v) * (1.0 + v);
        match self {
            TractionBound::Elliptic => r.sqrt(),
            TractionBound::Parabolic => r,
        }
    }
}

/// FASTSIM creep-force law (Kalker 1982).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fastsim {
    /// Material of wheel and rail.
    pub material: Material,
    /// Coulomb friction coefficient μ (-).
    pub friction_coefficient: f64,
    /// Elements per strip along x (a value of 0 is treated as 1).
    pub grid_x: usize,
    /// Number of strips across y (a value of 0 is treated as 1).
    pub grid_y: usize,
    /// Pressure shape of the traction bound.
    pub bound: TractionBound,
}

/// Kalker's flexibilities of an ellipse (m/Pa, m/Pa, 1/Pa).
struct Flexibility {
    l1: f64,
    l2: f64,
    l3: f64,
    c_spin: f64,
}

impl Flexibility {
    /// L1 = 8a/(3C11 G), L2 = 8a/(3C22 G), L3 = πa√(a/b)/(4C23 G) of the ellipse a, b (m/Pa).
    fn of(a: f64, b: f64, material: &Material) -> Self {
        let g = material.shear_modulus;
        let c = KalkerCoefficients::at(a / b, material.poisson_ratio);
        Self {
            l1: 8.0 * a / (3.0 * c.c11 * g),
            l2: 8.0 * a / (3.0 * c.c22 * g),
            l3: std::f64::consts::PI * a * (a / b).sqrt() / (4.0 * c.c23 * g),
            c_spin: (a * b).sqrt(),
        }
    }

    /// 1/L of the one flexibility of the slip zone at creepage (ξ, η, φ),
    /// L = (ξ²L1 + η²L2 + c²φ²L3)/(ξ² + η² + c²φ²), c = √(ab); 1/L1 without creepage (Pa/m).
    fn sliding_inverse(&self, creepage: &Creepage) -> f64 {
        let (xi, eta, spin) = (
            creepage.longitudinal,
            creepage.lateral,
            self.c_spin * creepage.spin,
        );
        let weight = xi * xi + eta * eta + spin * spin;
        let flexibility = xi * xi * self.l1 + eta * eta * self.l2 + spin * spin * self.l3;
        if weight > 0.0 && flexibility.is_finite() {
            weight / flexibility
        } else {
            1.0 / self.l1
        }
    }

    /// The adhesion slopes of the traction at creepage (ξ, η, φ): ∂q_x/∂x = ξ/L1 − φy/L3,
    /// ∂q_y/∂x = η/L2 + φx/L3, as (ξ/L1, η/L2, φ/L3) (Pa/m, Pa/m, Pa/m²).
    fn slopes(&self, creepage: &Creepage) -> (f64, f64, f64) {
        (
            creepage.longitudinal / self.l1,
            creepage.lateral / self.l2,
            creepage.spin / self.l3,
        )
    }
}

/// One strip of a FASTSIM march: where it lies, its traction bound and the adhesion slopes of
/// its traction.
struct MarchStrip {
    /// Contact-frame y of the strip centre (m).
    lateral: f64,
    /// Strip width (m).
    width: f64,
    /// Half-length a_j of the strip along x (m).
    half_length: f64,
    /// Traction bound μp at the strip centre x = 0 (Pa).
    peak_bound: f64,
    /// ∂q_x/∂x = ξ_j/L1 − φ_j y_j/L3 (Pa/m).
    slope_x: f64,
    /// ∂q_y/∂x at x = 0, η_j/L2 (Pa/m).
    slope_y: f64,
    /// Spin part of ∂q_y/∂x per metre of x, φ_j/L3 (Pa/m²).
    spin: f64,
    /// The same three slopes with one flexibility L for all creepages, as the slip zone
    /// marches (Pa/m, Pa/m, Pa/m²).
    sliding: (f64, f64, f64),
}

/// A FASTSIM problem set up: the normalised element positions along every strip with the
/// bound's shape there, the element length in u = x/a_j and the strips.
struct March {
    shape: Vec<(f64, f64)>,
    du: f64,
    strips: Vec<MarchStrip>,
}

impl March {
    /// Marches every strip from its leading edge x = a_j and hands each element to `visit`:
    /// q grows by the rigid slip, Δq_x = (ξ_j/L1 − φ_j y_j/L3)Δx, Δq_y = (η_j/L2 + φ_j x̄/L3)Δx
    /// (Pa), and where
    /// |q| > μp it is scaled back onto the bound (slip).
    fn run(&self, mut visit: impl FnMut(TractionElement)) {
        for strip in &self.strips {
            let a = strip.half_length;
            let (mut qx, mut qy) = (0.0_f64, 0.0_f64);
            let mut x_prev = a;
            for &(u, shape_u) in &self.shape {
                let x = a * u;
                let dx = x - x_prev;
                let (px, py) = (qx, qy);
                qx += strip.slope_x * dx;
                qy += (strip.slope_y + strip.spin * 0.5 * (x + x_prev)) * dx;
                let bound = strip.peak_bound * shape_u;
                let slipping = qx * qx + qy * qy > bound * bound;
                if slipping {
                    let (sx, sy, s_spin) = strip.sliding;
                    qx = px + sx * dx;
                    qy = py + (sy + s_spin * 0.5 * (x + x_prev)) * dx;
                    let magnitude = qx.hypot(qy);
                    if magnitude > bound {
                        qx *= bound / magnitude;
                        qy *= bound / magnitude;
                    }
                }
                x_prev = x;
                visit(TractionElement {
                    x,
                    y: strip.lateral,
                    length: a * self.du,
                    width: strip.width,
                    bound,
                    traction: (qx, qy),
                    slipping,
                });
            }
        }
    }

    /// The creep forces, the elements' contributions summed by the midpoint rule (N, N, N·m).
    fn forces(&self) -> CreepForces {
        let mut forces = CreepForces::default();
        self.run(|element| {
            let f = element.force();
            forces.fx += f.fx;
            forces.fy += f.fy;
            forces.mz += f.mz;
        });
        forces
    }

    /// Every element of the march, with the friction coefficient `mu` (-).
    fn grid(&self, mu: f64) -> TractionGrid {
        let mut elements = Vec::with_capacity(self.shape.len() * self.strips.len());
        self.run(|element| elements.push(element));
        TractionGrid {
            friction_coefficient: mu,
            elements,
        }
    }
}

impl Fastsim {
    /// The normalised element centres u_i = 1 − (i + ½)·2/n_x along a strip with the bound's
    /// shape there, and the element length 2/n_x in u (-).
    fn strip_shape(&self) -> (Vec<(f64, f64)>, f64) {
        let nx = self.grid_x.max(1);
        let du = 2.0 / nx as f64;
        let shape = (0..nx)
            .map(|i| {
                let u = 1.0 - (i as f64 + 0.5) * du;
                (u, self.bound.along_strip(u))
            })
            .collect();
        (shape, du)
    }

    /// The march on the ellipse `patch` at `creepage`: `grid_y` strips, the bound's peak μ·p̂
    /// with p̂ such that the discrete pressure sums to N.
    fn ellipse_march(&self, patch: &ContactPatch, creepage: &Creepage) -> March {
        let (a, b) = (patch.a, patch.b);
        let flexibility = Flexibility::of(a, b, &self.material);
        let (xi, eta, phi) = flexibility.slopes(creepage);
        let inv_l = flexibility.sliding_inverse(creepage);
        let (s_xi, s_eta, s_phi) = (
            creepage.longitudinal * inv_l,
            creepage.lateral * inv_l,
            creepage.spin * inv_l,
        );
        let (shape, du) = self.strip_shape();
        let ny = self.grid_y.max(1);
        let dv = 2.0 / ny as f64;
        let v_at = |j: usize| -1.0 + (j as f64 + 0.5) * dv;
        let bound = self.bound;
        // Element area a√(1−v²)du · b dv; the discrete pressure integral is separable.
        let sum_x: f64 = shape.iter().map(|&(_, s)| s * du).sum();
        let sum_y: f64 = (0..ny)
            .map(|j| {
                let v = v_at(j);
                bound.across_strips(v) * ((1.0 - v) * (1.0 + v)).sqrt() * dv
            })
            .sum();
        let peak_bound = self.friction_coefficient * patch.normal_force / (a * b * sum_x * sum_y);
        let strips = (0..ny)
            .map(|j| {
                let v = v_at(j);
                let y = b * v;
                MarchStrip {
                    lateral: y,
                    width: b * dv,
                    half_length: a * ((1.0 - v) * (1.0 + v)).sqrt(),
                    peak_bound: peak_bound * bound.across_strips(v),
                    slope_x: xi - phi * y,
                    slope_y: eta,
                    spin: phi,
                    sliding: (s_xi - s_phi * y, s_eta, s_phi),
                }
            })
            .collect();
        March { shape, du, strips }
    }

    /// The march strip by strip on a non-elliptic patch, `None` if it carries nothing; see
    /// [`CreepForceLaw::strip_forces`].
    fn strip_march(&self, patch: &StripPatch) -> Option<March> {
        let mu = self.friction_coefficient;
        let eq = &patch.equivalent;
        if !eq.is_loaded() || mu.is_nan() || mu <= 0.0 {
            return None;
        }
        let flexibility = Flexibility::of(eq.a, eq.b, &self.material);
        // One slip-zone flexibility for the patch, at its load-weighted mean creepage.
        let inv_l = flexibility.sliding_inverse(&patch.mean_creepage());
        let (shape, du) = self.strip_shape();
        let sum_x: f64 = shape.iter().map(|&(_, b)| b * du).sum();
        let weight: f64 = patch
            .strips
            .iter()
            .map(|s| s.width * s.half_length * s.peak_pressure)
            .sum();
        if !(weight > 0.0 && weight.is_finite()) {
            return None;
        }
        let scale = mu * eq.normal_force / (sum_x * weight);
        // About the load centre ȳ a strip's ξ_j holds the patch's rigid spin −φ̄(y_j − ȳ), which
        // adheres through L3 as on an ellipse; the rest of ξ_j (its rolling radius) through L1.
        let mean = patch.mean_creepage();
        let centre = patch
            .strips
            .iter()
            .map(|s| s.width * s.half_length * s.peak_pressure * s.lateral)
            .sum::<f64>()
            / weight;
        let strips = patch
            .strips
            .iter()
            .zip(patch.creepages)
            .map(|(strip, c)| {
                let (slope_x, slope_y, spin) = flexibility.slopes(c);
                let offset = mean.spin * (strip.lateral - centre);
                MarchStrip {
                    lateral: strip.lateral,
                    width: strip.width,
                    half_length: strip.half_length,
                    peak_bound: scale * strip.peak_pressure,
                    slope_x: slope_x + offset * (1.0 / flexibility.l1 - 1.0 / flexibility.l3),
                    slope_y,
                    spin,
                    sliding: (c.longitudinal * inv_l, c.lateral * inv_l, c.spin * inv_l),
                }
            })
            .collect();
        Some(March { shape, du, strips })
    }

    /// FASTSIM's traction on every element of the ellipse `patch` at `creepage`, the same march
    /// as [`CreepForceLaw::forces`] (with L1 for L without creepage); no elements when the patch
    /// carries nothing. Summing [`TractionElement::force`] gives the forces (N, N, N·m).
    pub fn traction_grid(&self, patch: &ContactPatch, creepage: &Creepage) -> TractionGrid {
        let mu = self.friction_coefficient;
        if !patch.is_loaded() || mu.is_nan() || mu <= 0.0 {
            return TractionGrid::empty(mu);
        }
        self.ellipse_march(patch, creepage).grid(mu)
    }

    /// FASTSIM's traction on every element of the non-elliptic `patch`, strip by strip, the same
    /// march as [`CreepForceLaw::strip_forces`]; no elements when the patch carries nothing.
    pub fn strip_traction_grid(&self, patch: &StripPatch) -> TractionGrid {
        let mu = self.friction_coefficient;
        self.strip_march(patch)
            .map_or_else(|| TractionGrid::empty(mu), |march| march.grid(mu))
    }
}

impl CreepForceLaw for Fastsim {
    /// FASTSIM strip by strip on a non-elliptic patch (Kik & Piotrowski 2008): each strip keeps
    /// its own creepages (ξ_j, η_j, φ_j), so the rigid slip along it is (ξ_j, η_j + φ_j x); the
    /// flexibilities L1, L2, L3 are those of the equivalent ellipse, the slip zone's one L at
    /// the load-weighted mean creepage; the bound is
    /// μ p_j·shape(x/a_j), p_j the patch's strip pressure and the shape the bound's along-strip
    /// one, scaled so the discrete pressure sums to N (N, N, N·m).
    fn strip_forces(&self, patch: &StripPatch, _reference_speed: f64) -> CreepForces {
        self.strip_march(patch)
            .map_or_else(CreepForces::default, |march| march.forces())
    }

    /// Creep forces by Kalker's FASTSIM (Kalker 1982) (N, N, N·m); `reference_speed` is not used.
    fn forces(
        &self,
        patch: &ContactPatch,
        creepage: &Creepage,
        _reference_speed: f64,
    ) -> CreepForces {
        let mu = self.friction_coefficient;
        if !patch.is_loaded() || mu.is_nan() || mu <= 0.0 {
            return CreepForces::default();
        }
        self.ellipse_march(patch, creepage).forces()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::tangential::friction_power;
    use crate::contact::tangential::kalker::KalkerLinear;

    const Q: f64 = 1.0e5;
    const MU: f64 = 0.3;

    fn fastsim(bound: TractionBound, grid: usize) -> Fastsim {
        Fastsim {
            material: Material::steel(),
            friction_coefficient: MU,
            grid_x: grid,
            grid_y: grid,
            bound,
        }
    }

    fn patch(a_over_b: f64) -> ContactPatch {
        let b = 5.0e-3;
        ContactPatch {
            a: a_over_b * b,
            b,
            normal_force: Q,
        }
    }

    fn creep(xi: f64, eta: f64, phi: f64) -> Creepage {
        Creepage::new(xi, eta, phi)
    }

    /// The creepages of each strip of a rigid patch at `c`: (ξ − φy_j, η, φ).
    fn rigid_strip_creepages(
        strips: &[crate::contact::normal::semi_hertz::PatchStrip],
        c: &Creepage,
    ) -> Vec<Creepage> {
        strips
            .iter()
            .map(|s| creep(c.longitudinal - c.spin * s.lateral, c.lateral, c.spin))
            .collect()
    }

    #[test]
    fn equals_kalker_linear_at_small_creepage_on_20_by_20_grid() {
        let kalker = KalkerLinear {
            material: Material::steel(),
        };
        for bound in [TractionBound::Elliptic, TractionBound::Parabolic] {
            let law = fastsim(bound, 20);
            for g in [0.5, 1.0, 2.0] {
                let p = patch(g);
                let cx = creep(1e-7, 0.0, 0.0);
                let cy = creep(0.0, -1e-7, 0.0);
                let cs = creep(0.0, 0.0, 1e-5);
                let (fx, kx) = (law.forces(&p, &cx, 1.0), kalker.forces(&p, &cx, 1.0));
                let (fy, ky) = (law.forces(&p, &cy, 1.0), kalker.forces(&p, &cy, 1.0));
                let (fs, ks) = (law.forces(&p, &cs, 1.0), kalker.forces(&p, &cs, 1.0));
                assert!((fx.fx / kx.fx - 1.0).abs() < 0.02, "x: {fx:?} {kx:?}");
                assert!((fy.fy / ky.fy - 1.0).abs() < 0.02, "y: {fy:?} {ky:?}");
                assert!((fs.fy / ks.fy - 1.0).abs() < 0.02, "spin Fy: {fs:?} {ks:?}");
                assert!((fs.mz / ks.mz - 1.0).abs() < 0.02, "spin Mz: {fs:?} {ks:?}");
            }
        }
    }

    #[test]
    fn saturates_to_mu_q() {
        for bound in [TractionBound::Elliptic, TractionBound::Parabolic] {
            let law = fastsim(bound, 20);
            for c in [
                creep(0.5, 0.0, 0.0),
                creep(0.0, -0.5, 0.0),
                creep(-0.3, 0.4, 0.0),
            ] {
                let f = law.forces(&patch(1.3), &c, 1.0);
                let ratio = f.tangential_magnitude() / (MU * Q);
                // The first element of each strip is still in adhesion: error ~1e-3.
                assert!((ratio - 1.0).abs() < 2e-3, "{bound:?} {c:?}: {ratio}");
                // Full sliding opposes the creepage direction.
                let s = c.translational_magnitude();
                assert!((f.fx / (MU * Q) + c.longitudinal / s).abs() < 2e-3);
                assert!((f.fy / (MU * Q) + c.lateral / s).abs() < 2e-3);
            }
        }
    }

    #[test]
    fn parabolic_and_elliptic_bounds_differ_as_documented() {
        // The published a/b = 2 check (F_y/(μN) = −0.61 exact, −0.64 parabolic, −0.60
        // elliptic [pub]) does not record its creepage; for pure lateral creepage no single η
        // reproduces both FASTSIM values here, so the documented behaviour is tested instead.
        let p = patch(2.0);
        let elliptic = fastsim(TractionBound::Elliptic, 40);
        let parabolic = fastsim(TractionBound::Parabolic, 40);
        let fy = |law: &Fastsim, c: Creepage| law.forces(&p, &c, 1.0).fy / (MU * Q);
        // Same linear limit.
        let small = creep(0.0, 1e-8, 0.0);
        assert!((fy(&parabolic, small) / fy(&elliptic, small) - 1.0).abs() < 0.01);
        // The parabolic bound vanishes linearly at the leading edge, like the adhesion traction,
        // so it slides completely at finite creepage; the elliptic one (∝ √distance) keeps an
        // adhesion zone at the leading edge and approaches μN only asymptotically.
        let large = creep(0.0, 8e-3, 0.0);
        assert!((fy(&parabolic, large) + 1.0).abs() < 1e-9);
        assert!(fy(&elliptic, large) > -0.999);
        // Its centre peak is 4/3 of Hertz's, so where traction concentrates in the middle, as in
        // large pure spin, the parabolic bound permits clearly more force.
        let spin = creep(0.0, 0.0, 0.8);
        assert!(fy(&parabolic, spin) < 1.1 * fy(&elliptic, spin));
    }

    #[test]
    fn forces_are_odd_and_bounded() {
        let law = fastsim(TractionBound::Elliptic, 20);
        let p = patch(0.7);
        let f = law.forces(&p, &creep(2e-3, -1e-3, 0.8), 1.0);
        let g = law.forces(&p, &creep(-2e-3, 1e-3, -0.8), 1.0);
        assert!((f.fx + g.fx).abs() < 1e-9 * Q && (f.fy + g.fy).abs() < 1e-9 * Q);
        assert!((f.mz + g.mz).abs() < 1e-9 * Q * p.a);
        assert!(f.tangential_magnitude() <= MU * Q * (1.0 + 1e-12));
    }

    #[test]
    fn friction_power_non_negative() {
        for bound in [TractionBound::Elliptic, TractionBound::Parabolic] {
            let law = fastsim(bound, 20);
            for g in [0.3, 1.0, 3.0] {
                for xi in [-0.05, -1e-3, 0.0, 2e-4, 0.01] {
                    for eta in [-0.02, -1e-4, 0.0, 1e-3, 0.05] {
                        for phi in [-5.0, -0.3, 0.0, 0.1, 2.0] {
                            let c = creep(xi, eta, phi);
                            let f = law.forces(&patch(g), &c, 10.0);
                            assert!(friction_power(&f, &c, 10.0) >= 0.0, "{c:?} {f:?}");
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn unloaded_or_frictionless_gives_zero() {
        let mut law = fastsim(TractionBound::Elliptic, 10);
        let c = creep(1e-3, 1e-3, 0.1);
        let unloaded = ContactPatch {
            a: 0.0,
            b: 0.0,
            normal_force: 0.0,
        };
        assert_eq!(law.forces(&unloaded, &c, 1.0), CreepForces::default());
        law.friction_coefficient = 0.0;
        assert_eq!(law.forces(&patch(1.0), &c, 1.0), CreepForces::default());
    }

    #[test]
    fn strip_wise_on_an_ellipse_equals_fastsim_on_the_ellipse() {
        use crate::contact::normal::pressure_grid::ellipse_strips;
        let law = fastsim(TractionBound::Elliptic, 30);
        for g in [0.4, 1.0, 2.5] {
            let p = patch(g);
            // Other strips than the ellipse's 30: the two agree to their discretisation.
            let strips = ellipse_strips(p.a, p.b, 1.0, 45);
            for c in [
                creep(1e-4, 0.0, 0.0),
                creep(2e-3, 0.0, 0.0),
                creep(0.0, -1e-3, 0.0),
                creep(-4e-4, 6e-4, 0.0),
                creep(0.0, 0.0, 0.3),
                creep(5e-4, -2e-4, 0.5),
                creep(0.05, 0.0, 0.0),
            ] {
                let creepages = rigid_strip_creepages(&strips, &c);
                let strip_patch = StripPatch {
                    strips: &strips,
                    creepages: &creepages,
                    equivalent: p,
                };
                let f = law.strip_forces(&strip_patch, 1.0);
                let e = law.forces(&p, &c, 1.0);
                let scale = e.tangential_magnitude();
                let err = (f.fx - e.fx).hypot(f.fy - e.fy) / scale;
                eprintln!(
                    "a/b {g} {c:?}: strips {f:?} ellipse {e:?} ({:.3} %)",
                    100.0 * err
                );
                assert!(err < 0.015, "a/b {g} {c:?}: {f:?} against {e:?}");
                if c.spin != 0.0 {
                    assert!((f.mz / e.mz - 1.0).abs() < 0.02, "Mz {f:?} against {e:?}");
                }
            }
        }
    }

    #[test]
    fn the_traction_grid_sums_to_the_forces() {
        use crate::contact::normal::pressure_grid::ellipse_strips;
        let law = fastsim(TractionBound::Elliptic, 24);
        let sum = |grid: &TractionGrid| {
            grid.elements
                .iter()
                .map(TractionElement::force)
                .fold(CreepForces::default(), |s, f| CreepForces {
                    fx: s.fx + f.fx,
                    fy: s.fy + f.fy,
                    mz: s.mz + f.mz,
                })
        };
        let close = |a: CreepForces, b: CreepForces| {
            let scale = MU * Q;
            (a.fx - b.fx).abs() < 1e-9 * scale
                && (a.fy - b.fy).abs() < 1e-9 * scale
                && (a.mz - b.mz).abs() < 1e-9 * scale * 1e-2
        };
        for g in [0.5, 1.7] {
            let p = patch(g);
            for c in [
                creep(1e-4, 0.0, 0.0),
                creep(-8e-4, 5e-4, 0.4),
                creep(0.0, 0.0, 1.5),
            ] {
                let grid = law.traction_grid(&p, &c);
                assert_eq!(grid.elements.len(), 24 * 24);
                let (total, forces) = (sum(&grid), law.forces(&p, &c, 1.0));
                assert!(close(total, forces), "{c:?}: {total:?} against {forces:?}");
                assert!(forces.tangential_magnitude() > 0.0);
                // Strip by strip on the ellipse cut into other strips.
                let strips = ellipse_strips(p.a, p.b, 1.0, 31);
                let creepages = rigid_strip_creepages(&strips, &c);
                let strip_patch = StripPatch {
                    strips: &strips,
                    creepages: &creepages,
                    equivalent: p,
                };
                let grid = law.strip_traction_grid(&strip_patch);
                assert_eq!(grid.elements.len(), 24 * 31);
                let forces = law.strip_forces(&strip_patch, 1.0);
                assert!(close(sum(&grid), forces), "strips {c:?}");
            }
        }
    }

    #[test]
    fn no_creepage_no_traction_and_full_slip_at_the_bound() {
        let law = fastsim(TractionBound::Elliptic, 20);
        let p = patch(0.8);
        let rest = law.traction_grid(&p, &creep(0.0, 0.0, 0.0));
        assert_eq!(rest.elements.len(), 400);
        assert!(rest
            .elements
            .iter()
            .all(|e| !e.slipping && e.magnitude() == 0.0 && e.bound > 0.0));
        for c in [creep(0.5, 0.0, 0.0), creep(-0.3, 0.4, 2.0)] {
            let grid = law.traction_grid(&p, &c);
            assert!(!grid.elements.is_empty());
            for e in &grid.elements {
                assert!(e.slipping, "{c:?}: stick at {e:?}");
                assert!((e.magnitude() / e.bound - 1.0).abs() < 1e-12, "{e:?}");
            }
        }
        // A small creepage leaves the leading part in adhesion, the trailing edge slipping.
        let partial = law.traction_grid(&p, &creep(3e-3, 0.0, 0.0));
        let centre_strip: Vec<&TractionElement> = partial.elements[200..220].iter().collect();
        assert!(!centre_strip[0].slipping && centre_strip[19].slipping);
        assert_eq!(partial.friction_coefficient, MU);
    }
}
