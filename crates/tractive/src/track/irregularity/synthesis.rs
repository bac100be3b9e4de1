//! Irregularities drawn from a spectrum as a sum of cosines with random phases:
//! x(s) = Σ_k a_k·cos(Ω_k·(s − s_0) + φ_k), a_k = √(2·S(Ω_k)·ΔΩ), over the frequencies
//! Ω_k = k·ΔΩ in the band [2π/λ_max, 2π/λ_min], φ_k uniform in [0, 2π).
//!
//! With S one-sided (see [`super::spectrum`]), the variance is Σ a_k²/2 = Σ S(Ω_k)·ΔΩ, the
//! band's ∫ S dΩ. The sum is evaluated on the sampling grid by a fast Fourier synthesis over
//! a period P = n·Δs (n a power of two, P at least the track and 16 λ_max, so ΔΩ = 2π/P
//! resolves the longest wavelength into 16 or more frequencies), then interpolated by splines.
//! The phases come from SplitMix64 seeded by `seed`, drawn channel by channel in the order of
//! [`Channel::ALL`] and by increasing frequency: the same seed gives the same irregularities.

use nalgebra::Complex;

use super::spectrum::Spectrum;
use super::{fft, Channel, Irregularities};
use crate::scenario::IrregularitySource;
use crate::study::SplitMix64;

/// Most samples a generated irregularity may have (per channel): 200 km at 0.1 m.
pub const MAX_SAMPLES: f64 = 2.0e6;

/// Smallest number of samples on the shortest wavelength.
pub const SAMPLES_PER_WAVELENGTH: f64 = 4.0;

/// Periods of the longest wavelength in the synthesis period.
const PERIODS_OF_LONGEST: f64 = 16.0;

/// Settings of a sampled spectrum that cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SynthesisError {
    /// The wavelength band is empty or not finite and positive.
    #[error("the wavelength band [{min}, {max}] m must have 0 < min < max, both finite")]
    Band { min: f64, max: f64 },
    /// The step does not resolve the shortest wavelength.
    #[error("the step {step} m must be > 0 and at most 1/{SAMPLES_PER_WAVELENGTH} of the shortest wavelength {min} m")]
    Step { step: f64, min: f64 },
    /// The track (or 16 longest wavelengths, whichever is longer) needs too many samples.
    #[error(
        "{length} m of track (or 16 longest wavelengths) at a step of {step} m needs more than \
         {MAX_SAMPLES} samples; use a longer step"
    )]
    TooLong { length: f64, step: f64 },
}

/// A spectrum and how to sample it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Synthesis {
    /// The spectrum.
    pub spectrum: Spectrum,
    /// Seed of the phases.
    pub seed: u64,
    /// Shortest wavelength, m.
    pub wavelength_min: f64,
    /// Longest wavelength, m.
    pub wavelength_max: f64,
    /// Sampling step, m.
    pub step: f64,
}

impl Synthesis {
    /// The scenario's spectrum settings with their defaults; `None` without a spectrum.
    pub fn from_source(source: &IrregularitySource) -> Option<Synthesis> {
        source.spectrum.map(|name| Synthesis {
            spectrum: name.into(),
            seed: source.seed.unwrap_or(IrregularitySource::DEFAULT_SEED),
            wavelength_min: source
                .wavelength_min_m
                .unwrap_or(IrregularitySource::DEFAULT_WAVELENGTH_MIN_M),
            wavelength_max: source
                .wavelength_max_m
                .unwrap_or(IrregularitySource::DEFAULT_WAVELENGTH_MAX_M),
            step: source.step_m.unwrap_or(IrregularitySource::DEFAULT_STEP_M),
        })
    }

    /// Number of grid intervals over [start, end] (m), after checking band, step and the size
    /// of the synthesis (the track or 16 longest wavelengths).
    pub fn intervals(&self, start: f64, end: f64) -> Result<usize, SynthesisError> {
        let (min, max, step) = (self.wavelength_min, self.wavelength_max, self.step);
        if !(min.is_finite() && max.is_finite() && min > 0.0 && min < max) {
            return Err(SynthesisError::Band { min, max });
        }
        if !(step > 0.0 && step * SAMPLES_PER_WAVELENGTH <= min) {
            return Err(SynthesisError::Step { step, min });
        }
        let length = (end - start).max(0.0);
        let intervals = (length / step).ceil().max(1.0);
        if intervals.max(PERIODS_OF_LONGEST * max / step) >= MAX_SAMPLES {
            return Err(SynthesisError::TooLong { length, step });
        }
        Ok(intervals as usize)
    }

    /// Samples from `start` to at least `end` (m) every `step`, of every channel.
    pub fn generate(&self, start: f64, end: f64) -> Result<Irregularities, SynthesisError> {
        let m = self.intervals(start, end)?;
        let longest = (PERIODS_OF_LONGEST * self.wavelength_max / self.step).ceil() as usize;
        let n = (m + 1).max(longest).next_power_of_two();
        let d_omega = std::f64::consts::TAU / (n as f64 * self.step);
        let tau = std::f64::consts::TAU;
        let band = (tau / self.wavelength_max, tau / self.wavelength_min);
        let mut random = SplitMix64::new(self.seed);
        let chainage: Vec<f64> = (0..=m).map(|j| start + j as f64 * self.step).collect();
        let values = Channel::ALL.map(|channel| {
            let mut c = vec![Complex::new(0.0, 0.0); n];
            for (k, ck) in c.iter_mut().enumerate().take(n / 2).skip(1) {
                let omega = k as f64 * d_omega;
                if omega < band.0 || omega > band.1 {
                    continue;
                }
                let phase = tau * random.unit();
                let amplitude = (2.0 * self.spectrum.density(channel, omega) * d_omega).sqrt();
                *ck = Complex::new(amplitude * phase.cos(), amplitude * phase.sin());
            }
            fft::synthesise(&mut c);
            c[..=m].iter().map(|x| x.re).collect()
        });
        Ok(Irregularities::from_samples(chainage, values))
    }
}

#[cfg(test)]
mod tests {
    use super::super::spectrum::ErriLevelName;
    use super::*;

    fn synthesis(spectrum: Spectrum, seed: u64, step: f64) -> Synthesis {
        Synthesis {
            spectrum,
            seed,
            wavelength_min: 0.5,
            wavelength_max: 80.0,
            step,
        }
    }

    fn mean_square(v: impl Iterator<Item = f64>) -> f64 {
        let (mut sum, mut n) = (0.0, 0usize);
        for x in v {
            sum += x * x;
            n += 1;
        }
        sum / n as f64
    }

    #[test]
    fn the_rms_over_a_period_matches_the_spectrum_integral() {
        // 2^18 samples at 0.125 m: the track is one whole period, so the mean square of the
        // samples is Σ S(Ω_k)·ΔΩ exactly; it differs from ∫ S dΩ by the Riemann sum's error at
        // ΔΩ = 1.9e-4 rad/m, at most about ΔΩ/Ω_min = 0.2 % (measured: 1.4e-4 in the RMS).
        let n = 1usize << 18;
        let end = (n - 1) as f64 * 0.125;
        for spectrum in [
            Spectrum::Erri(ErriLevelName::Low),
            Spectrum::Erri(ErriLevelName::High),
            Spectrum::Fra(4),
        ] {
            let irr = synthesis(spectrum, 3, 0.125).generate(0.0, end).unwrap();
            assert_eq!(irr.chainage().len(), n);
            for channel in Channel::ALL {
                let expected = spectrum.variance(channel, 0.5, 80.0);
                let got = mean_square(irr.samples(channel).iter().copied());
                if expected == 0.0 {
                    assert_eq!(got, 0.0, "{spectrum:?} {channel:?}");
                    continue;
                }
                let ratio = (got / expected).sqrt();
                assert!(
                    (ratio - 1.0).abs() < 0.002,
                    "{spectrum:?} {channel:?}: RMS ratio {ratio}"
                );
            }
        }
        // ERRI low level: 2.07 mm RMS of level over 0.5–80 m (the integral itself is checked
        // against a closed form in the spectrum's tests).
        let level = Spectrum::Erri(ErriLevelName::Low).variance(Channel::Vertical, 0.5, 80.0);
        assert!((level.sqrt() - 2.074e-3).abs() < 1e-6, "{}", level.sqrt());
    }

    #[test]
    fn the_rms_over_a_shorter_track_matches_on_average_over_seeds() {
        // 5 km is not a whole period: each seed's RMS scatters around √∫ S dΩ, by 1.6 % (one
        // standard deviation, measured over 24 seeds; the longest waves, which carry most of
        // the variance, fit only 60 times); the mean of 8 seeds scatters by 0.6 %, so 3 % is
        // five of those and fails on any error of normalisation (a factor 2 is 41 %).
        let spectrum = Spectrum::Erri(ErriLevelName::High);
        let expected = spectrum.variance(Channel::Vertical, 0.5, 80.0);
        let seeds = 8;
        let mean: f64 = (0..seeds)
            .map(|seed| {
                let irr = synthesis(spectrum, seed, 0.1)
                    .generate(0.0, 5000.0)
                    .unwrap();
                // Between the samples, through the splines.
                mean_square((0..50_000).map(|k| irr.at(0.05 + 0.1 * k as f64).vertical))
            })
            .sum::<f64>()
            / seeds as f64;
        let ratio = (mean / expected).sqrt();
        assert!((ratio - 1.0).abs() < 0.03, "RMS ratio {ratio}");
    }

    #[test]
    fn the_same_seed_gives_the_same_irregularities_and_another_seed_others() {
        let s = synthesis(Spectrum::Erri(ErriLevelName::Low), 42, 0.1);
        let (a, b) = (
            s.generate(10.0, 500.0).unwrap(),
            s.generate(10.0, 500.0).unwrap(),
        );
        for channel in Channel::ALL {
            let bits = |i: &Irregularities| {
                i.samples(channel)
                    .iter()
                    .map(|v| v.to_bits())
                    .collect::<Vec<_>>()
            };
            assert_eq!(bits(&a), bits(&b), "{channel:?}");
        }
        let c = Synthesis { seed: 43, ..s }.generate(10.0, 500.0).unwrap();
        assert_ne!(a.samples(Channel::Vertical), c.samples(Channel::Vertical));
        assert_eq!(a.chainage()[0], 10.0);
        assert!(*a.chainage().last().unwrap() >= 500.0);
    }

    #[test]
    fn rates_agree_with_finite_differences_of_the_values() {
        let irr = synthesis(Spectrum::Erri(ErriLevelName::High), 5, 0.1)
            .generate(0.0, 300.0)
            .unwrap();
        let h = 1e-5;
        for s in [3.3, 77.7, 150.05, 299.0] {
            let p = irr.at(s);
            let (a, b) = (irr.at(s + h), irr.at(s - h));
            let fd = |f: fn(&super::super::Irregularity) -> f64| (f(&a) - f(&b)) / (2.0 * h);
            for (rate, fd, scale) in [
                (p.lateral_rate, fd(|i| i.lateral), 1e-3),
                (p.vertical_rate, fd(|i| i.vertical), 1e-3),
                (p.roll_rate, fd(|i| i.roll), 1e-3),
                (p.gauge_rate, fd(|i| i.gauge), 1e-3),
            ] {
                // Central differences of a cubic: error h²/6·|y'''|, below 1e-9 of the rates' scale.
                assert!(
                    (rate - fd).abs() < 1e-9 * scale + 1e-7 * rate.abs(),
                    "at {s}: {rate} {fd}"
                );
            }
        }
        // Held beyond the ends.
        let end = irr.at(1.0e4);
        assert_eq!(
            end.vertical,
            *irr.samples(Channel::Vertical).last().unwrap()
        );
        assert_eq!(end.vertical_rate, 0.0);
    }

    #[test]
    fn unusable_settings_are_refused() {
        let s = synthesis(Spectrum::Fra(1), 1, 0.1);
        let band = Synthesis {
            wavelength_min: 80.0,
            ..s
        }
        .generate(0.0, 10.0)
        .unwrap_err();
        assert_eq!(
            band,
            SynthesisError::Band {
                min: 80.0,
                max: 80.0
            }
        );
        let step = Synthesis { step: 0.2, ..s }
            .generate(0.0, 10.0)
            .unwrap_err();
        assert!(matches!(step, SynthesisError::Step { .. }), "{step}");
        let long = s.generate(0.0, 1.0e6).unwrap_err();
        assert!(matches!(long, SynthesisError::TooLong { .. }), "{long}");
    }
}
