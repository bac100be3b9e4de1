//! A radix-2 fast Fourier synthesis: x_j = Σ_k c_k·e^(+i·2π·k·j/n) for n a power of two
//! (Cooley and Tukey, 1965), the sum of cosines of the irregularity generator in O(n log n).

use nalgebra::Complex;

/// Replace `c` (length a power of two) by its synthesis x_j = Σ_k c_k·e^(+i·2π·k·j/n), without
/// the 1/n factor, by iterative decimation in time.
pub(super) fn synthesise(c: &mut [Complex<f64>]) {
    let n = c.len();
    if n < 2 {
        return;
    }
    debug_assert!(n.is_power_of_two());
    let bits = n.trailing_zeros();
    for i in 0..n {
        let j = i.reverse_bits() >> (usize::BITS - bits);
        if j > i {
            c.swap(i, j);
        }
    }
    // Twiddles e^(+i·2π·j/n), j < n/2, each from its own angle (no accumulated round-off).
    let twiddles: Vec<Complex<f64>> = (0..n / 2)
        .map(|j| {
            let angle = std::f64::consts::TAU * j as f64 / n as f64;
            Complex::new(angle.cos(), angle.sin())
        })
        .collect();
    let mut len = 2;
    while len <= n {
        let stride = n / len;
        for block in c.chunks_exact_mut(len) {
            let (low, high) = block.split_at_mut(len / 2);
            for (k, (a, b)) in low.iter_mut().zip(high.iter_mut()).enumerate() {
                let t = twiddles[k * stride] * *b;
                *b = *a - t;
                *a += t;
            }
        }
        len *= 2;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::SplitMix64;

    #[test]
    fn the_fast_synthesis_equals_the_direct_sum() {
        let mut random = SplitMix64::new(7);
        for n in [1usize, 2, 4, 8, 64, 256] {
            let c: Vec<Complex<f64>> = (0..n)
                .map(|_| Complex::new(random.uniform(-1.0, 1.0), random.uniform(-1.0, 1.0)))
                .collect();
            let mut fast = c.clone();
            synthesise(&mut fast);
            for (j, x) in fast.iter().enumerate() {
                let direct: Complex<f64> = c
                    .iter()
                    .enumerate()
                    .map(|(k, ck)| {
                        let angle = std::f64::consts::TAU * (k * j % n) as f64 / n as f64;
                        ck * Complex::new(angle.cos(), angle.sin())
                    })
                    .sum();
                assert!((x - direct).norm() < 1e-12 * n as f64, "n = {n}, j = {j}");
            }
        }
    }
}
