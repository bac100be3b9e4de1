//! One motor's drive as a component: rotor, gear and, if flexible, the torsional spring–damper
//! between motor and wheelset (paper eq. 2.7 with M_ob the shaft torque).

use crate::drive::{Gear, Torsion};
use crate::sim::component::{Component, Context};
use crate::sim::dependencies::{DependencyGraph, PortKey, Source};
use crate::sim::ledger::{EnergyTerm, PowerLedger};
use crate::sim::ports::Ports;
use crate::sim::signals::{OutputSink, Signal, SignalGroup};
use crate::sim::states::{Derivatives, StateDeclarations, StateId, StateView};

/// The states of a flexible drive.
#[derive(Debug, Clone, Copy)]
struct Flexible {
    torsion: Torsion,
    /// Rotor angular velocity ω_m, rad/s.
    motor_speed: StateId,
    /// Twist of the spring referred to the wheelset, rad.
    twist: StateId,
}

/// The drive of motor j onto wheelset j.
#[derive(Debug, Clone)]
pub struct Drive {
    index: usize,
    gear: Gear,
    /// Rotor inertia J_m, kg·m².
    motor_inertia: f64,
    flexible: Option<Flexible>,
}

impl Drive {
    /// A drive whose rotor turns rigidly with the wheelset through the gear.
    pub fn rigid(index: usize, gear: Gear, motor_inertia: f64) -> Drive {
        Drive {
            index,
            gear,
            motor_inertia,
            flexible: None,
        }
    }

    /// A drive with a torsional spring–damper, declaring ω_m and the twist.
    pub fn flexible(
        index: usize,
        gear: Gear,
        motor_inertia: f64,
        torsion: Torsion,
        states: &mut StateDeclarations,
    ) -> Drive {
        let n = index + 1;
        let motor_speed = states.add(format!("omega_m{n}"), "rad/s", 1.0);
        let twist = states.add(format!("twist{n}"), "rad", 1.0);
        Drive {
            index,
            gear,
            motor_inertia,
            flexible: Some(Flexible {
                torsion,
                motor_speed,
                twist,
            }),
        }
    }

    /// Gear efficiency a rigid drive sees: η while the motor drives, 1/η when driven back.
    fn effective_efficiency(&self, motor_torque: f64, motor_speed: f64) -> f64 {
        if motor_torque * motor_speed >= 0.0 {
            self.gear.efficiency
        } else {
            1.0 / self.gear.efficiency
        }
    }

    /// Shaft torque of a rigid drive at wheelset acceleration ω̇_w, T = i·η·(M_e − J_m·i·ω̇_w),
    /// and the torque the rotor passes to the gear, M_e − J_m·i·ω̇_w, both N·m.
    fn rigid_shaft(&self, motor_torque: f64, efficiency: f64, wheel_accel: f64) -> (f64, f64) {
        let i = self.gear.ratio;
        let t_in = motor_torque - self.motor_inertia * i * wheel_accel;
        (i * efficiency * t_in, t_in)
    }

    /// Shaft torque delivered to the wheelset, N·m (after a full evaluation).
    fn shaft_torque(&self, y: &StateView, ports: &Ports) -> f64 {
        let (motor, wheelset) = (&ports.motors[self.index], &ports.wheelsets[self.index]);
        match &self.flexible {
            Some(f) => f.torsion.torque(
                y.get(f.twist),
                motor.speed / self.gear.ratio - wheelset.speed,
            ),
            None => {
                let eta = self.effective_efficiency(motor.torque, motor.speed);
                self.rigid_shaft(motor.torque, eta, wheelset.acceleration).0
            }
        }
    }
}

impl Component for Drive {
    fn dependencies(&self, graph: &mut DependencyGraph, _ctx: &Context) {
        let j = self.index;
        let wheel = Source::Port(PortKey::WheelsetSpeed(j));
        let torque = Source::Port(PortKey::MotorTorque(j));
        match &self.flexible {
            Some(f) => {
                let own = [Source::State(f.motor_speed), Source::State(f.twist)];
                graph.port(PortKey::MotorSpeed(j), &own[..1]);
                graph.port(PortKey::WheelsetDrive(j), &[own[0], own[1], wheel]);
                graph.row(f.twist, &[own[0], wheel]);
                graph.row(f.motor_speed, &[own[0], own[1], wheel, torque]);
                graph.books(EnergyTerm::GearLoss, &[own[0], own[1], wheel]);
                graph.books(EnergyTerm::DampingLoss, &[own[0], wheel]);
            }
            None => {
                graph.port(PortKey::MotorSpeed(j), &[wheel]);
                graph.port(PortKey::WheelsetDrive(j), &[torque, wheel]);
                let accel = Source::Port(PortKey::WheelsetAcceleration(j));
                graph.books(EnergyTerm::GearLoss, &[torque, wheel, accel]);
            }
        }
    }

    fn visit_states(&mut self, visit: &mut dyn FnMut(&mut StateId)) {
        if let Some(f) = &mut self.flexible {
            visit(&mut f.motor_speed);
            visit(&mut f.twist);
        }
    }

    fn publish(&self, y: &StateView, ports: &mut Ports) {
        let j = self.index;
        ports.motors[j].speed = match &self.flexible {
            Some(f) => y.get(f.motor_speed),
            None => self.gear.ratio * ports.wheelsets[j].speed,
        };
    }

    fn forward(
        &mut self,
        _ctx: &Context,
        y: &StateView,
        ports: &mut Ports,
        dy: &mut Derivatives,
        ledger: &mut PowerLedger,
    ) {
        let j = self.index;
        let (wm, me) = (ports.motors[j].speed, ports.motors[j].torque);
        let wheelset = &mut ports.wheelsets[j];
        let i = self.gear.ratio;
        match &self.flexible {
            Some(f) => {
                let rate = wm / i - wheelset.speed;
                let twist = y.get(f.twist);
                let ts = f.torsion.torque(twist, rate);
                let motor_accel = (me - self.gear.input_torque(ts, wm)) / self.motor_inertia;
                dy.set(f.twist, rate);
                dy.set(f.motor_speed, motor_accel);
                wheelset.drive_torque = ts;
                wheelset.drive_inertia = 0.0;
                ledger.book(EnergyTerm::GearLoss, self.gear.loss(ts, wm));
                ledger.book(EnergyTerm::DampingLoss, f.torsion.damping * rate * rate);
                ledger.store(
                    self.motor_inertia * wm * motor_accel + f.torsion.stiffness * twist * rate,
                );
            }
            None => {
                let eta = self.effective_efficiency(me, wm);
                wheelset.drive_torque = i * eta * me;
                wheelset.drive_inertia = eta * i * i * self.motor_inertia;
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
        if self.flexible.is_some() {
            return;
        }
        let j = self.index;
        let (wm, me) = (ports.motors[j].speed, ports.motors[j].torque);
        let (ww, wheel_accel) = (ports.wheelsets[j].speed, ports.wheelsets[j].acceleration);
        let eta = self.effective_efficiency(me, wm);
        let (shaft, t_in) = self.rigid_shaft(me, eta, wheel_accel);
        ledger.book(EnergyTerm::GearLoss, t_in * wm - shaft * ww);
        ledger.store(self.motor_inertia * wm * self.gear.ratio * wheel_accel);
    }

    fn stored_energy(&self, _ctx: &Context, y: &StateView, ports: &Ports) -> f64 {
        let wm = ports.motors[self.index].speed;
        let spring = self.flexible.map_or(0.0, |f| {
            let twist = y.get(f.twist);
            0.5 * f.torsion.stiffness * twist * twist
        });
        0.5 * self.motor_inertia * wm * wm + spring
    }

    fn outputs(&self, _ctx: &Context, y: &StateView, ports: &Ports, sink: &mut OutputSink) {
        let n = self.index + 1;
        sink.put(
            SignalGroup::Detail,
            || Signal::new(format!("n_m{n}"), "rpm", format!("speed of motor {n}")),
            ports.motors[self.index].speed * 60.0 / std::f64::consts::TAU,
        );
        sink.put(
            SignalGroup::Detail,
            || {
                Signal::new(
                    format!("T_s{n}"),
                    "N·m",
                    format!("drive torque delivered to wheelset {n}"),
                )
            },
            self.shaft_torque(y, ports),
        );
    }

    fn boxed_clone(&self) -> Box<dyn Component> {
        Box::new(self.clone())
    }
}
