//! Hertz's elliptic contact of two convex elastic bodies (Hertz 1882; Johnson, Contact Mechanics §4.2).
//!
//! Principal relative curvatures A (rolling plane, x) and B (lateral plane, y), both in 1/m, with
//! A = ½(1/R1x + 1/R2x) and B = ½(1/R1y + 1/R2y) for aligned principal axes. The contact ellipse
//! has semi-axis `a` along x and `b` along y; the longer axis lies in the plane of the smaller
//! curvature. With c₀ = [3πN(k1 + k2)/(4(A + B))]^(1/3) = [3N/(4E*(A + B))]^(1/3) the semi-axes
//! are a = m·c₀, b = n·c₀ \[pub\]; so here `m`, `n` belong to a and b: m > 1 > n when A < B, and
//! m < 1 < n when A > B (then the check table values apply with m and n swapped).

use super::elliptic::complete_elliptic_integrals;
use super::Material;
use std::f64::consts::PI;

/// Reasons why a Hertz contact cannot be computed.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum HertzError {
    /// A principal relative curvature is not positive: conformal or counter-formal contact.
    #[error(
        "non-Hertzian contact: relative curvatures A = {curv_a} 1/m (rolling) and \
         B = {curv_b} 1/m (lateral) must both be positive"
    )]
    NonHertzian {
        /// Relative curvature in the rolling plane (1/m).
        curv_a: f64,
        /// Relative curvature in the lateral plane (1/m).
        curv_b: f64,
    },
    /// A curvature is NaN or infinite.
    #[error("relative curvature must be finite: A = {curv_a} 1/m, B = {curv_b} 1/m")]
    NonFiniteCurvature {
        /// Relative curvature in the rolling plane (1/m).
        curv_a: f64,
        /// Relative curvature in the lateral plane (1/m).
        curv_b: f64,
    },
    /// A radius of curvature is zero or NaN.
    #[error("radius of curvature must be non-zero and not NaN (use infinity for straight): {0} m")]
    InvalidRadius(f64),
    /// The normal force is negative, NaN or infinite.
    #[error("normal force must be finite and non-negative: {0} N")]
    InvalidNormalForce(f64),
    /// The material constants are not physical.
    #[error(
        "invalid material: shear modulus {shear_modulus} Pa must be positive and finite, \
         Poisson ratio {poisson_ratio} within (-1, 0.5]"
    )]
    InvalidMaterial {
        /// Shear modulus (Pa).
        shear_modulus: f64,
        /// Poisson ratio (-).
        poisson_ratio: f64,
    },
    /// The axis-ratio iteration failed (not expected for valid input; reported, never hidden).
    #[error("Hertz eccentricity iteration did not converge for curvature ratio {0}")]
    NotConverged(f64),
}

/// Hertz contact ellipse under a given normal force.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HertzEllipse {
    /// Semi-axis along the rolling direction x (m).
    pub a: f64,
    /// Semi-axis in the lateral direction y (m).
    pub b: f64,
    /// Normal approach (mutual penetration) of distant points δ (m).
    pub approach: f64,
    /// Maximum pressure p₀ = 3N/(2πab) at the centre (Pa).
    pub max_pressure: f64,
    /// Hertz coefficient of `a`: a = m·c₀ (-).
    pub m: f64,
    /// Hertz coefficient of `b`: b = n·c₀ (-).
    pub n: f64,
}

/// Shape of the ellipse, independent of the force: coefficients and the integral K(e).
#[derive(Debug, Clone, Copy)]
struct EllipseShape {
    /// Coefficient of the major semi-axis, [2E(e)/(π(1 − e²))]^(1/3) ≥ 1.
    m_major: f64,
    /// Coefficient of the minor semi-axis, [2E(e)√(1 − e²)/π]^(1/3) ≤ 1.
    n_minor: f64,
    /// K(e) of the eccentricity e, for the approach.
    first_kind: f64,
    /// True when the major axis lies along x (A ≤ B).
    major_along_x: bool,
}

/// Iteration cap of the axis-ratio solve; the safeguarded secant needs about 6–10 steps.
const MAX_SHAPE_ITERATIONS: usize = 100;

/// Curvature ratio B/A (≥ 1) of an ellipse with axis ratio k' = minor/major (Johnson eq. 4.2x):
/// B/A = (E/k'² − K)/(K − E) = (K e² − (K − E))/(k'² (K − E)), written free of cancellation.
fn curvature_ratio(k_prime: f64) -> f64 {
    let i = complete_elliptic_integrals(k_prime);
    let e_squared = (1.0 - k_prime) * (1.0 + k_prime);
    (i.first_kind * e_squared - i.first_minus_second) / (k_prime * k_prime * i.first_minus_second)
}

/// Axis ratio k' = minor/major in (0, 1] for the curvature ratio `ratio` = max/min ≥ 1.
fn solve_axis_ratio(ratio: f64) -> Result<f64, HertzError> {
    if ratio - 1.0 <= 1e-13 {
        return Ok(1.0);
    }
    let ln_ratio = ratio.ln();
    // Residual in t = ln k': decreasing, positive for too small k', zero at the solution.
    let residual = |t: f64| curvature_ratio(t.exp()).ln() - ln_ratio;
    // Bracket: k' = 1 gives ratio 1 (residual < 0); k' = 1/ratio gives a ratio above the target.
    let mut lo = -ln_ratio;
    let mut f_lo = residual(lo);
    let mut widen = 0;
    while f_lo <= 0.0 {
        lo *= 2.0;
        f_lo = residual(lo);
        widen += 1;
        if widen > 60 || !f_lo.is_finite() {
            return Err(HertzError::NotConverged(ratio));
        }
    }
    let mut hi = 0.0_f64;
    // Start from Greenwood's estimate b/a ≈ (A/B)^(2/3), then secant steps kept in the bracket.
    let mut t_prev = lo;
    let mut f_prev = f_lo;
    let mut t = -2.0 / 3.0 * ln_ratio;
    for _ in 0..MAX_SHAPE_ITERATIONS {
        let f = residual(t);
        if f == 0.0 {
            return Ok(t.exp());
        }
        if f > 0.0 {
            lo = t;
        } else {
            hi = t;
        }
        let mut t_next = t - f * (t - t_prev) / (f - f_prev);
        if !(t_next > lo && t_next < hi) {
            t_next = 0.5 * (lo + hi);
        }
        if (t_next - t).abs() <= 1e-14 * (1.0 + t.abs()) {
            return Ok(t_next.exp());
        }
        t_prev = t;
        f_prev = f;
        t = t_next;
    }
    Err(HertzError::NotConverged(ratio))
}

fn validate_material(material: &Material) -> Result<(), HertzError> {
    let g = material.shear_modulus;
    let nu = material.poisson_ratio;
    if g > 0.0 && g.is_finite() && nu > -1.0 && nu <= 0.5 {
        Ok(())
    } else {
        Err(HertzError::InvalidMaterial {
            shear_modulus: g,
            poisson_ratio: nu,
        })
    }
}

fn validate_curvatures(curv_a: f64, curv_b: f64) -> Result<(), HertzError> {
    if curv_a.is_nan() || curv_b.is_nan() || curv_a.is_infinite() || curv_b.is_infinite() {
        return Err(HertzError::NonFiniteCurvature { curv_a, curv_b });
    }
    if curv_a <= 0.0 || curv_b <= 0.0 {
        return Err(HertzError::NonHertzian { curv_a, curv_b });
    }
    Ok(())
}

impl EllipseShape {
    /// Ellipse shape from the curvatures (validated by the caller): Hertz's m, n (Hertz 1882).
    fn from_curvatures(curv_a: f64, curv_b: f64) -> Result<Self, HertzError> {
        let major_along_x = curv_a <= curv_b;
        let ratio = curv_a.max(curv_b) / curv_a.min(curv_b);
        let k_prime = solve_axis_ratio(ratio)?;
        let i = complete_elliptic_integrals(k_prime);
        Ok(Self {
            m_major: (2.0 * i.second_kind / (PI * k_prime * k_prime)).cbrt(),
            n_minor: (2.0 * i.second_kind * k_prime / PI).cbrt(),
            first_kind: i.first_kind,
            major_along_x,
        })
    }

    /// Coefficients (m, n) of the semi-axes a (along x) and b (along y).
    fn coefficients(&self) -> (f64, f64) {
        if self.major_along_x {
            (self.m_major, self.n_minor)
        } else {
            (self.n_minor, self.m_major)
        }
    }

    /// Approach per unit c₀: δ = p₀·b_minor·K(e)/E* = 3N K(e)/(2π a_major E*) (Johnson eq. 3.61) (m).
    fn approach(&self, normal_force: f64, c0: f64, contact_modulus: f64) -> f64 {
        if normal_force == 0.0 {
            return 0.0;
        }
        3.0 * normal_force * self.first_kind / (2.0 * PI * self.m_major * c0 * contact_modulus)
    }
}

/// Length scale c₀ = [3N/(4E*(A + B))]^(1/3) of the Hertz semi-axes (m).
fn length_scale(normal_force: f64, curv_sum: f64, contact_modulus: f64) -> f64 {
    (3.0 * normal_force / (4.0 * contact_modulus * curv_sum)).cbrt()
}

/// A Hertz contact before its force: the validated curvatures' sum, the contact modulus and the
/// ellipse's shape, its axis ratio solved once for the stiffness and the ellipse under any force.
#[derive(Debug, Clone, Copy)]
pub struct HertzShape {
    /// Sum of the principal relative curvatures A + B (1/m).
    curv_sum: f64,
    /// Contact modulus E* (Pa).
    contact_modulus: f64,
    /// Axis coefficients and K(e) of the ellipse.
    shape: EllipseShape,
}

impl HertzShape {
    /// Shape of the contact of curvatures A (x), B (y) in 1/m: B/A = (E/k'² − K)/(K − E) solved
    /// for the axis ratio k' (Hertz 1882); errors for non-Hertzian input or invalid material.
    pub fn new(curv_a: f64, curv_b: f64, material: &Material) -> Result<HertzShape, HertzError> {
        validate_material(material)?;
        validate_curvatures(curv_a, curv_b)?;
        Ok(HertzShape {
            curv_sum: curv_a + curv_b,
            contact_modulus: material.contact_modulus(),
            shape: EllipseShape::from_curvatures(curv_a, curv_b)?,
        })
    }

    /// Hertz constant K_H = δ₁^(−3/2), δ₁ the approach under 1 N (Hertz 1882) (N/m^1.5).
    pub fn hertz_constant(&self) -> f64 {
        let c0_unit = length_scale(1.0, self.curv_sum, self.contact_modulus);
        let approach_unit = self.shape.approach(1.0, c0_unit, self.contact_modulus);
        approach_unit.powf(-1.5)
    }

    /// Force N = K_H δ^(3/2) and stiffness dN/dδ = (3/2) K_H δ^(1/2) at δ ≥ 0 (m) (N, N/m).
    pub fn force_and_stiffness(&self, approach: f64) -> (f64, f64) {
        let k = self.hertz_constant();
        let root = approach.sqrt();
        (k * approach * root, 1.5 * k * root)
    }

    /// Ellipse under force N ≥ 0 (N): a = m·c₀, b = n·c₀, δ, p₀ = 3N/(2πab) (m, m, m, Pa).
    ///
    /// A zero force gives a zero-size ellipse (a = b = δ = p₀ = 0, m and n still the shape);
    /// a negative force is an error: the normal contact cannot pull.
    pub fn ellipse(&self, normal_force: f64) -> Result<HertzEllipse, HertzError> {
        if normal_force.is_nan() || normal_force < 0.0 || normal_force.is_infinite() {
            return Err(HertzError::InvalidNormalForce(normal_force));
        }
        let c0 = length_scale(normal_force, self.curv_sum, self.contact_modulus);
        let (m, n) = self.shape.coefficients();
        let a = m * c0;
        let b = n * c0;
        let max_pressure = if normal_force > 0.0 {
            3.0 * normal_force / (2.0 * PI * a * b)
        } else {
            0.0
        };
        Ok(HertzEllipse {
            a,
            b,
            approach: self.shape.approach(normal_force, c0, self.contact_modulus),
            max_pressure,
            m,
            n,
        })
    }
}

/// Distinct contacts whose shapes a [`HertzShapeMemo`] keeps: both wheels of four wheelsets.
const MEMO_ENTRIES: usize = 8;

/// The shapes of the last few distinct contacts, each under the exact bits of its curvatures
/// and material: the shape is a pure function of these, so a repeat returns the very shape the
/// solve would give, and a contact that keeps its curvatures skips the solve.
#[derive(Debug, Clone, Copy, Default)]
pub struct HertzShapeMemo {
    /// Bits of (A, B, G, ν) and the shape solved for them.
    entries: [Option<([u64; 4], HertzShape)>; MEMO_ENTRIES],
    /// The entry the next new contact replaces (the oldest).
    next: usize,
}

impl HertzShapeMemo {
    /// [`HertzShape::new`] of curvatures A, B (1/m) and `material`, kept for a repeat (Hertz 1882).
    pub fn shape(
        &mut self,
        curv_a: f64,
        curv_b: f64,
        material: &Material,
    ) -> Result<HertzShape, HertzError> {
        let key = [
            curv_a.to_bits(),
            curv_b.to_bits(),
            material.shear_modulus.to_bits(),
            material.poisson_ratio.to_bits(),
        ];
        let kept = self.entries.iter().flatten().find(|(bits, _)| *bits == key);
        if let Some((_, shape)) = kept {
            return Ok(*shape);
        }
        let shape = HertzShape::new(curv_a, curv_b, material)?;
        self.entries[self.next] = Some((key, shape));
        self.next = (self.next + 1) % MEMO_ENTRIES;
        Ok(shape)
    }
}

impl HertzEllipse {
    /// Hertz ellipse from the principal relative curvatures A (x), B (y) in 1/m and force N ≥ 0 (N).
    ///
    /// The shape is solved anew; with several forces on one contact use [`HertzShape::ellipse`].
    pub fn from_curvatures(
        curv_a: f64,
        curv_b: f64,
        normal_force: f64,
        material: &Material,
    ) -> Result<HertzEllipse, HertzError> {
        HertzShape::new(curv_a, curv_b, material)?.ellipse(normal_force)
    }

    /// Hertz ellipse of a wheel on a straight rail from radii (m) and normal force (N).
    ///
    /// Radii are convex positive, concave negative, `f64::INFINITY` for a straight generator;
    /// the rail's longitudinal radius is infinite: A = 1/(2R_wheel), B = ½(1/R_wy + 1/R_ry).
    pub fn from_radii(
        wheel_rolling_radius: f64,
        wheel_transverse_radius: f64,
        rail_transverse_radius: f64,
        normal_force: f64,
        material: &Material,
    ) -> Result<HertzEllipse, HertzError> {
        let (curv_a, curv_b) = curvatures_from_radii(
            wheel_rolling_radius,
            wheel_transverse_radius,
            rail_transverse_radius,
        )?;
        Self::from_curvatures(curv_a, curv_b, normal_force, material)
    }

    /// Normal force carried by this ellipse, N = (2π/3)·a·b·p₀ (Hertz pressure integral) (N).
    pub fn normal_force(&self) -> f64 {
        2.0 * PI / 3.0 * self.a * self.b * self.max_pressure
    }
}

/// Curvature 1/R of a signed radius (1/m); zero or NaN radii are errors, infinity is straight.
fn curvature(radius: f64) -> Result<f64, HertzError> {
    if radius == 0.0 || radius.is_nan() {
        Err(HertzError::InvalidRadius(radius))
    } else {
        Ok(1.0 / radius)
    }
}

/// Relative curvatures (A, B) of wheel on rail from the signed radii (1/m).
fn curvatures_from_radii(
    wheel_rolling_radius: f64,
    wheel_transverse_radius: f64,
    rail_transverse_radius: f64,
) -> Result<(f64, f64), HertzError> {
    let curv_a = 0.5 * curvature(wheel_rolling_radius)?;
    let curv_b = 0.5 * (curvature(wheel_transverse_radius)? + curvature(rail_transverse_radius)?);
    Ok((curv_a, curv_b))
}

/// Hertz constant K_H of N = K_H·δ^(3/2) for curvatures A, B (1/m) (Hertz 1882) (N/m^1.5).
pub fn hertz_constant(curv_a: f64, curv_b: f64, material: &Material) -> Result<f64, HertzError> {
    HertzShape::new(curv_a, curv_b, material).map(|shape| shape.hertz_constant())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Curvatures (A, B) = (1, (1 + cos θ)/(1 − cos θ)) so that cos θ = (B − A)/(A + B).
    fn curvatures_for_theta(theta_deg: f64) -> (f64, f64) {
        let c = theta_deg.to_radians().cos();
        (1.0, (1.0 + c) / (1.0 - c))
    }

    #[test]
    fn m_n_match_check_table_of_contact_reference() {
        let table = [
            (20.0, 3.816, 0.412),
            (30.0, 2.731, 0.493),
            (40.0, 2.136, 0.567),
            (45.0, 1.926, 0.604),
            (50.0, 1.754, 0.641),
            (60.0, 1.486, 0.717),
            (70.0, 1.285, 0.800),
            (80.0, 1.128, 0.893),
            (90.0, 1.0, 1.0),
        ];
        let steel = Material::steel();
        for (theta, m_ref, n_ref) in table {
            let (ca, cb) = curvatures_for_theta(theta);
            let e = HertzEllipse::from_curvatures(ca, cb, 1.0e5, &steel).unwrap();
            assert!((e.m / m_ref - 1.0).abs() < 0.005, "θ={theta}: m={}", e.m);
            assert!((e.n / n_ref - 1.0).abs() < 0.005, "θ={theta}: n={}", e.n);
            // Swapped orientation: the long axis turns to y, m and n swap.
            let s = HertzEllipse::from_curvatures(cb, ca, 1.0e5, &steel).unwrap();
            assert!((s.n / m_ref - 1.0).abs() < 0.005, "θ={theta} swapped");
            assert!((s.m / n_ref - 1.0).abs() < 0.005, "θ={theta} swapped");
            assert!((s.a - e.b).abs() <= 1e-12 * e.b && (s.b - e.a).abs() <= 1e-12 * e.a);
        }
    }

    #[test]
    fn sphere_on_plane_matches_closed_form() {
        let steel = Material::steel();
        let young = steel.young_modulus();
        let nu = steel.poisson_ratio;
        // 1/E* = (1 − ν1²)/E1 + (1 − ν2²)/E2, both bodies steel.
        let e_star = 1.0 / (2.0 * (1.0 - nu * nu) / young);
        let radius = 0.46;
        let force = 1.0e5;
        // Sphere on a plane: A = B = 1/(2R).
        let e = HertzEllipse::from_radii(radius, radius, f64::INFINITY, force, &steel).unwrap();
        let a_ref = (3.0 * force * radius / (4.0 * e_star)).cbrt();
        let delta_ref = a_ref * a_ref / radius;
        let p0_ref = 3.0 * force / (2.0 * PI * a_ref * a_ref);
        assert!((e.a / a_ref - 1.0).abs() < 1e-12);
        assert!((e.b / a_ref - 1.0).abs() < 1e-12);
        assert!((e.approach / delta_ref - 1.0).abs() < 1e-12);
        assert!((e.max_pressure / p0_ref - 1.0).abs() < 1e-12);
        let k = hertz_constant(0.5 / radius, 0.5 / radius, &steel).unwrap();
        assert!((k / (4.0 / 3.0 * e_star * radius.sqrt()) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn hertz_constant_reproduces_force_from_approach() {
        let steel = Material::steel();
        for (ca, cb) in [(1.1, 3.3), (2.5, 0.4), (1.0, 150.0)] {
            let k = hertz_constant(ca, cb, &steel).unwrap();
            for force in [1.0e3, 5.0e4, 1.2e5] {
                let e = HertzEllipse::from_curvatures(ca, cb, force, &steel).unwrap();
                assert!((k * e.approach.powf(1.5) / force - 1.0).abs() < 1e-12);
                assert!((e.normal_force() / force - 1.0).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn axis_ratio_follows_curvature_ratio_and_scales_with_force() {
        let steel = Material::steel();
        // Wheel r = 0.46 m, rail head crown 0.3 m: A < B, so the long axis is along x.
        let e1 = HertzEllipse::from_radii(0.46, f64::INFINITY, 0.3, 1.0e5, &steel).unwrap();
        assert!(e1.a > e1.b);
        let e8 = HertzEllipse::from_radii(0.46, f64::INFINITY, 0.3, 8.0e5, &steel).unwrap();
        // a, b ∝ N^(1/3), δ ∝ N^(2/3), p0 ∝ N^(1/3).
        assert!((e8.a / e1.a - 2.0).abs() < 1e-12);
        assert!((e8.b / e1.b - 2.0).abs() < 1e-12);
        assert!((e8.approach / e1.approach - 4.0).abs() < 1e-12);
        assert!((e8.max_pressure / e1.max_pressure - 2.0).abs() < 1e-12);
    }

    #[test]
    fn non_hertzian_curvature_is_reported() {
        let steel = Material::steel();
        // Concave wheel flange root (−0.015 m) in a rail gauge corner of 0.013 m: B < 0.
        let r = HertzEllipse::from_radii(0.46, -0.012, 0.013, 1.0e5, &steel);
        assert!(matches!(r, Err(HertzError::NonHertzian { curv_b, .. }) if curv_b < 0.0));
        // Exactly conformal (B = 0).
        let r = HertzEllipse::from_radii(0.46, -0.3, 0.3, 1.0e5, &steel);
        assert!(matches!(r, Err(HertzError::NonHertzian { .. })));
        assert!(matches!(
            hertz_constant(0.0, 1.0, &steel),
            Err(HertzError::NonHertzian { .. })
        ));
    }

    #[test]
    fn invalid_input_is_reported() {
        let steel = Material::steel();
        assert!(matches!(
            HertzEllipse::from_curvatures(1.0, 2.0, -1.0, &steel),
            Err(HertzError::InvalidNormalForce(_))
        ));
        assert!(matches!(
            HertzEllipse::from_radii(0.0, 1.0, 1.0, 1.0, &steel),
            Err(HertzError::InvalidRadius(_))
        ));
        assert!(matches!(
            HertzEllipse::from_curvatures(f64::NAN, 2.0, 1.0, &steel),
            Err(HertzError::NonFiniteCurvature { .. })
        ));
        let rubber_like = Material {
            shear_modulus: 1.0e6,
            poisson_ratio: 0.6,
        };
        assert!(matches!(
            HertzEllipse::from_curvatures(1.0, 2.0, 1.0, &rubber_like),
            Err(HertzError::InvalidMaterial { .. })
        ));
    }

    #[test]
    fn zero_force_gives_zero_size_ellipse() {
        let e = HertzEllipse::from_curvatures(1.0, 3.0, 0.0, &Material::steel()).unwrap();
        assert_eq!((e.a, e.b, e.approach, e.max_pressure), (0.0, 0.0, 0.0, 0.0));
        assert!((e.m / 1.486 - 1.0).abs() < 0.005);
    }

    #[test]
    fn memo_returns_the_solved_shape_of_exactly_these_curvatures_and_material() {
        let steel = Material::steel();
        let softer = Material {
            shear_modulus: 0.5 * steel.shear_modulus,
            ..steel
        };
        let mut memo = HertzShapeMemo::default();
        // More distinct contacts than entries, then each again: old ones are solved anew.
        for round in 0..2 {
            for k in 0..=MEMO_ENTRIES {
                let curv_b = 1.5 + k as f64;
                for material in [steel, softer] {
                    let kept = memo.shape(0.8, curv_b, &material).unwrap();
                    let solved = HertzShape::new(0.8, curv_b, &material).unwrap();
                    assert_eq!(kept.ellipse(9.0e4), solved.ellipse(9.0e4), "round {round}");
                    assert_eq!(kept.hertz_constant(), solved.hertz_constant());
                }
            }
        }
        assert!(matches!(
            memo.shape(0.8, -1.0, &steel),
            Err(HertzError::NonHertzian { .. })
        ));
    }

    #[test]
    fn extreme_curvature_ratio_converges() {
        let steel = Material::steel();
        for ratio in [1.0 + 1e-9, 1.0 + 1e-6, 1e3, 1e6] {
            let e = HertzEllipse::from_curvatures(1.0, ratio, 1.0e5, &steel).unwrap();
            assert!(e.a >= e.b && e.a.is_finite() && e.b > 0.0, "ratio {ratio}");
            // Residual of the shape equation at the solution.
            let back = curvature_ratio(e.b / e.a);
            assert!((back / ratio - 1.0).abs() < 1e-9, "ratio {ratio}: {back}");
        }
    }
}
