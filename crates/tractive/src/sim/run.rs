//! Running a scenario: integrate between controller events, act on each event, record.

use super::layout::EnergyTerm;
use super::model::{BuildError, Model};
use super::recording::Recording;
use super::signals::record_row;
use super::solver::{
    EventFunctions, Integrator, OutputClock, SolverError, SolverOptions, SolverStats, StopReason,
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
    /// The final state and its layout names.
    pub final_state: Vec<f64>,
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

/// Discrete state of the run between events.
struct RunState {
    controller: ControllerState,
    notching: bool,
    last_notch: f64,
    switching_losses: f64,
    events: Vec<LoggedEvent>,
}

/// Run a scenario; `progress` receives the simulated time now and then.
pub fn simulate(
    scenario: &Scenario,
    progress: &mut dyn FnMut(f64),
) -> Result<Simulation, SimError> {
    let mut model = Model::from_scenario(scenario)?;
    let table = PositionTable::from_scenario(&scenario.circuit);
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
    let mut y = model.initial_state(scenario.track.start_m);
    let y0_stored = model.stored_energy(&y);
    let mut t = 0.0;
    let mut run = RunState {
        controller: ControllerState::default(),
        notching: automatic,
        last_notch: 0.0,
        switching_losses: 0.0,
        events: Vec::new(),
    };
    let first = if automatic {
        table.next_notch(ControllerState::default(), auto.field_weakening)
    } else {
        Some(schedule.state_at(0.0))
    };
    if let Some(state) = first {
        change_controller(
            &mut model,
            &table,
            &mut run,
            &mut y,
            t,
            state,
            EventKind::Notch,
        );
    }

    let mut recording = Recording::default();
    let mut samples: Vec<(f64, Vec<f64>)> = Vec::new();
    let mut scratch = vec![0.0; model.layout.len()];
    let mut row = Vec::new();
    let l = model.layout.clone();
    loop {
        let dwell_end = run.last_notch + auto.min_dwell_s;
        let mut t_stop = sim.duration_s;
        if !automatic {
            if let Some(tc) = schedule.next_change_after(t) {
                t_stop = t_stop.min(tc);
            }
        }
        let closed = model.setting.is_some();
        let events = RunEvents {
            current: [l.currents[0], l.currents[1]],
            speed: l.speed,
            position: l.position,
            overload: closed.then_some(scenario.control.overload_current_a),
            notch_below: run.notching.then_some((auto.notching_current_a, dwell_end)),
            target_speed: run.notching.then_some(auto.target_speed_kmh / 3.6),
            boundary: model.track.boundary_after(model.segment),
        };
        let stop = integrator.integrate(
            &mut model,
            &events,
            &mut t,
            &mut y,
            t_stop,
            &mut |ts, ys| {
                samples.push((ts, ys.to_vec()));
                progress(ts);
            },
            &mut clock,
        )?;
        for (ts, ys) in samples.drain(..) {
            record_row(
                &model,
                &table,
                run.controller,
                ts,
                &ys,
                &mut scratch,
                &mut row,
            );
            recording.push_row(&mut row);
        }
        match stop {
            StopReason::ReachedStop => {
                if t >= sim.duration_s {
                    break;
                }
                if !automatic {
                    let state = schedule.state_at(t);
                    if state != run.controller {
                        change_controller(
                            &mut model,
                            &table,
                            &mut run,
                            &mut y,
                            t,
                            state,
                            EventKind::Notch,
                        );
                    }
                } else if run.notching && t >= dwell_end {
                    let current = y[l.currents[0]].abs().max(y[l.currents[1]].abs());
                    if current < auto.notching_current_a {
                        notch_up(
                            &mut model,
                            &table,
                            &mut run,
                            &mut y,
                            t,
                            auto.field_weakening,
                        );
                    }
                }
            }
            StopReason::Event { index } => match index {
                EVENT_OVERLOAD => {
                    run.notching = false;
                    change_controller(
                        &mut model,
                        &table,
                        &mut run,
                        &mut y,
                        t,
                        ControllerState::default(),
                        EventKind::OverloadTrip,
                    );
                }
                EVENT_NOTCH => notch_up(
                    &mut model,
                    &table,
                    &mut run,
                    &mut y,
                    t,
                    auto.field_weakening,
                ),
                EVENT_TARGET => {
                    run.notching = false;
                    log(&mut run, &model, &y, t, EventKind::TargetSpeed);
                }
                _ => {
                    model.segment += 1;
                    log(&mut run, &model, &y, t, EventKind::TrackSegment);
                }
            },
        }
    }
    progress(t);

    let e = |term| y[l.energy_index(term)];
    let energy = EnergyAccount {
        from_line: e(EnergyTerm::Line),
        circuit_losses: e(EnergyTerm::CircuitLoss),
        starting_resistor_losses: e(EnergyTerm::StartingLoss),
        switching_losses: run.switching_losses,
        creep_losses: e(EnergyTerm::CreepLoss),
        gear_losses: e(EnergyTerm::GearLoss),
        damping_losses: e(EnergyTerm::DampingLoss),
        running_resistance_work: e(EnergyTerm::RunningWork),
        gradient_work: e(EnergyTerm::GradientWork),
        curve_resistance_work: e(EnergyTerm::CurveWork),
        stored: model.stored_energy(&y) - y0_stored,
    };
    Ok(Simulation {
        recording,
        events: run.events,
        energy,
        stats: integrator.stats(),
        final_state: y,
    })
}

/// Move the automatic controller one notch up, or stop notching at the top.
fn notch_up(
    model: &mut Model,
    table: &PositionTable,
    run: &mut RunState,
    y: &mut [f64],
    t: f64,
    field_weakening: bool,
) {
    match table.next_notch(run.controller, field_weakening) {
        Some(next) => change_controller(model, table, run, y, t, next, EventKind::Notch),
        None => run.notching = false,
    }
}

/// Change the circuit: map the currents (flux-conserving), book the magnetic energy lost at the switch.
fn change_controller(
    model: &mut Model,
    table: &PositionTable,
    run: &mut RunState,
    y: &mut [f64],
    t: f64,
    state: ControllerState,
    kind: EventKind,
) {
    let to = table.setting(state);
    let before = model.currents(y);
    let energy_before = circuit::magnetic_energy(&model.circuit, model.setting.as_ref(), &before);
    let after = circuit::map_currents(&model.circuit, model.setting.as_ref(), to.as_ref(), &before);
    let energy_after = circuit::magnetic_energy(&model.circuit, to.as_ref(), &after);
    run.switching_losses += energy_before - energy_after;
    model.set_currents(y, &after);
    model.setting = to;
    run.controller = state;
    run.last_notch = t;
    log(run, model, y, t, kind);
}

fn log(run: &mut RunState, model: &Model, y: &[f64], t: f64, kind: EventKind) {
    run.events.push(LoggedEvent {
        t,
        kind,
        controller: run.controller,
        current: model.currents(y).armature[0],
    });
}
