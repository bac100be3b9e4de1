//! The assembled system: components built from the scenario, the state layout their
//! declarations give, and the solver's interface.

use super::assembly::Components;
use super::component::Context;
use super::components::multibody::{ContactWatch, LumpedTrain};
use super::components::{Body, CoupledTrain, Drive, Multibody, TractionCircuit, Wheelset};
use super::dependencies::{DependencyError, DependencyGraph};
use super::ledger::{EnergyTerm, PowerLedger};
use super::partials::Partials;
use super::ports::Ports;
use super::signals::{OutputSink, Signal, SignalSet};
use super::solver::{OdeSystem, Sparsity};
use super::states::{Derivatives, StateDeclarations, StateId, StateLayout, StateView, StatesMut};
use super::tracker::Tracked;
use crate::control::Measured;
use crate::drive::{Gear, Torsion};
use crate::electric::circuit::CircuitSetting;
use crate::electric::magnetisation::MagnetisationError;
use crate::scenario::{Coupling, JacobianMethod, Scenario, VehicleModel};
use crate::track::geometry::TrackGeometry;
use crate::track::{Stretch, Track, GRAVITY};
use crate::train::RunningResistance;
use crate::vehicle::adhesion::WheelOnRail;
use nalgebra::DMatrix;

/// Why a scenario could not be built into a system.
#[derive(Debug, thiserror::Error)]
pub enum BuildError {
    #[error("motor.magnetisation: {0}")]
    Magnetisation(#[from] MagnetisationError),
    #[error("adhesion: the wheel–rail contact patch cannot be computed: {0}")]
    Contact(#[from] crate::contact::normal::hertz::HertzError),
    #[error("adhesion.{}", .0)]
    CreepLaw(#[from] crate::contact::tangential::choice::CreepLawError),
    #[error("the components do not fit together: {0}")]
    Assembly(#[from] DependencyError),
    #[error("{0}")]
    Multibody(#[from] crate::vehicle::multibody::build::MultibodyBuildError),
    #[error("vehicle.multibody: {0}")]
    Statics(#[from] crate::vehicle::multibody::StaticsError),
    #[error("track: {0}")]
    Track(#[from] crate::track::geometry::TrackError),
}

/// Wheels on each wheelset.
const WHEELS_PER_WHEELSET: usize = 2;

/// Where the controller's and the track's watched values sit in the state vector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Probe {
    /// The armature currents of the two groups; `None` without motors.
    armature: Option<[usize; 2]>,
    speed: usize,
    position: usize,
}

impl Probe {
    /// The watched values of state `y`.
    pub fn measure(&self, y: &[f64]) -> Measured {
        Measured {
            main_current: self
                .armature
                .map_or(0.0, |[a, b]| y[a].abs().max(y[b].abs())),
            speed: y[self.speed],
            position: y[self.position],
        }
    }

    /// The armature current of the first group in state `y` (the main current I_t), A; zero
    /// without motors.
    pub fn main_armature(&self, y: &[f64]) -> f64 {
        self.armature.map_or(0.0, |[a, _]| y[a])
    }
}

/// The vehicle and its train as one ODE system; a clone is a twin with the same settings.
#[derive(Clone)]
pub struct System {
    /// In evaluation order: circuit, drives, wheelsets, body, coupled train (or circuit,
    /// drives, coupled train, multibody vehicle).
    components: Components,
    layout: StateLayout,
    /// Every declared dependency, in state-vector indices.
    pattern: Sparsity,
    /// The entries the components differentiate analytically (a part of `pattern`), if any.
    analytic: Option<Sparsity>,
    /// The energy accounts the system keeps, each with its state.
    energy: Vec<(EnergyTerm, StateId)>,
    /// Chainage states and their values at t = 0.
    initial: Vec<(StateId, f64)>,
    probe: Probe,
    track: Track,
    /// The stretch of track the current integration runs on.
    stretch: Stretch,
    /// The circuit as the controller has set it; `None` when off.
    setting: Option<CircuitSetting>,
    /// Whether the solver gets the declared sparsity (coloured Jacobian) or none (dense).
    coloured: bool,
    /// Ports and ledger of the last evaluation (work space, overwritten by each evaluation).
    ports: Ports,
    ledger: PowerLedger,
    /// The state of the last evaluation, and a derivative buffer for evaluations of our own.
    last_evaluated: Vec<f64>,
    scratch: Vec<f64>,
    /// Peaks and milestones over every accepted step.
    tracked: Tracked,
    /// The wheelsets' contact ranges, when the vehicle's wheelsets move sideways.
    contact: Option<ContactWatch>,
}

/// Chainage, speed and initial values of a vehicle's states.
type VehicleStates = (StateId, StateId, Vec<(StateId, f64)>);

/// The longitudinal vehicle: wheelsets turning on one body, the train behind it.
fn longitudinal_vehicle(
    s: &Scenario,
    states: &mut StateDeclarations,
    components: &mut Components,
) -> Result<VehicleStates, BuildError> {
    let d = &s.drive;
    let radius = s.locomotive.wheel_diameter_m / 2.0;
    let loco_mass = s.locomotive.mass_t * 1000.0;
    let wheelsets = s.locomotive.wheelsets;
    let wheel_load = loco_mass * GRAVITY / (wheelsets * WHEELS_PER_WHEELSET) as f64;
    let a = &s.adhesion;
    let law = a.creep_law()?;
    for j in 0..wheelsets {
        let wheelset = match law {
            None => Wheelset::ideal(j, radius, d.wheelset_inertia_kgm2, WHEELS_PER_WHEELSET),
            Some(params) => {
                let wheel = WheelOnRail::new(
                    wheel_load,
                    radius,
                    a.rail_crown_radius_m,
                    params,
                    a.regularisation_speed_m_s,
                )?;
                Wheelset::creeping(
                    j,
                    radius,
                    d.wheelset_inertia_kgm2,
                    wheel,
                    WHEELS_PER_WHEELSET,
                    states,
                )
            }
        };
        components.wheelsets.push(wheelset);
    }

    let t = &s.train;
    let train_mass = t.mass_t * 1000.0;
    let running = RunningResistance::from_scenario(&t.resistance);
    let (inertial_mass, resisted_mass) = match t.coupling {
        Coupling::Lumped => (
            loco_mass + train_mass * t.rotating_mass_factor,
            loco_mass + train_mass,
        ),
        Coupling::Drawbar => (loco_mass, loco_mass),
    };
    let reads_chainage = Track::from_scenario(&s.track).reads_chainage();
    let body = Body::new(
        inertial_mass,
        resisted_mass,
        running,
        reads_chainage,
        states,
    );
    let mut initial = vec![(body.position(), s.track.start_m)];
    let (speed, position) = (body.speed(), body.position());
    components.body = Some(body);
    components.train = drawbar_train(s, states, &mut initial);
    Ok((speed, position, initial))
}

/// The train behind the vehicle when it hangs on a drawbar, with its coaches' initial chainages.
fn drawbar_train(
    s: &Scenario,
    states: &mut StateDeclarations,
    initial: &mut Vec<(StateId, f64)>,
) -> Option<CoupledTrain> {
    let t = &s.train;
    if t.coupling != Coupling::Drawbar {
        return None;
    }
    let coach_mass = t.mass_t * 1000.0 / t.coaches as f64;
    let train = CoupledTrain::new(
        t.coaches,
        coach_mass * t.rotating_mass_factor,
        coach_mass,
        t.drawbar_stiffness_n_per_m,
        t.drawbar_damping_n_s_per_m,
        RunningResistance::from_scenario(&t.resistance),
        Track::from_scenario(&s.track).reads_chainage(),
        states,
    );
    initial.extend(train.positions().map(|id| (id, s.track.start_m)));
    Some(train)
}

/// The multibody vehicle settled at the start of the track, its train on a drawbar behind it.
fn multibody_vehicle(
    s: &Scenario,
    states: &mut StateDeclarations,
    components: &mut Components,
) -> Result<VehicleStates, BuildError> {
    let mut vehicle = crate::vehicle::multibody::build::from_scenario(s)?;
    let track = TrackGeometry::from_scenario(&s.track)?;
    let rest = crate::vehicle::multibody::settle(&mut vehicle, &track, s.track.start_m)?;
    let t = &s.train;
    let running = RunningResistance::from_scenario(&t.resistance);
    let held = s.vehicle.held_speed();
    let lumped = match (held, t.coupling) {
        // A vehicle held at speed pulls no train.
        (Some(_), _) => Some(LumpedTrain {
            inertial_mass: 0.0,
            mass: 0.0,
        }),
        (None, Coupling::Lumped) => Some(LumpedTrain {
            inertial_mass: t.mass_t * 1000.0 * t.rotating_mass_factor,
            mass: t.mass_t * 1000.0,
        }),
        (None, Coupling::Drawbar) => None,
    };
    let component = Multibody::new(vehicle, track, rest, running, lumped, states);
    let (speed, position) = (component.speed(), component.position());
    let mut initial = component.initial(held.unwrap_or(0.0));
    initial.push((position, s.track.start_m));
    components.train = drawbar_train(s, states, &mut initial);
    components.multibody = Some(Box::new(component));
    Ok((speed, position, initial))
}

/// Whether a system of scenario `s` keeps the energy account `term`: the holding work only for
/// a vehicle held at speed, the track's work only for a multibody vehicle on irregular rails.
fn keeps_account(s: &Scenario, term: EnergyTerm) -> bool {
    match term {
        EnergyTerm::HoldingWork => s.vehicle.held_speed().is_some(),
        EnergyTerm::TrackWork => {
            s.vehicle.model == VehicleModel::Multibody && s.track.irregularities.is_some()
        }
        _ => true,
    }
}

impl System {
    /// Assemble the system of a validated scenario.
    pub fn from_scenario(s: &Scenario) -> Result<System, BuildError> {
        let mut states = StateDeclarations::default();
        let mut components = Components::default();

        let (armature, motors) = match s.vehicle.held_speed() {
            // A vehicle held at speed has no motors.
            Some(_) => (None, 0),
            None => {
                let circuit = TractionCircuit::new(s.circuit_params()?, &mut states);
                let at = (Some(circuit.armature()), circuit.motors());
                components.circuit = Some(circuit);
                at
            }
        };

        let d = &s.drive;
        let m = &s.motor;
        let gear = Gear {
            ratio: d.gear_ratio,
            efficiency: d.gear_efficiency,
        };
        for j in 0..motors {
            let drive = if d.flexible {
                let torsion = Torsion::with_damping_ratio(
                    d.torsional_stiffness_nm_per_rad,
                    d.damping_ratio,
                    m.rotor_inertia_kgm2 * d.gear_ratio * d.gear_ratio,
                    d.wheelset_inertia_kgm2,
                );
                Drive::flexible(j, gear, m.rotor_inertia_kgm2, torsion, &mut states)
            } else {
                Drive::rigid(j, gear, m.rotor_inertia_kgm2)
            };
            components.drives.push(drive);
        }

        let wheelsets = s.locomotive.wheelsets;
        let start = s.track.start_m;
        let track = Track::from_scenario(&s.track);
        let (speed, position, initial) = match s.vehicle.model {
            VehicleModel::Longitudinal => longitudinal_vehicle(s, &mut states, &mut components)?,
            VehicleModel::Multibody => multibody_vehicle(s, &mut states, &mut components)?,
        };
        let mut energy: Vec<_> = EnergyTerm::ALL
            .into_iter()
            .filter(|&term| keeps_account(s, term))
            .map(|term| (term, states.add(term.state_name(), "J", 1.0)))
            .collect();

        let stretch = track.at(start);
        let mut graph = DependencyGraph::default();
        let ctx = Context {
            setting: None,
            stretch: &stretch,
        };
        for c in components.iter() {
            c.dependencies(&mut graph, &ctx);
        }
        graph.account_rows(&energy);
        let pairs = graph.resolve()?;
        let layout = states.into_layout(&pairs);
        Self::place_states(&mut components, &mut energy, &layout)?;
        let mut pattern = Sparsity::new(layout.len());
        for &(row, column) in &pairs {
            pattern.add(layout.index(row), layout.index(column));
        }
        let analytic = Self::analytic_entries(&components, &layout, &pattern)?;
        let contact = components.iter().find_map(|c| c.contact_watch(&layout));
        let probe = Probe {
            armature: armature.map(|ids| ids.map(|id| layout.index(id))),
            speed: layout.index(speed),
            position: layout.index(position),
        };
        Ok(System {
            components,
            layout,
            pattern,
            analytic,
            energy,
            initial,
            probe,
            track,
            stretch,
            setting: None,
            coloured: s.simulation.jacobian == JacobianMethod::Coloured,
            ports: Ports::new(motors, wheelsets),
            ledger: PowerLedger::default(),
            last_evaluated: Vec::new(),
            scratch: Vec::new(),
            tracked: Tracked::default(),
            contact,
        })
    }

    /// Give every state id the components and the energy accounts hold its index in the
    /// state vector of `layout`; each declared state must be held by one of them.
    fn place_states(
        components: &mut Components,
        energy: &mut [(EnergyTerm, StateId)],
        layout: &StateLayout,
    ) -> Result<(), DependencyError> {
        let mut held = vec![false; layout.len()];
        let mut place = |id: &mut StateId| {
            layout.place(id);
            held[layout.index(*id)] = true;
        };
        for c in components.iter_mut() {
            c.visit_states(&mut place);
        }
        for (_, id) in energy.iter_mut() {
            place(id);
        }
        match held.iter().position(|&h| !h) {
            Some(k) => Err(DependencyError::Unheld(layout.specs()[k].name.clone())),
            None => Ok(()),
        }
    }

    /// The entries the components declare analytic, checked against the declared `pattern`;
    /// `None` when there are none.
    fn analytic_entries(
        components: &Components,
        layout: &StateLayout,
        pattern: &Sparsity,
    ) -> Result<Option<Sparsity>, DependencyError> {
        let mut entries = Vec::new();
        for c in components.iter() {
            c.analytic_entries(&mut entries);
        }
        if entries.is_empty() {
            return Ok(None);
        }
        let mut analytic = Sparsity::new(layout.len());
        for (row, column) in entries {
            let (i, j) = (layout.index(row), layout.index(column));
            if !pattern.contains(i, j) {
                let name = |k: usize| layout.specs()[k].name.clone();
                return Err(DependencyError::AnalyticUndeclared {
                    row: name(i),
                    column: name(j),
                });
            }
            analytic.add(i, j);
        }
        Ok(Some(analytic))
    }

    /// Whether the vehicle has motors (and so a circuit and a controller to drive them).
    pub fn has_motors(&self) -> bool {
        self.probe.armature.is_some()
    }

    /// The state layout.
    pub fn layout(&self) -> &StateLayout {
        &self.layout
    }

    /// The track.
    pub fn track(&self) -> &Track {
        &self.track
    }

    /// The watch on the wheelsets' contact ranges (the multibody vehicle's).
    pub fn contact_watch(&self) -> Option<&ContactWatch> {
        self.contact.as_ref()
    }

    /// Where the watched values sit.
    pub fn probe(&self) -> Probe {
        self.probe
    }

    /// The state at rest at the start of the track, circuit open.
    pub fn initial_state(&self) -> Vec<f64> {
        let mut y = vec![0.0; self.layout.len()];
        for &(id, x) in &self.initial {
            y[self.layout.index(id)] = x;
        }
        y
    }

    /// Hold the stretch of track at chainage `x` for the next integration (see [`Context`]).
    pub fn enter_stretch_at(&mut self, x: f64) {
        self.stretch = self.track.at(x);
    }

    /// Hold the inputs `other` holds (the circuit setting and the stretch of track): `self` is
    /// then a twin of `other` for evaluations, when both were assembled from one scenario.
    pub fn hold_inputs_of(&mut self, other: &System) {
        self.setting = other.setting;
        self.stretch = other.stretch.clone();
    }

    /// Switch the circuit to `to`, mapping the states (flux-conserving); returns the energy the
    /// switch destroys, J.
    pub fn switch_circuit(&mut self, y: &mut [f64], to: Option<CircuitSetting>) -> f64 {
        let mut states = StatesMut { values: y };
        let from = self.setting.as_ref();
        let lost = self
            .components
            .iter()
            .map(|c| c.switch(from, to.as_ref(), &mut states))
            .sum();
        self.setting = to;
        lost
    }

    /// Evaluate every component at `y`: derivatives into `dy`; ports and ledger kept.
    pub fn evaluate(&mut self, y: &[f64], dy: &mut [f64]) {
        let view = StateView::new(y);
        let ctx = Context::new(&self.setting, &self.stretch);
        let ports = &mut self.ports;
        let ledger = &mut self.ledger;
        ports.clear_loads();
        *ledger = PowerLedger::default();
        let mut derivatives = Derivatives::new(dy);
        self.components
            .evaluate(&ctx, &view, ports, &mut derivatives, ledger);
        for &(term, id) in &self.energy {
            derivatives.set(id, ledger.rate(term));
        }
        if self.last_evaluated.len() == y.len() {
            self.last_evaluated.copy_from_slice(y);
        } else {
            self.last_evaluated = y.to_vec();
        }
    }

    /// Track the summary figures at (t, y), in time order; evaluates unless the last
    /// evaluation was at `y`.
    pub fn observe(&mut self, t: f64, y: &[f64]) {
        if self.last_evaluated != y {
            let mut scratch = std::mem::take(&mut self.scratch);
            scratch.resize(y.len(), 0.0);
            self.evaluate(y, &mut scratch);
            self.scratch = scratch;
        }
        let measured = self.probe.measure(y);
        self.tracked.observe(t, &measured, &self.ports);
    }

    /// Take in the peaks of the last evaluation (an output sample between steps).
    pub fn observe_peaks(&mut self) {
        self.tracked.observe_peaks(&self.ports);
    }

    /// Peaks and milestones so far.
    pub fn tracked(&self) -> &Tracked {
        &self.tracked
    }

    /// Ports of the last evaluation.
    pub fn ports(&self) -> &Ports {
        &self.ports
    }

    /// Power flows of the last evaluation.
    pub fn ledger(&self) -> &PowerLedger {
        &self.ledger
    }

    /// Energy stored in masses, rotors, springs and inductances at `y`, J.
    pub fn stored_energy(&mut self, y: &[f64]) -> f64 {
        let mut scratch = vec![0.0; y.len()];
        self.evaluate(y, &mut scratch);
        let view = StateView::new(y);
        let ctx = Context::new(&self.setting, &self.stretch);
        self.components
            .iter()
            .map(|c| c.stored_energy(&ctx, &view, &self.ports))
            .sum()
    }

    /// The value of an energy account in state `y`, J; zero for one the system does not keep.
    pub fn energy(&self, y: &[f64], term: EnergyTerm) -> f64 {
        self.energy
            .iter()
            .find(|(t, _)| *t == term)
            .map_or(0.0, |&(_, id)| y[self.layout.index(id)])
    }

    /// Every output of the components after an evaluation at `y`, into `sink`.
    fn outputs(&self, y: &[f64], sink: &mut OutputSink) {
        let view = StateView::new(y);
        let ctx = Context::new(&self.setting, &self.stretch);
        self.components.outputs(&ctx, &view, &self.ports, sink);
        let energy = |term| self.energy(y, term);
        sink.put(
            super::signals::SignalGroup::Detail,
            || Signal::new("E_line", "J", "energy drawn from the line since t = 0"),
            energy(EnergyTerm::Line),
        );
        sink.put(
            super::signals::SignalGroup::Detail,
            || {
                Signal::new(
                    "E_start",
                    "J",
                    "energy dissipated in the starting resistors since t = 0",
                )
            },
            energy(EnergyTerm::StartingLoss),
        );
    }

    /// The components' signals in `set`, in column order.
    pub fn signals(&mut self, set: SignalSet) -> Vec<Signal> {
        let y = self.initial_state();
        let mut scratch = vec![0.0; y.len()];
        self.evaluate(&y, &mut scratch);
        let mut signals = Vec::new();
        self.outputs(&y, &mut OutputSink::listing(set, &mut signals));
        signals
    }

    /// Evaluate at `y` and append the values of the signals in `set` to `row`.
    pub fn record(&mut self, y: &[f64], set: SignalSet, scratch: &mut [f64], row: &mut Vec<f64>) {
        self.evaluate(y, scratch);
        self.outputs(y, &mut OutputSink::row(set, row));
    }
}

impl OdeSystem for System {
    fn dimension(&self) -> usize {
        self.layout.len()
    }

    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
        self.evaluate(y, dy);
    }

    /// The states no derivative reads are last (see [`super::states`]).
    fn quadrature_count(&self) -> usize {
        self.layout.quadratures()
    }

    /// Nothing depends on time explicitly: controller changes are events between integrations.
    fn is_autonomous(&self) -> bool {
        true
    }

    /// The declared dependencies, the energy accounts' rows included (so the coloured
    /// Jacobian is the same as a dense one).
    fn step_accepted(&mut self, t: f64, y: &[f64]) {
        self.observe(t, y);
    }

    fn sparsity(&self) -> Option<Sparsity> {
        if !self.coloured {
            return None;
        }
        Some(self.pattern.clone())
    }

    /// The entries the components differentiate themselves (with the coloured Jacobian only).
    fn analytic_pattern(&self) -> Option<Sparsity> {
        self.analytic.clone().filter(|_| self.coloured)
    }

    /// The components' partials at `y`, after an evaluation there (spent unless the last
    /// evaluation was at `y`).
    fn analytic_jacobian(&mut self, _t: f64, y: &[f64], jac: &mut DMatrix<f64>) -> usize {
        let spent = if self.last_evaluated == y {
            0
        } else {
            let mut scratch = std::mem::take(&mut self.scratch);
            scratch.resize(y.len(), 0.0);
            self.evaluate(y, &mut scratch);
            self.scratch = scratch;
            1
        };
        let view = StateView::new(y);
        let ctx = Context::new(&self.setting, &self.stretch);
        let mut partials = Partials::new(jac);
        for c in self.components.iter() {
            c.partials(&ctx, &view, &self.ports, &mut partials);
        }
        spent
    }

    fn absolute_tolerance_scales(&self) -> Option<Vec<f64>> {
        Some(self.layout.specs().iter().map(|s| s.scale).collect())
    }

    /// The positions the components declared with their velocities.
    fn kinematic_pairs(&self) -> Vec<(usize, usize)> {
        self.layout.kinematic_pairs().to_vec()
    }
}
