//! Running a scenario: integrate between events, let the controller act on each, record.

use super::components::multibody::ContactWatch;
use super::findings::Findings;
use super::ledger::EnergyTerm;
use super::recorder::{Recorder, Streaming};
use super::recording::Recording;
use super::signals::{Signal, SignalSet};
use super::sink::RowSink;
use super::solver::{
    EventFunctions, Integrator, JacobianReuse, OutputClock, Solver, SolverError, SolverOptions,
    SolverStats, StopReason,
};
use super::system::{BuildError, Probe, System};
use super::tracker::Tracked;
use crate::control::{self, ControlEvent, Controller, ControllerState, Decision, Measured};
use crate::scenario::{BeyondEnd, Scenario, ScenarioError, SolverChoice, VehicleModel};

/// Why a run failed.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    #[error(transparent)]
    Invalid(#[from] ScenarioError),
    #[error(transparent)]
    Build(#[from] BuildError),
    /// The solver could not start (its options or the system's structure); a failure during
    /// the run stops it instead, with its results so far ([`Simulation::solver_stop`]).
    #[error("the solver failed: {0}")]
    Solver(#[from] SolverError),
    /// The sink of the time series failed (e.g. a full disk).
    #[error("cannot write the time series: {0}")]
    Output(#[source] std::io::Error),
}

impl SimError {
    /// Whether the scenario itself is unusable (refused, or no vehicle can be built from it).
    pub fn is_bad_input(&self) -> bool {
        matches!(self, SimError::Invalid(_))
            || matches!(self, SimError::Build(b) if !matches!(b, BuildError::Assembly(_)))
    }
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
    /// The locomotive passed a point where the gradient or curvature changes.
    TrackSegment,
    /// The locomotive passed the end of the track data; the run goes on along the last segment
    /// or stops there, as `track.beyond_end` says.
    EndOfTrack,
}

impl EventKind {
    /// The event's name, as `events.csv` writes it: `notch`, `overload_trip`, `target_speed`,
    /// `track_segment` or `end_of_track`.
    pub fn as_str(self) -> &'static str {
        match self {
            EventKind::Notch => "notch",
            EventKind::OverloadTrip => "overload_trip",
            EventKind::TargetSpeed => "target_speed",
            EventKind::TrackSegment => "track_segment",
            EventKind::EndOfTrack => "end_of_track",
        }
    }
}

impl From<ControlEvent> for EventKind {
    fn from(e: ControlEvent) -> EventKind {
        match e {
            ControlEvent::Notch => EventKind::Notch,
            ControlEvent::OverloadTrip => EventKind::OverloadTrip,
            ControlEvent::TargetSpeed => EventKind::TargetSpeed,
        }
    }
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
    /// Work of the force holding a vehicle without motors at its speed.
    pub holding_work: f64,
    /// Work of the rails on the wheelsets as their irregularities move under them.
    pub track_work: f64,
    /// Kinetic (translating and rotating), spring and magnetic energy at the end minus at the start.
    pub stored: f64,
}

impl EnergyAccount {
    /// Energy put in (from the line, by the holding force, by the moving rails) minus every way
    /// it went, relative to the energy put in.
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
        let put_in = self.from_line + self.holding_work + self.track_work;
        (put_in - spent) / put_in.abs().max(f64::MIN_POSITIVE)
    }

    /// The account of a ledger term, J.
    pub fn term(&self, term: EnergyTerm) -> f64 {
        match term {
            EnergyTerm::Line => self.from_line,
            EnergyTerm::CircuitLoss => self.circuit_losses,
            EnergyTerm::StartingLoss => self.starting_resistor_losses,
            EnergyTerm::CreepLoss => self.creep_losses,
            EnergyTerm::GearLoss => self.gear_losses,
            EnergyTerm::DampingLoss => self.damping_losses,
            EnergyTerm::RunningWork => self.running_resistance_work,
            EnergyTerm::GradientWork => self.gradient_work,
            EnergyTerm::CurveWork => self.curve_resistance_work,
            EnergyTerm::HoldingWork => self.holding_work,
            EnergyTerm::TrackWork => self.track_work,
        }
    }

    /// The largest magnitude of any account, the stored energy included, J: the scale of the run.
    pub fn magnitude(&self) -> f64 {
        EnergyTerm::ALL
            .into_iter()
            .map(|t| self.term(t).abs())
            .chain([self.switching_losses.abs(), self.stored.abs()])
            .fold(0.0, f64::max)
    }
}

/// The result of a run; `S` is where the time series went (in memory by default).
#[derive(Debug, Clone)]
pub struct Simulation<S = Recording> {
    /// The sink that received every output row.
    pub recording: S,
    /// Number of output rows handed to the sink.
    pub output_rows: usize,
    /// Time the run ended, s: `simulation.duration_s`, or earlier when it stopped at the end of
    /// the track, at a derailment or where the solver failed.
    pub end_time: f64,
    /// The solver's failure that stopped the run at `end_time`, if one did (step-size underflow,
    /// `simulation.max_steps` used up, a non-finite state): named in the findings' problems.
    pub solver_stop: Option<SolverError>,
    /// What the run found about itself at its end.
    pub findings: Findings,
    pub events: Vec<LoggedEvent>,
    pub energy: EnergyAccount,
    pub stats: SolverStats,
    /// Peaks and milestones over every accepted step and event.
    pub tracked: Tracked,
    /// Chainage at the start, m.
    pub start_position: f64,
    /// The watched values at the end of the run.
    pub end: Measured,
    /// Controller state at the end.
    pub final_controller: ControllerState,
    /// Time at each controller position 0..=last, s ([`super::dwell`]).
    pub time_at_position_s: Vec<f64>,
    /// Balancing speed at the running notch on the ruling gradient, km/h; `None` when there is
    /// none below 400 km/h ([`super::running_limits`]).
    pub balancing_speed_kmh: Option<f64>,
    /// Top speed the motors allow, km/h; `None` for a vehicle without motors.
    pub motor_top_speed_kmh: Option<f64>,
    /// Mass of the locomotive and its trailing load, t.
    pub gross_mass_t: f64,
}

/// A track point the next integration watches.
#[derive(Debug, Clone, Copy, PartialEq)]
enum TrackWatch {
    /// Gradient or curvature changes at this chainage, m.
    Jump(f64),
    /// The track data end at this chainage, m.
    End(f64),
}

impl TrackWatch {
    fn chainage(self) -> f64 {
        match self {
            TrackWatch::Jump(x) | TrackWatch::End(x) => x,
        }
    }
}

/// Event functions of one integration: the controller's, then the track's (x − x_k), then,
/// for wheelsets that move sideways, the derailment watch (−margin to the contact table's edge).
struct RunEvents<'a> {
    controller: &'a dyn Controller,
    probe: Probe,
    track: &'a [TrackWatch],
    contact: Option<&'a ContactWatch>,
}

impl EventFunctions for RunEvents<'_> {
    fn count(&self) -> usize {
        self.controller.event_count() + self.track.len() + usize::from(self.contact.is_some())
    }

    fn evaluate(&self, t: f64, y: &[f64], out: &mut [f64]) {
        let m = self.probe.measure(y);
        let (control, rest) = out.split_at_mut(self.controller.event_count());
        self.controller.event_functions(t, &m, control);
        let (track, contact) = rest.split_at_mut(self.track.len());
        for (g, w) in track.iter_mut().zip(self.track) {
            *g = m.position - w.chainage();
        }
        if let (Some(watch), Some(g)) = (self.contact, contact.first_mut()) {
            *g = -watch.margin(y).0;
        }
    }
}

/// The controller's recorded signals: position, field step, grouping, starting resistance.
fn controller_signals() -> [Signal; 4] {
    [
        Signal::new(
            "position",
            "-",
            "controller position (0 = off; 1-28 series, 29-43 series-parallel for the EU07)",
        ),
        Signal::new("field_step", "-", "field-weakening step (0 = full field)"),
        Signal::new(
            "grouping",
            "-",
            "motor grouping: 0 off, 1 series, 2 series-parallel",
        ),
        Signal::new("R_D", "Ω", "starting resistance in each branch"),
    ]
}

/// Every column of the time series a scenario records, in order; the controller's only for
/// a vehicle with motors.
pub fn recorded_signals(system: &mut System, set: SignalSet) -> Vec<Signal> {
    if set == SignalSet::SummaryOnly {
        return Vec::new();
    }
    let mut signals = vec![Signal::new("t", "s", "time")];
    if system.has_motors() {
        signals.extend(controller_signals());
    }
    signals.extend(system.signals(set));
    signals
}

/// A run in progress, handing its rows to `S`.
struct Runner<S> {
    system: System,
    controller: Box<dyn Controller>,
    y: Vec<f64>,
    t: f64,
    switching_losses: f64,
    events: Vec<LoggedEvent>,
    recorder: Recorder<S>,
    findings: Findings,
}

impl<S: RowSink> Runner<S> {
    /// Carry out a decision of the controller at the current point and log it.
    fn apply(&mut self, decision: Option<Decision>) {
        let Some(decision) = decision else {
            return;
        };
        if decision.switched {
            let to = self.controller.setting();
            self.switching_losses += self.system.switch_circuit(&mut self.y, to);
        }
        self.log(decision.event.into());
        self.observe_now();
    }

    fn log(&mut self, kind: EventKind) {
        self.events.push(LoggedEvent {
            t: self.t,
            kind,
            controller: self.controller.state(),
            current: self.system.probe().main_armature(&self.y),
        });
    }

    /// Track the summary figures at the current point.
    fn observe_now(&mut self) {
        self.system.observe(self.t, &self.y);
    }

    /// Log that the vehicle passed the end of the track data at `end_m`; whether the run goes on.
    fn end_of_track(&mut self, end_m: f64, beyond: BeyondEnd) -> bool {
        self.log(EventKind::EndOfTrack);
        let at = format!(
            "the vehicle passed the end of the track data at {end_m} m at t = {:.3} s",
            self.t
        );
        self.findings.warnings.push(match beyond {
            BeyondEnd::Continue => format!("{at}; the last segment was continued"),
            BeyondEnd::Stop => {
                format!("{at}; the run stopped there (track.beyond_end = \"stop\")")
            }
        });
        beyond == BeyondEnd::Continue
    }

    /// The track points ahead of the vehicle.
    /// A wheelset reached the bound of the lateral range its contact carries: the run stops
    /// there, and says why.
    fn derailed(&mut self, watch: &ContactWatch) {
        let (_, bound) = watch.margin(&self.y);
        let x = self.system.probe().measure(&self.y).position;
        let (wheelset, at_mm) = (bound.wheelset, bound.lateral.abs() * 1e3);
        let when = format!("at t = {:.2} s, chainage {x:.1} m", self.t);
        self.findings.problems.push(format!(
            "wheelset {wheelset} reached the edge of its contact table ({at_mm:.1} mm from its \
             rails' centre, vehicle.multibody.contact_range_mm) {when}: flange climbing or \
             derailment; the run stopped there, and its results end at that point"
        ));
    }

    /// The solver failed during the run: it stops at its last accepted point, and says why;
    /// the failure is returned for [`Simulation::solver_stop`].
    fn solver_failed(&mut self, failure: SolverError) -> SolverError {
        let x = self.system.probe().measure(&self.y).position;
        let when = format!("at t = {:.3} s, chainage {x:.1} m", self.t);
        self.findings.problems.push(match failure {
            SolverError::TooManySteps { max_steps, .. } => format!(
                "the run needed more than simulation.max_steps = {max_steps} solver steps and \
                 stopped {when}, and its results end there (raise simulation.max_steps, or \
                 simulation.max_step_s if the steps were short for want of it)"
            ),
            ref other => format!(
                "the solver failed {when} ({other}); the run stopped there, and its results \
                 end at that point"
            ),
        });
        failure
    }

    fn track_watch(&self) -> Vec<TrackWatch> {
        let x = self.system.probe().measure(&self.y).position;
        let track = self.system.track();
        let mut watch: Vec<TrackWatch> = track
            .next_jump_after(x)
            .map(TrackWatch::Jump)
            .into_iter()
            .collect();
        if x < track.end_m() {
            watch.push(TrackWatch::End(track.end_m()));
        }
        watch
    }

    /// The energy accounts at the end, with the stored energy counted from `stored_at_start`.
    fn energy(&mut self, stored_at_start: f64) -> EnergyAccount {
        let y = &self.y;
        let e = |term| self.system.energy(y, term);
        let account = EnergyAccount {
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
            holding_work: e(EnergyTerm::HoldingWork),
            track_work: e(EnergyTerm::TrackWork),
            stored: 0.0,
        };
        let y = self.y.clone();
        EnergyAccount {
            stored: self.system.stored_energy(&y) - stored_at_start,
            ..account
        }
    }
}

/// Run a scenario, keeping the time series in memory; `progress` receives the simulated time
/// now and then.
pub fn simulate(
    scenario: &Scenario,
    progress: &mut dyn FnMut(f64),
) -> Result<Simulation, SimError> {
    simulate_into(scenario, Recording::default(), progress)
}

/// Run a scenario, handing each output row to `sink` as soon as it is recorded; `progress`
/// receives the simulated time now and then.
pub fn simulate_into<S: RowSink>(
    scenario: &Scenario,
    sink: S,
    progress: &mut dyn FnMut(f64),
) -> Result<Simulation<S>, SimError> {
    scenario.validate()?;
    let system = System::from_scenario(scenario)?;
    let sim = &scenario.simulation;
    let options = SolverOptions {
        relative_tolerance: sim.relative_tolerance,
        absolute_tolerance: sim.absolute_tolerance,
        max_step: Some(sim.max_step_s),
        max_steps: sim.max_steps,
        // The multibody vehicle's Jacobian is a dense block over some 80 coupled states, a
        // hundred right-hand sides when taken by differences: kept longer, it halves the run.
        jacobian_reuse: match scenario.vehicle.model {
            VehicleModel::Longitudinal => JacobianReuse::Eager,
            VehicleModel::Multibody => JacobianReuse::Lazy,
        },
        ..SolverOptions::default()
    };
    let n = system.layout().len();
    match sim.solver {
        SolverChoice::Ros34pw2 => {
            let integrator = Integrator::new(n, options)?;
            run_with(scenario, system, integrator, sink, progress)
        }
        #[cfg(feature = "diffsol")]
        SolverChoice::Bdf => {
            let options = SolverOptions {
                max_step: None,
                ..options
            };
            let integrator = super::solver::DiffsolBdf::new(n, options)?;
            run_with(scenario, system, integrator, sink, progress)
        }
        #[cfg(not(feature = "diffsol"))]
        SolverChoice::Bdf => unreachable!("validation refuses the BDF solver in this build"),
    }
}

/// The run of a validated scenario on its assembled system with the given solver.
fn run_with<S: RowSink, V: Solver>(
    scenario: &Scenario,
    mut system: System,
    mut integrator: V,
    mut sink: S,
    progress: &mut dyn FnMut(f64),
) -> Result<Simulation<S>, SimError> {
    let sim = &scenario.simulation;
    let mut clock = OutputClock::new(sim.output_interval_s)?;
    let y = system.initial_state();
    let stored_at_start = system.stored_energy(&y);
    let start_position = system.probe().measure(&y).position;
    let set = sim.signals;
    let signals = recorded_signals(&mut system, set);
    if set != SignalSet::SummaryOnly {
        sink.columns(&signals).map_err(SimError::Output)?;
    }
    let recorder = Recorder::new(set, sink, y.len());
    let mut run = Runner {
        system,
        controller: control::from_scenario(scenario),
        y,
        t: 0.0,
        switching_losses: 0.0,
        events: Vec::new(),
        recorder,
        findings: Findings::default(),
    };
    let first = run.controller.start();
    run.apply(first);
    run.observe_now();
    let mut twin = run.system.clone();
    let mut solver_stop = None;

    loop {
        let t_stop = run
            .controller
            .next_time(run.t)
            .map_or(sim.duration_s, |t| t.min(sim.duration_s));
        run.controller.watch(run.t);
        let x = run.system.probe().measure(&run.y).position;
        run.system.enter_stretch_at(x);
        let track = run.track_watch();
        let used = integrator.stats().steps + integrator.stats().rejected_steps;
        let budget = sim.max_steps.saturating_sub(used);
        if budget == 0 {
            solver_stop = Some(run.solver_failed(SolverError::TooManySteps {
                t: run.t,
                max_steps: sim.max_steps,
            }));
            break;
        }
        integrator.set_max_steps(budget);
        twin.hold_inputs_of(&run.system);
        let contact = run.system.contact_watch().cloned();
        let stop = {
            let events = RunEvents {
                controller: run.controller.as_ref(),
                probe: run.system.probe(),
                track: &track,
                contact: contact.as_ref(),
            };
            let mut streaming = Streaming {
                recorder: &mut run.recorder,
                twin: &mut twin,
                controller: run.controller.as_ref(),
                progress: &mut *progress,
            };
            integrator.integrate(
                &mut run.system,
                &events,
                &mut run.t,
                &mut run.y,
                t_stop,
                &mut streaming,
                &mut clock,
            )
        };
        if let Some(e) = run.recorder.failure.take() {
            return Err(SimError::Output(e));
        }
        let stop = match stop {
            Err(e) if e.is_during_run() => {
                let e = match e {
                    SolverError::TooManySteps { t, .. } => SolverError::TooManySteps {
                        t,
                        max_steps: sim.max_steps,
                    },
                    other => other,
                };
                solver_stop = Some(run.solver_failed(e));
                break;
            }
            other => other?,
        };
        match stop {
            StopReason::ReachedStop if run.t >= sim.duration_s => break,
            StopReason::ReachedStop => {
                let decision = run.controller.at_time(run.t);
                run.apply(decision);
            }
            StopReason::Event { index } => {
                let control_events = run.controller.event_count();
                match index.checked_sub(control_events) {
                    None => {
                        let decision = run.controller.on_event(index, run.t);
                        run.apply(decision);
                    }
                    Some(k) if k == track.len() => {
                        if let Some(watch) = &contact {
                            run.derailed(watch);
                        }
                        break;
                    }
                    Some(k) => match track[k] {
                        TrackWatch::End(end) => {
                            if !run.end_of_track(end, scenario.track.beyond_end) {
                                break;
                            }
                        }
                        TrackWatch::Jump(_) => run.log(EventKind::TrackSegment),
                    },
                }
            }
        }
    }
    progress(run.t);
    let energy = run.energy(stored_at_start);
    run.findings.check_energy(&energy);
    let mut tracked = run.system.tracked().with_peaks_of(&run.recorder.peaks);
    run.findings
        .check_flange_climb(tracked.peak_flange_climb_ratio);
    let last_position = run.controller.table().last_position();
    let powered = run.system.has_motors();
    let mut time_at_position_s = super::dwell::time_at_positions(&run.events, last_position, run.t);
    if !powered {
        // A vehicle held at speed neither accelerates nor has a controller.
        tracked.milestones_s = [None; 4];
        tracked.milestone_chainages_m = [None; 4];
        time_at_position_s.clear();
    }
    Ok(Simulation {
        time_at_position_s,
        balancing_speed_kmh: powered
            .then(|| super::running_limits::balancing_speed_kmh(scenario))
            .flatten(),
        motor_top_speed_kmh: powered.then(|| super::running_limits::motor_top_speed_kmh(scenario)),
        gross_mass_t: scenario.locomotive.mass_t
            + if powered { scenario.train.mass_t } else { 0.0 },
        end: run.system.probe().measure(&run.y),
        final_controller: run.controller.state(),
        recording: run.recorder.sink,
        output_rows: run.recorder.rows,
        end_time: run.t,
        solver_stop,
        findings: run.findings,
        energy,
        events: run.events,
        stats: integrator.stats(),
        tracked,
        start_position,
    })
}
