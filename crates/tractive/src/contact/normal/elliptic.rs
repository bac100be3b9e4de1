//! Complete elliptic integrals of the first and second kind by the arithmetic–geometric mean.
//!
//! The functions take the complementary modulus k' = √(1 − k²) as input: for the very elongated
//! Hertz ellipses of flange contact k' is small and k² = 1 − k'² would lose it to rounding.

/// Both complete elliptic integrals and the AGM sum from which `K − E` follows without cancellation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CompleteEllipticIntegrals {
    /// K(k), first kind (-).
    pub first_kind: f64,
    /// E(k), second kind (-).
    pub second_kind: f64,
    /// K(k) − E(k), computed directly from the AGM series (-).
    pub first_minus_second: f64,
}

/// Iteration cap of the AGM; it converges quadratically, 8 steps reach 1e-16 for k' ≥ 1e-12.
const MAX_AGM_STEPS: usize = 40;

/// K(k), E(k) by the arithmetic–geometric mean (Gauss; Legendre's series for E), modulus given
/// by its complement `k_prime` = √(1 − k²) in (0, 1].
///
/// With a₀ = 1, b₀ = k', c₀ = k: K = π/(2 aₙ), K − E = K · Σ 2^(n−1) cₙ², cₙ₊₁ = (aₙ − bₙ)/2.
/// A non-positive or non-finite `k_prime` yields infinite K (the integral diverges at k = 1).
pub fn complete_elliptic_integrals(k_prime: f64) -> CompleteEllipticIntegrals {
    if k_prime.is_nan() || k_prime <= 0.0 || k_prime.is_infinite() {
        return CompleteEllipticIntegrals {
            first_kind: f64::INFINITY,
            second_kind: 1.0,
            first_minus_second: f64::INFINITY,
        };
    }
    let mut a = 1.0_f64;
    let mut b = k_prime.min(1.0);
    // c₀² = k² = (1 − k')(1 + k'), exact also for k' close to 1.
    let c0_squared = (1.0 - b) * (1.0 + b);
    let mut sum = 0.5 * c0_squared;
    let mut weight = 0.5_f64;
    for _ in 0..MAX_AGM_STEPS {
        let c = 0.5 * (a - b);
        weight *= 2.0;
        sum += weight * c * c;
        let next_a = 0.5 * (a + b);
        b = (a * b).sqrt();
        a = next_a;
        // Quadratic convergence: once c ≤ 1e-8·a the next c is ~1e-17·a, below rounding, and
        // the remaining terms of the sum are negligible; testing smaller c would never stop.
        if c.abs() <= 1e-8 * a {
            break;
        }
    }
    let first_kind = std::f64::consts::FRAC_PI_2 / a;
    let first_minus_second = first_kind * sum;
    CompleteEllipticIntegrals {
        first_kind,
        second_kind: first_kind - first_minus_second,
        first_minus_second,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn circle_limit_gives_pi_over_two() {
        let i = complete_elliptic_integrals(1.0);
        assert!((i.first_kind - FRAC_PI_2).abs() < 1e-15);
        assert!((i.second_kind - FRAC_PI_2).abs() < 1e-15);
        assert_eq!(i.first_minus_second, 0.0);
    }

    #[test]
    fn known_values_at_k_squared_one_half() {
        // k² = 1/2: K = Γ(1/4)²/(4√π) = 1.854074677301372, E = 1.350643881047675 (Legendre).
        let i = complete_elliptic_integrals(0.5_f64.sqrt());
        assert!((i.first_kind - 1.854_074_677_301_372).abs() < 1e-13);
        assert!((i.second_kind - 1.350_643_881_047_675).abs() < 1e-13);
    }

    #[test]
    fn legendre_relation_holds() {
        // E K' + E' K − K K' = π/2 for complementary moduli k, k'.
        for kp in [0.01_f64, 0.2, 0.5, 0.8, 0.99] {
            let k = ((1.0 - kp) * (1.0 + kp)).sqrt();
            let i = complete_elliptic_integrals(kp);
            let j = complete_elliptic_integrals(k);
            let lhs = i.second_kind * j.first_kind + j.second_kind * i.first_kind
                - i.first_kind * j.first_kind;
            assert!((lhs - FRAC_PI_2).abs() < 1e-13, "k' = {kp}: {lhs}");
        }
    }

    #[test]
    fn small_modulus_series_for_k_minus_e() {
        // K − E = (π/4) k² (1 + 3k²/8 + …) for small k; check that no cancellation occurs.
        let kp = 1.0 - 1e-8;
        let k2 = (1.0 - kp) * (1.0 + kp);
        let i = complete_elliptic_integrals(kp);
        let series = std::f64::consts::FRAC_PI_4 * k2 * (1.0 + 3.0 * k2 / 8.0);
        assert!(((i.first_minus_second - series) / series).abs() < 1e-10);
    }
}
