//! One wheelset as a component: its rotation and the longitudinal contact of each of its wheels.
//!
//! With creep-force adhesion the wheelset turns on its own, J·ω̇_w = T_drive − r·Σ F_x (paper
//! eq. 2.7 on the wheelset side), each wheel's F_x from its Polach contact; with ideal adhesion it
//! rolls without slip with the body, ω_w = v/r, and attaches J/r² to the body's mass.

use crate::sim::component::{Component, Context};
use crate::sim::dependencies::{DependencyGraph, PortKey, Source};
use crate::sim::ledger::{EnergyTerm, PowerLedger};
use crate::sim::ports::Ports;
use crate::sim::signals::{OutputSink, Signal, SignalGroup};
use crate::sim::states::{Derivatives, StateDeclarations, StateId, StateView};
use crate::vehicle::adhesion::{WheelContact, WheelOnRail};

/// How the wheelset meets the rails.
#[derive(Debug, Clone)]
enum Rolling {
    /// Creep forces at the wheels; the wheelset's angular velocity is a state. In the
    /// longitudinal model every wheel of the wheelset has the same load and the same
    /// kinematics on the rail, so one contact, evaluated once, stands for all `wheels`.
    Creeping {
        contact: WheelOnRail,
        wheels: usize,
        speed: StateId,
        /// The last (v, ω_w) and the contact there, reused while both stay bit-identical (the
        /// contact is a pure function of them).
        last: Option<([u64; 2], WheelContact)>,
    },
    /// No slip: the wheelset turns with the body.
    Ideal { wheels: usize },
}

/// Wheelset j.
#[derive(Debug, Clone)]
pub struct Wheelset {
    index: usize,
    /// Rolling radius r, m.
    radius: f64,
    /// Inertia about the axle J_w, kg·m².
    inertia: f64,
    rolling: Rolling,
}

impl Wheelset {
    /// A wheelset held by creep forces at its `wheels` wheels, each in `contact` with its rail,
    /// declaring ω_w.
    pub fn creeping(
        index: usize,
        radius: f64,
        inertia: f64,
        contact: WheelOnRail,
        wheels: usize,
        states: &mut StateDeclarations,
    ) -> Wheelset {
        let speed = states.add(format!("omega_w{}", index + 1), "rad/s", 1.0);
        Wheelset {
            index,
            radius,
            inertia,
            rolling: Rolling::Creeping {
                contact,
                wheels,
                speed,
                last: None,
            },
        }
    }

    /// A wheelset with `wheels` wheels rolling without slip.
    pub fn ideal(index: usize, radius: f64, inertia: f64, wheels: usize) -> Wheelset {
        Wheelset {
            index,
            radius,
            inertia,
            rolling: Rolling::Ideal { wheels },
        }
    }
}

impl Component for Wheelset {
    fn dependencies(&self, graph: &mut DependencyGraph, _ctx: &Context) {
        let j = self.index;
        let body = Source::Port(PortKey::BodySpeed);
        let drive = Source::Port(PortKey::WheelsetDrive(j));
        match &self.rolling {
            Rolling::Creeping { speed, .. } => {
                let own = Source::State(*speed);
                graph.port(PortKey::WheelsetSpeed(j), &[own]);
                graph.port(PortKey::BodyLoad, &[own, body]);
                graph.port(PortKey::WheelsetAcceleration(j), &[own, body, drive]);
                graph.row(*speed, &[own, body, drive]);
                graph.books(EnergyTerm::CreepLoss, &[own, body]);
            }
            Rolling::Ideal { .. } => {
                graph.port(PortKey::WheelsetSpeed(j), &[body]);
                graph.port(PortKey::BodyLoad, &[drive]);
                graph.port(
                    PortKey::WheelsetAcceleration(j),
                    &[Source::Port(PortKey::BodyAcceleration)],
                );
            }
        }
    }

    fn visit_states(&mut self, visit: &mut dyn FnMut(&mut StateId)) {
        if let Rolling::Creeping { speed, .. } = &mut self.rolling {
            visit(speed);
        }
    }

    fn publish(&self, y: &StateView, ports: &mut Ports) {
        let speed = match &self.rolling {
            Rolling::Creeping { speed, .. } => y.get(*speed),
            Rolling::Ideal { .. } => ports.body.speed / self.radius,
        };
        ports.wheelsets[self.index].speed = speed;
    }

    fn forward(
        &mut self,
        _ctx: &Context,
        _y: &StateView,
        ports: &mut Ports,
        dy: &mut Derivatives,
        ledger: &mut PowerLedger,
    ) {
        let v = ports.body.speed;
        let r = self.radius;
        let port = &mut ports.wheelsets[self.index];
        let inertia = self.inertia + port.drive_inertia;
        match &mut self.rolling {
            Rolling::Creeping {
                contact,
                wheels,
                speed,
                last,
            } => {
                let key = [v.to_bits(), port.speed.to_bits()];
                let wheel = match last {
                    Some((k, wheel)) if *k == key => *wheel,
                    _ => {
                        let wheel = contact.contact(v, port.speed);
                        *last = Some((key, wheel));
                        wheel
                    }
                };
                let n = *wheels as f64;
                let force = n * wheel.force;
                port.left_contact_force = wheel.force;
                port.creepage = wheel.creepage;
                ledger.book(EnergyTerm::CreepLoss, n * wheel.friction_power);
                let accel = (port.drive_torque - force * r) / inertia;
                dy.set(*speed, accel);
                port.acceleration = accel;
                port.contact_force = force;
                ports.body.force += force;
                ledger.store(self.inertia * port.speed * accel);
            }
            Rolling::Ideal { .. } => {
                ports.body.force += port.drive_torque / r;
                ports.body.attached_mass += inertia / (r * r);
            }
        }
    }

    fn backward(
        &self,
        _y: &StateView,
        ports: &mut Ports,
        _dy: &mut Derivatives,
        ledger: &mut PowerLedger,
    ) {
        let Rolling::Ideal { wheels } = &self.rolling else {
            return;
        };
        let r = self.radius;
        let accel = ports.body.acceleration / r;
        let port = &mut ports.wheelsets[self.index];
        let shaft = port.drive_torque - port.drive_inertia * accel;
        let force = (shaft - self.inertia * accel) / r;
        port.acceleration = accel;
        port.contact_force = force;
        port.left_contact_force = force / *wheels as f64;
        port.creepage = 0.0;
        ledger.store(self.inertia * port.speed * accel);
    }

    fn stored_energy(&self, _ctx: &Context, _y: &StateView, ports: &Ports) -> f64 {
        let w = ports.wheelsets[self.index].speed;
        0.5 * self.inertia * w * w
    }

    fn outputs(&self, _ctx: &Context, _y: &StateView, ports: &Ports, sink: &mut OutputSink) {
        let port = &ports.wheelsets[self.index];
        WheelsetSignals {
            number: self.index + 1,
            speed: port.speed,
            chainage: ports.body.position,
            velocity: ports.body.speed,
            creepage: port.creepage,
            left_force: port.left_contact_force,
            left_radius: self.radius,
        }
        .put(sink);
    }

    fn boxed_clone(&self) -> Box<dyn Component> {
        Box::new(self.clone())
    }
}

/// What every wheelset reports, whatever the vehicle model carrying it.
pub(crate) struct WheelsetSignals {
    /// Wheelset number, from 1 at the front.
    pub number: usize,
    /// Angular velocity ω_w, rad/s.
    pub speed: f64,
    /// Chainage of its centre, m.
    pub chainage: f64,
    /// Velocity of its centre, m/s.
    pub velocity: f64,
    /// Longitudinal creepage of its left wheel, -.
    pub creepage: f64,
    /// Longitudinal force of the rail on its left wheel, N.
    pub left_force: f64,
    /// Rolling radius of its left wheel, m.
    pub left_radius: f64,
}

impl WheelsetSignals {
    /// Spin, chainage, velocity, creepage, and the left wheel's force and traction torque F·r.
    pub(crate) fn put(&self, sink: &mut OutputSink) {
        use SignalGroup::{Detail, Figures};
        let n = self.number;
        let first = if n == 1 { Figures } else { Detail };
        sink.put(
            Detail,
            || {
                Signal::new(
                    format!("omega_w{n}"),
                    "rad/s",
                    format!("angular velocity of wheelset {n}"),
                )
            },
            self.speed,
        );
        sink.put(
            first,
            || {
                Signal::new(
                    format!("x_w{n}"),
                    "m",
                    format!("displacement of the centre of wheelset {n} (its chainage)"),
                )
            },
            self.chainage,
        );
        sink.put(
            first,
            || {
                Signal::new(
                    format!("v_w{n}"),
                    "m/s",
                    format!("velocity of the centre of wheelset {n}"),
                )
            },
            self.velocity,
        );
        sink.put(
            Figures,
            || {
                Signal::new(
                    format!("s_{n}"),
                    "-",
                    format!(
                        "longitudinal creepage of wheelset {n} (its left wheel), (v - ωr)/V_ref (< 0 when driving)"
                    ),
                )
            },
            self.creepage,
        );
        sink.put(
            first,
            || {
                Signal::new(
                    format!("F_x{n}L"),
                    "N",
                    format!(
                        "longitudinal contact force of the rail on the left wheel of wheelset {n}"
                    ),
                )
            },
            self.left_force,
        );
        sink.put(
            first,
            || {
                Signal::new(
                    format!("M_t{n}L"),
                    "N·m",
                    format!("traction torque at the contact of the left wheel of wheelset {n}, F_x{n}L·r"),
                )
            },
            self.left_force * self.left_radius,
        );
    }
}
