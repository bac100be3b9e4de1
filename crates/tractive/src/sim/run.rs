//! Running a scenario: integrate between controller events, act on each event, record.

use super::layout::EnergyTerm;
use super::model::{BuildError, Model};
use super::recording::Recording;
use super::signals::record_row;
use super::solver::{
    EventFunctions, Integrator, OutputClock, Solver, SolverError, SolverOptions, SolverStats,
    StopReason,
};
use crate::control::{ControllerState, PositionTable, Schedule};
use crate::electric::circuit;
use crate::scenario::{ControlMode, Scenario};

/// Why a run failed.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    #[error(transparent)]
    Build(#[from] BuildError),
    #[error("the solver failed: {0}")]
    Solver(#[from] SolverError),
}

/// What happened at a discrete instant of the run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EventKind {
    /// The controller moved (by schedule or automatic notching).
    Notch,
    /// The overload relay tripped: the controller dropped to off and stays there.
    OverloadTrip,
    /// The automatic start reached its target speed and stopped notching.
    TargetSpeed,
    /// The locomotive entered the next track segment.
    TrackSegment,
}

/// One logged event.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoggedEvent {
    pub t: f64,
    pub kind: EventKind,
    /// Controller state after the event.
    pub controller: ControllerState,
    /// Main current at the event, A.
    pub current: f64,
}

/// Energy accounts at the end of a run, J.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EnergyAccount {
    pub from_line: f64,
    pub circuit_losses: f64,
    pub starting_resistor_losses: f64,
    pub switching_losses: f64,
    pub creep_losses: f64,
    pub gear_losses: f64,
    pub damping_losses: f64,
    pub running_resistance_work: f64,
    pub gradient_work: f64,
    pub curve_resistance_work: f64,
    /// Kinetic (translating and rotating), spring and magnetic energy at the end minus at the start.
    pub stored: f64,
}

impl EnergyAccount {
    /// Energy from the line minus every way it went, relative to the energy from the line.
    pub fn relative_residual(&self) -> f64 {
        let spent = self.circuit_losses
            + self.switching_losses
            + self.creep_losses
            + self.gear_losses
            + self.damping_losses
            + self.running_resistance_work
            + self.gradient_work
            + self.curve_resistance_work
            + self.stored;
        (self.from_line - spent) / self.from_line.abs().max(f64::MIN_POSITIVE)
    }
}

/// The result of a run.
#[derive(Debug, Clone)]
pub struct Simulation {
    pub recording: Recording,
    pub events: Vec<LoggedEvent>,
    pub energy: EnergyAccount,
    pub stats: SolverStats,
}

/// Root functions of the run: overload, notching current, target speed, next track boundary.
struct RunEvents {
    current: [usize; 2],
    speed: usize,
    position: usize,
    overload: Option<f64>,
    /// Notch when the current is below the limit and the dwell has ended: g = min(I_n − I, t − t_dwell).
    notch_below: Option<(f64, f64)>,
    target_speed: Option<f64>,
    boundary: Option<f64>,
}

const EVENT_OVERLOAD: usize = 0;
const EVENT_NOTCH: usize = 1;
const EVENT_TARGET: usize = 2;
const EVENT_BOUNDARY: usize = 3;

impl EventFunctions for RunEvents {
    fn count(&self) -> usize {
        4
    }

    fn evaluate(&self, t: f64, y: &[f64], out: &mut [f64]) {
        let current = y[self.current[0]].abs().max(y[self.current[1]].abs());
        let inactive = -1.0;
        out[EVENT_OVERLOAD] = self.overload.map_or(inactive, |limit| current - limit);
        out[EVENT_NOTCH] = self.notch_below.map_or(inactive, |(limit, dwell_end)| {
            (limit - current).min(t - dwell_end)
        });
        out[EVENT_TARGET] = self
            .target_speed
            .map_or(inactive, |target| y[self.speed] - target);
        out[EVENT_BOUNDARY] = self.boundary.map_or(inactive, |x| y[self.position] - x);
    }
}

/// A run in progress: the model, its state and the discrete state between events.
struct Runner {
    model: Model,
    table: PositionTable,
    y: Vec<f64>,
    t: f64,
    controller: ControllerState,
    /// Whether the automatic start still notches up.
    notching: bool,
    last_notch: f64,
    switching_losses: f64,
    events: Vec<LoggedEvent>,
}

impl Runner {
    /// Change the circuit: map the currents (flux-conserving), book the magnetic energy lost at the switch.
    fn change_controller(&mut self, state: ControllerState, kind: EventKind) {
        let model = &mut self.model;
        let to = self.table.setting(state);
        let before = model.currents(&self.y);
        let energy_before =
            circuit::magnetic_energy(&model.circuit, model.setting.as_ref(), &before);
        let after =
            circuit::map_currents(&model.circuit, model.setting.as_ref(), to.as_ref(), &before);
        let energy_after = circuit::magnetic_energy(&model.circuit, to.as_ref(), &after);
        self.switching_losses += energy_before - energy_after;
        model.set_currents(&mut self.y, &after);
        model.setting = to;
        self.controller = state;
        self.last_notch = self.t;
        self.log(kind);
    }

    /// Move the automatic controller one notch up, or stop notching at the top.
    fn notch_up(&mut self, field_weakening: bool) {
        match self.table.next_notch(self.controller, field_weakening) {
            Some(next) => self.change_controller(next, EventKind::Notch),
            None => self.notching = false,
        }
    }

    fn log(&mut self, kind: EventKind) {
        self.events.push(LoggedEvent {
            t: self.t,
            kind,
            controller: self.controller,
            current: self.model.currents(&self.y).armature[0],
        });
    }

    /// The energy accounts at the end, with the stored energy counted from `stored_at_start`.
    fn energy(&self, stored_at_start: f64) -> EnergyAccount {
        let l = &self.model.layout;
        let e = |term| self.y[l.energy_index(term)];
        EnergyAccount {
            from_line: e(EnergyTerm::Line),
            circuit_losses: e(EnergyTerm::CircuitLoss),
            starting_resistor_losses: e(EnergyTerm::StartingLoss),
            switching_losses: self.switching_losses,
            creep_losses: e(EnergyTerm::CreepLoss),
            gear_losses: e(EnergyTerm::GearLoss),
            damping_losses: e(EnergyTerm::DampingLoss),
            running_resistance_work: e(EnergyTerm::RunningWork),
            gradient_work: e(EnergyTerm::GradientWork),
            curve_resistance_work: e(EnergyTerm::CurveWork),
            stored: self.model.stored_energy(&self.y) - stored_at_start,
        }
    }
}

/// Run a scenario; `progress` receives the simulated time now and then.
pub fn simulate(
    scenario: &Scenario,
    progress: &mut dyn FnMut(f64),
) -> Result<Simulation, SimError> {
    let model = Model::from_scenario(scenario)?;
    let schedule = Schedule::from_scenario(&scenario.control.schedule);
    let automatic = scenario.control.mode == ControlMode::Automatic;
    let auto = &scenario.control.automatic;
    let sim = &scenario.simulation;
    let options = SolverOptions {
        relative_tolerance: sim.relative_tolerance,
        absolute_tolerance: sim.absolute_tolerance,
        max_step: Some(sim.max_step_s),
        ..SolverOptions::default()
    };
    let mut integrator = Integrator::new(model.layout.len(), options)?;
    let mut clock = OutputClock::new(sim.output_interval_s)?;
    let y = model.initial_state(scenario.track.start_m);
    let stored_at_start = model.stored_energy(&y);
    let l = model.layout.clone();
    let mut run = Runner {
        model,
        table: PositionTable::from_scenario(&scenario.circuit),
        y,
        t: 0.0,
        controller: ControllerState::default(),
        notching: automatic,
        last_notch: 0.0,
        switching_losses: 0.0,
        events: Vec::new(),
    };
    let first = if automatic {
        run.table
            .next_notch(ControllerState::default(), auto.field_weakening)
    } else {
        Some(schedule.state_at(0.0))
    };
    if let Some(state) = first {
        run.change_controller(state, EventKind::Notch);
    }

    let mut recording = Recording::default();
    let mut samples: Vec<(f64, Vec<f64>)> = Vec::new();
    let mut scratch = vec![0.0; l.len()];
    let mut row = Vec::new();
    loop {
        let t_stop = match schedule.next_change_after(run.t) {
            Some(change) if !automatic => change.min(sim.duration_s),
            _ => sim.duration_s,
        };
        let events = RunEvents {
            current: [l.currents[0], l.currents[1]],
            speed: l.speed,
            position: l.position,
            overload: run
                .model
                .setting
                .is_some()
                .then_some(scenario.control.overload_current_a),
            notch_below: run
                .notching
                .then_some((auto.notching_current_a, run.last_notch + auto.min_dwell_s)),
            target_speed: run.notching.then_some(auto.target_speed_kmh / 3.6),
            boundary: run.model.track.boundary_after(run.model.segment),
        };
        let stop = integrator.integrate(
            &mut run.model,
            &events,
            &mut run.t,
            &mut run.y,
            t_stop,
            &mut |ts: f64, ys: &[f64]| {
                samples.push((ts, ys.to_vec()));
                progress(ts);
            },
            &mut clock,
        )?;
        for (ts, ys) in samples.drain(..) {
            record_row(
                &run.model,
                &run.table,
                run.controller,
                ts,
                &ys,
                &mut scratch,
                &mut row,
            );
            recording.push_row(&mut row);
        }
        match stop {
            StopReason::ReachedStop if run.t >= sim.duration_s => break,
            StopReason::ReachedStop => {
                let state = schedule.state_at(run.t);
                if state != run.controller {
                    run.change_controller(state, EventKind::Notch);
                }
            }
            StopReason::Event {
                index: EVENT_OVERLOAD,
            } => {
                run.notching = false;
                run.change_controller(ControllerState::default(), EventKind::OverloadTrip);
            }
            StopReason::Event { index: EVENT_NOTCH } => run.notch_up(auto.field_weakening),
            StopReason::Event {
                index: EVENT_TARGET,
            } => {
                run.notching = false;
                run.log(EventKind::TargetSpeed);
            }
            StopReason::Event { .. } => {
                run.model.segment += 1;
                run.log(EventKind::TrackSegment);
            }
        }
    }
    progress(run.t);
    Ok(Simulation {
        recording,
        energy: run.energy(stored_at_start),
        events: run.events,
        stats: integrator.stats(),
    })
}
