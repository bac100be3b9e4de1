//! The library's physics parameters built from a scenario: the one place where scenario keys
//! become model inputs, so the EU07 constants exist only in `eu07_default.toml`.

use super::Scenario;
use crate::electric::circuit::{CircuitParams, MotorWindings};
use crate::electric::magnetisation::{Magnetisation, MagnetisationError};

impl Scenario {
    /// The traction circuit: `[motor]` windings and magnetisation (k in V·s/rad per motor),
    /// `[circuit]` fixed resistance, `[line]` voltage and supply resistance, and two groups of
    /// `locomotive.wheelsets / 2` motors (one motor per wheelset).
    pub fn circuit_params(&self) -> Result<CircuitParams, MagnetisationError> {
        let m = &self.motor;
        let magnetisation =
            Magnetisation::from_table(&m.magnetisation.current_a, &m.magnetisation.k_vs_per_rad)?;
        Ok(CircuitParams {
            motors_per_group: self.locomotive.wheelsets / 2,
            windings: MotorWindings {
                armature_resistance: m.armature_resistance_ohm,
                field_resistance: m.field_resistance_ohm,
                armature_inductance: m.armature_inductance_h,
                field_inductance: m.field_inductance_h,
            },
            fixed_resistance: self.circuit.fixed_resistance_ohm,
            line_voltage: self.line.voltage_v,
            supply_resistance: self.line.supply_resistance_ohm,
            magnetisation,
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::scenario::Scenario;

    #[test]
    fn circuit_params_take_every_value_from_the_scenario() {
        // A Co'Co' circuit: the longitudinal vehicle (the multibody one is the EU07's Bo'Bo').
        let text =
            "[vehicle]\nmodel = \"longitudinal\"\n[locomotive]\nwheelsets = 6\n[line]\nvoltage_v = 1500\nsupply_resistance_ohm = 0.2\n\
                    [motor]\nfield_inductance_h = 0.01\n[circuit]\nfixed_resistance_ohm = 0.3";
        let s = Scenario::from_sources(Some(("coco.toml".into(), text)), &[]).unwrap();
        let p = s.circuit_params().unwrap();
        assert_eq!(p.motors_per_group, 3);
        assert_eq!(p.line_voltage, 1500.0);
        assert_eq!(p.supply_resistance, 0.2);
        assert_eq!(p.fixed_resistance, 0.3);
        assert_eq!(p.windings.field_inductance, 0.01);
        assert_eq!(
            p.windings.armature_resistance,
            s.motor.armature_resistance_ohm
        );
        let (current, k) = p.magnetisation.table();
        assert_eq!(current, &s.motor.magnetisation.current_a[..]);
        assert_eq!(k, &s.motor.magnetisation.k_vs_per_rad[..]);
        assert_eq!(p.validate(), Ok(()));
    }

    #[test]
    fn eu07_default_gives_two_groups_of_two_motors() {
        let p = Scenario::eu07_default().unwrap().circuit_params().unwrap();
        assert_eq!(p.motors_per_group, 2);
        assert_eq!(p.line_voltage, 3000.0);
    }
}
