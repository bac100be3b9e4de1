//! The recorded signals: names, units and meanings, and how each is read off the model.

use super::model::{Evaluation, Model};
use crate::control::{ControllerState, PositionTable};

/// One recorded signal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Signal {
    /// Column name, e.g. `I_t`.
    pub name: &'static str,
    /// Unit, e.g. `A`.
    pub unit: &'static str,
    /// What it is.
    pub meaning: &'static str,
}

const fn sig(name: &'static str, unit: &'static str, meaning: &'static str) -> Signal {
    Signal {
        name,
        unit,
        meaning,
    }
}

/// Every signal of `timeseries.csv`, in column order.
pub const SIGNALS: &[Signal] = &[
    sig("t", "s", "time"),
    sig(
        "position",
        "-",
        "controller position (0 = off; 1-28 series, 29-43 series-parallel for the EU07)",
    ),
    sig("field_step", "-", "field-weakening step (0 = full field)"),
    sig(
        "grouping",
        "-",
        "motor grouping: 0 off, 1 series, 2 series-parallel",
    ),
    sig("R_D", "Ω", "starting resistance in each branch"),
    sig("I_line", "A", "current drawn from the line"),
    sig(
        "I_t",
        "A",
        "main circuit current: armature current of motors 1-2 (paper eq. 2.1)",
    ),
    sig(
        "I_t34",
        "A",
        "armature current of motors 3-4 (equal to I_t in series grouping)",
    ),
    sig("I_sz12", "A", "field current of motors 1-2 (paper eq. 2.2)"),
    sig("I_sz34", "A", "field current of motors 3-4 (paper eq. 2.4)"),
    sig(
        "e_r1",
        "V",
        "voltage induced in the armature of motor 1 (paper eq. 2.3)",
    ),
    sig(
        "M_e1",
        "N·m",
        "electromagnetic torque of motor 1, k(I_sz12)·I_t",
    ),
    sig("M_e2", "N·m", "electromagnetic torque of motor 2"),
    sig("M_e3", "N·m", "electromagnetic torque of motor 3"),
    sig("M_e4", "N·m", "electromagnetic torque of motor 4"),
    sig("n_m1", "rpm", "speed of motor 1"),
    sig("T_s1", "N·m", "drive torque delivered to wheelset 1"),
    sig("omega_w1", "rad/s", "angular velocity of wheelset 1"),
    sig(
        "x_w1",
        "m",
        "displacement of the centre of wheelset 1 (the locomotive's chainage)",
    ),
    sig("v_w1", "m/s", "velocity of the centre of wheelset 1"),
    sig("speed", "km/h", "locomotive speed"),
    sig("a", "m/s²", "locomotive acceleration"),
    sig(
        "s_1",
        "-",
        "longitudinal creepage of wheelset 1, (v - ωr)/V_ref (< 0 when driving)",
    ),
    sig("s_2", "-", "longitudinal creepage of wheelset 2"),
    sig("s_3", "-", "longitudinal creepage of wheelset 3"),
    sig("s_4", "-", "longitudinal creepage of wheelset 4"),
    sig(
        "F_x1L",
        "N",
        "longitudinal contact force of the rail on the left wheel of wheelset 1",
    ),
    sig(
        "M_t1L",
        "N·m",
        "traction torque at the contact of the left wheel of wheelset 1, F_x1L·r",
    ),
    sig(
        "F_t",
        "N",
        "tractive effort: sum of the longitudinal contact forces",
    ),
    sig(
        "F_drawbar",
        "N",
        "drawbar force (0 with the lumped trailing load)",
    ),
    sig(
        "F_res",
        "N",
        "running, gradient and curve resistance of the whole train",
    ),
    sig("P_line", "W", "power drawn from the line"),
    sig("E_line", "J", "energy drawn from the line since t = 0"),
    sig(
        "E_start",
        "J",
        "energy dissipated in the starting resistors since t = 0",
    ),
];

/// Fill one row of signal values (in `SIGNALS` order) for state `y` at time `t`.
pub fn record_row(
    model: &Model,
    table: &PositionTable,
    controller: ControllerState,
    t: f64,
    y: &[f64],
    scratch: &mut [f64],
    row: &mut Vec<f64>,
) {
    let ev: Evaluation = model.evaluate(y, scratch);
    let setting = table.setting(controller);
    let l = &model.layout;
    let energy = |term| y[l.energy_index(term)];
    let r = model.wheel_radius();
    let v = y[l.speed];
    let mut emfs = [0.0; 4];
    crate::electric::circuit::emfs(&model.circuit, &ev.currents, &ev.motor_speeds, &mut emfs);
    row.extend_from_slice(&[
        t,
        controller.position as f64,
        controller.field_step as f64,
        table.grouping_code(controller),
        setting.map_or(0.0, |s| s.starting_resistance),
        ev.line_current,
        ev.currents.armature[0],
        ev.currents.armature[1],
        ev.currents.field[0],
        ev.currents.field[1],
        emfs[0],
        ev.torques[0],
        ev.torques[1],
        ev.torques[2],
        ev.torques[3],
        ev.motor_speeds[0] * 60.0 / std::f64::consts::TAU,
        ev.shaft_torques[0],
        ev.wheel_speeds[0],
        y[l.position],
        v,
        v * 3.6,
        ev.acceleration,
        ev.wheels[0].creepage,
        ev.wheels[1].creepage,
        ev.wheels[2].creepage,
        ev.wheels[3].creepage,
        ev.wheels[0].force,
        ev.wheels[0].force * r,
        ev.tractive_effort,
        ev.drawbar_force,
        ev.resistance,
        ev.line_current * model.circuit.line_voltage,
        energy(super::layout::EnergyTerm::Line),
        energy(super::layout::EnergyTerm::StartingLoss),
    ]);
}
