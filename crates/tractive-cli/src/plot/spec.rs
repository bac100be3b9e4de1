//! The table of figures the tool draws, after figures 6–14 of the paper plus two
//! operating-point views (speed over time, tractive effort over speed).

/// One plotted axis: a readable quantity name and the unit conversion for display.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axis {
    /// Quantity as printed on the axis, the unit in brackets is appended.
    pub label: &'static str,
    /// Unit the signal is stored in (the table's unit).
    pub unit: &'static str,
    /// Unit shown on the axis.
    pub shown_unit: &'static str,
    /// Multiplier from `unit` to `shown_unit`.
    pub factor: f64,
}

impl Axis {
    /// An axis shown in the stored unit.
    pub(super) const fn plain(label: &'static str, unit: &'static str) -> Axis {
        Axis {
            label,
            unit,
            shown_unit: unit,
            factor: 1.0,
        }
    }

    /// An axis stored in `unit` and shown in its thousand-fold multiple `shown_unit`.
    pub(super) const fn kilo(
        label: &'static str,
        unit: &'static str,
        shown_unit: &'static str,
    ) -> Axis {
        Axis {
            label,
            unit,
            shown_unit,
            factor: 1e-3,
        }
    }

    /// An axis stored in `unit` and shown in its thousandth `shown_unit` (e.g. m as mm).
    pub(super) const fn milli(
        label: &'static str,
        unit: &'static str,
        shown_unit: &'static str,
    ) -> Axis {
        Axis {
            label,
            unit,
            shown_unit,
            factor: 1e3,
        }
    }

    /// Factor converting a column stored in `unit` for display, if that unit fits this axis.
    pub fn factor_for(&self, unit: &str) -> Option<f64> {
        if unit == self.unit {
            Some(self.factor)
        } else if unit == self.shown_unit {
            Some(1.0)
        } else {
            None
        }
    }

    /// Axis caption, e.g. `Time t [s]`.
    pub fn caption(&self) -> String {
        format!("{} [{}]", self.label, self.shown_unit)
    }
}

/// How a curve is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Pattern {
    /// Continuous line through the samples.
    Solid,
    /// Dashed line through the samples.
    Dashed,
    /// Each sample held until the next one (piecewise-constant signals).
    Step,
    /// A marker at each sample, no line.
    Markers,
}

/// One signal drawn in a panel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trace {
    /// Column name in the table.
    pub signal: &'static str,
    /// Line pattern.
    pub pattern: Pattern,
    /// Column of this trace's x values, when it differs from the figure's x signal (a curve
    /// given parametrically, e.g. a profile in track axes).
    pub x_signal: Option<&'static str>,
    /// Legend entry, when it should differ from the signal name.
    pub legend: Option<&'static str>,
}

impl Trace {
    /// The same trace plotted against its own x column `x_signal`.
    pub(super) const fn against(self, x_signal: &'static str) -> Trace {
        Trace {
            x_signal: Some(x_signal),
            ..self
        }
    }

    /// The same trace with the legend entry `legend`.
    pub(super) const fn named(self, legend: &'static str) -> Trace {
        Trace {
            legend: Some(legend),
            ..self
        }
    }
}

/// One set of axes; figures stack their panels vertically over a shared x axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Panel {
    /// The y axis.
    pub y: Axis,
    /// Signals plotted against the figure's x signal.
    pub traces: &'static [Trace],
}

/// One output figure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FigureSpec {
    /// File stem of the SVG and PNG outputs.
    pub stem: &'static str,
    /// Title printed above the figure.
    pub title: &'static str,
    /// Column name of the x signal.
    pub x_signal: &'static str,
    /// The x axis.
    pub x: Axis,
    /// Panels from top to bottom.
    pub panels: &'static [Panel],
}

const TIME: Axis = Axis::plain("Time t", "s");

pub(super) const fn solid(signal: &'static str) -> Trace {
    Trace {
        signal,
        pattern: Pattern::Solid,
        x_signal: None,
        legend: None,
    }
}

pub(super) const fn dashed(signal: &'static str) -> Trace {
    Trace {
        signal,
        pattern: Pattern::Dashed,
        x_signal: None,
        legend: None,
    }
}

pub(super) const fn markers(signal: &'static str) -> Trace {
    Trace {
        signal,
        pattern: Pattern::Markers,
        x_signal: None,
        legend: None,
    }
}

const fn step(signal: &'static str) -> Trace {
    Trace {
        signal,
        pattern: Pattern::Step,
        x_signal: None,
        legend: None,
    }
}

pub(super) const fn panel(y: Axis, traces: &'static [Trace]) -> Panel {
    Panel { y, traces }
}

/// A figure whose x signal is time.
const fn over_time(
    stem: &'static str,
    title: &'static str,
    panels: &'static [Panel],
) -> FigureSpec {
    FigureSpec {
        stem,
        title,
        x_signal: "t",
        x: TIME,
        panels,
    }
}

/// Every figure the tool can draw, in output order.
pub const FIGURES: &[FigureSpec] = &[
    over_time(
        "fig06_main_current",
        "Main circuit current",
        &[panel(
            Axis::plain("Current", "A"),
            &[solid("I_t"), dashed("I_line")],
        )],
    ),
    over_time(
        "fig07_resistance_control",
        "Controller position and starting resistance",
        &[
            panel(Axis::plain("Controller position", "-"), &[step("position")]),
            panel(Axis::plain("Starting resistance R_D", "Ω"), &[solid("R_D")]),
        ],
    ),
    over_time(
        "fig08_field_currents",
        "Field currents",
        &[panel(
            Axis::plain("Field current", "A"),
            &[solid("I_sz12"), dashed("I_sz34")],
        )],
    ),
    over_time(
        "fig09_motor_torque",
        "Electromagnetic torque of motor 1",
        &[panel(
            Axis::kilo("Torque M_e1", "N·m", "kN·m"),
            &[solid("M_e1")],
        )],
    ),
    over_time(
        "fig10_displacement",
        "Displacement of the first wheelset",
        &[panel(
            Axis::plain("Displacement x_w1", "m"),
            &[solid("x_w1")],
        )],
    ),
    over_time(
        "fig11_velocity",
        "Velocity of the first wheelset",
        &[panel(Axis::plain("Velocity v_w1", "m/s"), &[solid("v_w1")])],
    ),
    over_time(
        "fig12_longitudinal_contact_force",
        "Longitudinal contact force, left wheel, wheelset 1",
        &[panel(
            Axis::kilo("Longitudinal force F_x1L", "N", "kN"),
            &[solid("F_x1L")],
        )],
    ),
    over_time(
        "fig13_lateral_contact_force",
        "Lateral contact force, left wheel, wheelset 1 (multibody vehicle)",
        &[panel(
            Axis::kilo("Lateral force F_y1L", "N", "kN"),
            &[solid("F_y1L")],
        )],
    ),
    over_time(
        "fig14_traction_torque",
        "Traction torque at the contact, left wheel, wheelset 1",
        &[panel(
            Axis::kilo("Traction torque M_t1L", "N·m", "kN·m"),
            &[solid("M_t1L")],
        )],
    ),
    over_time(
        "speed_time",
        "Speed",
        &[panel(Axis::plain("Speed", "km/h"), &[solid("speed")])],
    ),
    over_time(
        "wheel_creepage",
        "Longitudinal creepage of the wheelsets",
        &[panel(
            Axis::plain("Creepage (v − ωr)/V_ref", "-"),
            &[solid("s_1"), solid("s_2"), solid("s_3"), solid("s_4")],
        )],
    ),
    over_time(
        "axle_loads",
        "Wheel loads on the left rail: the load transfer between the axles",
        &[panel(
            Axis::kilo("Wheel load Q", "N", "kN"),
            &[solid("Q_1L"), dashed("Q_2L"), solid("Q_3L"), dashed("Q_4L")],
        )],
    ),
    FigureSpec {
        stem: "derailment_quotient",
        title: "Derailment quotient Y/Q of the leading wheelsets along the track",
        x_signal: "x_w1",
        x: Axis::plain("Chainage of wheelset 1", "m"),
        panels: &[panel(
            Axis::plain("Y/Q, Y towards the field side", "-"),
            &[
                solid("YQ_1L"),
                dashed("YQ_1R"),
                solid("YQ_3L"),
                dashed("YQ_3R"),
            ],
        )],
    },
    over_time(
        "wheelset_lateral",
        "Lateral displacement and yaw of the wheelsets",
        &[
            panel(
                Axis::plain("Lateral displacement", "mm"),
                &[solid("y_w1"), dashed("y_w2"), solid("y_w3"), dashed("y_w4")],
            ),
            panel(
                Axis::plain("Yaw", "mrad"),
                &[
                    solid("yaw_w1"),
                    dashed("yaw_w2"),
                    solid("yaw_w3"),
                    dashed("yaw_w4"),
                ],
            ),
        ],
    ),
    FigureSpec {
        stem: "tractive_effort_speed",
        title: "Tractive effort against speed",
        x_signal: "speed",
        x: Axis::plain("Speed", "km/h"),
        panels: &[panel(
            Axis::kilo("Tractive effort F_t", "N", "kN"),
            &[solid("F_t")],
        )],
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stems_are_unique_and_every_figure_has_traces() {
        for (i, a) in FIGURES.iter().enumerate() {
            assert!(
                FIGURES[i + 1..].iter().all(|b| b.stem != a.stem),
                "{}",
                a.stem
            );
            assert!(!a.panels.is_empty() && a.panels.iter().all(|p| !p.traces.is_empty()));
        }
    }

    #[test]
    fn kilo_axis_converts_stored_unit_and_accepts_shown_unit() {
        let axis = Axis::kilo("Torque", "N·m", "kN·m");
        assert_eq!(axis.factor_for("N·m"), Some(1e-3));
        assert_eq!(axis.factor_for("kN·m"), Some(1.0));
        assert_eq!(axis.factor_for("A"), None);
        assert_eq!(axis.caption(), "Torque [kN·m]");
    }
}
