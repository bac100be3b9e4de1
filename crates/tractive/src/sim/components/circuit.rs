//! The traction circuit as a component: two groups of series motors on the line (paper eq.
//! 2.1–2.6 in `electric::circuit`), torques to the motor shafts, Joule heat to the ledger.

use crate::electric::circuit::{self, CircuitParams, CircuitSetting, Currents, Grouping};
use crate::sim::component::{Component, Context};
use crate::sim::dependencies::{DependencyGraph, PortKey, Source};
use crate::sim::ledger::{EnergyTerm, PowerLedger};
use crate::sim::ports::Ports;
use crate::sim::signals::{OutputSink, Signal, SignalGroup};
use crate::sim::states::{Derivatives, StateDeclarations, StateId, StateView, StatesMut};

/// Armature and field current of each group of motors.
#[derive(Debug, Clone)]
pub struct TractionCircuit {
    params: CircuitParams,
    /// Motor numbers of each group as written in names, e.g. `12` and `34`.
    labels: [String; 2],
    armature: [StateId; 2],
    field: [StateId; 2],
    /// The last field currents and k(I_sz) of both groups, reused while the currents stay
    /// bit-identical (k is a pure function of them).
    last_field_k: Option<([u64; 2], [f64; 2])>,
    /// Work space of an evaluation, one entry per motor: the torques, then the shaft speeds.
    torques: Vec<f64>,
    speeds: Vec<f64>,
}

impl TractionCircuit {
    /// The circuit of `2 × params.motors_per_group` motors, declaring its four currents.
    pub fn new(params: CircuitParams, states: &mut StateDeclarations) -> TractionCircuit {
        let m = params.motors_per_group;
        let label =
            |g: usize| -> String { (g * m + 1..=(g + 1) * m).map(|k| k.to_string()).collect() };
        let labels = [label(0), label(1)];
        let mut current =
            |prefix: &str, g: usize| states.add(format!("{prefix}{}", labels[g]), "A", 1.0);
        let armature = [current("I_a", 0), current("I_a", 1)];
        let field = [current("I_sz", 0), current("I_sz", 1)];
        TractionCircuit {
            params,
            labels,
            armature,
            field,
            last_field_k: None,
            torques: vec![0.0; 2 * m],
            speeds: vec![0.0; 2 * m],
        }
    }

    /// The declared armature currents of both groups.
    pub fn armature(&self) -> [StateId; 2] {
        self.armature
    }

    /// Number of motors.
    pub fn motors(&self) -> usize {
        2 * self.params.motors_per_group
    }

    fn currents(&self, y: &StateView) -> Currents {
        Currents {
            armature: self.armature.map(|id| y.get(id)),
            field: self.field.map(|id| y.get(id)),
        }
    }

    /// k(I_sz) of both groups at `currents`, each computed only when its field current is new:
    /// not the one of the last evaluation, and for the second group not the first one's (in
    /// series grouping both carry the same current).
    fn field_k(&self, currents: &Currents) -> [f64; 2] {
        let bits = currents.field.map(f64::to_bits);
        let k = |g: usize| match self.last_field_k {
            Some((last, k)) if last[g] == bits[g] => k[g],
            _ => self.params.magnetisation.k(currents.field[g]),
        };
        let first = k(0);
        let second = if bits[1] == bits[0] { first } else { k(1) };
        [first, second]
    }

    /// The currents as the setting defines them (`raw` when the circuit is open).
    fn effective(setting: Option<&CircuitSetting>, raw: Currents) -> Currents {
        setting.map_or(raw, |s| raw.effective(s))
    }
}

impl Component for TractionCircuit {
    fn dependencies(&self, graph: &mut DependencyGraph, _ctx: &Context) {
        let currents: Vec<Source> = self
            .armature
            .iter()
            .chain(&self.field)
            .map(|&id| Source::State(id))
            .collect();
        let mut rows = currents.clone();
        for j in 0..self.motors() {
            graph.port(PortKey::MotorTorque(j), &currents);
            rows.push(Source::Port(PortKey::MotorSpeed(j)));
        }
        for &id in self.armature.iter().chain(&self.field) {
            graph.row(id, &rows);
        }
        for term in [
            EnergyTerm::Line,
            EnergyTerm::CircuitLoss,
            EnergyTerm::StartingLoss,
        ] {
            graph.books(term, &currents);
        }
    }

    fn visit_states(&mut self, visit: &mut dyn FnMut(&mut StateId)) {
        self.armature
            .iter_mut()
            .chain(&mut self.field)
            .for_each(visit);
    }

    fn forward(
        &mut self,
        ctx: &Context,
        y: &StateView,
        ports: &mut Ports,
        dy: &mut Derivatives,
        ledger: &mut PowerLedger,
    ) {
        let currents = Self::effective(ctx.setting, self.currents(y));
        let k = self.field_k(&currents);
        self.last_field_k = Some((currents.field.map(f64::to_bits), k));
        circuit::torques_with_field_k(&self.params, &currents, k, &mut self.torques);
        for (port, &t) in ports.motors.iter_mut().zip(&self.torques) {
            port.torque = t;
        }
        ports.circuit.main_current = currents.armature[0].abs().max(currents.armature[1].abs());
        let Some(setting) = ctx.setting else {
            for &id in self.armature.iter().chain(&self.field) {
                dy.set(id, 0.0);
            }
            ports.circuit.line_current = 0.0;
            return;
        };
        for (speed, port) in self.speeds.iter_mut().zip(&ports.motors) {
            *speed = port.speed;
        }
        let d =
            circuit::derivatives_with_field_k(&self.params, setting, &currents, k, &self.speeds);
        for g in 0..2 {
            dy.set(self.armature[g], d.armature[g]);
            dy.set(self.field[g], d.field[g]);
        }
        let heat = circuit::dissipation(&self.params, setting, &currents);
        let line_current = circuit::line_current(Some(setting), &currents);
        ports.circuit.line_current = line_current;
        ledger.book(EnergyTerm::Line, self.params.line_voltage * line_current);
        ledger.book(EnergyTerm::CircuitLoss, heat.supply + heat.resistive);
        let branch_current_squared = match setting.grouping {
            Grouping::Series => currents.armature[0].powi(2),
            Grouping::SeriesParallel => currents.armature[0].powi(2) + currents.armature[1].powi(2),
        };
        ledger.book(
            EnergyTerm::StartingLoss,
            setting.starting_resistance * branch_current_squared,
        );
        ledger.store(magnetic_rate(&self.params, &currents, &d));
    }

    fn stored_energy(&self, ctx: &Context, y: &StateView, _ports: &Ports) -> f64 {
        circuit::magnetic_energy(&self.params, ctx.setting, &self.currents(y))
    }

    fn switch(
        &self,
        from: Option<&CircuitSetting>,
        to: Option<&CircuitSetting>,
        y: &mut StatesMut,
    ) -> f64 {
        let before = Currents {
            armature: self.armature.map(|id| y.get(id)),
            field: self.field.map(|id| y.get(id)),
        };
        let after = circuit::map_currents(&self.params, from, to, &before);
        for g in 0..2 {
            y.set(self.armature[g], after.armature[g]);
            y.set(self.field[g], after.field[g]);
        }
        circuit::magnetic_energy(&self.params, from, &before)
            - circuit::magnetic_energy(&self.params, to, &after)
    }

    fn outputs(&self, ctx: &Context, y: &StateView, ports: &Ports, sink: &mut OutputSink) {
        use SignalGroup::{Detail, Figures};
        let c = Self::effective(ctx.setting, self.currents(y));
        let [a, b] = &self.labels;
        let line = ports.circuit.line_current;
        sink.put(
            Figures,
            || Signal::new("I_line", "A", "current drawn from the line"),
            line,
        );
        sink.put(
            Figures,
            || {
                Signal::new(
                    "I_t",
                    "A",
                    format!("main circuit current: armature current of motors {a} (paper eq. 2.1)"),
                )
            },
            c.armature[0],
        );
        sink.put(
            Detail,
            || {
                Signal::new(
                    format!("I_t{b}"),
                    "A",
                    format!("armature current of motors {b} (equal to I_t in series grouping)"),
                )
            },
            c.armature[1],
        );
        for (g, label) in self.labels.iter().enumerate() {
            let equation = ["2.2", "2.4"][g];
            sink.put(
                Figures,
                || {
                    Signal::new(
                        format!("I_sz{label}"),
                        "A",
                        format!("field current of motors {label} (paper eq. {equation})"),
                    )
                },
                c.field[g],
            );
        }
        // e_r1 = k(I_sz of motor 1's group)·ω_1 (as `circuit::emfs` computes it), with the k
        // of the evaluation just done.
        let emf_1 = self.field_k(&c)[0] * ports.motors[0].speed;
        sink.put(
            Detail,
            || {
                Signal::new(
                    "e_r1",
                    "V",
                    "voltage induced in the armature of motor 1 (paper eq. 2.3)",
                )
            },
            emf_1,
        );
        for (j, port) in ports.motors.iter().enumerate() {
            let group = if j == 0 { Figures } else { Detail };
            sink.put(
                group,
                || {
                    let n = j + 1;
                    let label = &self.labels[j / self.params.motors_per_group];
                    Signal::new(
                        format!("M_e{n}"),
                        "N·m",
                        format!("electromagnetic torque of motor {n}, k(I_sz{label})·I_a{label}"),
                    )
                },
                port.torque,
            );
        }
        sink.put(
            Detail,
            || Signal::new("P_line", "W", "power drawn from the line"),
            line * self.params.line_voltage,
        );
    }

    fn boxed_clone(&self) -> Box<dyn Component> {
        Box::new(self.clone())
    }
}

/// d/dt of the magnetic energy, Σ_groups m·(L_t·I_t·İ_t + L_sz·I_sz·İ_sz), W.
fn magnetic_rate(params: &CircuitParams, c: &Currents, d: &Currents) -> f64 {
    let w = &params.windings;
    let m = params.motors_per_group as f64;
    (0..2)
        .map(|g| {
            m * (w.armature_inductance * c.armature[g] * d.armature[g]
                + w.field_inductance * c.field[g] * d.field[g])
        })
        .sum()
}
