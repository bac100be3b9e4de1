//! The multibody vehicle as one component: the carbody's chainage and speed, every body's
//! coordinates and velocities, and every wheelset's spin (see [`crate::vehicle::multibody`]).
//!
//! It takes the place of the longitudinal model's body and wheelsets: it reads each drive's
//! torque and the train's pull, and writes the wheelsets' speeds and accelerations and the
//! body's chainage, speed and acceleration for the drives, the train and the controller.
//! Every derivative of the vehicle is declared to read every state of the vehicle (the bodies
//! are coupled through their suspensions and contacts) and every drive.

use super::body::put_motion_signals;
use super::wheelset::WheelsetSignals;
use std::rc::Rc;

use crate::sim::component::{Component, Context};
use crate::sim::dependencies::{DependencyGraph, PortKey, Source};
use crate::sim::ledger::{EnergyTerm, PowerLedger};
use crate::sim::ports::Ports;
use crate::sim::signals::{OutputSink, Signal, SignalGroup};
use crate::sim::states::{Derivatives, StateDeclarations, StateId, StateLayout, StateView};
use crate::track::geometry::TrackGeometry;
use crate::track::GRAVITY;
use crate::train::RunningResistance;
use crate::vehicle::multibody::body::{BodyKind, BodyState, PITCH, X, Y};
use crate::vehicle::multibody::track_frame::TrackLine;
use crate::vehicle::multibody::{MultibodyVehicle, VehicleEvaluation, VehicleLoads, VehicleState};

/// Names of a body's six coordinates, for its states.
const COORDINATES: [&str; 6] = ["x", "y", "z", "roll", "pitch", "yaw"];
/// Units of the six coordinates and of their rates.
const UNITS: [(&str, &str); 6] = [
    ("m", "m/s"),
    ("m", "m/s"),
    ("m", "m/s"),
    ("rad", "rad/s"),
    ("rad", "rad/s"),
    ("rad", "rad/s"),
];

/// Where each wheelset sits against the lateral range its contact can carry, for the run's
/// derailment event: margin = min over wheelsets of the distance from y − y_rails to the
/// range's bound (m), the range the contact carries
/// ([`crate::vehicle::multibody::wheel_rail::WheelRail::carried_range`]).
#[derive(Debug, Clone)]
pub struct ContactWatch {
    /// State-vector index of the reference chainage.
    position: usize,
    /// Per wheelset: state-vector index of its lateral displacement and its nominal x (m).
    lateral: Vec<(usize, f64)>,
    /// Lateral range relative to the rails (m).
    range: (f64, f64),
    track: Rc<TrackGeometry>,
}

/// Where a wheelset reached the bound of its range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RangeBound {
    /// Wheelset number (from 1).
    pub wheelset: usize,
    /// The bound, relative to the rails' centre (m).
    pub lateral: f64,
}

impl ContactWatch {
    /// The smallest distance of any wheelset from the bound of its range (m; negative beyond
    /// it) and where that wheelset's nearest bound is.
    pub fn margin(&self, y: &[f64]) -> (f64, RangeBound) {
        let s = y[self.position];
        let mut worst = (
            f64::INFINITY,
            RangeBound {
                wheelset: 0,
                lateral: 0.0,
            },
        );
        for (j, &(index, x)) in self.lateral.iter().enumerate() {
            let rails = TrackLine::at(self.track.as_ref(), s + x)
                .irregularity
                .lateral;
            let relative = y[index] - rails;
            let (above, below) = (self.range.1 - relative, relative - self.range.0);
            let (margin, side) = if above < below {
                (above, 1)
            } else {
                (below, 0)
            };
            if margin < worst.0 {
                let lateral = if side == 1 {
                    self.range.1
                } else {
                    self.range.0
                };
                worst = (
                    margin,
                    RangeBound {
                        wheelset: j + 1,
                        lateral,
                    },
                );
            }
        }
        worst
    }
}

/// One body's declared states: (coordinate index, position state, velocity state).
type Slots = Vec<(usize, Option<StateId>, StateId)>;

/// A train lumped onto the vehicle (`train.coupling = "lumped"`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LumpedTrain {
    /// Inertial mass, the rotating-mass factor applied (kg).
    pub inertial_mass: f64,
    /// Mass the resistances act on (kg).
    pub mass: f64,
}

/// The multibody vehicle component.
#[derive(Clone)]
pub struct Multibody {
    vehicle: MultibodyVehicle,
    track: Rc<TrackGeometry>,
    running: RunningResistance,
    lumped: Option<LumpedTrain>,
    position: StateId,
    speed: StateId,
    slots: Vec<Slots>,
    /// The settled state, from which every body starts.
    rest: VehicleState,
    evaluation: VehicleEvaluation,
    state: VehicleState,
    wheelset_speeds: Vec<StateId>,
    /// Each drive's torque and attached inertia at the evaluation (work space).
    drive_torque: Vec<f64>,
    drive_inertia: Vec<f64>,
}

impl Multibody {
    /// The component of `vehicle` settled in `rest`, declaring the chainage x, speed v, each
    /// body's free coordinates and velocities, and each wheelset's spin ω_wj.
    pub fn new(
        vehicle: MultibodyVehicle,
        track: TrackGeometry,
        rest: VehicleState,
        running: RunningResistance,
        lumped: Option<LumpedTrain>,
        states: &mut StateDeclarations,
    ) -> Multibody {
        let speed = states.add("v", "m/s", 1.0);
        let position = states.add("x", "m", 1.0);
        states.kinematic(position, speed);
        let mut wheelset_speeds = Vec::new();
        let slots = vehicle
            .bodies()
            .iter()
            .map(|b| {
                let name = b.name.replace(' ', "");
                (0..6)
                    .filter(|&k| b.kind.is_free(k))
                    .map(|k| {
                        if b.kind == BodyKind::Wheelset && k == PITCH {
                            let id = states.add(
                                format!("omega_w{}", wheelset_speeds.len() + 1),
                                "rad/s",
                                1.0,
                            );
                            wheelset_speeds.push(id);
                            return (k, None, id);
                        }
                        let q = states.add(format!("{name}_{}", COORDINATES[k]), UNITS[k].0, 1.0);
                        let u =
                            states.add(format!("{name}_{}_rate", COORDINATES[k]), UNITS[k].1, 1.0);
                        states.kinematic(q, u);
                        (k, Some(q), u)
                    })
                    .collect()
            })
            .collect();
        Multibody {
            state: rest.clone(),
            rest,
            vehicle,
            track: Rc::new(track),
            running,
            lumped,
            position,
            speed,
            slots,
            evaluation: VehicleEvaluation::default(),
            wheelset_speeds,
            drive_torque: Vec::new(),
            drive_inertia: Vec::new(),
        }
    }

    /// The declared speed.
    pub fn speed(&self) -> StateId {
        self.speed
    }

    /// The declared chainage.
    pub fn position(&self) -> StateId {
        self.position
    }

    /// The watch on the wheelsets' lateral positions, with state indices from `layout`.
    pub fn contact_watch(&self, layout: &StateLayout) -> ContactWatch {
        let lateral = self
            .vehicle
            .wheelsets()
            .iter()
            .filter_map(|&w| {
                let (_, q, _) = self.slots[w].iter().find(|(k, _, _)| *k == Y)?;
                Some((layout.index((*q)?), self.vehicle.bodies()[w].centre.x))
            })
            .collect();
        ContactWatch {
            position: layout.index(self.position),
            lateral,
            range: self.vehicle.contact().carried_range(),
            track: Rc::clone(&self.track),
        }
    }

    /// Every declared state and its value: the settled vehicle's coordinates, and the
    /// velocities of [`MultibodyVehicle::nominal_state`] at speed v (m/s), the wheelsets
    /// rolling, every body else at rest in its frame.
    pub fn initial(&self, v: f64) -> Vec<(StateId, f64)> {
        let mut values = vec![(self.speed, v)];
        let rolling = self.vehicle.nominal_state(self.rest.s, v);
        for ((slots, b), nominal) in self
            .slots
            .iter()
            .zip(&self.rest.bodies)
            .zip(&rolling.bodies)
        {
            for &(k, q, u) in slots {
                if let Some(q) = q {
                    values.push((q, b.q[k]));
                }
                values.push((u, nominal.u[k]));
            }
        }
        values
    }

    fn own_states(&self) -> Vec<Source> {
        let mut all = vec![Source::State(self.position), Source::State(self.speed)];
        for &(_, q, u) in self.slots.iter().flatten() {
            all.extend(q.map(Source::State));
            all.push(Source::State(u));
        }
        all
    }

    fn read(&mut self, y: &StateView) {
        self.state.s = y.get(self.position);
        self.state.v = y.get(self.speed);
        for i in 0..self.slots.len() {
            self.state.bodies[i] = self.body_state(i, y);
        }
    }

    /// Body i's state in `y`; the coordinates it has no state for keep their rest values.
    fn body_state(&self, i: usize, y: &StateView) -> BodyState {
        let mut b = self.rest.bodies[i];
        for &(k, q, u) in &self.slots[i] {
            if let Some(q) = q {
                b.q[k] = y.get(q);
            }
            b.u[k] = y.get(u);
        }
        b
    }

    /// The rate of the bodies' kinetic and gravitational energy (see
    /// `MultibodyVehicle::body_energy_rate`) and of the springs' potential (W).
    fn storage_rate(&self) -> f64 {
        self.vehicle.body_energy_rate(&self.state, &self.evaluation)
            + self
                .evaluation
                .elements
                .iter()
                .map(|e| e.storage_rate)
                .sum::<f64>()
    }
}

impl Component for Multibody {
    fn dependencies(&self, graph: &mut DependencyGraph, _ctx: &Context) {
        let mut reads = self.own_states();
        if self.lumped.is_none() {
            // The pull of the drawbar train.
            reads.push(Source::Port(PortKey::BodyLoad));
        }
        // Drive j turns wheelset j; a vehicle without motors has none.
        for j in 0..self.vehicle.drives().len() {
            reads.push(Source::Port(PortKey::WheelsetDrive(j)));
        }
        graph.port(PortKey::BodyPosition, &[Source::State(self.position)]);
        graph.port(PortKey::BodySpeed, &[Source::State(self.speed)]);
        graph.port(PortKey::BodyAcceleration, &reads);
        let drives = self.vehicle.drives().len();
        for (j, &w) in self.wheelset_speeds.iter().enumerate() {
            // A driven axle's speed is taken relative to its motor's housing, which turns with
            // the bodies.
            match j < drives {
                true => graph.port(PortKey::WheelsetSpeed(j), &self.own_states()),
                false => graph.port(PortKey::WheelsetSpeed(j), &[Source::State(w)]),
            }
            graph.port(PortKey::WheelsetAcceleration(j), &reads);
        }
        graph.row(self.position, &[Source::State(self.speed)]);
        graph.row(self.speed, &reads);
        for &(_, q, u) in self.slots.iter().flatten() {
            if let Some(q) = q {
                graph.row(q, &[Source::State(u)]);
            }
            graph.row(u, &reads);
        }
        for term in [
            EnergyTerm::CreepLoss,
            EnergyTerm::DampingLoss,
            EnergyTerm::RunningWork,
            EnergyTerm::GradientWork,
            EnergyTerm::HoldingWork,
            EnergyTerm::TrackWork,
        ] {
            graph.books(term, &reads);
        }
    }

    fn visit_states(&mut self, visit: &mut dyn FnMut(&mut StateId)) {
        visit(&mut self.position);
        visit(&mut self.speed);
        for (_, q, u) in self.slots.iter_mut().flatten() {
            if let Some(q) = q {
                visit(q);
            }
            visit(u);
        }
        self.wheelset_speeds.iter_mut().for_each(visit);
    }

    fn publish(&self, y: &StateView, ports: &mut Ports) {
        let (s, v) = (y.get(self.position), y.get(self.speed));
        (ports.body.position, ports.body.speed) = (s, v);
        for (j, (port, &w)) in ports
            .wheelsets
            .iter_mut()
            .zip(&self.wheelset_speeds)
            .enumerate()
        {
            // The drive turns the axle relative to its motor's housing.
            port.speed = match j < self.vehicle.drives().len() {
                true => {
                    let housing = |i| self.body_state(i, y);
                    y.get(w)
                        - self
                            .vehicle
                            .housing_rate(j, self.track.as_ref(), s, v, housing)
                }
                false => y.get(w),
            };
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
        self.read(y);
        self.drive_torque.clear();
        self.drive_torque
            .extend(ports.wheelsets.iter().map(|w| w.drive_torque));
        self.drive_inertia.clear();
        self.drive_inertia
            .extend(ports.wheelsets.iter().map(|w| w.drive_inertia));
        let v = self.state.v;
        let mass = self.vehicle.total_mass();
        let resistance = self.running.force(mass, v);
        let gradient = ctx.stretch.gradient();
        let (trailing_mass, train_pull) = match self.lumped {
            Some(t) => {
                let running = self.running.force(t.mass, v);
                let climbing = t.mass * GRAVITY * gradient;
                ledger.book(EnergyTerm::RunningWork, running * v);
                ledger.book(EnergyTerm::GradientWork, climbing * v);
                ports.body.train_resistance += running + climbing;
                (t.inertial_mass, running + climbing)
            }
            None => (0.0, ports.body.coupler_force),
        };
        let loads = VehicleLoads {
            drive_torque: &self.drive_torque,
            drive_inertia: &self.drive_inertia,
            resistance,
            coupler_pull: train_pull,
            trailing_mass,
        };
        let mut evaluation = std::mem::take(&mut self.evaluation);
        self.vehicle
            .evaluate(self.track.as_ref(), &self.state, &loads, &mut evaluation);
        self.evaluation = evaluation;
        let e = &self.evaluation;
        dy.set(self.position, v);
        dy.set(self.speed, e.acceleration);
        for (slots, r) in self.slots.iter().zip(&e.rates) {
            for &(k, q, u) in slots {
                if let Some(q) = q {
                    dy.set(q, r.q[k]);
                }
                dy.set(u, r.u[k]);
            }
        }
        let mut tractive = 0.0;
        for (j, (port, c)) in ports.wheelsets.iter_mut().zip(&e.contacts).enumerate() {
            let w = self.vehicle.wheelsets()[j];
            port.acceleration = e.rates[w].u[PITCH];
            port.contact_force = c.wheels[0].force.x + c.wheels[1].force.x;
            port.left_contact_force = c.wheels[0].force.x;
            port.creepage = c.wheels[0].creepage.longitudinal;
            let contact = self.vehicle.contact();
            port.flange_climb_ratio = (0..2)
                .map(|k| contact.flange_climb_ratio(&c.wheels[k], k))
                .fold(0.0, f64::max);
            tractive += port.contact_force;
        }
        let body = &mut ports.body;
        body.force = tractive;
        body.resistance = resistance;
        body.train_resistance += resistance;
        body.acceleration = e.acceleration;
        let creep: f64 = e
            .contacts
            .iter()
            .flat_map(|c| c.wheels.iter())
            .map(|w| w.friction_power)
            .sum();
        ledger.book(EnergyTerm::CreepLoss, creep);
        ledger.book(
            EnergyTerm::DampingLoss,
            e.elements.iter().map(|l| l.dissipation).sum(),
        );
        ledger.book(EnergyTerm::RunningWork, resistance * v);
        ledger.book(EnergyTerm::HoldingWork, e.holding_force * v);
        ledger.book(EnergyTerm::TrackWork, e.track_power);
        let climbing: f64 = self
            .vehicle
            .bodies()
            .iter()
            .zip(&self.state.bodies)
            .zip(&self.evaluation.frames)
            .map(|((body, b), frame)| body.mass * GRAVITY * frame.gradient * (v + b.u[X]))
            .sum();
        ledger.book(EnergyTerm::GradientWork, climbing);
        let train_rate = trailing_mass * v * self.evaluation.acceleration;
        ledger.store(self.storage_rate() + train_rate);
    }

    fn stored_energy(&self, _ctx: &Context, y: &StateView, _ports: &Ports) -> f64 {
        let v = y.get(self.speed);
        let energy = 0.5 * self.lumped.map_or(0.0, |t| t.inertial_mass) * v * v
            + self.vehicle.body_energy(&self.state, &self.evaluation);
        energy
            + self
                .vehicle
                .suspensions()
                .iter()
                .zip(&self.evaluation.elements)
                .map(|(s, load)| s.potential_energy(load))
                .sum::<f64>()
    }

    fn outputs(&self, _ctx: &Context, _y: &StateView, ports: &Ports, sink: &mut OutputSink) {
        use SignalGroup::{Detail, Figures};
        let e = &self.evaluation;
        let body = &ports.body;
        put_motion_signals(sink, body, body.force);
        sink.put(Detail, || Signal::new("F_res", "N", "running and gradient resistance of the whole train (the locomotive's gradient acts on its bodies)"), body.train_resistance);
        for (j, (&w, c)) in self.vehicle.wheelsets().iter().zip(&e.contacts).enumerate() {
            let n = j + 1;
            let centre = self.vehicle.bodies()[w].centre;
            let b = &self.state.bodies[w];
            let port = &ports.wheelsets[j];
            WheelsetSignals {
                number: n,
                speed: port.speed,
                chainage: self.state.s + centre.x + b.q[X],
                velocity: self.state.v + b.u[X],
                creepage: port.creepage,
                left_force: c.wheels[0].force.x,
                left_radius: c.wheels[0].rolling_radius,
            }
            .put(sink);
            sink.put(
                Detail,
                || {
                    Signal::new(
                        format!("dx_w{n}"),
                        "mm",
                        format!("longitudinal displacement of wheelset {n} relative to its frame"),
                    )
                },
                b.q[X] * 1e3,
            );
            sink.put(
                Figures,
                || {
                    Signal::new(
                        format!("y_w{n}"),
                        "mm",
                        format!("lateral displacement of wheelset {n}"),
                    )
                },
                b.q[1] * 1e3,
            );
            sink.put(
                Figures,
                || {
                    Signal::new(
                        format!("yaw_w{n}"),
                        "mrad",
                        format!("yaw angle of wheelset {n}"),
                    )
                },
                b.q[5] * 1e3,
            );
            for (k, side) in ["L", "R"].into_iter().enumerate() {
                let wheel = &c.wheels[k];
                let group = if n == 1 && k == 0 { Figures } else { Detail };
                let name = if k == 0 { "left" } else { "right" };
                if k == 1 {
                    sink.put(Detail, || Signal::new(format!("F_x{n}{side}"), "N", format!("longitudinal contact force of the rail on the {name} wheel of wheelset {n}")), wheel.force.x);
                }
                sink.put(group, || Signal::new(format!("F_y{n}{side}"), "N", format!("lateral contact force of the rail on the {name} wheel of wheelset {n} (+ left)")), wheel.force.y);
                let loads = if k == 0 { Figures } else { Detail };
                sink.put(
                    loads,
                    || {
                        Signal::new(
                            format!("Q_{n}{side}"),
                            "N",
                            format!("vertical wheel load on the {name} rail of wheelset {n}"),
                        )
                    },
                    wheel.force.z,
                );
                sink.put(Detail, || Signal::new(format!("N_flange_{n}{side}"), "N", format!("normal force on the flange patches (contact angle of 30° or more) of the {name} wheel of wheelset {n}")), wheel.flange_normal_force);
                sink.put(
                    Detail,
                    || {
                        Signal::new(
                            format!("patches_{n}{side}"),
                            "-",
                            format!("loaded contact patches of the {name} wheel of wheelset {n}"),
                        )
                    },
                    wheel.patches as f64,
                );
                sink.put(Detail, || Signal::new(format!("YQ_{n}{side}"), "-", format!("derailment quotient Y/Q of the {name} wheel of wheelset {n}, Y towards the field side")), if wheel.force.z > 0.0 { -(if k == 0 { 1.0 } else { -1.0 }) * wheel.force.y / wheel.force.z } else { 0.0 });
                sink.put(
                    Detail,
                    || {
                        Signal::new(
                            format!("wheel_y_{n}{side}"),
                            "mm",
                            format!("contact point on the {name} wheel profile of wheelset {n}"),
                        )
                    },
                    wheel.wheel_y * 1e3,
                );
                sink.put(
                    Detail,
                    || {
                        Signal::new(
                            format!("rail_y_{n}{side}"),
                            "mm",
                            format!("contact point on the {name} rail profile under wheelset {n}"),
                        )
                    },
                    wheel.rail_y * 1e3,
                );
                sink.put(Detail, || Signal::new(format!("a_{n}{side}"), "mm", format!("longitudinal semi-axis of the {name} contact ellipse of wheelset {n}")), wheel.semi_axes[0] * 1e3);
                sink.put(
                    Detail,
                    || {
                        Signal::new(
                            format!("b_{n}{side}"),
                            "mm",
                            format!(
                                "lateral semi-axis of the {name} contact ellipse of wheelset {n}"
                            ),
                        )
                    },
                    wheel.semi_axes[1] * 1e3,
                );
                sink.put(
                    Detail,
                    || {
                        Signal::new(
                            format!("eta_{n}{side}"),
                            "-",
                            format!("lateral creepage of the {name} wheel of wheelset {n}"),
                        )
                    },
                    wheel.creepage.lateral,
                );
                sink.put(
                    Detail,
                    || {
                        Signal::new(
                            format!("P_f{n}{side}"),
                            "W",
                            format!("frictional power Tγ in the {name} contact of wheelset {n}"),
                        )
                    },
                    wheel.friction_power,
                );
            }
        }
        for (body, b) in self.vehicle.bodies().iter().zip(&self.state.bodies) {
            if body.kind == BodyKind::Wheelset || body.kind == BodyKind::Guided {
                continue;
            }
            let name = body.name.replace(' ', "");
            let free = |k: usize| body.kind.is_free(k);
            for (k, (what, scale, unit)) in [
                (0, ("longitudinal displacement", 1e3, "mm")),
                (1, ("lateral displacement", 1e3, "mm")),
                (2, ("vertical displacement", 1e3, "mm")),
                (3, ("roll", 1e3, "mrad")),
                (4, ("pitch", 1e3, "mrad")),
                (5, ("yaw", 1e3, "mrad")),
            ] {
                if free(k) {
                    sink.put(
                        Detail,
                        || {
                            Signal::new(
                                format!("{name}_{}", COORDINATES[k]),
                                unit,
                                format!("{what} of the {} relative to its frame", body.name),
                            )
                        },
                        b.q[k] * scale,
                    );
                }
            }
        }
    }

    fn contact_watch(&self, layout: &StateLayout) -> Option<ContactWatch> {
        Some(Multibody::contact_watch(self, layout))
    }

    fn boxed_clone(&self) -> Box<dyn Component> {
        Box::new(self.clone())
    }
}
