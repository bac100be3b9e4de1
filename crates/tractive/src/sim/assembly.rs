//! The components of an assembled system, kept by kind.
//!
//! Every kind of component keeps its place in the evaluation order (circuit, drives,
//! wheelsets, body, coupled train, multibody vehicle; a system has either the longitudinal
//! vehicle's wheelsets and body or the multibody vehicle), so the three passes of an
//! evaluation and the outputs call each component's own code directly instead of through a table of dynamic
//! calls whose targets change from one component to the next. Everything else goes through
//! [`Component`] in the same order.

use super::component::{Component, Context};
use super::components::{Body, CoupledTrain, Drive, Multibody, TractionCircuit, Wheelset};
use super::ledger::PowerLedger;
use super::ports::Ports;
use super::signals::OutputSink;
use super::states::{Derivatives, StateView};

/// The components of a system, in evaluation order within and across kinds.
#[derive(Clone, Default)]
pub(super) struct Components {
    pub circuit: Option<TractionCircuit>,
    pub drives: Vec<Drive>,
    pub wheelsets: Vec<Wheelset>,
    pub body: Option<Body>,
    pub train: Option<CoupledTrain>,
    pub multibody: Option<Box<Multibody>>,
}

impl Components {
    /// Every component in evaluation order.
    pub fn iter(&self) -> impl DoubleEndedIterator<Item = &dyn Component> {
        fn dynamic<C: Component>(c: &C) -> &dyn Component {
            c
        }
        self.circuit
            .iter()
            .map(dynamic)
            .chain(self.drives.iter().map(dynamic))
            .chain(self.wheelsets.iter().map(dynamic))
            .chain(self.body.iter().map(dynamic))
            .chain(self.train.iter().map(dynamic))
            .chain(self.multibody.iter().map(|m| dynamic(m.as_ref())))
    }

    /// Every component in evaluation order, mutably.
    pub fn iter_mut(&mut self) -> impl Iterator<Item = &mut dyn Component> {
        fn dynamic<C: Component>(c: &mut C) -> &mut dyn Component {
            c
        }
        self.circuit
            .iter_mut()
            .map(dynamic)
            .chain(self.drives.iter_mut().map(dynamic))
            .chain(self.wheelsets.iter_mut().map(dynamic))
            .chain(self.body.iter_mut().map(dynamic))
            .chain(self.train.iter_mut().map(dynamic))
            .chain(self.multibody.iter_mut().map(|m| dynamic(m.as_mut())))
    }

    /// The three passes of one evaluation (see [`Component`]): `publish` in reverse order,
    /// `forward` in order, `backward` in reverse order.
    pub fn evaluate(
        &mut self,
        ctx: &Context,
        y: &StateView,
        ports: &mut Ports,
        dy: &mut Derivatives,
        ledger: &mut PowerLedger,
    ) {
        if let Some(m) = &self.multibody {
            m.publish(y, ports);
        }
        if let Some(t) = &self.train {
            t.publish(y, ports);
        }
        if let Some(b) = &self.body {
            b.publish(y, ports);
        }
        for w in self.wheelsets.iter().rev() {
            w.publish(y, ports);
        }
        for d in self.drives.iter().rev() {
            d.publish(y, ports);
        }
        if let Some(c) = &self.circuit {
            c.publish(y, ports);
        }

        if let Some(c) = &mut self.circuit {
            c.forward(ctx, y, ports, dy, ledger);
        }
        for d in &mut self.drives {
            d.forward(ctx, y, ports, dy, ledger);
        }
        for w in &mut self.wheelsets {
            w.forward(ctx, y, ports, dy, ledger);
        }
        if let Some(b) = &mut self.body {
            b.forward(ctx, y, ports, dy, ledger);
        }
        if let Some(t) = &mut self.train {
            t.forward(ctx, y, ports, dy, ledger);
        }
        if let Some(m) = &mut self.multibody {
            m.forward(ctx, y, ports, dy, ledger);
        }

        if let Some(m) = &self.multibody {
            m.backward(y, ports, dy, ledger);
        }
        if let Some(t) = &self.train {
            t.backward(y, ports, dy, ledger);
        }
        if let Some(b) = &self.body {
            b.backward(y, ports, dy, ledger);
        }
        for w in self.wheelsets.iter().rev() {
            w.backward(y, ports, dy, ledger);
        }
        for d in self.drives.iter().rev() {
            d.backward(y, ports, dy, ledger);
        }
        if let Some(c) = &self.circuit {
            c.backward(y, ports, dy, ledger);
        }
    }

    /// Every component's output signals after a full evaluation, in order.
    pub fn outputs(&self, ctx: &Context, y: &StateView, ports: &Ports, sink: &mut OutputSink) {
        if let Some(c) = &self.circuit {
            c.outputs(ctx, y, ports, sink);
        }
        for d in &self.drives {
            d.outputs(ctx, y, ports, sink);
        }
        for w in &self.wheelsets {
            w.outputs(ctx, y, ports, sink);
        }
        if let Some(b) = &self.body {
            b.outputs(ctx, y, ports, sink);
        }
        if let Some(t) = &self.train {
            t.outputs(ctx, y, ports, sink);
        }
        if let Some(m) = &self.multibody {
            m.outputs(ctx, y, ports, sink);
        }
    }
}
