//! The shape every physical part of a system has: it declares its states, the dependencies of
//! its derivatives, and takes part in the three evaluation passes (see [`super::ports`]); it may
//! also give the partial derivatives of its own rows (see [`super::partials`]).

use super::components::multibody::ContactWatch;
use super::dependencies::DependencyGraph;
use super::ledger::PowerLedger;
use super::partials::Partials;
use super::ports::Ports;
use super::signals::OutputSink;
use super::states::{Derivatives, StateId, StateLayout, StateView, StatesMut};
use crate::electric::circuit::CircuitSetting;
use crate::track::Stretch;

/// What every component may read besides the states: the inputs held for one integration.
///
/// Gradient is piecewise constant along the track and the curve resistance continuous between
/// the chainages where it jumps; each integration runs on the stretch where it began and stops
/// where a value jumps (an event), so the right-hand side is smooth inside every integration.
/// Only along a transition does the curve resistance read the chainage.
#[derive(Debug, Clone, Copy)]
pub struct Context<'a> {
    /// The circuit as the controller has set it; `None` when off.
    pub setting: Option<&'a CircuitSetting>,
    /// The stretch of track under the vehicle.
    pub stretch: &'a Stretch,
}

impl<'a> Context<'a> {
    /// The inputs of one integration: the circuit setting and the stretch of track.
    pub fn new(setting: &'a Option<CircuitSetting>, stretch: &'a Stretch) -> Context<'a> {
        Context {
            setting: setting.as_ref(),
            stretch,
        }
    }
}

/// One physical part of the system. Its constructor declares its states.
///
/// An evaluation calls `publish` on every component in reverse assembly order (the body before
/// the wheelsets, so that a rolling wheelset can take its speed from the body), then `forward`
/// in assembly order (motor torques down to the forces on the body), then `backward` in reverse
/// order (the body's acceleration, then the accelerations back up to the motors). Each pass reads and writes only [`Ports`], its own
/// states and derivatives, and the [`PowerLedger`].
pub trait Component {
    /// Declare what each port the component writes and each of its derivatives reads.
    fn dependencies(&self, graph: &mut DependencyGraph, ctx: &Context);

    /// Hand every state id the component holds to `visit`, mutably: the assembly gives each
    /// its index in the state vector once the layout is fixed (see [`StateId`]). An id held
    /// twice may be visited twice.
    fn visit_states(&mut self, visit: &mut dyn FnMut(&mut StateId));

    /// Write the kinematic values that follow from the states alone.
    fn publish(&self, y: &StateView, ports: &mut Ports) {
        let _ = (y, ports);
    }

    /// Forces, torques and attached inertias; the derivatives that follow from them. A
    /// component may keep the result of a costly pure function of its inputs (a contact law)
    /// to reuse it when the same inputs come again.
    fn forward(
        &mut self,
        ctx: &Context,
        y: &StateView,
        ports: &mut Ports,
        dy: &mut Derivatives,
        ledger: &mut PowerLedger,
    );

    /// What follows from the accelerations of the parts the component is attached to.
    fn backward(
        &self,
        y: &StateView,
        ports: &mut Ports,
        dy: &mut Derivatives,
        ledger: &mut PowerLedger,
    ) {
        let _ = (y, ports, dy, ledger);
    }

    /// The partial derivatives of its own derivative rows that the component computes itself
    /// in [`Component::partials`], as (row, column) pairs of declared states, each among its
    /// declared dependencies. None by default: finite differences give every entry.
    fn analytic_entries(&self, entries: &mut Vec<(StateId, StateId)>) {
        let _ = entries;
    }

    /// Write ∂(d row/dt)/∂column at `y` for every entry of [`Component::analytic_entries`],
    /// with the ports of an evaluation at `y`.
    fn partials(&self, ctx: &Context, y: &StateView, ports: &Ports, partials: &mut Partials) {
        let _ = (ctx, y, ports, partials);
    }

    /// Energy stored in the component (kinetic, spring, magnetic), J.
    fn stored_energy(&self, ctx: &Context, y: &StateView, ports: &Ports) -> f64;

    /// Map the states across a switch of the circuit from `from` to `to` (an instantaneous
    /// event); returns the energy the switch destroys, J.
    fn switch(
        &self,
        from: Option<&CircuitSetting>,
        to: Option<&CircuitSetting>,
        y: &mut StatesMut,
    ) -> f64 {
        let _ = (from, to, y);
        0.0
    }

    /// The component's output signals, after a full evaluation.
    fn outputs(&self, ctx: &Context, y: &StateView, ports: &Ports, sink: &mut OutputSink);

    /// The watch on the wheelsets' contact ranges, for a component that carries wheelsets
    /// moving sideways on their rails; state indices from `layout`.
    fn contact_watch(&self, layout: &StateLayout) -> Option<ContactWatch> {
        let _ = layout;
        None
    }

    /// A copy of the component, settings included (for a twin of the assembled system).
    fn boxed_clone(&self) -> Box<dyn Component>;
}

impl Clone for Box<dyn Component> {
    fn clone(&self) -> Self {
        self.boxed_clone()
    }
}
