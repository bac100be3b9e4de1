//! The speeds a scenario's train can run at, from the model's own steady-state functions: the
//! balancing speed, where the tractive effort of the last notch meets the train's resistance on
//! the ruling gradient, and the top speed the motors allow.
//!
//! The balancing speed takes the circuit's steady operating point ([`steady_state`]) at the
//! highest controller position with the weakest field the control uses (the automatic start's
//! last field step when it weakens the field, full field when it does not; the largest field
//! step of a driver's schedule), all wheels rolling without slip (ω_m = i·v/r). The effort
//! F(v) = Σ_j i·η·k(I_sz)·I_t / r falls with the speed, the resistance R(v) of the whole train
//! (locomotive and trailing load) on the steepest gradient of the track data, straight track,
//! rises: their one crossing is found by bisection.

use crate::control::{ControllerState, PositionTable};
use crate::electric::circuit::{steady_state, torques, CircuitParams, CircuitSetting};
use crate::scenario::{ControlMode, Scenario};
use crate::track::GRAVITY;
use crate::train::RunningResistance;

/// Fastest speed the bisection looks at, m/s (400 km/h, the plausibility limit of speeds).
const SEARCH_LIMIT: f64 = 400.0 / 3.6;

/// Bisection steps: 60 halvings narrow 400 km/h to below 1e-15 km/h.
const BISECTIONS: usize = 60;

/// Top speed the motors allow, v = 2π·n_max/60 · r / i, km/h (n_max rpm, r the wheel radius
/// in m, i the gear ratio).
pub fn motor_top_speed_kmh(s: &Scenario) -> f64 {
    let omega_max = s.motor.max_speed_rpm * std::f64::consts::TAU / 60.0;
    omega_max * s.locomotive.wheel_diameter_m / 2.0 / s.drive.gear_ratio * 3.6
}

/// The notch the control runs on last: the highest position, at the weakest field it uses.
pub fn running_notch(s: &Scenario) -> ControllerState {
    let table = PositionTable::from_scenario(&s.circuit);
    let field_step = match s.control.mode {
        ControlMode::Automatic if s.control.automatic.field_weakening => table.field_steps(),
        ControlMode::Automatic => 0,
        ControlMode::Schedule => s
            .control
            .schedule
            .iter()
            .map(|e| e.field_step)
            .max()
            .unwrap_or(0),
    };
    ControllerState {
        position: table.last_position(),
        field_step,
    }
}

/// Steady tractive effort at the rails at speed v (m/s), F = Σ_j i·η·k(I_sz)·I_t / r with the
/// steady currents at motor speeds ω_m = i·v/r, N; `None` if the circuit has no solution.
pub fn steady_effort(
    s: &Scenario,
    params: &CircuitParams,
    setting: &CircuitSetting,
    v: f64,
) -> Option<f64> {
    let radius = s.locomotive.wheel_diameter_m / 2.0;
    let (i, eta) = (s.drive.gear_ratio, s.drive.gear_efficiency);
    let speeds = vec![i * v / radius; s.locomotive.wheelsets];
    let currents = steady_state(params, setting, &speeds).ok()?;
    let mut motor_torques = vec![0.0; speeds.len()];
    torques(params, &currents, &mut motor_torques);
    Some(motor_torques.iter().map(|m| i * eta * m / radius).sum())
}

/// Resistance of the whole train at speed v (m/s) on the ruling gradient, straight track,
/// R = r(v)·m + m·g·i_max, N (m the locomotive's and the trailing load's mass, kg).
pub fn steady_resistance(s: &Scenario, v: f64) -> f64 {
    let mass = (s.locomotive.mass_t + s.train.mass_t) * 1000.0;
    let running = RunningResistance::from_scenario(&s.train.resistance);
    running.force(mass, v) + mass * GRAVITY * ruling_gradient(s)
}

/// Steepest gradient of the track data (positive uphill), -.
pub fn ruling_gradient(s: &Scenario) -> f64 {
    s.track
        .segments
        .iter()
        .map(|segment| segment.gradient_permille / 1000.0)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Balancing speed v_b with F(v_b) = R(v_b) at the running notch, km/h; `None` when the effort
/// cannot overcome the resistance at any speed, or still does at 400 km/h.
pub fn balancing_speed_kmh(s: &Scenario) -> Option<f64> {
    let table = PositionTable::from_scenario(&s.circuit);
    let setting = table.setting(running_notch(s))?;
    let params = s.circuit_params().ok()?;
    let surplus = |v: f64| Some(steady_effort(s, &params, &setting, v)? - steady_resistance(s, v));
    let (mut low, mut high) = (0.0, SEARCH_LIMIT);
    if surplus(low)? <= 0.0 || surplus(high)? >= 0.0 {
        return None;
    }
    for _ in 0..BISECTIONS {
        let middle = 0.5 * (low + high);
        if surplus(middle)? > 0.0 {
            low = middle;
        } else {
            high = middle;
        }
    }
    Some(0.5 * (low + high) * 3.6)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scenario(overrides: &[&str]) -> Scenario {
        let overrides: Vec<String> = overrides.iter().map(|o| o.to_string()).collect();
        Scenario::from_sources(None, &overrides).unwrap()
    }

    #[test]
    fn the_motor_top_speed_of_the_eu07_is_its_published_figure() {
        // 2390 rpm · 2π/60 = 250.28 rad/s; · 0.625 m / 4.3889 = 35.64 m/s = 128.3 km/h,
        // just above the EU07's published 125 km/h.
        let v = motor_top_speed_kmh(&scenario(&[]));
        assert!((v - 128.31).abs() < 0.01, "{v}");
        let higher_gear = motor_top_speed_kmh(&scenario(&["drive.gear_ratio=5.0"]));
        assert!((higher_gear - v * 4.3889 / 5.0).abs() < 1e-9);
    }

    #[test]
    fn effort_meets_resistance_at_the_balancing_speed() {
        let s = scenario(&[]);
        let vb = balancing_speed_kmh(&s).unwrap() / 3.6;
        let notch = running_notch(&s);
        assert_eq!((notch.position, notch.field_step), (43, 6));
        let setting = PositionTable::from_scenario(&s.circuit)
            .setting(notch)
            .unwrap();
        let params = s.circuit_params().unwrap();
        let effort = steady_effort(&s, &params, &setting, vb).unwrap();
        let resistance = steady_resistance(&s, vb);
        assert!((effort - resistance).abs() < 1e-6 * resistance);
        // On the flat, 304 t: r(v)·m by hand at the balancing speed.
        let kmh = vb * 3.6;
        let by_hand = (20.0 + 0.0635 * kmh + 0.00268 * kmh * kmh) * 304.0;
        assert!((resistance - by_hand).abs() < 1e-6 * by_hand);
    }

    #[test]
    fn a_climb_and_full_field_lower_the_balancing_speed() {
        let flat = balancing_speed_kmh(&scenario(&[])).unwrap();
        let climb = "track.segments=[{ length_m = 100.0, gradient_permille = 0.0 }, \
                     { length_m = 100.0, gradient_permille = 10.0 }]";
        let uphill = balancing_speed_kmh(&scenario(&[climb])).unwrap();
        assert!(uphill < flat - 5.0, "{uphill} vs {flat}");
        let no_field_weakening =
            balancing_speed_kmh(&scenario(&["control.automatic.field_weakening=false"])).unwrap();
        assert!(no_field_weakening < flat - 5.0);
    }
}
