//! Seeded random samples for Monte-Carlo studies, reproducible on every platform.
//!
//! The generator is SplitMix64 (G. L. Steele, D. Lea and C. H. Flood, "Fast splittable
//! pseudorandom number generators", OOPSLA 2014): a 64-bit counter advanced by the golden-ratio
//! increment and scrambled by two xor-shift-multiply rounds. It passes BigCrush, needs no
//! dependency, and its output depends only on the seed.

/// A SplitMix64 stream.
#[derive(Debug, Clone)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// The stream that starts from `seed`.
    pub fn new(seed: u64) -> SplitMix64 {
        SplitMix64 { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// A uniform number in [0, 1): the top 53 bits as the fraction of a double.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A uniform number in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// A normal number with mean `mean` and standard deviation `sd`, by the Box–Muller
    /// transform (G. E. P. Box and M. E. Muller, 1958) of two uniform numbers; one of the
    /// pair is used, so each sample takes two draws.
    pub fn normal(&mut self, mean: f64, sd: f64) -> f64 {
        // 1 − u lies in (0, 1]: the logarithm stays finite.
        let radius = (-2.0 * (1.0 - self.unit()).ln()).sqrt();
        let angle = std::f64::consts::TAU * self.unit();
        mean + sd * radius * angle.cos()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix64_gives_the_published_first_outputs_of_seed_zero() {
        // Reference outputs of the algorithm's C code (Vigna's splitmix64.c) for seed 0.
        let mut stream = SplitMix64::new(0);
        assert_eq!(stream.next_u64(), 0xe220_a839_7b1d_cdaf);
        assert_eq!(stream.next_u64(), 0x6e78_9e6a_a1b9_65f4);
        assert_eq!(stream.next_u64(), 0x06c4_5d18_8009_454f);
    }

    #[test]
    fn uniform_samples_stay_in_bounds_and_average_to_the_middle() {
        let mut stream = SplitMix64::new(7);
        let samples: Vec<f64> = (0..20_000).map(|_| stream.uniform(150.0, 450.0)).collect();
        assert!(samples.iter().all(|&x| (150.0..450.0).contains(&x)));
        let mean = samples.iter().sum::<f64>() / samples.len() as f64;
        // Standard error of the mean: 300 / sqrt(12 · 20000) ≈ 0.61.
        assert!((mean - 300.0).abs() < 3.0, "{mean}");
    }

    #[test]
    fn normal_samples_have_the_asked_mean_and_spread() {
        let mut stream = SplitMix64::new(11);
        let samples: Vec<f64> = (0..20_000).map(|_| stream.normal(0.3, 0.05)).collect();
        let n = samples.len() as f64;
        let mean = samples.iter().sum::<f64>() / n;
        let variance = samples.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
        // Standard errors: 0.05 / sqrt(20000) ≈ 3.5e-4 for the mean, about 0.5 % for the sd.
        assert!((mean - 0.3).abs() < 2e-3, "{mean}");
        assert!((variance.sqrt() - 0.05).abs() < 2e-3, "{}", variance.sqrt());
    }
}
