//! The trailing coaches behind the locomotive, each a mass on a drawbar spring–damper to the
//! one ahead: m_k·a_k = P_k − P_(k+1) − R_k, P_k = k_d·(x_(k−1) − x_k) + c_d·(v_(k−1) − v_k).
//!
//! The coaches are points: the train's length is not modelled, so every coach meets the
//! gradient and curvature of the stretch under the locomotive, at the locomotive's chainage.

use super::resistance::{resist, resist_slope, RESISTANCE_TERMS};
use crate::sim::component::{Component, Context};
use crate::sim::dependencies::{DependencyGraph, PortKey, Source};
use crate::sim::ledger::{EnergyTerm, PowerLedger};
use crate::sim::partials::Partials;
use crate::sim::ports::Ports;
use crate::sim::signals::{OutputSink, Signal, SignalGroup};
use crate::sim::states::{Derivatives, StateDeclarations, StateId, StateView};
use crate::train::{drawbar_force, RunningResistance};

/// One coach.
#[derive(Debug, Clone, Copy)]
struct Coach {
    position: StateId,
    speed: StateId,
}

/// Coaches coupled by drawbars, the first one to the locomotive.
#[derive(Debug, Clone)]
pub struct CoupledTrain {
    coaches: Vec<Coach>,
    /// Mass of each coach with its rotating-mass factor, kg.
    inertial_mass: f64,
    /// Mass of each coach for resistance and gradient, kg.
    mass: f64,
    stiffness: f64,
    damping: f64,
    running: RunningResistance,
    /// Whether the curve resistance varies with the locomotive's chainage (transitions).
    reads_chainage: bool,
}

/// Extension and extension rate of drawbar k (the one ahead of coach k), m and m/s.
fn extension(ahead: (f64, f64), coach: (f64, f64)) -> (f64, f64) {
    (ahead.0 - coach.0, ahead.1 - coach.1)
}

impl CoupledTrain {
    /// `count` coaches of equal mass, declaring each one's chainage and speed;
    /// `reads_chainage` when their curve resistance varies with the locomotive's chainage.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        count: usize,
        inertial_mass: f64,
        mass: f64,
        stiffness: f64,
        damping: f64,
        running: RunningResistance,
        reads_chainage: bool,
        states: &mut StateDeclarations,
    ) -> CoupledTrain {
        let coaches = (1..=count)
            .map(|k| {
                let suffix = if count == 1 {
                    String::new()
                } else {
                    k.to_string()
                };
                Coach {
                    position: states.add(format!("x_train{suffix}"), "m", 1.0),
                    speed: states.add(format!("v_train{suffix}"), "m/s", 1.0),
                }
            })
            .collect();
        CoupledTrain {
            coaches,
            inertial_mass,
            mass,
            stiffness,
            damping,
            running,
            reads_chainage,
        }
    }

    /// The declared chainage of every coach, for the initial state.
    pub fn positions(&self) -> impl Iterator<Item = StateId> + '_ {
        self.coaches.iter().map(|c| c.position)
    }

    /// Chainage and speed of the body or coach ahead of coach k.
    fn ahead(&self, k: usize, y: &StateView, ports: &Ports) -> (f64, f64) {
        match k {
            0 => (ports.body.position, ports.body.speed),
            _ => {
                let c = self.coaches[k - 1];
                (y.get(c.position), y.get(c.speed))
            }
        }
    }

    fn state(y: &StateView, c: &Coach) -> (f64, f64) {
        (y.get(c.position), y.get(c.speed))
    }

    /// Force in drawbar k, N.
    fn pull(&self, k: usize, y: &StateView, ports: &Ports) -> f64 {
        let (e, rate) = extension(self.ahead(k, y, ports), Self::state(y, &self.coaches[k]));
        drawbar_force(self.stiffness, self.damping, e, rate)
    }
}

impl Component for CoupledTrain {
    fn visit_states(&mut self, visit: &mut dyn FnMut(&mut StateId)) {
        for c in &mut self.coaches {
            visit(&mut c.position);
            visit(&mut c.speed);
        }
    }

    fn dependencies(&self, graph: &mut DependencyGraph, _ctx: &Context) {
        let ahead = |k: usize| -> [Source; 2] {
            match k {
                0 => [
                    Source::Port(PortKey::BodyPosition),
                    Source::Port(PortKey::BodySpeed),
                ],
                _ => [
                    Source::State(self.coaches[k - 1].position),
                    Source::State(self.coaches[k - 1].speed),
                ],
            }
        };
        let own = |c: &Coach| [Source::State(c.position), Source::State(c.speed)];
        let first = &self.coaches[0];
        graph.port(PortKey::BodyLoad, &[ahead(0), own(first)].concat());
        let chainage: &[Source] = match self.reads_chainage {
            true => &[Source::Port(PortKey::BodyPosition)],
            false => &[],
        };
        for (k, c) in self.coaches.iter().enumerate() {
            let mut reads = [ahead(k), own(c)].concat();
            if let Some(behind) = self.coaches.get(k + 1) {
                reads.extend(own(behind));
            }
            reads.extend(chainage);
            graph.row(c.speed, &reads);
            graph.books(EnergyTerm::DampingLoss, &[ahead(k)[1], own(c)[1]]);
            let resisted = [&own(c)[1..], chainage].concat();
            for term in RESISTANCE_TERMS {
                graph.books(term, &resisted);
            }
            graph.row(c.position, &[Source::State(c.speed)]);
        }
    }

    fn forward(
        &mut self,
        ctx: &Context,
        y: &StateView,
        ports: &mut Ports,
        dy: &mut Derivatives,
        ledger: &mut PowerLedger,
    ) {
        let mut pull_ahead = self.pull(0, y, ports);
        ports.body.coupler_force = pull_ahead;
        for (k, c) in self.coaches.iter().enumerate() {
            let (x, v) = Self::state(y, c);
            let (e, rate) = extension(self.ahead(k, y, ports), (x, v));
            let pull_behind = match k + 1 < self.coaches.len() {
                true => self.pull(k + 1, y, ports),
                false => 0.0,
            };
            let x_loco = ports.body.position;
            let behind = resist(&self.running, self.mass, v, x_loco, ctx.stretch, ledger);
            let a = (pull_ahead - pull_behind - behind) / self.inertial_mass;
            dy.set(c.position, v);
            dy.set(c.speed, a);
            ports.body.train_resistance += behind;
            ledger.book(EnergyTerm::DampingLoss, self.damping * rate * rate);
            ledger.store(self.inertial_mass * v * a + self.stiffness * e * rate);
            pull_ahead = pull_behind;
        }
    }

    /// dx_k/dt = v_k, and a_k by the states of the coaches on either side of coach k (those of
    /// the locomotive ahead of the first coach stay with finite differences).
    fn analytic_entries(&self, entries: &mut Vec<(StateId, StateId)>) {
        for (k, c) in self.coaches.iter().enumerate() {
            entries.push((c.position, c.speed));
            let neighbours =
                self.coaches[k.saturating_sub(1)..(k + 2).min(self.coaches.len())].iter();
            for n in neighbours {
                entries.extend([(c.speed, n.position), (c.speed, n.speed)]);
            }
        }
    }

    /// M·∂a_k/∂(x, v) of the coach ahead = (k_d, c_d), of coach k = −(k_d, c_d + R′(v_k)) per
    /// drawbar pulling on it, of the coach behind = (k_d, c_d).
    fn partials(&self, ctx: &Context, y: &StateView, ports: &Ports, partials: &mut Partials) {
        let m = self.inertial_mass;
        let (stiffness, damping) = (self.stiffness / m, self.damping / m);
        for (k, c) in self.coaches.iter().enumerate() {
            partials.set(c.position, c.speed, 1.0);
            let v = y.get(c.speed);
            let x_loco = ports.body.position;
            let slope = resist_slope(&self.running, self.mass, v, x_loco, ctx.stretch) / m;
            let mut bars = 1.0;
            if let Some(ahead) = k.checked_sub(1).map(|j| self.coaches[j]) {
                partials.set(c.speed, ahead.position, stiffness);
                partials.set(c.speed, ahead.speed, damping);
            }
            if let Some(behind) = self.coaches.get(k + 1) {
                partials.set(c.speed, behind.position, stiffness);
                partials.set(c.speed, behind.speed, damping);
                bars = 2.0;
            }
            partials.set(c.speed, c.position, -bars * stiffness);
            partials.set(c.speed, c.speed, -bars * damping - slope);
        }
    }

    fn stored_energy(&self, _ctx: &Context, y: &StateView, ports: &Ports) -> f64 {
        (0..self.coaches.len())
            .map(|k| {
                let (_, v) = Self::state(y, &self.coaches[k]);
                let (e, _) = extension(self.ahead(k, y, ports), Self::state(y, &self.coaches[k]));
                0.5 * self.inertial_mass * v * v + 0.5 * self.stiffness * e * e
            })
            .sum()
    }

    fn outputs(&self, _ctx: &Context, y: &StateView, ports: &Ports, sink: &mut OutputSink) {
        for k in 1..self.coaches.len() {
            sink.put(
                SignalGroup::Detail,
                || {
                    Signal::new(
                        format!("F_drawbar{}", k + 1),
                        "N",
                        format!("force in the drawbar ahead of coach {}", k + 1),
                    )
                },
                self.pull(k, y, ports),
            );
        }
    }

    fn boxed_clone(&self) -> Box<dyn Component> {
        Box::new(self.clone())
    }
}
