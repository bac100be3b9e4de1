//! Coefficients of the Rosenbrock-W method ROS34PW2 and their transformation for implementation.
//!
//! ROS34PW2 (Rang & Angermann 2005, BIT 45:761–787): 4 stages, order 3 with an embedded order-2
//! solution, stiffly accurate and L-stable, and a W-method: its order holds for any
//! approximation of the Jacobian, so the Jacobian can be kept over many steps.

/// Number of stages.
pub(crate) const STAGES: usize = 4;

/// Diagonal coefficient γ.
const GAMMA: f64 = 4.358_665_215_084_59e-1;

/// Stage coefficients α_ij (strictly lower triangular).
const ALPHA: [[f64; STAGES]; STAGES] = [
    [0.0, 0.0, 0.0, 0.0],
    [8.717_330_430_169_18e-1, 0.0, 0.0, 0.0],
    [
        8.445_706_001_536_942e-1,
        -1.129_906_423_648_418_5e-1,
        0.0,
        0.0,
    ],
    [0.0, 0.0, 1.0, 0.0],
];

/// Coupling coefficients γ_ij (lower triangular, γ on the diagonal).
const GAMMA_IJ: [[f64; STAGES]; STAGES] = [
    [GAMMA, 0.0, 0.0, 0.0],
    [-8.717_330_430_169_18e-1, GAMMA, 0.0, 0.0],
    [
        -9.033_805_701_304_408e-1,
        5.418_067_238_809_532_6e-2,
        GAMMA,
        0.0,
    ],
    [
        2.421_238_070_609_534_6e-1,
        -1.223_250_583_904_514_7,
        5.452_602_553_351_021e-1,
        GAMMA,
    ],
];

/// Weights of the order-3 solution.
const B: [f64; STAGES] = [
    2.421_238_070_609_534_6e-1,
    -1.223_250_583_904_514_7,
    1.545_260_255_335_102,
    GAMMA,
];

/// Weights of the embedded order-2 solution.
const B_EMBEDDED: [f64; STAGES] = [
    3.781_090_314_581_937e-1,
    -9.604_229_221_242_318e-2,
    0.5,
    2.179_332_607_542_295e-1,
];

/// The method in the form that needs no Jacobian-vector products: with u_i = Σ_j γ_ij k_j,
/// (I/(hγ) − J) u_i = f(t + c_i h, y + Σ_j a_ij u_j) + Σ_j (s_ij/h) u_j + h d_i ∂f/∂t,
/// y₁ = y + Σ m_i u_i, error estimate Σ e_i u_i (Hairer & Wanner 1996, §IV.7, eq. 7.25).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Tableau {
    /// γ.
    pub gamma: f64,
    /// a = αΓ⁻¹ (strictly lower).
    pub a: [[f64; STAGES]; STAGES],
    /// s = diag(1/γ) − Γ⁻¹ (strictly lower).
    pub s: [[f64; STAGES]; STAGES],
    /// Stage times c_i = Σ_j α_ij.
    pub c: [f64; STAGES],
    /// d_i = Σ_j γ_ij (diagonal included).
    pub d: [f64; STAGES],
    /// m = bΓ⁻¹.
    pub m: [f64; STAGES],
    /// e = (b − b̂)Γ⁻¹.
    pub e: [f64; STAGES],
}

/// Inverse of a lower-triangular matrix by forward substitution.
#[allow(clippy::needless_range_loop)]
fn lower_inverse(l: &[[f64; STAGES]; STAGES]) -> [[f64; STAGES]; STAGES] {
    let mut inv = [[0.0; STAGES]; STAGES];
    for col in 0..STAGES {
        for row in col..STAGES {
            let mut sum = if row == col { 1.0 } else { 0.0 };
            for k in col..row {
                sum -= l[row][k] * inv[k][col];
            }
            inv[row][col] = sum / l[row][row];
        }
    }
    inv
}

/// Row vector times matrix.
fn row_times(v: &[f64; STAGES], m: &[[f64; STAGES]; STAGES]) -> [f64; STAGES] {
    let mut out = [0.0; STAGES];
    for (j, o) in out.iter_mut().enumerate() {
        *o = (0..STAGES).map(|i| v[i] * m[i][j]).sum();
    }
    out
}

impl Tableau {
    /// The transformed ROS34PW2 coefficients.
    pub(crate) fn ros34pw2() -> Self {
        let inv = lower_inverse(&GAMMA_IJ);
        let mut a = [[0.0; STAGES]; STAGES];
        let mut s = [[0.0; STAGES]; STAGES];
        let mut c = [0.0; STAGES];
        let mut d = [0.0; STAGES];
        for i in 0..STAGES {
            for j in 0..i {
                a[i][j] = (0..STAGES).map(|k| ALPHA[i][k] * inv[k][j]).sum();
                s[i][j] = -inv[i][j];
            }
            c[i] = ALPHA[i].iter().sum();
            d[i] = GAMMA_IJ[i].iter().sum();
        }
        let difference: [f64; STAGES] = std::array::from_fn(|i| B[i] - B_EMBEDDED[i]);
        Self {
            gamma: GAMMA,
            a,
            s,
            c,
            d,
            m: row_times(&B, &inv),
            e: row_times(&difference, &inv),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dot(u: &[f64; STAGES], v: &[f64; STAGES]) -> f64 {
        u.iter().zip(v).map(|(a, b)| a * b).sum()
    }

    fn times(m: &[[f64; STAGES]; STAGES], v: &[f64; STAGES]) -> [f64; STAGES] {
        std::array::from_fn(|i| dot(&m[i], v))
    }

    /// Order conditions of W-methods (Hairer & Wanner 1996, Table IV.7.3 for arbitrary
    /// Jacobian approximations): every elementary weight with α and full Γ up to order 3.
    #[test]
    fn weights_satisfy_w_method_order_conditions() {
        let one = [1.0; STAGES];
        let alpha = times(&ALPHA, &one);
        let gamma = times(&GAMMA_IJ, &one);
        let g = GAMMA;
        let close = |value: f64, expected: f64| (value - expected).abs() < 1e-14;
        for (weights, order) in [(B, 3), (B_EMBEDDED, 2)] {
            assert!(close(dot(&weights, &one), 1.0));
            assert!(close(dot(&weights, &alpha), 0.5));
            assert!(close(dot(&weights, &gamma), 0.0));
            let alpha_sq: [f64; STAGES] = std::array::from_fn(|i| alpha[i] * alpha[i]);
            let third_order = [
                (dot(&weights, &alpha_sq), 1.0 / 3.0),
                (dot(&weights, &times(&ALPHA, &alpha)), 1.0 / 6.0),
                (dot(&weights, &times(&ALPHA, &gamma)), 0.0),
                (dot(&weights, &times(&GAMMA_IJ, &alpha)), 0.0),
                (dot(&weights, &times(&GAMMA_IJ, &gamma)), 0.0),
            ];
            let all_hold = third_order.iter().all(|&(v, e)| close(v, e));
            assert_eq!(all_hold, order == 3, "order {order}: {third_order:?}");
        }
        // Classical Rosenbrock condition Σ b_i β_ij β_j = 1/6 − γ + γ² follows from the above.
        let beta: [[f64; STAGES]; STAGES] = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                if j < i {
                    ALPHA[i][j] + GAMMA_IJ[i][j]
                } else {
                    0.0
                }
            })
        });
        let beta_sum = times(&beta, &one);
        assert!(close(
            dot(&B, &times(&beta, &beta_sum)),
            1.0 / 6.0 - g + g * g
        ));
    }

    /// Stability function R(z) = 1 + z bᵀ(I − z(α + Γ))⁻¹1 (Hairer & Wanner 1996, eq. IV.7.13).
    fn stability(z_re: f64, z_im: f64) -> (f64, f64) {
        // Complex forward substitution for (I − zB)x = 1, B = α + Γ lower triangular.
        let mut x = [(0.0, 0.0); STAGES];
        for i in 0..STAGES {
            let (mut r, mut im) = (1.0, 0.0);
            for (j, xj) in x.iter().enumerate().take(i) {
                let bij = ALPHA[i][j] + GAMMA_IJ[i][j];
                r += bij * (z_re * xj.0 - z_im * xj.1);
                im += bij * (z_re * xj.1 + z_im * xj.0);
            }
            let (dr, di) = (1.0 - z_re * GAMMA, -z_im * GAMMA);
            let den = dr * dr + di * di;
            x[i] = ((r * dr + im * di) / den, (im * dr - r * di) / den);
        }
        let (sr, si) = x.iter().zip(&B).fold((0.0, 0.0), |acc, (xi, b)| {
            (acc.0 + b * xi.0, acc.1 + b * xi.1)
        });
        (1.0 + z_re * sr - z_im * si, z_re * si + z_im * sr)
    }

    /// L-stability: |R(iy)| ≤ 1 on the imaginary axis and R(z) → 0 as z → −∞; R(z) ≈ e^z to
    /// third order near 0.
    #[test]
    fn method_is_l_stable() {
        for k in 0..200 {
            let y = 10f64.powf(-3.0 + 0.05 * f64::from(k));
            let (r, i) = stability(0.0, y);
            assert!(r * r + i * i <= 1.0 + 1e-12, "|R(i{y})| > 1");
        }
        let (r, _) = stability(-1e9, 0.0);
        assert!(r.abs() < 1e-8, "R(-inf) = {r}");
        let z: f64 = -1e-2;
        let (r, _) = stability(z, 0.0);
        let error = (r - z.exp()).abs();
        assert!(error < 1e-9 && error > 1e-12, "R(z) - e^z = {error}");
        for j in 0..STAGES {
            assert!((B[j] - (ALPHA[3][j] + GAMMA_IJ[3][j])).abs() < 1e-15);
        }
    }

    #[test]
    fn transformed_form_reproduces_weights() {
        let t = Tableau::ros34pw2();
        let back = row_times(&t.m, &GAMMA_IJ);
        for j in 0..STAGES {
            assert!((back[j] - B[j]).abs() < 1e-14);
        }
        assert!((t.c[3] - 1.0).abs() < 1e-15);
    }
}
