//! Power spectral densities of track irregularities, as `reference/vehicle.md` gives them.
//!
//! Normalisation (the sources differ; this is the one fixed here): S(Ω) is **one-sided** in the
//! spatial angular frequency Ω = 2π/λ (rad/m) over Ω > 0, so that the variance of the
//! irregularity with wavelengths in [λ_min, λ_max] is σ² = ∫ S(Ω) dΩ from 2π/λ_max to
//! 2π/λ_min. Units: m²/(rad/m) for alignment, level and gauge; rad²/(rad/m) for the
//! cross-level angle.

use super::Channel;
use crate::scenario::SpectrumName;

/// ERRI B176 corner frequency Ωc, rad/m \[pub\].
const ERRI_OMEGA_C: f64 = 0.8246;
/// ERRI B176 low-frequency roll-off Ωr, rad/m \[pub\].
const ERRI_OMEGA_R: f64 = 0.0206;
/// ERRI B176 cross-level and gauge roll-off Ωs, rad/m \[pub\].
const ERRI_OMEGA_S: f64 = 0.438;
/// ERRI B176 half distance between the rails b, m \[pub\].
const ERRI_HALF_GAUGE: f64 = 0.75;
/// FRA corner frequency Ωc, rad/m \[pub\].
const FRA_OMEGA_C: f64 = 0.8245;
/// FRA vertical roughness A_v of classes 1 to 6, m²·rad/m \[pub\].
const FRA_A_V: [f64; 6] = [
    1.2107e-4, 1.0181e-4, 0.6816e-4, 0.5376e-4, 0.2095e-4, 0.0339e-4,
];

/// ERRI B176 roughness constants of one level: vertical, alignment, gauge (m²·rad/m).
#[derive(Debug, Clone, Copy, PartialEq)]
struct ErriLevel {
    vertical: f64,
    alignment: f64,
    gauge: f64,
}

/// ERRI B176 low level \[pub\].
const ERRI_LOW: ErriLevel = ErriLevel {
    vertical: 4.032e-7,
    alignment: 2.119e-7,
    gauge: 5.32e-8,
};

/// ERRI B176 high level \[pub\].
const ERRI_HIGH: ErriLevel = ErriLevel {
    vertical: 1.08e-6,
    alignment: 6.125e-7,
    gauge: 1.032e-7,
};

/// A named spectrum with its constants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Spectrum {
    /// ORE/ERRI B176: alignment, level, cross-level and gauge.
    Erri(ErriLevelName),
    /// FRA class 1..=6: vertical level only (vehicle.md gives no other channel); the other
    /// channels are zero.
    Fra(usize),
}

/// Which ERRI level.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErriLevelName {
    /// Low level (good track).
    Low,
    /// High level (poor track).
    High,
}

impl From<SpectrumName> for Spectrum {
    fn from(name: SpectrumName) -> Spectrum {
        match name {
            SpectrumName::ErriLow => Spectrum::Erri(ErriLevelName::Low),
            SpectrumName::ErriHigh => Spectrum::Erri(ErriLevelName::High),
            SpectrumName::Fra1 => Spectrum::Fra(1),
            SpectrumName::Fra2 => Spectrum::Fra(2),
            SpectrumName::Fra3 => Spectrum::Fra(3),
            SpectrumName::Fra4 => Spectrum::Fra(4),
            SpectrumName::Fra5 => Spectrum::Fra(5),
            SpectrumName::Fra6 => Spectrum::Fra(6),
        }
    }
}

/// ERRI B176 alignment or level, S = A·Ωc² / ((Ω² + Ωr²)(Ω² + Ωc²)), m²/(rad/m).
fn erri_position(a: f64, omega: f64) -> f64 {
    let w2 = omega * omega;
    let c2 = ERRI_OMEGA_C * ERRI_OMEGA_C;
    a * c2 / ((w2 + ERRI_OMEGA_R * ERRI_OMEGA_R) * (w2 + c2))
}

/// ERRI B176 cross-level or gauge, S = A·Ωc²·Ω² / ((Ω² + Ωr²)(Ω² + Ωc²)(Ω² + Ωs²)), in A's unit per rad/m.
fn erri_difference(a: f64, omega: f64) -> f64 {
    let w2 = omega * omega;
    erri_position(a, omega) * w2 / (w2 + ERRI_OMEGA_S * ERRI_OMEGA_S)
}

/// FRA vertical level, S = 0.25·A_v·Ωc² / (Ω²(Ω² + Ωc²)), m²/(rad/m) (the form with 0.25).
fn fra_vertical(a: f64, omega: f64) -> f64 {
    let w2 = omega * omega;
    let c2 = FRA_OMEGA_C * FRA_OMEGA_C;
    0.25 * a * c2 / (w2 * (w2 + c2))
}

impl Spectrum {
    /// One-sided density of `channel` at Ω (rad/m): m²/(rad/m), rad²/(rad/m) for the roll.
    pub fn density(&self, channel: Channel, omega: f64) -> f64 {
        match *self {
            Spectrum::Erri(level) => {
                let k = match level {
                    ErriLevelName::Low => ERRI_LOW,
                    ErriLevelName::High => ERRI_HIGH,
                };
                match channel {
                    Channel::Lateral => erri_position(k.alignment, omega),
                    Channel::Vertical => erri_position(k.vertical, omega),
                    Channel::Roll => {
                        erri_difference(k.vertical / (ERRI_HALF_GAUGE * ERRI_HALF_GAUGE), omega)
                    }
                    Channel::Gauge => erri_difference(k.gauge, omega),
                }
            }
            Spectrum::Fra(class) => match channel {
                Channel::Vertical => fra_vertical(FRA_A_V[class.clamp(1, 6) - 1], omega),
                _ => 0.0,
            },
        }
    }

    /// Variance over wavelengths [λ_min, λ_max] (m), σ² = ∫ S dΩ over [2π/λ_max, 2π/λ_min]
    /// by Simpson's rule on ln Ω (4096 panels), m² or rad².
    pub fn variance(&self, channel: Channel, wavelength_min: f64, wavelength_max: f64) -> f64 {
        let tau = std::f64::consts::TAU;
        let (lo, hi) = ((tau / wavelength_max).ln(), (tau / wavelength_min).ln());
        let n = 4096;
        let h = (hi - lo) / n as f64;
        // ∫ S dΩ = ∫ S(e^u)·e^u du.
        let f = |u: f64| {
            let w = u.exp();
            self.density(channel, w) * w
        };
        let inner: f64 = (1..n)
            .map(|k| {
                let weight = if k % 2 == 1 { 4.0 } else { 2.0 };
                weight * f(lo + k as f64 * h)
            })
            .sum();
        (f(lo) + inner + f(hi)) * h / 3.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn densities_follow_their_formulas() {
        let low = Spectrum::Erri(ErriLevelName::Low);
        let w: f64 = 0.5;
        let (c2, r2, s2) = (0.8246_f64.powi(2), 0.0206_f64.powi(2), 0.438_f64.powi(2));
        let level = 4.032e-7 * c2 / ((w * w + r2) * (w * w + c2));
        assert!((low.density(Channel::Vertical, w) - level).abs() < 1e-15 * level);
        let roll = 4.032e-7 / 0.5625 * c2 * w * w / ((w * w + r2) * (w * w + c2) * (w * w + s2));
        assert!((low.density(Channel::Roll, w) - roll).abs() < 1e-15 * roll);
        // The high level is rougher in every channel.
        let high = Spectrum::Erri(ErriLevelName::High);
        for ch in Channel::ALL {
            assert!(high.density(ch, w) > low.density(ch, w), "{ch:?}");
        }
        // FRA class 6 is the best track, class 1 the worst; FRA has the level only.
        let fra = |k| Spectrum::Fra(k).density(Channel::Vertical, w);
        assert!(fra(1) > fra(6));
        let expected =
            0.25 * 0.0339e-4 * 0.8245_f64.powi(2) / (w * w * (w * w + 0.8245_f64.powi(2)));
        assert!((fra(6) - expected).abs() < 1e-15 * expected);
        assert_eq!(Spectrum::Fra(4).density(Channel::Lateral, w), 0.0);
    }

    #[test]
    fn the_variance_integral_matches_a_closed_form() {
        // For the FRA level, ∫ 0.25·A·c²/(Ω²(Ω² + c²)) dΩ = 0.25·A·(1/Ω − atan(Ω/c)/c) between the limits.
        let (a, c) = (0.5376e-4, 0.8245_f64);
        let tau = std::f64::consts::TAU;
        let g = |w: f64| 0.25 * a * (-1.0 / w - (w / c).atan() / c);
        let exact = g(tau / 0.5) - g(tau / 80.0);
        let got = Spectrum::Fra(4).variance(Channel::Vertical, 0.5, 80.0);
        assert!((got - exact).abs() < 1e-10 * exact, "{got} {exact}");
    }
}
