//! The trailing load: running resistance and the drawbar between locomotive and train.

use crate::scenario;

/// Speed below which the constant part of the running resistance fades in, m/s.
///
/// The constant term a of r(v) acts against motion; at rest it must not push the train backwards,
/// so it is multiplied by tanh(v / V_FADE): the force stays continuous and its work ∫F·v dt ≥ 0.
pub const RESISTANCE_FADE_SPEED: f64 = 0.01;

/// Running resistance r(v) = a + b·v + c·v² per tonne, v in km/h [der, eu07.md].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunningResistance {
    pub a_n_per_t: f64,
    pub b_n_per_t_per_kmh: f64,
    pub c_n_per_t_per_kmh2: f64,
}

impl RunningResistance {
    /// From the scenario's coefficients.
    pub fn from_scenario(r: &scenario::RunningResistance) -> Self {
        RunningResistance {
            a_n_per_t: r.a_n_per_t,
            b_n_per_t_per_kmh: r.b_n_per_t_per_kmh,
            c_n_per_t_per_kmh2: r.c_n_per_t_per_kmh2,
        }
    }

    /// Resistance force F = m_t·(a·tanh(v/v_f) + b·V + c·V·|V|), V in km/h, against v; N (v in m/s, mass in kg).
    pub fn force(&self, mass_kg: f64, v: f64) -> f64 {
        let kmh = v * 3.6;
        let per_tonne = self.a_n_per_t * (v / RESISTANCE_FADE_SPEED).tanh()
            + self.b_n_per_t_per_kmh * kmh
            + self.c_n_per_t_per_kmh2 * kmh * kmh.abs();
        per_tonne * mass_kg / 1000.0
    }

    /// dF/dv of [`RunningResistance::force`], N·s/m (v in m/s, mass in kg).
    pub fn slope(&self, mass_kg: f64, v: f64) -> f64 {
        let kmh = v * 3.6;
        let fade = (v / RESISTANCE_FADE_SPEED).tanh();
        let per_tonne = self.a_n_per_t * (1.0 - fade * fade) / RESISTANCE_FADE_SPEED
            + 3.6 * (self.b_n_per_t_per_kmh + 2.0 * self.c_n_per_t_per_kmh2 * kmh.abs());
        per_tonne * mass_kg / 1000.0
    }
}

/// Drawbar force F = k·(x_loco − x_train) + c·(v_loco − v_train), N; positive when pulling.
pub fn drawbar_force(stiffness: f64, damping: f64, extension: f64, extension_rate: f64) -> f64 {
    stiffness * extension + damping * extension_rate
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn running_resistance_reproduces_its_polynomial_and_opposes_motion() {
        let r = RunningResistance {
            a_n_per_t: 20.0,
            b_n_per_t_per_kmh: 0.0635,
            c_n_per_t_per_kmh2: 0.00268,
        };
        let v = 100.0 / 3.6;
        let expected = (20.0 + 0.0635 * 100.0 + 0.00268 * 1.0e4) * 304.0;
        assert!((r.force(304_000.0, v) - expected).abs() < 1e-9 * expected);
        assert!((r.force(304_000.0, -v) + expected).abs() < 1e-9 * expected);
        assert_eq!(r.force(304_000.0, 0.0), 0.0);
    }
}
