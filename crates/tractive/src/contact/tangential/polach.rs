//! Polach's creep-force model with falling friction and spin (Polach 1999, 2005).
//!
//! The translational force follows Polach 2005 \[pub\]:
//! F = (2Qμ/π)[k_A ε/(1 + (k_A ε)²) + arctan(k_S ε)], ε = (2/3)(Cπa²b/(Qμ)) s with
//! C = (3/8)(G/a)√((C11 ξ)² + (C22 η)²)/s, so ε = (πGab/(4Qμ))√((C11 ξ)² + (C22 η)²) \[der\]
//! needs no division by s; the force is split along the creepage direction (ξ, η)/s.
//! Friction falls with the slip velocity w = s·V_ref: μ = μ0[(1 − A)e^(−Bw) + A] \[pub\].
//!
//! Spin (Polach 1999): the lateral creepage is augmented to s_yC = η + φa when that exceeds |η|,
//! s_C = √(ξ² + s_yC²), and the spin part of F_y saturates with
//! K_M = 1 − (1 − |ε_M|/3)³ (|ε_M| ≤ 3, else 1), F_yS = −(9/16) a Q μ K_M K_S φ/s_C,
//! K_S = 1 + 6.3(1 − e^(−a/b)) \[pub\]. Here ε_M = (16/9) G b√(ab) C23 s_C/(Q μ K_S) is
//! normalised \[der\] so that F_yS equals Kalker's −G(ab)^(3/2) C23 φ for small creepage, i.e.
//! F_yS = −G(ab)^(3/2) C23 φ · K_M/ε_M. Polach gives no spin moment; here M_z is Kalker's linear
//! moment reduced by the same factor K_M/ε_M \[der\], which keeps the η–φ coupling reciprocal and
//! the frictional power non-negative. Finally the resultant tangential force is limited to μQ
//! (all three components scaled alike), since the spin part alone may exceed it.

use super::kalker::KalkerCoefficients;
use super::{ContactPatch, CreepForceLaw, CreepForces, Creepage};
use crate::contact::normal::Material;
use std::f64::consts::PI;

/// Parameters of Polach's model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PolachParams {
    /// Reduction factor k_A of the creep stiffness in the adhesion area (-).
    pub k_a: f64,
    /// Reduction factor k_S of the creep stiffness in the slip area (-).
    pub k_s: f64,
    /// Static (maximum) friction coefficient μ0 (-).
    pub mu0: f64,
    /// Ratio A = μ∞/μ0 of friction at infinite slip velocity to static friction (-).
    pub fall_ratio: f64,
    /// Exponential rate B of the friction decrease with slip velocity (s/m).
    pub fall_rate: f64,
}

impl PolachParams {
    /// Dry rail: k_A = 1.00, k_S = 0.40, μ0 = 0.55, A = 0.40, B = 0.60 s/m [pub: Polach, Wear 2005, Table 2].
    pub const fn dry() -> Self {
        Self {
            k_a: 1.0,
            k_s: 0.4,
            mu0: 0.55,
            fall_ratio: 0.4,
            fall_rate: 0.6,
        }
    }

    /// Wet rail: k_A = 0.30, k_S = 0.75, μ0 = 0.30, A = 0.40, B = 0.16 s/m [as commonly quoted; not verified].
    pub const fn wet() -> Self {
        Self {
            k_a: 0.3,
            k_s: 0.75,
            mu0: 0.3,
            fall_ratio: 0.4,
            fall_rate: 0.16,
        }
    }

    /// Linear fits in μ0 of one open simulator: k_A = 2.8μ0 − 0.54, k_S = 1.2μ0 − 0.26,
    /// B = 1.6μ0 − 0.28 s/m, A = 0.4 [as quoted in the contact reference; not verified].
    pub fn wet_linear_fit(mu0: f64) -> Self {
        Self {
            k_a: 2.8 * mu0 - 0.54,
            k_s: 1.2 * mu0 - 0.26,
            mu0,
            fall_ratio: 0.4,
            fall_rate: 1.6 * mu0 - 0.28,
        }
    }

    /// Polach 1999 form: no stiffness reduction (k_A = k_S = 1) and constant friction μ0 (A = 1).
    pub const fn original(mu0: f64) -> Self {
        Self {
            k_a: 1.0,
            k_s: 1.0,
            mu0,
            fall_ratio: 1.0,
            fall_rate: 0.0,
        }
    }

    /// Smallest μ0 of the wet linear fit that keeps k_S = 1.2μ0 − 0.26 positive, 0.26/1.2 \[der\].
    pub const WET_FIT_MIN_FRICTION: f64 = 0.26 / 1.2;

    /// Whether the parameters describe a creep force opposing the creepage and a friction that
    /// falls, if at all, to a positive floor: k_A, k_S, μ0 > 0, 0 < A ≤ 1, B ≥ 0; else the rule broken.
    pub fn check(&self) -> Result<(), String> {
        let rules: [ParameterRule; 5] = [
            ("k_A", self.k_a, |v| v > 0.0, "> 0"),
            ("k_S", self.k_s, |v| v > 0.0, "> 0"),
            ("μ0", self.mu0, |v| v > 0.0, "> 0"),
            ("A", self.fall_ratio, |v| v > 0.0 && v <= 1.0, "in (0, 1]"),
            ("B", self.fall_rate, |v| v >= 0.0, ">= 0 s/m"),
        ];
        match rules
            .iter()
            .find(|(_, value, holds, _)| !(value.is_finite() && holds(*value)))
        {
            Some((name, value, _, rule)) => Err(format!("{name} must be {rule}, got {value:.4}")),
            None => Ok(()),
        }
    }

    /// The same parameters with the static friction replaced by `mu0`.
    pub const fn with_friction(self, mu0: f64) -> Self {
        Self { mu0, ..self }
    }

    /// Friction coefficient at slip velocity w, μ = μ0[(1 − A)e^(−Bw) + A] (Polach 2005) (-).
    pub fn friction_at(&self, slip_velocity: f64) -> f64 {
        let a = self.fall_ratio;
        self.mu0 * ((1.0 - a) * (-self.fall_rate * slip_velocity.abs()).exp() + a)
    }
}

/// A parameter's name, its value, the rule it must satisfy and that rule as text.
type ParameterRule = (&'static str, f64, fn(f64) -> bool, &'static str);

/// Polach's creep-force law (Polach 1999, 2005).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Polach {
    /// Model parameters.
    pub params: PolachParams,
    /// Material of wheel and rail.
    pub material: Material,
}

/// Polach's saturation function (2/π)[k_A ε/(1 + (k_A ε)²) + arctan(k_S ε)] of ε ≥ 0 (-).
fn saturation(k_a: f64, k_s: f64, epsilon: f64) -> f64 {
    let ka_eps = k_a * epsilon;
    2.0 / PI * (ka_eps / (1.0 + ka_eps * ka_eps) + (k_s * epsilon).atan())
}

/// Spin reduction K_M(ε)/ε with K_M = 1 − (1 − ε/3)³ for ε ≤ 3, 1 beyond (Polach 1999) (-).
fn spin_reduction(epsilon_m: f64) -> f64 {
    if epsilon_m <= 3.0 {
        1.0 - epsilon_m / 3.0 + epsilon_m * epsilon_m / 27.0
    } else {
        1.0 / epsilon_m
    }
}

impl CreepForceLaw for Polach {
    /// Creep forces by Polach's model (Polach 1999, 2005; see module docs) (N, N, N·m).
    fn forces(
        &self,
        patch: &ContactPatch,
        creepage: &Creepage,
        reference_speed: f64,
    ) -> CreepForces {
        let coefficients = KalkerCoefficients::at(patch.a / patch.b, self.material.poisson_ratio);
        self.forces_with(patch, &coefficients, creepage, reference_speed)
    }
}

impl Polach {
    /// Creep forces by Polach's model with Kalker's coefficients already known for this patch's
    /// a/b (a patch of fixed shape need not look them up at every call) (N, N, N·m).
    pub fn forces_with(
        &self,
        patch: &ContactPatch,
        c: &KalkerCoefficients,
        creepage: &Creepage,
        reference_speed: f64,
    ) -> CreepForces {
        let p = &self.params;
        if !patch.is_loaded() || p.mu0.is_nan() || p.mu0 <= 0.0 {
            return CreepForces::default();
        }
        let (a, b, q) = (patch.a, patch.b, patch.normal_force);
        let (xi, eta, phi) = (creepage.longitudinal, creepage.lateral, creepage.spin);
        let g = self.material.shear_modulus;
        let s = magnitude(xi, eta);
        let mu = p.friction_at(s * reference_speed);
        let mu_q = mu * q;

        let epsilon = PI * g * a * b / (4.0 * mu_q) * magnitude(c.c11 * xi, c.c22 * eta);
        let (mut fx, mut fy) = if s > 0.0 {
            let f = mu_q * saturation(p.k_a, p.k_s, epsilon);
            (-f * xi / s, -f * eta / s)
        } else {
            (0.0, 0.0)
        };

        let augmented = eta + phi * a;
        let s_yc = if augmented.abs() > eta.abs() {
            augmented
        } else {
            eta
        };
        let s_c = magnitude(xi, s_yc);
        let root_ab = (a * b).sqrt();
        // Without spin and lateral creepage the reduction multiplies zeros: any finite positive
        // value gives the same (signed) zeros, so the purely longitudinal contact of a wheelset
        // on straight track skips it.
        let reduction = if phi == 0.0 && eta == 0.0 && (s_c / mu_q).is_finite() {
            1.0
        } else {
            let k_spin = 1.0 + 6.3 * (1.0 - (-a / b).exp());
            spin_reduction(16.0 / 9.0 * g * b * root_ab * c.c23 * s_c / (mu_q * k_spin))
        };
        let g_ab_32 = g * a * b * root_ab;
        fy -= g_ab_32 * c.c23 * phi * reduction;
        let mut mz = g_ab_32 * reduction * (c.c23 * eta - root_ab * c.c33 * phi);

        let resultant = magnitude(fx, fy);
        if resultant > mu_q {
            let scale = mu_q / resultant;
            fx *= scale;
            fy *= scale;
            mz *= scale;
        }
        CreepForces { fx, fy, mz }
    }
}

/// √(x² + y²) as `f64::hypot` gives it, with the value of a vector along an axis (a purely
/// longitudinal creepage, a force without a lateral part) taken without the call: hypot(x, ±0)
/// is |x| exactly.
fn magnitude(x: f64, y: f64) -> f64 {
    if y == 0.0 {
        x.abs()
    } else if x == 0.0 {
        y.abs()
    } else {
        x.hypot(y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::normal::HertzEllipse;
    use crate::contact::tangential::friction_power;
    use crate::contact::tangential::kalker::KalkerLinear;

    const V_REF: f64 = 20.0;
    const Q: f64 = 1.0e5;

    fn patch() -> ContactPatch {
        let e = HertzEllipse::from_radii(0.46, f64::INFINITY, 0.3, Q, &Material::steel()).unwrap();
        ContactPatch::from_ellipse(&e, Q)
    }

    fn law(params: PolachParams) -> Polach {
        Polach {
            params,
            material: Material::steel(),
        }
    }

    fn creep(xi: f64, eta: f64, phi: f64) -> Creepage {
        Creepage::new(xi, eta, phi)
    }

    #[test]
    fn equals_kalker_linear_at_small_creepage() {
        let polach = law(PolachParams::original(0.4));
        let kalker = KalkerLinear {
            material: Material::steel(),
        };
        let p = patch();
        for c in [
            creep(1e-6, 0.0, 0.0),
            creep(0.0, -1e-6, 0.0),
            creep(0.0, 0.0, 1e-4),
        ] {
            let fp = polach.forces(&p, &c, V_REF);
            let fk = kalker.forces(&p, &c, V_REF);
            if c.longitudinal != 0.0 {
                assert!((fp.fx / fk.fx - 1.0).abs() < 0.02, "{fp:?} {fk:?}");
            } else {
                assert!((fp.fy / fk.fy - 1.0).abs() < 0.02, "{fp:?} {fk:?}");
            }
            if c.spin != 0.0 {
                assert!((fp.mz / fk.mz - 1.0).abs() < 0.02, "{fp:?} {fk:?}");
            }
        }
    }

    #[test]
    fn reduction_factors_scale_initial_slope() {
        // Linear limit of the saturation function: (2/π)(k_A + k_S)ε vs (4/π)ε unreduced [der].
        let dry = law(PolachParams::dry());
        let kalker = KalkerLinear {
            material: Material::steel(),
        };
        let c = creep(-1e-7, 0.0, 0.0);
        let ratio = dry.forces(&patch(), &c, V_REF).fx / kalker.forces(&patch(), &c, V_REF).fx;
        assert!((ratio - 0.5 * (1.0 + 0.4)).abs() < 1e-3, "{ratio}");
    }

    #[test]
    fn saturates_to_mu_q() {
        let mu = 0.4;
        let polach = law(PolachParams::original(mu));
        for c in [
            creep(-0.5, 0.0, 0.0),
            creep(0.0, 0.5, 0.0),
            creep(0.3, -0.3, 0.0),
        ] {
            let f = polach.forces(&patch(), &c, V_REF);
            assert!(
                (f.tangential_magnitude() / (mu * Q) - 1.0).abs() < 2e-3,
                "{f:?}"
            );
        }
        // With spin the additive spin force may turn the resultant a little below μQ (a feature
        // of Polach's superposition), and large pure spin is capped at μQ.
        for c in [
            creep(0.3, -0.3, 2.0),
            creep(0.0, 0.0, 50.0),
            creep(0.0, 0.01, -30.0),
        ] {
            let f = polach.forces(&patch(), &c, V_REF);
            let ratio = f.tangential_magnitude() / (mu * Q);
            assert!(ratio <= 1.0 + 1e-12 && ratio > 0.9, "{c:?}: {ratio}");
        }
    }

    #[test]
    fn falling_friction_gives_adhesion_maximum() {
        let polach = law(PolachParams::dry());
        let force = |xi: f64| polach.forces(&patch(), &creep(-xi, 0.0, 0.0), V_REF).fx;
        let creepages: Vec<f64> = (1..=400).map(|i| f64::from(i) * 2.5e-4).collect();
        let forces: Vec<f64> = creepages.iter().map(|&x| force(x)).collect();
        let (i_max, f_max) =
            forces.iter().enumerate().fold(
                (0, 0.0),
                |acc, (i, &f)| if f > acc.1 { (i, f) } else { acc },
            );
        assert!(
            i_max > 0 && i_max < forces.len() - 1,
            "maximum inside the range"
        );
        assert!(f_max < 0.55 * Q);
        // Strictly decreasing after the maximum, towards A·μ0·Q.
        assert!(forces[i_max..].windows(2).all(|w| w[1] < w[0]));
        assert!(force(10.0) < 0.45 * 0.55 * Q);
    }

    #[test]
    fn constant_friction_is_monotone() {
        let polach = law(PolachParams {
            fall_ratio: 1.0,
            ..PolachParams::dry()
        });
        let mut previous = 0.0;
        for i in 1..=2000 {
            let xi = 1e-5 * f64::from(i);
            let f = polach.forces(&patch(), &creep(-xi, 0.0, 0.0), V_REF).fx;
            assert!(f > previous);
            previous = f;
        }
    }

    #[test]
    fn zero_creepage_and_unloaded_patch_give_zero() {
        let polach = law(PolachParams::dry());
        let f = polach.forces(&patch(), &creep(0.0, 0.0, 0.0), V_REF);
        assert_eq!((f.fx, f.fy, f.mz), (0.0, 0.0, 0.0));
        let unloaded = ContactPatch {
            a: 0.0,
            b: 0.0,
            normal_force: 0.0,
        };
        let f = polach.forces(&unloaded, &creep(0.01, 0.01, 1.0), V_REF);
        assert_eq!((f.fx, f.fy, f.mz), (0.0, 0.0, 0.0));
        // Standstill reference speed: finite.
        let f = polach.forces(&patch(), &creep(1e-12, 0.0, 0.0), 0.0);
        assert!(f.fx.is_finite() && f.fx < 0.0);
    }

    #[test]
    fn odd_in_creepage() {
        let polach = law(PolachParams::dry());
        let f = polach.forces(&patch(), &creep(0.003, -0.002, 0.4), V_REF);
        let g = polach.forces(&patch(), &creep(-0.003, 0.002, -0.4), V_REF);
        assert!(
            (f.fx + g.fx).abs() < 1e-9 && (f.fy + g.fy).abs() < 1e-9 && (f.mz + g.mz).abs() < 1e-12
        );
    }

    #[test]
    fn friction_power_non_negative() {
        for params in [
            PolachParams::dry(),
            PolachParams::wet(),
            PolachParams::wet_linear_fit(0.3),
        ] {
            let polach = law(params);
            for xi in [-0.05, -1e-3, 0.0, 2e-4, 0.01] {
                for eta in [-0.02, -1e-4, 0.0, 1e-3, 0.05] {
                    for phi in [-5.0, -0.3, 0.0, 0.1, 2.0] {
                        let c = creep(xi, eta, phi);
                        let f = polach.forces(&patch(), &c, V_REF);
                        assert!(friction_power(&f, &c, V_REF) >= 0.0, "{c:?} {f:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn check_names_the_first_broken_rule() {
        for set in [
            PolachParams::dry(),
            PolachParams::wet(),
            PolachParams::original(0.3),
        ] {
            assert_eq!(set.check(), Ok(()));
        }
        let rule = PolachParams::wet_linear_fit(0.2).check().unwrap_err();
        assert_eq!(rule, "k_S must be > 0, got -0.0200");
        let floorless = PolachParams {
            fall_ratio: 0.0,
            ..PolachParams::dry()
        };
        assert!(floorless
            .check()
            .unwrap_err()
            .starts_with("A must be in (0, 1]"));
        assert!(PolachParams::dry().with_friction(f64::NAN).check().is_err());
    }

    #[test]
    fn parameter_sets() {
        let fit = PolachParams::wet_linear_fit(0.3);
        assert!((fit.k_s - 0.10).abs() < 1e-12 && (fit.fall_rate - 0.20).abs() < 1e-12);
        assert!((fit.k_a - 0.30).abs() < 1e-12);
        assert_eq!(PolachParams::dry().with_friction(0.3).mu0, 0.3);
        let dry = PolachParams::dry();
        assert!((dry.friction_at(0.0) - 0.55).abs() < 1e-15);
        assert!((dry.friction_at(1e6) - 0.22).abs() < 1e-12);
    }
}
