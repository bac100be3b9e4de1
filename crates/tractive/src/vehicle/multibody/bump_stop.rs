//! A bump stop: no force within its free play, then a stiffening force–deflection curve.

/// Odd force–deflection law F(d) of a stop: zero for |d| ≤ clearance, then linear between the
/// given points, continued with the last segment's slope.
#[derive(Debug, Clone, PartialEq)]
pub struct BumpStop {
    /// Deflection where contact begins (m, ≥ 0).
    pub clearance: f64,
    /// Points (deflection m, force N) beyond the clearance, deflection and force increasing.
    pub curve: Vec<(f64, f64)>,
}

impl BumpStop {
    /// Force resisting the deflection d (N, opposing d) and its stiffness dF/dd (N/m).
    pub fn force(&self, d: f64) -> (f64, f64) {
        let x = d.abs();
        if x <= self.clearance || self.curve.is_empty() {
            return (0.0, 0.0);
        }
        let mut previous = (self.clearance, 0.0);
        let last = self.curve.len() - 1;
        for (i, &point) in self.curve.iter().enumerate() {
            if x <= point.0 || i == last {
                let slope = (point.1 - previous.1) / (point.0 - previous.0);
                return (d.signum() * (previous.1 + slope * (x - previous.0)), slope);
            }
            previous = point;
        }
        (0.0, 0.0)
    }

    /// Energy stored at deflection d, ∫₀^|d| F (J).
    pub fn energy(&self, d: f64) -> f64 {
        let x = d.abs();
        let mut previous = (self.clearance, 0.0);
        let mut energy = 0.0;
        for (i, &point) in self.curve.iter().enumerate() {
            if x <= previous.0 {
                break;
            }
            let end = if i + 1 == self.curve.len() {
                x
            } else {
                x.min(point.0)
            };
            let slope = (point.1 - previous.1) / (point.0 - previous.0);
            let span = end - previous.0;
            energy += span * (previous.1 + 0.5 * slope * span);
            previous = point;
        }
        energy
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_stop_is_free_within_its_play_odd_and_continuous() {
        let stop = BumpStop {
            clearance: 0.025,
            curve: vec![(0.030, 600.0), (0.035, 1760.0)],
        };
        assert_eq!(stop.force(0.02), (0.0, 0.0));
        assert!((stop.force(0.0275).0 - 300.0).abs() < 1e-9);
        assert!((stop.force(-0.0275).0 + 300.0).abs() < 1e-9);
        assert!((stop.force(0.030).0 - 600.0).abs() < 1e-9);
        // Beyond the last point the last slope continues.
        assert!((stop.force(0.040).0 - 2920.0).abs() < 1e-6);
        // The stored energy is the integral of the force.
        let n = 4000;
        let h = 0.045 / n as f64;
        let integral: f64 = (0..n).map(|i| stop.force((i as f64 + 0.5) * h).0 * h).sum();
        assert!((stop.energy(-0.045) - integral).abs() < 1e-6 * integral);
    }
}
