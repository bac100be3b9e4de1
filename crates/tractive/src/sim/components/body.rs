//! The vehicle body as a component: chainage and speed of the locomotive (with any lumped
//! trailing load): its resistance in the forward pass, m·a = Σ F − R − P in the backward pass
//! once every wheelset and coupler has applied its force.

use super::resistance::{resist, RESISTANCE_TERMS};
use crate::sim::component::{Component, Context};
use crate::sim::dependencies::{DependencyGraph, PortKey, Source};
use crate::sim::ledger::PowerLedger;
use crate::sim::partials::Partials;
use crate::sim::ports::{BodyPort, Ports};
use crate::sim::signals::{OutputSink, Signal, SignalGroup};
use crate::sim::states::{Derivatives, StateDeclarations, StateId, StateView};
use crate::train::RunningResistance;

/// The locomotive body moving along the track.
#[derive(Debug, Clone)]
pub struct Body {
    /// Mass with any lumped trailing load (rotating-mass factor applied), kg.
    inertial_mass: f64,
    /// Mass the resistances act on, kg.
    resisted_mass: f64,
    running: RunningResistance,
    /// Whether the curve resistance varies with the chainage (a track with transitions).
    reads_chainage: bool,
    position: StateId,
    speed: StateId,
}

impl Body {
    /// The body, declaring its chainage x and speed v; `reads_chainage` when its curve
    /// resistance varies with x (a track with transitions).
    pub fn new(
        inertial_mass: f64,
        resisted_mass: f64,
        running: RunningResistance,
        reads_chainage: bool,
        states: &mut StateDeclarations,
    ) -> Body {
        let speed = states.add("v", "m/s", 1.0);
        let position = states.add("x", "m", 1.0);
        Body {
            inertial_mass,
            resisted_mass,
            running,
            reads_chainage,
            position,
            speed,
        }
    }

    /// The declared speed.
    pub fn speed(&self) -> StateId {
        self.speed
    }

    /// The declared chainage, for the initial state.
    pub fn position(&self) -> StateId {
        self.position
    }
}

impl Component for Body {
    fn dependencies(&self, graph: &mut DependencyGraph, _ctx: &Context) {
        let (x, v) = (Source::State(self.position), Source::State(self.speed));
        graph.port(PortKey::BodyPosition, &[x]);
        graph.port(PortKey::BodySpeed, &[v]);
        let resisted = if self.reads_chainage {
            vec![v, x]
        } else {
            vec![v]
        };
        let reads = [resisted.as_slice(), &[Source::Port(PortKey::BodyLoad)]].concat();
        graph.port(PortKey::BodyAcceleration, &reads);
        graph.row(self.speed, &reads);
        for term in RESISTANCE_TERMS {
            graph.books(term, &resisted);
        }
        graph.row(self.position, &[v]);
    }

    fn visit_states(&mut self, visit: &mut dyn FnMut(&mut StateId)) {
        visit(&mut self.position);
        visit(&mut self.speed);
    }

    fn publish(&self, y: &StateView, ports: &mut Ports) {
        ports.body.position = y.get(self.position);
        ports.body.speed = y.get(self.speed);
    }

    fn forward(
        &mut self,
        ctx: &Context,
        _y: &StateView,
        ports: &mut Ports,
        _dy: &mut Derivatives,
        ledger: &mut PowerLedger,
    ) {
        let body = &mut ports.body;
        body.resistance = resist(
            &self.running,
            self.resisted_mass,
            body.speed,
            body.position,
            ctx.stretch,
            ledger,
        );
        body.train_resistance += body.resistance;
    }

    /// m·a = Σ F − (R + P_coupler), with the masses the rolling wheelsets attach.
    fn backward(
        &self,
        _y: &StateView,
        ports: &mut Ports,
        dy: &mut Derivatives,
        ledger: &mut PowerLedger,
    ) {
        let body = &mut ports.body;
        let held_back = body.resistance + body.coupler_force;
        let a = (body.force - held_back) / (self.inertial_mass + body.attached_mass);
        body.acceleration = a;
        dy.set(self.position, body.speed);
        dy.set(self.speed, a);
        ledger.store(self.inertial_mass * body.speed * a);
    }

    /// dx/dt = v.
    fn analytic_entries(&self, entries: &mut Vec<(StateId, StateId)>) {
        entries.push((self.position, self.speed));
    }

    fn partials(&self, _ctx: &Context, _y: &StateView, _ports: &Ports, partials: &mut Partials) {
        partials.set(self.position, self.speed, 1.0);
    }

    fn stored_energy(&self, _ctx: &Context, y: &StateView, _ports: &Ports) -> f64 {
        let v = y.get(self.speed);
        0.5 * self.inertial_mass * v * v
    }

    fn outputs(&self, _ctx: &Context, _y: &StateView, ports: &Ports, sink: &mut OutputSink) {
        use SignalGroup::Detail;
        let body = &ports.body;
        let tractive = ports.wheelsets.iter().map(|w| w.contact_force).sum();
        put_motion_signals(sink, body, tractive);
        sink.put(
            Detail,
            || {
                Signal::new(
                    "F_res",
                    "N",
                    "running, gradient and curve resistance of the whole train",
                )
            },
            body.train_resistance,
        );
    }

    fn boxed_clone(&self) -> Box<dyn Component> {
        Box::new(self.clone())
    }
}

/// The vehicle's speed, acceleration, tractive effort `tractive` (N) and drawbar force.
pub(crate) fn put_motion_signals(sink: &mut OutputSink, body: &BodyPort, tractive: f64) {
    use SignalGroup::{Detail, Figures};
    sink.put(
        Figures,
        || Signal::new("speed", "km/h", "locomotive speed"),
        body.speed * 3.6,
    );
    sink.put(
        Detail,
        || Signal::new("a", "m/s²", "locomotive acceleration"),
        body.acceleration,
    );
    sink.put(
        Figures,
        || {
            Signal::new(
                "F_t",
                "N",
                "tractive effort: sum of the longitudinal contact forces",
            )
        },
        tractive,
    );
    sink.put(
        Detail,
        || {
            Signal::new(
                "F_drawbar",
                "N",
                "drawbar force (0 with the lumped trailing load)",
            )
        },
        body.coupler_force,
    );
}
