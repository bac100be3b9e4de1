//! Hysteresis damping of the Hertz normal force (Lankarani & Nikravesh 1990).

/// Normal force with hysteresis damping, N = K δ^(3/2) [1 + 3(1 − e²)/4 · δ̇/δ̇⁻]
/// (Lankarani & Nikravesh 1990) (N).
///
/// `penetration` δ (m), `penetration_rate` δ̇ (m/s, positive while loading), `hertz_constant`
/// K (N/m^1.5), coefficient of `restitution` e (-, clamped to [0, 1]), `impact_velocity` δ̇⁻ the
/// approach rate at the start of the impact (m/s, its magnitude is used). The force is zero
/// without penetration and is clamped at zero when a fast separation would make it tensile. A
/// zero or non-finite impact velocity leaves no finite damping scale: the force is then the
/// elastic Hertz force alone.
pub fn normal_force_with_damping(
    penetration: f64,
    penetration_rate: f64,
    hertz_constant: f64,
    restitution: f64,
    impact_velocity: f64,
) -> f64 {
    if penetration.is_nan() || penetration <= 0.0 {
        return 0.0;
    }
    let elastic = hertz_constant * penetration.powf(1.5);
    let impact_speed = impact_velocity.abs();
    let damping_factor = if impact_speed > 0.0 && impact_speed.is_finite() {
        let e = restitution.clamp(0.0, 1.0);
        1.0 + 0.75 * (1.0 - e * e) * penetration_rate / impact_speed
    } else {
        1.0
    };
    (elastic * damping_factor).max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    const K: f64 = 1.0e11;

    #[test]
    fn zero_rate_gives_hertz_force() {
        let delta = 8.0e-5;
        let f = normal_force_with_damping(delta, 0.0, K, 0.6, 0.5);
        assert!((f / (K * delta.powf(1.5)) - 1.0).abs() < 1e-15);
    }

    #[test]
    fn loading_exceeds_unloading_and_damping_follows_restitution() {
        let delta = 5.0e-5;
        let loading = normal_force_with_damping(delta, 0.2, K, 0.6, 0.5);
        let unloading = normal_force_with_damping(delta, -0.2, K, 0.6, 0.5);
        assert!(loading > unloading);
        // Hysteresis loop width: 2 · K δ^1.5 · 3(1 − e²)/4 · δ̇/δ̇⁻.
        let width = 2.0 * K * delta.powf(1.5) * 0.75 * (1.0 - 0.36) * 0.2 / 0.5;
        assert!(((loading - unloading) / width - 1.0).abs() < 1e-12);
        // Fully elastic impact (e = 1): no hysteresis.
        let elastic_up = normal_force_with_damping(delta, 0.2, K, 1.0, 0.5);
        let elastic_down = normal_force_with_damping(delta, -0.2, K, 1.0, 0.5);
        assert_eq!(elastic_up, elastic_down);
    }

    #[test]
    fn never_negative_and_zero_without_contact() {
        assert_eq!(normal_force_with_damping(-1.0e-5, 1.0, K, 0.5, 0.5), 0.0);
        assert_eq!(normal_force_with_damping(0.0, 1.0, K, 0.5, 0.5), 0.0);
        // Separation much faster than the impact velocity would give tension: clamped.
        assert_eq!(normal_force_with_damping(1.0e-5, -10.0, K, 0.0, 0.5), 0.0);
        for rate in [-5.0, -1.0, -0.1, 0.0, 0.1, 1.0] {
            assert!(normal_force_with_damping(2.0e-5, rate, K, 0.3, 0.4) >= 0.0);
        }
    }
}
