//! Natural cubic interpolating spline z(y) through profile points.

use super::segment::ProfileSample;

/// Natural cubic spline (zero second derivative at both ends) through strictly increasing knots.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct CubicSpline {
    y: Vec<f64>,
    z: Vec<f64>,
    /// Second derivatives at the knots (1/m).
    m: Vec<f64>,
}

impl CubicSpline {
    /// Interpolates `z` over strictly increasing `y` (at least 2 knots; the caller validates).
    pub(crate) fn new(y: Vec<f64>, z: Vec<f64>) -> Self {
        let n = y.len();
        let mut m = vec![0.0; n];
        if n > 2 {
            // Tridiagonal system for the interior second derivatives (Thomas algorithm).
            let mut diag = vec![0.0; n];
            let mut rhs = vec![0.0; n];
            let mut upper = vec![0.0; n];
            for i in 1..n - 1 {
                let h0 = y[i] - y[i - 1];
                let h1 = y[i + 1] - y[i];
                let lower = h0 / 6.0;
                let mut d = (h0 + h1) / 3.0;
                let mut r = (z[i + 1] - z[i]) / h1 - (z[i] - z[i - 1]) / h0;
                if i > 1 {
                    let f = lower / diag[i - 1];
                    d -= f * upper[i - 1];
                    r -= f * rhs[i - 1];
                }
                diag[i] = d;
                rhs[i] = r;
                upper[i] = h1 / 6.0;
            }
            for i in (1..n - 1).rev() {
                let next = if i + 1 < n - 1 { m[i + 1] } else { 0.0 };
                m[i] = (rhs[i] - upper[i] * next) / diag[i];
            }
        }
        Self { y, z, m }
    }

    /// The knots (m).
    pub(crate) fn knots(&self) -> (&[f64], &[f64]) {
        (&self.y, &self.z)
    }

    /// Value and derivatives at `y` (m); beyond the ends the end tangent line continues.
    pub(crate) fn sample(&self, y: f64) -> ProfileSample {
        let n = self.y.len();
        if y <= self.y[0] || y >= self.y[n - 1] {
            let (i, y_end) = if y <= self.y[0] {
                (0, self.y[0])
            } else {
                (n - 2, self.y[n - 1])
            };
            let end = self.sample_interval(i, y_end);
            return ProfileSample {
                z: end.z + end.slope * (y - y_end),
                slope: end.slope,
                second: if y == y_end { end.second } else { 0.0 },
            };
        }
        let i = self.y.partition_point(|&k| k <= y) - 1;
        self.sample_interval(i.min(n - 2), y)
    }

    fn sample_interval(&self, i: usize, y: f64) -> ProfileSample {
        let h = self.y[i + 1] - self.y[i];
        let a = (self.y[i + 1] - y) / h;
        let b = (y - self.y[i]) / h;
        let (m0, m1) = (self.m[i], self.m[i + 1]);
        let z = a * self.z[i]
            + b * self.z[i + 1]
            + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0;
        let slope = (self.z[i + 1] - self.z[i]) / h
            + ((1.0 - 3.0 * a * a) * m0 + (3.0 * b * b - 1.0) * m1) * h / 6.0;
        ProfileSample {
            z,
            slope,
            second: a * m0 + b * m1,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_a_cubic_with_matching_end_conditions_closely() {
        // A parabola has constant z''; a natural spline deviates only near the ends.
        let y: Vec<f64> = (0..=200).map(|i| -0.05 + 0.0005 * i as f64).collect();
        let z: Vec<f64> = y.iter().map(|v| 2.0 * v * v).collect();
        let s = CubicSpline::new(y.clone(), z);
        for &q in &[-0.02, -0.001, 0.0123, 0.03] {
            let p = s.sample(q);
            assert!((p.z - 2.0 * q * q).abs() < 1e-12, "z at {q}");
            assert!((p.slope - 4.0 * q).abs() < 1e-9, "slope at {q}");
            assert!((p.second - 4.0).abs() < 1e-6, "second at {q}");
        }
    }

    #[test]
    fn passes_through_its_knots() {
        let y = vec![0.0, 0.1, 0.25, 0.3, 0.5];
        let z = vec![1.0, -2.0, 0.5, 0.7, 0.0];
        let s = CubicSpline::new(y.clone(), z.clone());
        for (a, b) in y.iter().zip(&z) {
            assert!((s.sample(*a).z - b).abs() < 1e-14);
        }
    }
}
