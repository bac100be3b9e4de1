//! The longitudinal electromechanical model as one ODE: the traction circuit (paper eq. 2.1–2.6),
//! the drives (eq. 2.7 with M_ob from the drive), the wheelsets with their creep forces, the
//! locomotive and the trailing load, plus energy quadratures for the balance.

use super::layout::{EnergyTerm, StateLayout};
use super::solver::OdeSystem;
use crate::contact::tangential::polach::PolachParams;
use crate::drive::{Gear, Torsion};
use crate::electric::circuit::{self, CircuitParams, CircuitSetting, Currents, MotorWindings};
use crate::electric::magnetisation::{Magnetisation, MagnetisationError};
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
        let magnetisation =
            Magnetisation::from_table(&m.magnetisation.current_a, &m.magnetisation.k_vs_per_rad)?;
        let circuit = CircuitParams {
            windings: MotorWindings {
                armature_resistance: m.armature_resistance_ohm,
                field_resistance: m.field_resistance_ohm,
                armature_inductance: m.armature_inductance_h,
                field_inductance: m.field_inductance_h,
            },
            fixed_resistance: s.circuit.fixed_resistance_ohm,
            line_voltage: s.line.voltage_v,
            supply_resistance: s.line.supply_resistance_ohm,
            magnetisation,
        };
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
        let r = self.wheel_radius;
        let i_gear = self.gear.ratio;
        let v = y[l.speed];
        let raw = self.currents(y);
        let currents = self.setting.as_ref().map_or(raw, |s| raw.effective(s));
        let k = self.field_k(&currents);
        let torques = circuit::torques_with_field_k(&currents, k);
        let mut ev = Evaluation {
            currents,
            torques,
            ..Evaluation::default()
        };
        for j in 0..4 {
            ev.wheel_speeds[j] = l.wheel_speed.map_or(v / r, |w| y[w[j]]);
            ev.motor_speeds[j] = l
                .motor_speed
                .map_or(i_gear * ev.wheel_speeds[j], |m| y[m[j]]);
        }

        // Circuit (eq. 2.1–2.6) and its energy flows.
        let c = l.currents;
        let mut circuit_loss = 0.0;
        let mut starting_loss = 0.0;
        let mut line_power = 0.0;
        match &self.setting {
            Some(setting) => {
                let d = circuit::derivatives_with_field_k(
                    &self.circuit,
                    setting,
                    &currents,
                    k,
                    &ev.motor_speeds,
                );
                dy[c[0]] = d.armature[0];
                dy[c[1]] = d.armature[1];
                dy[c[2]] = d.field[0];
                dy[c[3]] = d.field[1];
                let heat = circuit::dissipation(&self.circuit, setting, &currents);
                ev.line_current = circuit::line_current(Some(setting), &currents);
                line_power = self.circuit.line_voltage * ev.line_current;
                circuit_loss = heat.supply + heat.resistive;
                let branch_sq = match setting.grouping {
                    circuit::Grouping::Series => currents.armature[0].powi(2),
                    circuit::Grouping::SeriesParallel => {
                        currents.armature[0].powi(2) + currents.armature[1].powi(2)
                    }
                };
                starting_loss = setting.starting_resistance * branch_sq;
            }
            None => c.iter().for_each(|&k| dy[k] = 0.0),
        }

        // Drives and wheelsets (eq. 2.7 with M_ob from the drive).
        let mut gear_loss = 0.0;
        let mut damping_loss = 0.0;
        let mut ideal_drive_force = 0.0;
        let mut ideal_equivalent_mass = 0.0;
        let mut motor_reaction = [0.0; 4];
        for j in 0..4 {
            let (wm, ww, me) = (ev.motor_speeds[j], ev.wheel_speeds[j], torques[j]);
            if let (Some(k), Some(tw), Some(ms)) = (self.torsion, l.twist, l.motor_speed) {
                let rate = wm / i_gear - ww;
                let ts = k.torque(y[tw[j]], rate);
                let t_in = self.gear.input_torque(ts, wm);
                dy[tw[j]] = rate;
                dy[ms[j]] = (me - t_in) / self.motor_inertia;
                ev.shaft_torques[j] = ts;
                gear_loss += self.gear.loss(ts, wm);
                damping_loss += k.damping * rate * rate;
                ideal_drive_force += ts / r;
                ideal_equivalent_mass += self.wheelset_inertia / (r * r);
            } else {
                let eta = self.effective_efficiency(me, wm);
                let inertia = self.wheelset_inertia + eta * i_gear * i_gear * self.motor_inertia;
                motor_reaction[j] = eta;
                ideal_drive_force += i_gear * eta * me / r;
                ideal_equivalent_mass += inertia / (r * r);
            }
        }

        // Resistance of what the locomotive carries, and the drawbar.
        let segment = self.track.segment(self.segment);
        let (gradient, curve) = track::gradient_and_curve_per_weight(&segment);
        let run = self.running_resistance.force(self.resisted_mass, v);
        let grad = self.resisted_mass * GRAVITY * gradient;
        let curv =
            self.resisted_mass * GRAVITY * curve * (v / crate::train::RESISTANCE_FADE_SPEED).tanh();
        let mut running_work = run * v;
        let mut gradient_work = grad * v;
        let mut curve_work = curv * v;
        ev.resistance = run + grad + curv;
        if let (Some(train), Some(xt), Some(vt)) = (self.train, l.train_position, l.train_speed) {
            let vt_val = y[vt];
            let f = drawbar_force(
                train.stiffness,
                train.damping,
                y[l.position] - y[xt],
                v - vt_val,
            );
            let t_run = self.running_resistance.force(train.mass, vt_val);
            let t_grad = train.mass * GRAVITY * gradient;
            let t_curv = train.mass
                * GRAVITY
                * curve
                * (vt_val / crate::train::RESISTANCE_FADE_SPEED).tanh();
            dy[xt] = vt_val;
            dy[vt] = (f - t_run - t_grad - t_curv) / train.inertial_mass;
            ev.drawbar_force = f;
            ev.resistance += t_run + t_grad + t_curv;
            running_work += t_run * vt_val;
            gradient_work += t_grad * vt_val;
            curve_work += t_curv * vt_val;
            damping_loss += train.damping * (v - vt_val).powi(2);
        }
        let loco_resistance = run + grad + curv + ev.drawbar_force;

        // Wheel–rail contact and the locomotive's motion.
        let mut creep_loss = 0.0;
        match (&self.adhesion, l.wheel_speed) {
            (Some(adhesion), Some(ws)) => {
                let mut effort = 0.0;
                for j in 0..4 {
                    let wheel = self.wheel_contact(adhesion, j, v, ev.wheel_speeds[j]);
                    let contact_torque = 2.0 * wheel.force * r;
                    dy[ws[j]] = if self.torsion.is_some() {
                        (ev.shaft_torques[j] - contact_torque) / self.wheelset_inertia
                    } else {
                        let eta = motor_reaction[j];
                        let inertia =
                            self.wheelset_inertia + eta * i_gear * i_gear * self.motor_inertia;
                        let accel = (i_gear * eta * torques[j] - contact_torque) / inertia;
                        let t_in = torques[j] - self.motor_inertia * i_gear * accel;
                        ev.shaft_torques[j] = i_gear * eta * t_in;
                        gear_loss +=
                            t_in * ev.motor_speeds[j] - ev.shaft_torques[j] * ev.wheel_speeds[j];
                        accel
                    };
                    ev.wheels[j] = wheel;
                    effort += 2.0 * wheel.force;
                    creep_loss += 2.0 * wheel.friction_power;
                }
                ev.tractive_effort = effort;
                ev.acceleration = (effort - loco_resistance) / self.inertial_mass;
            }
            _ => {
                let accel = (ideal_drive_force - loco_resistance)
                    / (self.inertial_mass + ideal_equivalent_mass);
                let wheel_accel = accel / r;
                for j in 0..4 {
                    if self.torsion.is_none() {
                        let eta = motor_reaction[j];
                        let t_in = torques[j] - self.motor_inertia * i_gear * wheel_accel;
                        ev.shaft_torques[j] = i_gear * eta * t_in;
                        gear_loss +=
                            t_in * ev.motor_speeds[j] - ev.shaft_torques[j] * ev.wheel_speeds[j];
                    }
                    let force =
                        (ev.shaft_torques[j] - self.wheelset_inertia * wheel_accel) / (2.0 * r);
                    ev.wheels[j] = WheelContact {
                        creepage: 0.0,
                        force,
                        friction_power: 0.0,
                    };
                    ev.tractive_effort += 2.0 * force;
                }
                ev.acceleration = accel;
            }
        }
        dy[l.position] = v;
        dy[l.speed] = ev.acceleration;

        let rates = [
            line_power,
            circuit_loss,
            starting_loss,
            creep_loss,
            gear_loss,
            damping_loss,
            running_work,
            gradient_work,
            curve_work,
        ];
        for (term, rate) in EnergyTerm::ALL.iter().zip(rates) {
            dy[l.energy_index(*term)] = rate;
        }
        ev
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

    /// The energy accounts are the last states and feed back into nothing.
    fn quadrature_count(&self) -> usize {
        EnergyTerm::ALL.len()
    }

    /// Nothing depends on time explicitly: controller changes are events between integrations.
    fn is_autonomous(&self) -> bool {
        true
    }
}
