//! Wheelset geometry functions from a contact table: equivalent conicity and the kinematic
//! (Klingel) wavelength.
//!
//! Equivalent conicity by harmonic linearisation (EN 15302): for a sinusoidal lateral motion
//! y = ŷ sin φ the actual Δr(y) is replaced by the linear 2·tan γₑ·y with the same first Fourier
//! harmonic:
//!     tan γₑ = 1/(2π ŷ) ∫₀^{2π} Δr(ŷ sin φ) sin φ dφ,
//! evaluated by the trapezoidal rule (spectrally accurate for periodic integrands; Δr from the
//! table, linear between its points). The wavelength method integrates Klingel's kinematic
//! equation y″ = −Δr(y)/(2 e r₀) (per distance travelled; e half the distance between the
//! contact points and r₀ the rolling radius, both in the centred position) over one period
//! from y = ŷ, y′ = 0, and gives tan γₑ = e r₀ (2π/λ)² (Klingel 1883: λ = 2π √(r₀ e / γ)).

use super::layout::GeometryError;
use super::table::ContactTable;

/// Quadrature points of the harmonic-linearisation integral.
const HARMONIC_POINTS: usize = 4096;
/// Steps per expected quarter wavelength in the kinematic integration.
const STEPS_PER_QUARTER: usize = 2000;

impl ContactTable {
    fn check_amplitude(&self, amplitude: f64) -> Result<(), GeometryError> {
        let (lo, hi) = self.range();
        if !(amplitude > 0.0 && -amplitude >= lo && amplitude <= hi) {
            return Err(GeometryError::Dimension {
                name: "amplitude (must be positive and inside the table range)",
                value: amplitude,
            });
        }
        Ok(())
    }

    /// Rolling-radius difference Δr(y) = r_left − r_right (m), `None` outside the table.
    pub fn rolling_radius_difference(&self, y: f64) -> Option<f64> {
        self.at(y).map(|s| s.rolling_radius_difference())
    }

    /// Contact-angle difference δ_left − δ_right at y (rad), `None` outside the table.
    pub fn contact_angle_difference(&self, y: f64) -> Option<f64> {
        self.at(y).map(|s| s.contact_angle_difference())
    }

    /// Roll angle of the wheelset with both wheels touching at y (rad), `None` outside.
    pub fn roll(&self, y: f64) -> Option<f64> {
        self.at(y).map(|s| s.roll)
    }

    /// Half the lateral distance between the contact points and the mean rolling radius in the
    /// centred position, (e, r₀) (m).
    pub fn centred_contact(&self) -> Result<(f64, f64), GeometryError> {
        let s = self
            .at(0.0)
            .ok_or(GeometryError::NoEquilibrium { lateral: 0.0 })?;
        Ok((
            0.5 * (s.contact_y[0] - s.contact_y[1]),
            0.5 * (s.rolling_radius[0] + s.rolling_radius[1]),
        ))
    }

    /// Equivalent conicity tan γₑ at lateral `amplitude` (m) by harmonic linearisation (EN
    /// 15302); see the module docs for the formula.
    pub fn equivalent_conicity(&self, amplitude: f64) -> Result<f64, GeometryError> {
        self.check_amplitude(amplitude)?;
        let n = HARMONIC_POINTS;
        let mut sum = 0.0;
        for i in 0..n {
            let phi = std::f64::consts::TAU * i as f64 / n as f64;
            let (s, _) = phi.sin_cos();
            let y = (amplitude * s).clamp(-amplitude, amplitude);
            sum += self.rolling_radius_difference(y).unwrap_or(0.0) * s;
        }
        let integral = sum * std::f64::consts::TAU / n as f64;
        Ok(integral / (std::f64::consts::TAU * amplitude))
    }

    /// Kinematic wavelength λ (m) of the free wheelset at lateral `amplitude` (m): one period of
    /// y″ = −Δr(y)/(2 e r₀) from y = ŷ, y′ = 0 (classical Runge–Kutta; λ is the distance
    /// between two successive downward zero crossings).
    pub fn kinematic_wavelength(&self, amplitude: f64) -> Result<f64, GeometryError> {
        self.check_amplitude(amplitude)?;
        let (e, r0) = self.centred_contact()?;
        let gamma = self.equivalent_conicity(amplitude)?;
        if gamma.is_nan() || gamma <= 0.0 {
            return Err(GeometryError::Dimension {
                name: "equivalent conicity (must be positive for a wavelength)",
                value: gamma,
            });
        }
        let guess = std::f64::consts::TAU * (e * r0 / gamma).sqrt();
        let h = guess / (4.0 * STEPS_PER_QUARTER as f64);
        let accel = |y: f64| {
            -self
                .rolling_radius_difference(y.clamp(-amplitude, amplitude))
                .unwrap_or(0.0)
                / (2.0 * e * r0)
        };
        let (mut x, mut y, mut v) = (0.0, amplitude, 0.0);
        let mut crossings = [0.0f64; 2];
        let mut found = 0;
        while found < 2 && x < 10.0 * guess {
            let (k1y, k1v) = (v, accel(y));
            let (k2y, k2v) = (v + 0.5 * h * k1v, accel(y + 0.5 * h * k1y));
            let (k3y, k3v) = (v + 0.5 * h * k2v, accel(y + 0.5 * h * k2y));
            let (k4y, k4v) = (v + h * k3v, accel(y + h * k3y));
            let y_next = y + h / 6.0 * (k1y + 2.0 * k2y + 2.0 * k3y + k4y);
            let v_next = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            if y > 0.0 && y_next <= 0.0 {
                // Downward zero crossing, located by cubic Hermite interpolation on the step.
                crossings[found] = x + hermite_root(y, v, y_next, v_next, h);
                found += 1;
            }
            x += h;
            y = y_next;
            v = v_next;
        }
        if found < 2 {
            return Err(GeometryError::NoEquilibrium { lateral: amplitude });
        }
        Ok(crossings[1] - crossings[0])
    }
}

/// Root in [0, h] of the cubic Hermite interpolant through (0, y0, v0) and (h, y1, v1), by
/// Newton from the linear estimate.
fn hermite_root(y0: f64, v0: f64, y1: f64, v1: f64, h: f64) -> f64 {
    let p = |t: f64| {
        let s = t / h;
        let (h00, h10, h01, h11) = (
            2.0 * s * s * s - 3.0 * s * s + 1.0,
            s * s * s - 2.0 * s * s + s,
            -2.0 * s * s * s + 3.0 * s * s,
            s * s * s - s * s,
        );
        h00 * y0 + h10 * h * v0 + h01 * y1 + h11 * h * v1
    };
    let mut t = h * y0 / (y0 - y1);
    for _ in 0..20 {
        let d = (p(t + 1e-9 * h) - p(t - 1e-9 * h)) / (2e-9 * h);
        let step = p(t) / d;
        t = (t - step).clamp(0.0, h);
        if step.abs() < 1e-15 * h {
            break;
        }
    }
    t
}
