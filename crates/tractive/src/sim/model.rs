//! The longitudinal electromechanical model as one ODE: the traction circuit (paper eq. 2.1–2.6),
//! the drives (eq. 2.7 with M_ob from the drive), the wheelsets with their creep forces, the
//! locomotive and the trailing load, plus energy quadratures for the balance.

use super::layout::{EnergyTerm, StateLayout};
use super::solver::OdeSystem;
use crate::contact::tangential::polach::PolachParams;
use crate::drive::{Gear, Torsion};
use crate::electric::circuit::{self, CircuitParams, CircuitSetting, Currents};
use crate::electric::magnetisation::MagnetisationError;
use crate::scenario::{AdhesionModel, Coupling, RailCondition, Scenario};
use crate::track::{self, Track, GRAVITY};
use crate::train::{drawbar_force, RunningResistance};
use crate::vehicle::adhesion::{WheelContact, WheelOnRail};
use std::cell::Cell;

/// Why a scenario could not be built into a model.
#[derive(Debug, thiserror::Error)]
pub enum BuildError {
    #[error("motor.magnetisation: {0}")]
    Magnetisation(#[from] MagnetisationError),
    #[error("adhesion: the wheel–rail contact patch cannot be computed: {0}")]
    Contact(#[from] crate::contact::normal::hertz::HertzError),
}

/// The trailing load behind a drawbar.
#[derive(Debug, Clone, Copy, PartialEq)]
struct TrailingMass {
    /// Mass with its rotating-mass factor, kg.
    inertial_mass: f64,
    /// Mass for resistance and gradient, kg.
    mass: f64,
    stiffness: f64,
    damping: f64,
}

/// All forces, torques and powers at one state.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Evaluation {
    pub currents: Currents,
    pub motor_speeds: [f64; 4],
    pub wheel_speeds: [f64; 4],
    /// Electromagnetic torques M_e = k(I_sz)·I_t, N·m.
    pub torques: [f64; 4],
    /// Drive torque delivered to each wheelset, N·m.
    pub shaft_torques: [f64; 4],
    /// Contact state of one wheel of each wheelset (both wheels of a wheelset are alike here).
    pub wheels: [WheelContact; 4],
    pub line_current: f64,
    /// Σ of the four wheelsets' longitudinal contact forces, N.
    pub tractive_effort: f64,
    /// Running + gradient + curve resistance of the whole train, N.
    pub resistance: f64,
    pub drawbar_force: f64,
    /// Locomotive acceleration, m/s².
    pub acceleration: f64,
}

/// Power flows of one evaluation, W: the rates of the energy accounts.
#[derive(Debug, Clone, Copy, Default)]
struct PowerRates {
    line: f64,
    circuit_loss: f64,
    starting_loss: f64,
    creep_loss: f64,
    gear_loss: f64,
    damping_loss: f64,
    running_work: f64,
    gradient_work: f64,
    curve_work: f64,
}

impl PowerRates {
    /// The rates in the order of `EnergyTerm::ALL`.
    fn in_term_order(&self) -> [f64; 9] {
        [
            self.line,
            self.circuit_loss,
            self.starting_loss,
            self.creep_loss,
            self.gear_loss,
            self.damping_loss,
            self.running_work,
            self.gradient_work,
            self.curve_work,
        ]
    }
}

/// What rigid drives give the wheelsets (and, with a flexible drive, the shaft torques summed).
#[derive(Debug, Clone, Copy, Default)]
struct RigidDrives {
    /// Gear efficiency each rigid drive sees (η motoring, 1/η driven back).
    efficiency: [f64; 4],
    /// Σ drive torque / r, N.
    drive_force: f64,
    /// Σ rotating inertia / r², kg.
    equivalent_mass: f64,
}

/// The assembled model with its discrete state (circuit setting, track segment).
#[derive(Debug, Clone)]
pub struct Model {
    pub layout: StateLayout,
    pub circuit: CircuitParams,
    /// The circuit as the controller has set it; `None` when off.
    pub setting: Option<CircuitSetting>,
    pub track: Track,
    /// Index of the track segment under the locomotive.
    pub segment: usize,
    gear: Gear,
    torsion: Option<Torsion>,
    motor_inertia: f64,
    wheelset_inertia: f64,
    wheel_radius: f64,
    adhesion: Option<WheelOnRail>,
    /// The last (v, ω_w) and contact of each wheelset: finite-difference Jacobian columns that
    /// leave both unchanged reuse the creep force instead of recomputing it (exact reuse).
    contact_memo: [Cell<Option<(f64, f64, WheelContact)>>; 4],
    /// The last field currents and their k(I_sz), reused in the same way.
    field_k_memo: Cell<Option<([f64; 2], [f64; 2])>>,
    /// Locomotive mass with any lumped trailing load (rotating-mass factor applied), kg.
    inertial_mass: f64,
    /// Mass the locomotive's resistance and gradient act on, kg.
    resisted_mass: f64,
    train: Option<TrailingMass>,
    running_resistance: RunningResistance,
}

impl Model {
    /// Build the model of a validated scenario.
    pub fn from_scenario(s: &Scenario) -> Result<Model, BuildError> {
        let m = &s.motor;
        let circuit = s.circuit_params()?;
        let d = &s.drive;
        let gear = Gear {
            ratio: d.gear_ratio,
            efficiency: d.gear_efficiency,
        };
        let motor_inertia = m.rotor_inertia_kgm2;
        let wheelset_inertia = d.wheelset_inertia_kgm2;
        let torsion = d.flexible.then(|| {
            Torsion::with_damping_ratio(
                d.torsional_stiffness_nm_per_rad,
                d.damping_ratio,
                motor_inertia * d.gear_ratio * d.gear_ratio,
                wheelset_inertia,
            )
        });
        let wheel_radius = s.locomotive.wheel_diameter_m / 2.0;
        let loco_mass = s.locomotive.mass_t * 1000.0;
        let a = &s.adhesion;
        let adhesion = match a.model {
            AdhesionModel::Ideal => None,
            AdhesionModel::Polach => {
                let mut params = match a.rail {
                    RailCondition::Dry => PolachParams::dry(),
                    RailCondition::Wet => PolachParams::wet(),
                    RailCondition::WetLinearFit => {
                        PolachParams::wet_linear_fit(PolachParams::wet().mu0)
                    }
                };
                if let Some(mu0) = a.friction_coefficient {
                    params = match a.rail {
                        RailCondition::WetLinearFit => PolachParams::wet_linear_fit(mu0),
                        _ => params.with_friction(mu0),
                    };
                }
                Some(WheelOnRail::new(
                    loco_mass * GRAVITY / 8.0,
                    wheel_radius,
                    a.rail_crown_radius_m,
                    params,
                    a.regularisation_speed_m_s,
                )?)
            }
        };
        let t = &s.train;
        let train_mass = t.mass_t * 1000.0;
        let (inertial_mass, resisted_mass, train) = match t.coupling {
            Coupling::Lumped => (
                loco_mass + train_mass * t.rotating_mass_factor,
                loco_mass + train_mass,
                None,
            ),
            Coupling::Drawbar => (
                loco_mass,
                loco_mass,
                Some(TrailingMass {
                    inertial_mass: train_mass * t.rotating_mass_factor,
                    mass: train_mass,
                    stiffness: t.drawbar_stiffness_n_per_m,
                    damping: t.drawbar_damping_n_s_per_m,
                }),
            ),
        };
        let layout = StateLayout::new(torsion.is_some(), adhesion.is_some(), train.is_some());
        let track = Track::from_scenario(&s.track);
        let segment = track.segment_index_at(s.track.start_m);
        Ok(Model {
            layout,
            circuit,
            setting: None,
            track,
            segment,
            gear,
            torsion,
            motor_inertia,
            wheelset_inertia,
            wheel_radius,
            adhesion,
            contact_memo: Default::default(),
            field_k_memo: Cell::new(None),
            inertial_mass,
            resisted_mass,
            train,
            running_resistance: RunningResistance::from_scenario(&t.resistance),
        })
    }

    /// The state at rest at the start of the track, circuit open.
    pub fn initial_state(&self, start_m: f64) -> Vec<f64> {
        let mut y = vec![0.0; self.layout.len()];
        y[self.layout.position] = start_m;
        if let Some(i) = self.layout.train_position {
            y[i] = start_m;
        }
        y
    }

    /// Wheel radius, m.
    pub fn wheel_radius(&self) -> f64 {
        self.wheel_radius
    }

    /// The circuit currents held in a state.
    pub fn currents(&self, y: &[f64]) -> Currents {
        let c = self.layout.currents;
        Currents {
            armature: [y[c[0]], y[c[1]]],
            field: [y[c[2]], y[c[3]]],
        }
    }

    /// Write circuit currents into a state.
    pub fn set_currents(&self, y: &mut [f64], currents: &Currents) {
        let c = self.layout.currents;
        y[c[0]] = currents.armature[0];
        y[c[1]] = currents.armature[1];
        y[c[2]] = currents.field[0];
        y[c[3]] = currents.field[1];
    }

    /// Energy stored in the masses, rotors, springs and inductances, J.
    pub fn stored_energy(&self, y: &[f64]) -> f64 {
        let l = &self.layout;
        let v = y[l.speed];
        let mut e = 0.5 * self.inertial_mass * v * v;
        let wheel_speed = |j: usize| l.wheel_speed.map_or(v / self.wheel_radius, |w| y[w[j]]);
        for j in 0..4 {
            let ww = wheel_speed(j);
            e += 0.5 * self.wheelset_inertia * ww * ww;
            let wm = l.motor_speed.map_or(self.gear.ratio * ww, |m| y[m[j]]);
            e += 0.5 * self.motor_inertia * wm * wm;
            if let (Some(tw), Some(k)) = (l.twist, self.torsion) {
                e += 0.5 * k.stiffness * y[tw[j]] * y[tw[j]];
            }
        }
        if let (Some(train), Some(xt), Some(vt)) = (self.train, l.train_position, l.train_speed) {
            let ext = y[l.position] - y[xt];
            e += 0.5 * train.inertial_mass * y[vt] * y[vt] + 0.5 * train.stiffness * ext * ext;
        }
        e + circuit::magnetic_energy(&self.circuit, self.setting.as_ref(), &self.currents(y))
    }

    /// Evaluate every force and write the state derivative into `dy`.
    pub fn evaluate(&self, y: &[f64], dy: &mut [f64]) -> Evaluation {
        let l = &self.layout;
        let v = y[l.speed];
        let raw = self.currents(y);
        let currents = self.setting.as_ref().map_or(raw, |s| raw.effective(s));
        let k = self.field_k(&currents);
        let mut ev = Evaluation {
            currents,
            ..Evaluation::default()
        };
        circuit::torques_with_field_k(&self.circuit, &currents, k, &mut ev.torques);
        for j in 0..4 {
            ev.wheel_speeds[j] = l.wheel_speed.map_or(v / self.wheel_radius, |w| y[w[j]]);
            ev.motor_speeds[j] = l
                .motor_speed
                .map_or(self.gear.ratio * ev.wheel_speeds[j], |m| y[m[j]]);
        }
        let mut power = PowerRates::default();
        self.circuit_rates(&mut ev, k, dy, &mut power);
        let rigid = self.flexible_drive_rates(y, &mut ev, dy, &mut power);
        let loco_resistance = self.resistance_rates(y, &mut ev, dy, &mut power);
        match (&self.adhesion, l.wheel_speed) {
            (Some(adhesion), Some(ws)) => {
                self.creep_motion(adhesion, ws, v, &rigid, &mut ev, dy, &mut power);
                ev.acceleration = (ev.tractive_effort - loco_resistance) / self.inertial_mass;
            }
            _ => self.rolling_motion(loco_resistance, &rigid, &mut ev, &mut power),
        }
        dy[l.position] = v;
        dy[l.speed] = ev.acceleration;
        for (term, rate) in EnergyTerm::ALL.iter().zip(power.in_term_order()) {
            dy[l.energy_index(*term)] = rate;
        }
        ev
    }

    /// Circuit derivatives (paper eq. 2.1–2.6), line current and Joule heat.
    fn circuit_rates(
        &self,
        ev: &mut Evaluation,
        k: [f64; 2],
        dy: &mut [f64],
        power: &mut PowerRates,
    ) {
        let c = self.layout.currents;
        let Some(setting) = &self.setting else {
            c.iter().for_each(|&i| dy[i] = 0.0);
            return;
        };
        let currents = &ev.currents;
        let d = circuit::derivatives_with_field_k(
            &self.circuit,
            setting,
            currents,
            k,
            &ev.motor_speeds,
        );
        dy[c[0]] = d.armature[0];
        dy[c[1]] = d.armature[1];
        dy[c[2]] = d.field[0];
        dy[c[3]] = d.field[1];
        let heat = circuit::dissipation(&self.circuit, setting, currents);
        ev.line_current = circuit::line_current(Some(setting), currents);
        power.line = self.circuit.line_voltage * ev.line_current;
        power.circuit_loss = heat.supply + heat.resistive;
        let branch_current_squared = match setting.grouping {
            circuit::Grouping::Series => currents.armature[0].powi(2),
            circuit::Grouping::SeriesParallel => {
                currents.armature[0].powi(2) + currents.armature[1].powi(2)
            }
        };
        power.starting_loss = setting.starting_resistance * branch_current_squared;
    }

    /// Torsional drives (eq. 2.7 with M_ob the shaft torque); for rigid drives, what the
    /// wheelset sees instead: η_eff, the drive force Σ i·η·M_e/r and the equivalent mass.
    fn flexible_drive_rates(
        &self,
        y: &[f64],
        ev: &mut Evaluation,
        dy: &mut [f64],
        power: &mut PowerRates,
    ) -> RigidDrives {
        let l = &self.layout;
        let (r, i) = (self.wheel_radius, self.gear.ratio);
        let mut rigid = RigidDrives::default();
        for j in 0..4 {
            let (wm, ww, me) = (ev.motor_speeds[j], ev.wheel_speeds[j], ev.torques[j]);
            if let (Some(k), Some(tw), Some(ms)) = (self.torsion, l.twist, l.motor_speed) {
                let rate = wm / i - ww;
                let ts = k.torque(y[tw[j]], rate);
                dy[tw[j]] = rate;
                dy[ms[j]] = (me - self.gear.input_torque(ts, wm)) / self.motor_inertia;
                ev.shaft_torques[j] = ts;
                power.gear_loss += self.gear.loss(ts, wm);
                power.damping_loss += k.damping * rate * rate;
                rigid.drive_force += ts / r;
                rigid.equivalent_mass += self.wheelset_inertia / (r * r);
            } else {
                let eta = self.effective_efficiency(me, wm);
                rigid.efficiency[j] = eta;
                rigid.drive_force += i * eta * me / r;
                rigid.equivalent_mass += self.rigid_inertia(eta) / (r * r);
            }
        }
        rigid
    }

    /// Running, gradient and curve resistance and the drawbar; returns what holds the
    /// locomotive back, N.
    fn resistance_rates(
        &self,
        y: &[f64],
        ev: &mut Evaluation,
        dy: &mut [f64],
        power: &mut PowerRates,
    ) -> f64 {
        let l = &self.layout;
        let v = y[l.speed];
        let (gradient, curve) =
            track::gradient_and_curve_per_weight(&self.track.segment(self.segment));
        let loco = self.resistance_of(self.resisted_mass, v, gradient, curve, power);
        ev.resistance = loco;
        let (Some(train), Some(xt), Some(vt)) = (self.train, l.train_position, l.train_speed)
        else {
            return loco;
        };
        let v_train = y[vt];
        let pull = drawbar_force(
            train.stiffness,
            train.damping,
            y[l.position] - y[xt],
            v - v_train,
        );
        let behind = self.resistance_of(train.mass, v_train, gradient, curve, power);
        dy[xt] = v_train;
        dy[vt] = (pull - behind) / train.inertial_mass;
        ev.drawbar_force = pull;
        ev.resistance += behind;
        power.damping_loss += train.damping * (v - v_train).powi(2);
        loco + pull
    }

    /// Resistance of a mass at speed v: running + gradient + curve (Röckl), booking their power, N.
    fn resistance_of(
        &self,
        mass: f64,
        v: f64,
        gradient: f64,
        curve: f64,
        power: &mut PowerRates,
    ) -> f64 {
        let running = self.running_resistance.force(mass, v);
        let grade = mass * GRAVITY * gradient;
        let curving = mass * GRAVITY * curve * (v / crate::train::RESISTANCE_FADE_SPEED).tanh();
        power.running_work += running * v;
        power.gradient_work += grade * v;
        power.curve_work += curving * v;
        running + grade + curving
    }

    /// Wheelsets turning on their own, held by Polach creep forces at each wheel.
    #[allow(clippy::too_many_arguments)]
    fn creep_motion(
        &self,
        adhesion: &WheelOnRail,
        wheel_states: [usize; 4],
        v: f64,
        rigid: &RigidDrives,
        ev: &mut Evaluation,
        dy: &mut [f64],
        power: &mut PowerRates,
    ) {
        let r = self.wheel_radius;
        for j in 0..4 {
            let wheel = self.wheel_contact(adhesion, j, v, ev.wheel_speeds[j]);
            let contact_torque = 2.0 * wheel.force * r;
            dy[wheel_states[j]] = if self.torsion.is_some() {
                (ev.shaft_torques[j] - contact_torque) / self.wheelset_inertia
            } else {
                let eta = rigid.efficiency[j];
                let accel = (self.gear.ratio * eta * ev.torques[j] - contact_torque)
                    / self.rigid_inertia(eta);
                power.gear_loss += self.rigid_shaft(j, eta, accel, ev);
                accel
            };
            ev.wheels[j] = wheel;
            ev.tractive_effort += 2.0 * wheel.force;
            power.creep_loss += 2.0 * wheel.friction_power;
        }
    }

    /// Wheelsets rolling without slip (ideal adhesion): one equation for the whole locomotive.
    fn rolling_motion(
        &self,
        loco_resistance: f64,
        rigid: &RigidDrives,
        ev: &mut Evaluation,
        power: &mut PowerRates,
    ) {
        let r = self.wheel_radius;
        let accel =
            (rigid.drive_force - loco_resistance) / (self.inertial_mass + rigid.equivalent_mass);
        let wheel_accel = accel / r;
        for j in 0..4 {
            if self.torsion.is_none() {
                power.gear_loss += self.rigid_shaft(j, rigid.efficiency[j], wheel_accel, ev);
            }
            let force = (ev.shaft_torques[j] - self.wheelset_inertia * wheel_accel) / (2.0 * r);
            ev.wheels[j] = WheelContact {
                creepage: 0.0,
                force,
                friction_power: 0.0,
            };
            ev.tractive_effort += 2.0 * force;
        }
        ev.acceleration = accel;
    }

    /// Inertia at the wheelset of a rigid drive, J_w + η·i²·J_m, kg·m².
    fn rigid_inertia(&self, efficiency: f64) -> f64 {
        let i = self.gear.ratio;
        self.wheelset_inertia + efficiency * i * i * self.motor_inertia
    }

    /// Shaft torque of rigid drive j at wheelset acceleration ω̇_w: T = i·η·(M_e − J_m·i·ω̇_w);
    /// records it and returns the gear loss T_in·ω_m − T·ω_w, W.
    fn rigid_shaft(&self, j: usize, efficiency: f64, wheel_accel: f64, ev: &mut Evaluation) -> f64 {
        let i = self.gear.ratio;
        let t_in = ev.torques[j] - self.motor_inertia * i * wheel_accel;
        ev.shaft_torques[j] = i * efficiency * t_in;
        t_in * ev.motor_speeds[j] - ev.shaft_torques[j] * ev.wheel_speeds[j]
    }

    /// k(I_sz) of both field pairs, reusing the last result when the field currents are bit-identical.
    fn field_k(&self, currents: &Currents) -> [f64; 2] {
        if let Some((field, k)) = self.field_k_memo.get() {
            if field.map(f64::to_bits) == currents.field.map(f64::to_bits) {
                return k;
            }
        }
        let k = circuit::field_k(&self.circuit, currents);
        self.field_k_memo.set(Some((currents.field, k)));
        k
    }

    /// Contact of wheelset j at (v, ω), reusing the last result when both are bit-identical.
    fn wheel_contact(&self, adhesion: &WheelOnRail, j: usize, v: f64, omega: f64) -> WheelContact {
        if let Some((v0, w0, contact)) = self.contact_memo[j].get() {
            if v0.to_bits() == v.to_bits() && w0.to_bits() == omega.to_bits() {
                return contact;
            }
        }
        let contact = adhesion.contact(v, omega);
        self.contact_memo[j].set(Some((v, omega, contact)));
        contact
    }

    /// Gear efficiency seen by a rigid drive: η while the motor drives, 1/η when driven back.
    fn effective_efficiency(&self, motor_torque: f64, motor_speed: f64) -> f64 {
        if motor_torque * motor_speed >= 0.0 {
            self.gear.efficiency
        } else {
            1.0 / self.gear.efficiency
        }
    }
}

impl OdeSystem for Model {
    fn dimension(&self) -> usize {
        self.layout.len()
    }

    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
        self.evaluate(y, dy);
    }

    /// The energy accounts (and the chainage without a drawbar) are last and feed back into nothing.
    fn quadrature_count(&self) -> usize {
        self.layout.quadratures()
    }

    /// Nothing depends on time explicitly: controller changes are events between integrations.
    fn is_autonomous(&self) -> bool {
        true
    }
}
