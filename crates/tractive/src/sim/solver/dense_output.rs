//! Continuous solution inside an accepted step: cubic Hermite interpolation.

/// Cubic Hermite interpolant through (t₀, y₀, f₀) and (t₁, y₁, f₁), third order like the
/// method (Hairer, Nørsett & Wanner 1993, §II.6, eq. 6.7). Exact at both ends.
#[derive(Debug, Clone, Copy)]
pub(crate) struct HermiteStep<'a> {
    /// Start of the step, s.
    pub t0: f64,
    /// End of the step, s.
    pub t1: f64,
    /// State at t₀.
    pub y0: &'a [f64],
    /// State at t₁.
    pub y1: &'a [f64],
    /// Derivative at t₀.
    pub f0: &'a [f64],
    /// Derivative at t₁.
    pub f1: &'a [f64],
}

impl HermiteStep<'_> {
    /// Writes the interpolated state at time t ∈ [t₀, t₁] into `out`.
    pub(crate) fn evaluate(&self, t: f64, out: &mut [f64]) {
        if t == self.t1 {
            out.copy_from_slice(self.y1);
            return;
        }
        if t == self.t0 {
            out.copy_from_slice(self.y0);
            return;
        }
        let h = self.t1 - self.t0;
        let theta = (t - self.t0) / h;
        let w = theta * (theta - 1.0);
        // Resliced to the length of `out`, so that the loop indexes without bounds checks.
        let n = out.len();
        let (y0, y1, f0, f1) = (&self.y0[..n], &self.y1[..n], &self.f0[..n], &self.f1[..n]);
        for (i, o) in out.iter_mut().enumerate() {
            let dy = y1[i] - y0[i];
            let bracket = (1.0 - 2.0 * theta) * dy + (theta - 1.0) * h * f0[i] + theta * h * f1[i];
            *o = y0[i] + theta * dy + w * bracket;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A cubic is reproduced exactly: y = t³ − 2t on [0.5, 2].
    #[test]
    fn reproduces_a_cubic() {
        let y = |t: f64| t * t * t - 2.0 * t;
        let f = |t: f64| 3.0 * t * t - 2.0;
        let (t0, t1) = (0.5, 2.0);
        let (y0, y1, f0, f1) = ([y(t0)], [y(t1)], [f(t0)], [f(t1)]);
        let step = HermiteStep {
            t0,
            t1,
            y0: &y0,
            y1: &y1,
            f0: &f0,
            f1: &f1,
        };
        let mut out = [0.0];
        for k in 0..=10 {
            let t = t0 + (t1 - t0) * f64::from(k) / 10.0;
            step.evaluate(t, &mut out);
            assert!((out[0] - y(t)).abs() < 1e-13, "t = {t}");
        }
    }
}
