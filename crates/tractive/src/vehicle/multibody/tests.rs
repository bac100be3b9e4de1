//! Checks of the multibody vehicle against statics, Klingel's kinematic oscillation and the
//! linearised stability of a restrained wheelset.

use nalgebra::{DMatrix, Vector3};

use super::body::{BodyKind, BodyState, RigidBody, PITCH, ROLL, X, Y, YAW, Z};
use super::build::element_at;
use super::statics::settle;
use super::suspension::Suspension;
use super::track_frame::{SteadyCurve, StraightTrack, TrackLine};
use super::vehicle::{MultibodyVehicle, VehicleEvaluation, VehicleLoads, VehicleState};
use super::wheel_rail::{WheelRail, WheelsetWrench};
use crate::contact::geometry::{ContactGeometry, ContactTable, WheelsetPose, YawContactTable};
use crate::contact::kinematics::axle_direction;
use crate::contact::normal::Material;
use crate::contact::profile::{s1002, uic60, S1002Params, TrackGauge, WheelsetDims};
use crate::contact::tangential::choice::{CreepLawChoice, PolachChoice, PolachSet};
use crate::sim::solver::{
    Integrator, NoEvents, NoObserver, OdeSystem, OutputClock, Solver, SolverOptions,
};
use crate::track::GRAVITY;

/// Polach's law with the dry set.
const POLACH_DRY: CreepLawChoice = CreepLawChoice::Polach(PolachChoice {
    rail: PolachSet::Dry,
    friction_coefficient: None,
});

/// S1002 on UIC60 1:40, standard gauge, the given nominal radius, creep law `law`; the
/// points from the table, or searched online.
fn contact_searched(nominal_radius: f64, online: bool, law: CreepLawChoice) -> WheelRail {
    let geometry = placed_profiles(nominal_radius);
    let table = ContactTable::from_geometry(&geometry, -0.008, 0.008, 5e-5).unwrap();
    let contact = WheelRail::new(table, nominal_radius, Material::steel(), law, 0.01).unwrap();
    if online {
        contact.with_online_search(geometry)
    } else {
        contact
    }
}

/// S1002 on UIC60 1:40 from the table, Polach dry.
fn contact(nominal_radius: f64) -> WheelRail {
    contact_searched(nominal_radius, false, POLACH_DRY)
}

fn body(name: &str, kind: BodyKind, mass: f64, inertia: [f64; 3], centre: [f64; 3]) -> RigidBody {
    RigidBody {
        name: name.into(),
        kind,
        mass,
        inertia: Vector3::from(inertia),
        centre: Vector3::from(centre),
    }
}

/// A left and a right element joining `a` to `b` at (x, ±1.0 m, height), named `name`
/// followed by the side's sign.
fn sides(
    name: &str,
    a: usize,
    b: usize,
    [x, height]: [f64; 2],
    k: [f64; 3],
    c: [f64; 3],
) -> [Suspension; 2] {
    [1.0, -1.0].map(|side| element_at(format!("{name}{side}"), a, b, [x, side, height], k, c))
}

/// The EU07 estimate of vehicle.md \[est\], carbody centre of gravity `offset` ahead of centre;
/// each motor's mass lumped half on its axle and half on its frame, without drives.
fn eu07(offset: f64) -> MultibodyVehicle {
    let (half_pivot, half_base, r0) = (8.55 / 2.0, 3.05 / 2.0, 0.625);
    let motor_half = 1800.0;
    let mut bodies = vec![body(
        "carbody",
        BodyKind::Carbody,
        41_800.0,
        [73_000.0, 920_000.0, 910_000.0],
        [offset, 0.0, 1.6],
    )];
    let mut elements = Vec::new();
    for (f, xf) in [half_pivot, -half_pivot].into_iter().enumerate() {
        let frame = bodies.len();
        bodies.push(body(
            &format!("frame{}", f + 1),
            BodyKind::Frame,
            7_500.0 + 2.0 * motor_half,
            [4_000.0, 10_000.0, 14_000.0],
            [xf, 0.0, 0.7],
        ));
        elements.extend(sides(
            &format!("secondary{f}"),
            0,
            frame,
            [xf, 0.9],
            [0.0, 0.25e6, 0.9e6],
            [0.0, 30e3, 40e3],
        ));
        elements.push(element_at(
            format!("traction link{f}"),
            0,
            frame,
            [xf, 0.0, 0.5],
            [10e6, 0.0, 0.0],
            [0.0; 3],
        ));
        for xw in [xf + half_base, xf - half_base] {
            let w = bodies.len();
            bodies.push(body(
                &format!("wheelset{}", w - 1 - f),
                BodyKind::Wheelset,
                2_200.0 + motor_half,
                [1_200.0, 230.0, 1_200.0],
                [xw, 0.0, r0],
            ));
            elements.extend(sides(
                &format!("primary{w}"),
                frame,
                w,
                [xw, r0],
                [10e6, 5e6, 1.2e6],
                [0.0, 0.0, 20e3],
            ));
        }
    }
    MultibodyVehicle::new(
        bodies,
        elements,
        contact(r0),
        Vec::new(),
        Vector3::new(-8.0, 0.0, 1.06),
        false,
    )
    .unwrap()
}

#[test]
fn at_rest_the_wheel_loads_carry_the_weight_and_split_by_the_centre_of_gravity() {
    let offset = 0.3;
    let mut vehicle = eu07(offset);
    let state = settle(&mut vehicle, &StraightTrack, 0.0).unwrap();
    let mut out = VehicleEvaluation::default();
    let zeros = [0.0; 4];
    let loads = VehicleLoads {
        drive_torque: &zeros,
        drive_inertia: &zeros,
        ..VehicleLoads::default()
    };
    vehicle.evaluate(&StraightTrack, &state, &loads, &mut out);
    let weight = vehicle.total_mass() * GRAVITY;
    let q: Vec<f64> = out
        .contacts
        .iter()
        .map(|c| c.wheels[0].force.z + c.wheels[1].force.z)
        .collect();
    let total: f64 = q.iter().sum();
    assert!((total / weight - 1.0).abs() < 1e-6, "{total} vs {weight}");
    // The front bogie carries its own weight and the carbody's share by the lever rule.
    let carbody = 41_800.0 * GRAVITY;
    let bogie = (7_500.0 + 3_600.0 + 2.0 * 4_000.0) * GRAVITY;
    let front = bogie + carbody * (0.5 + offset / 8.55);
    assert!(
        ((q[0] + q[1]) / front - 1.0).abs() < 1e-6,
        "{} vs {front}",
        q[0] + q[1]
    );
    // Each secondary spring of the front bogie carries a quarter... by the lever rule, half a side.
    let spring = &vehicle.suspensions()[0];
    let expected = -carbody * (0.5 + offset / 8.55) / 2.0;
    assert!(
        (spring.preload.z / expected - 1.0).abs() < 1e-6,
        "{} vs {expected}",
        spring.preload.z
    );
    // At rest every body is in equilibrium in the nominal position.
    for (i, r) in out.rates.iter().enumerate() {
        let worst = r.u.iter().fold(0.0f64, |m, a| m.max(a.abs()));
        assert!(worst < 1e-6, "body {i}: acceleration {worst}");
    }
    // Left and right alike.
    for c in &out.contacts {
        assert!((c.wheels[0].normal_force / c.wheels[1].normal_force - 1.0).abs() < 1e-9);
    }
}

/// The vehicle as an ODE: y = (s, v, then per body its position states and its velocities).
struct Packed<'a> {
    vehicle: &'a MultibodyVehicle,
    track: &'a dyn TrackLine,
    slots: Vec<(usize, usize, bool)>,
    out: VehicleEvaluation,
}

impl<'a> Packed<'a> {
    fn new(vehicle: &'a MultibodyVehicle, track: &'a dyn TrackLine) -> Self {
        let mut slots = Vec::new();
        for (i, b) in vehicle.bodies().iter().enumerate() {
            for k in 0..6 {
                if b.kind.has_position(k) {
                    slots.push((i, k, false));
                }
            }
            for k in 0..6 {
                if b.kind.is_free(k) {
                    slots.push((i, k, true));
                }
            }
        }
        Self {
            vehicle,
            track,
            slots,
            out: VehicleEvaluation::default(),
        }
    }

    fn pack(&self, state: &VehicleState) -> Vec<f64> {
        let mut y = vec![state.s, state.v];
        y.extend(self.slots.iter().map(|&(i, k, rate)| {
            let b = &state.bodies[i];
            if rate {
                b.u[k]
            } else {
                b.q[k]
            }
        }));
        y
    }

    fn unpack(&self, y: &[f64]) -> VehicleState {
        let mut state = self.vehicle.nominal_state(y[0], y[1]);
        state
            .bodies
            .iter_mut()
            .for_each(|b| *b = BodyState::default());
        for (&(i, k, rate), value) in self.slots.iter().zip(&y[2..]) {
            let b = &mut state.bodies[i];
            if rate {
                b.u[k] = *value
            } else {
                b.q[k] = *value
            }
        }
        state
    }
}

impl Packed<'_> {
    /// Index in y of the position coordinate k of body i.
    fn index_of(&self, i: usize, k: usize) -> usize {
        2 + self
            .slots
            .iter()
            .position(|s| *s == (i, k, false))
            .expect("a position state")
    }
}

/// Integrates `system` from (t, y) to `stop`.
fn advance(solver: &mut Integrator, system: &mut Packed, t: &mut f64, y: &mut [f64], stop: f64) {
    let mut clock = OutputClock::never();
    solver
        .integrate(system, &NoEvents, t, y, stop, &mut NoObserver, &mut clock)
        .unwrap();
}

impl OdeSystem for Packed<'_> {
    fn dimension(&self) -> usize {
        2 + self.slots.len()
    }

    fn rhs(&mut self, _t: f64, y: &[f64], dy: &mut [f64]) {
        let state = self.unpack(y);
        let zeros = vec![0.0; self.vehicle.drives().len()];
        let loads = VehicleLoads {
            drive_torque: &zeros,
            drive_inertia: &zeros,
            ..VehicleLoads::default()
        };
        self.vehicle
            .evaluate(self.track, &state, &loads, &mut self.out);
        dy[0] = y[1];
        dy[1] = self.out.acceleration;
        for (slot, d) in self.slots.iter().zip(dy[2..].iter_mut()) {
            let r = &self.out.rates[slot.0];
            *d = if slot.2 { r.u[slot.1] } else { r.q[slot.1] };
        }
    }

    fn is_autonomous(&self) -> bool {
        true
    }
}

/// A lone wheelset of the Manchester benchmark vehicle \[pub\] (1813 kg), or restrained to a
/// guided frame by primary springs `k = (k_x, k_y)` per axlebox at ±1.0 m.
fn wheelset(restraint: Option<[f64; 2]>) -> MultibodyVehicle {
    let r0 = 0.46;
    let mut bodies = vec![body(
        "wheelset",
        BodyKind::Wheelset,
        1_813.0,
        [1_120.0, 112.0, 1_120.0],
        [0.0, 0.0, r0],
    )];
    let mut elements = Vec::new();
    if let Some([kx, ky]) = restraint {
        bodies.push(body(
            "guide",
            BodyKind::Guided,
            1.0,
            [1.0; 3],
            [0.0, 0.0, r0],
        ));
        elements.extend(sides("primary", 1, 0, [0.0, r0], [kx, ky, 0.0], [0.0; 3]));
    }
    MultibodyVehicle::new(
        bodies,
        elements,
        contact(r0),
        Vec::new(),
        Vector3::zeros(),
        true,
    )
    .unwrap()
}

/// The lone wheelset at lateral offset y on its rails, pressed in under its weight, rolling at v.
fn placed(vehicle: &MultibodyVehicle, y: f64, v: f64) -> VehicleState {
    let sample = vehicle.contact().table().at(y).unwrap();
    let k = vehicle.contact().centred_hertz_constants()[0];
    let sink = (0.5 * vehicle.bodies()[0].mass * GRAVITY / k).powf(2.0 / 3.0);
    let mut state = vehicle.nominal_state(0.0, v);
    let b = &mut state.bodies[0];
    b.q[Y] = y;
    b.q[Z] = sample.vertical - sink;
    b.q[ROLL] = sample.roll;
    b.u[PITCH] = v / vehicle.contact().centred_rolling_radius();
    state
}

#[test]
fn a_free_wheelset_oscillates_with_klingels_kinematic_wavelength() {
    let vehicle = wheelset(None);
    let (amplitude, v) = (2e-3, 2.0);
    let expected = vehicle
        .contact()
        .table()
        .kinematic_wavelength(amplitude)
        .unwrap();
    let mut system = Packed::new(&vehicle, &StraightTrack);
    let mut y = system.pack(&placed(&vehicle, amplitude, v));
    let options = SolverOptions {
        relative_tolerance: 1e-7,
        absolute_tolerance: 1e-10,
        ..SolverOptions::default()
    };
    let mut solver = Integrator::new(y.len(), options).unwrap();
    let lateral = system.index_of(0, Y);
    // Upward zero crossings of y(s), located between output samples every 5 cm.
    let (mut t, dt) = (0.0, 0.05 / v);
    let mut crossings = Vec::new();
    let mut last = (0.0, y[lateral]);
    while crossings.len() < 3 && t < 4.0 * expected / v {
        let stop = t + dt;
        advance(&mut solver, &mut system, &mut t, &mut y, stop);
        let now = (y[0], y[lateral]);
        if last.1 < 0.0 && now.1 >= 0.0 {
            crossings.push(last.0 + (now.0 - last.0) * last.1 / (last.1 - now.1));
        }
        last = now;
    }
    assert!(crossings.len() >= 3, "only {} crossings", crossings.len());
    let measured = 0.5 * (crossings[2] - crossings[0]);
    assert!(
        (measured / expected - 1.0).abs() < 0.03,
        "wavelength {measured:.2} m, Klingel {expected:.2} m"
    );
}

/// Jacobian of the packed system at y by central differences.
fn jacobian(system: &mut Packed, y: &[f64]) -> DMatrix<f64> {
    let n = y.len();
    let mut jac = DMatrix::zeros(n, n);
    let (mut up, mut down) = (vec![0.0; n], vec![0.0; n]);
    for c in 0..n {
        let h = 1e-7 * (1.0 + y[c].abs());
        let mut yp = y.to_vec();
        yp[c] += h;
        system.rhs(0.0, &yp, &mut up);
        yp[c] -= 2.0 * h;
        system.rhs(0.0, &yp, &mut down);
        for r in 0..n {
            jac[(r, c)] = (up[r] - down[r]) / (2.0 * h);
        }
    }
    jac
}

/// A vehicle restrained to guided bodies, and its state at rest on straight track.
struct Restrained {
    vehicle: MultibodyVehicle,
    rest: VehicleState,
}

impl Restrained {
    /// `vehicle` in its static equilibrium.
    fn settled(mut vehicle: MultibodyVehicle) -> Self {
        let rest = settle(&mut vehicle, &StraightTrack, 0.0).unwrap();
        Self { vehicle, rest }
    }

    /// The vehicle at rest with its wheelsets offset by `lateral` (m), rolling at v (m/s).
    fn rolling(&self, lateral: f64, v: f64) -> VehicleState {
        let mut state = self.rest.clone();
        state.v = v;
        for &w in self.vehicle.wheelsets() {
            state.bodies[w].q[Y] += lateral;
            state.bodies[w].u[PITCH] = v / self.vehicle.contact().centred_rolling_radius();
        }
        state
    }

    /// The eigenvalues of the lateral motion (y, roll and yaw of every body) of the vehicle
    /// rolling centred at v on straight track. Left and right alike, the lateral and the
    /// vertical–longitudinal motions do not couple to first order, so these are the
    /// eigenvalues of the Jacobian's lateral block; a lightly damped longitudinal mode (a
    /// bogie surging on its secondary springs) does not get mistaken for hunting.
    fn lateral_eigenvalues(&self, v: f64) -> Vec<nalgebra::Complex<f64>> {
        let mut system = Packed::new(&self.vehicle, &StraightTrack);
        let y = system.pack(&self.rolling(0.0, v));
        let jac = jacobian(&mut system, &y);
        let lateral: Vec<usize> = (system.slots.iter().enumerate())
            .filter(|(_, slot)| [Y, ROLL, YAW].contains(&slot.1))
            .map(|(j, _)| 2 + j)
            .collect();
        let block = jac.select_rows(&lateral).select_columns(&lateral);
        block.complex_eigenvalues().iter().copied().collect()
    }

    /// Largest real part of the oscillatory lateral eigenvalues (1 to 200 rad/s) at speed v:
    /// the growth rate of the hunting (1/s).
    fn hunting_growth(&self, v: f64) -> f64 {
        self.lateral_eigenvalues(v)
            .iter()
            .filter(|l| l.im.abs() > 1.0 && l.im.abs() < 200.0)
            .map(|l| l.re)
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Growth of the leading wheelset's lateral amplitude over `distance` (m) of a run at v
    /// from a 10 µm offset (small enough to stay within one step of the contact table, where
    /// the run is linear): the ratio of the largest |y| in the last quarter to that in the
    /// first quarter.
    fn simulated_growth(&self, v: f64, distance: f64) -> f64 {
        let mut system = Packed::new(&self.vehicle, &StraightTrack);
        let mut y = system.pack(&self.rolling(1e-5, v));
        let options = SolverOptions {
            relative_tolerance: 1e-8,
            absolute_tolerance: 1e-13,
            ..SolverOptions::default()
        };
        let mut solver = Integrator::new(y.len(), options).unwrap();
        let lateral = system.index_of(self.vehicle.wheelsets()[0], Y);
        let (mut t, steps) = (0.0, 400);
        let dt = distance / v / steps as f64;
        let (mut first, mut last) = (0.0f64, 0.0f64);
        for i in 0..steps {
            let stop = t + dt;
            advance(&mut solver, &mut system, &mut t, &mut y, stop);
            if i < steps / 4 {
                first = first.max(y[lateral].abs());
            } else if i >= 3 * steps / 4 {
                last = last.max(y[lateral].abs());
            }
        }
        last / first
    }

    /// The linearised critical speed (m/s), checked by nonlinear runs over `distance` (m) 5 %
    /// below it (the hunting decays) and 5 % above it (it grows); with the two growth ratios.
    fn hunts_above_its_linearised_critical_speed(&self, distance: f64) -> (f64, f64, f64) {
        // The linearised critical speed by bisection on the sign of the hunting mode's real part.
        let (mut lo, mut hi) = (5.0, 200.0);
        assert!(self.hunting_growth(lo) < 0.0 && self.hunting_growth(hi) > 0.0);
        while hi - lo > 0.2 {
            let mid = 0.5 * (lo + hi);
            if self.hunting_growth(mid) > 0.0 {
                hi = mid
            } else {
                lo = mid
            }
        }
        let critical = 0.5 * (lo + hi);
        // The nonlinear run decays 5 % below it and grows 5 % above it.
        let below = self.simulated_growth(0.95 * critical, distance);
        let above = self.simulated_growth(1.05 * critical, distance);
        assert!(
            below < 1.0 && above > 1.0,
            "critical {critical:.1} m/s: growth {below:.3} below, {above:.3} above"
        );
        (critical, below, above)
    }
}

#[test]
fn a_restrained_wheelset_hunts_above_the_critical_speed_of_its_linearised_equations() {
    let wheelset = Restrained::settled(wheelset(Some([0.5e6, 0.25e6])));
    let (critical, ..) = wheelset.hunts_above_its_linearised_critical_speed(300.0);
    assert!((critical - 44.0).abs() < 2.0, "{critical:.1} m/s");
}

/// Half the Manchester benchmark carbody (kg), the load one bogie carries \[pub\].
const HALF_CARBODY: f64 = 16_000.0;

/// One bogie of the Manchester benchmark coach \[pub\]: its frame (2615 kg plus `ballast`)
/// on two wheelsets at ±1.28 m by the primary springs, and by the secondary springs (their
/// vertical stiffness scaled by `vertical`) to a guided body, the carbody moving at its
/// constant speed; the wheels' creep law `law`.
fn benchmark_bogie(ballast: f64, vertical: f64, law: CreepLawChoice) -> MultibodyVehicle {
    let r0 = 0.46;
    let mut bodies = vec![
        body("carbody", BodyKind::Guided, 1.0, [1.0; 3], [0.0, 0.0, 1.8]),
        body(
            "frame",
            BodyKind::Frame,
            2_615.0 + ballast,
            [1_722.0, 1_476.0, 3_067.0],
            [0.0, 0.0, 0.6],
        ),
    ];
    let mut elements = Vec::from(sides(
        "secondary",
        0,
        1,
        [0.0, 0.8275],
        [160e3, 160e3, vertical * 430e3],
        [0.0, 32e3, 20e3],
    ));
    for x in [1.28, -1.28] {
        let w = bodies.len();
        bodies.push(body(
            &format!("wheelset{w}"),
            BodyKind::Wheelset,
            1_813.0,
            [1_120.0, 112.0, 1_120.0],
            [x, 0.0, r0],
        ));
        elements.extend(sides(
            &format!("primary{w}"),
            1,
            w,
            [x, r0],
            [31.391e6, 3.884e6, 1.22e6],
            [0.0, 0.0, 4e3],
        ));
    }
    MultibodyVehicle::new(
        bodies,
        elements,
        contact_searched(r0, false, law),
        Vec::new(),
        Vector3::zeros(),
        true,
    )
    .unwrap()
}

/// The benchmark bogie at rest carrying half the carbody on its secondary springs, as in the
/// coach (a guided body is fixed: settled as it is, the secondary springs would hold the frame
/// up and the wheels carry only the bogie). It is settled with that half on its frame and
/// the secondary springs soft vertically, so that the primary springs and the wheels take
/// it; then the frame has its own mass, and the secondary springs their stiffness and a
/// preload that pushes the carried weight down onto the frame.
fn loaded_bogie(law: CreepLawChoice) -> Restrained {
    let mut ballasted = benchmark_bogie(HALF_CARBODY, 0.0, law);
    let rest = settle(&mut ballasted, &StraightTrack, 0.0).unwrap();
    let own = benchmark_bogie(0.0, 1.0, law);
    let elements = ballasted
        .suspensions()
        .iter()
        .zip(own.suspensions())
        .map(|(settled, e)| {
            let mut e = e.clone();
            e.preload = settled.preload;
            e.moment_preload = settled.moment_preload;
            if e.body_a == 0 {
                e.preload.z -= 0.5 * HALF_CARBODY * GRAVITY;
            }
            e
        })
        .collect();
    let vehicle = MultibodyVehicle::new(
        own.bodies().to_vec(),
        elements,
        own.contact().clone(),
        Vec::new(),
        Vector3::zeros(),
        true,
    )
    .unwrap();
    Restrained { vehicle, rest }
}

#[test]
fn a_bogie_restrained_to_its_carbody_hunts_above_the_critical_speed_of_its_linearised_equations() {
    // Kalker's linear law, not Polach's: Polach's force has the magnitude of
    // (C11 ξ, C22 η) along the direction of (ξ, η), so at zero creepage (a wheelset rolling
    // centred) it has no derivative. The Jacobian takes its partial derivatives along ξ and
    // η alone, while in hunting both creepages act together and meet a different stiffness:
    // with Polach dry the Jacobian puts this bogie's critical speed at 78 m/s, and a run at
    // 82 m/s decays.
    let bogie = loaded_bogie(CreepLawChoice::KalkerLinear);
    // At rest the bogie is in equilibrium, each wheel carrying an eighth of the coach.
    let mut system = Packed::new(&bogie.vehicle, &StraightTrack);
    let y = system.pack(&bogie.rest);
    let mut dy = vec![0.0; y.len()];
    system.rhs(0.0, &y, &mut dy);
    let worst = dy.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    assert!(worst < 1e-6, "acceleration at rest {worst}");
    let wheel = (HALF_CARBODY + 2_615.0 + 2.0 * 1_813.0) * GRAVITY / 4.0;
    for c in &system.out.contacts {
        let q = c.wheels[0].force.z;
        assert!(
            (q / wheel - 1.0).abs() < 1e-6,
            "Q = {q:.0} N, not {wheel:.0} N"
        );
    }
    let (critical, below, above) = bogie.hunts_above_its_linearised_critical_speed(200.0);
    println!("bogie: critical {critical:.2} m/s, growth {below:.3} below, {above:.3} above");
    assert!((critical - 95.9).abs() < 1.0, "{critical:.1} m/s");
}

/// Σ of the rails' lateral forces on every wheel after `seconds` at speed v in `curve`, and
/// the vehicle's mass.
fn lateral_force_in_curve(curve: &SteadyCurve, v: f64, seconds: f64) -> (f64, f64) {
    let mut vehicle = eu07(0.0);
    vehicle.hold_speed();
    let mut state = settle(&mut vehicle, curve, 0.0).unwrap();
    state.v = v;
    for &w in vehicle.wheelsets() {
        state.bodies[w].u[PITCH] = v / vehicle.contact().centred_rolling_radius();
    }
    let mut system = Packed::new(&vehicle, curve);
    let mut y = system.pack(&state);
    let options = SolverOptions {
        relative_tolerance: 1e-6,
        absolute_tolerance: 1e-9,
        ..SolverOptions::default()
    };
    let mut solver = Integrator::new(y.len(), options).unwrap();
    let mut t = 0.0;
    advance(&mut solver, &mut system, &mut t, &mut y, seconds);
    let mut dy = vec![0.0; y.len()];
    system.rhs(t, &y, &mut dy);
    let total = system
        .out
        .contacts
        .iter()
        .map(|c| c.wheels[0].force.y + c.wheels[1].force.y)
        .sum();
    (total, vehicle.total_mass())
}

#[test]
fn in_a_steady_curve_the_rails_carry_the_uncompensated_lateral_acceleration() {
    // R = 1200 m, 50 mm of cant over 1.5 m between the rail centres, at 30 m/s (tread
    // contact only) and at the balance speed √(g h R / s).
    let (radius, cant, base): (f64, f64, f64) = (1200.0, 0.05, 1.5);
    let curve = SteadyCurve {
        curvature: 1.0 / radius,
        cant_angle: -(cant / base).asin(),
    };
    let (force, mass) = lateral_force_in_curve(&curve, 30.0, 8.0);
    let expected = mass * (30.0 * 30.0 / radius - GRAVITY * cant / base);
    assert!(
        (force / expected - 1.0).abs() < 0.01,
        "Σ Y = {force:.0} N, m·a = {expected:.0} N"
    );
    let balance = (GRAVITY * cant * radius / base).sqrt();
    let (at_balance, _) = lateral_force_in_curve(&curve, balance, 8.0);
    assert!(
        at_balance.abs() < 0.01 * mass * GRAVITY * cant / base,
        "Σ Y at balance {at_balance:.0} N"
    );
}

/// The pose at lateral `lateral` and yaw `yaw`, 0.1 mm below the rigid contact of `table`'s
/// zero-yaw table.
fn pressed_in(table: &WheelRail, lateral: f64, yaw: f64) -> crate::contact::geometry::WheelsetPose {
    let rigid = table.table().at(lateral).unwrap();
    crate::contact::geometry::WheelsetPose {
        lateral,
        vertical: rigid.vertical - 1e-4,
        roll: rigid.roll,
        yaw,
    }
}

/// A 0.625 m wheelset rolling at 20 m/s and drifting sideways at 1 cm/s.
fn drifting_at_20_m_s() -> crate::contact::kinematics::WheelsetVelocity {
    crate::contact::kinematics::WheelsetVelocity {
        forward: 20.0,
        rolling: 20.0 / 0.625,
        lateral: 0.01,
        ..Default::default()
    }
}

#[test]
fn the_online_search_agrees_with_the_table_where_each_wheel_has_one_tread_point() {
    // Poses 0.1 mm below the rigid contact of the table, lateral −4…4 mm, yaw 0 and ±3 mrad:
    // the table linearises the penetration about its rigid pose at zero yaw, the search
    // measures it at the pose itself; they differ by second-order terms.
    let table = contact_searched(0.625, false, POLACH_DRY);
    let online = contact_searched(0.625, true, POLACH_DRY);
    let velocity = drifting_at_20_m_s();
    let mut compared = 0;
    for i in 0..=16 {
        let lateral = -0.004 + i as f64 * 0.0005;
        for yaw in [-0.003, 0.0, 0.003] {
            let pose = pressed_in(&table, lateral, yaw);
            let (a, b) = (
                table.wrench(&pose, &velocity).unwrap(),
                online.wrench(&pose, &velocity).unwrap(),
            );
            if b.wheels.iter().any(|w| w.patches != 1) {
                continue;
            }
            compared += 1;
            for (p, q) in a.wheels.iter().zip(&b.wheels) {
                let scale = p.normal_force;
                assert!(
                    (q.normal_force / scale - 1.0).abs() < 0.01,
                    "N {} vs {}",
                    p.normal_force,
                    q.normal_force
                );
                assert!(
                    (q.force - p.force).norm() < 0.01 * scale,
                    "F {:?} vs {:?}",
                    p.force,
                    q.force
                );
            }
        }
    }
    assert!(compared > 30, "{compared} poses with one point per wheel");
}

#[test]
fn the_flange_climb_ratio_is_y_over_q_over_nadals_limit() {
    // Polach dry: μ0 = 0.55; at the 70° flange angle Nadal's limit is
    // (tan 70° − 0.55)/(1 + 0.55 tan 70°) = 0.8751; a wheel on its flange (any contact angle
    // from 30°) with Y/Q at that limit gives 1, on either side.
    let contact = contact(0.625);
    let flange = 70f64.to_radians();
    let limit = (flange.tan() - 0.55) / (1.0 + 0.55 * flange.tan());
    assert!((limit - 0.8751).abs() < 1e-4);
    let gamma = 40f64.to_radians();
    let q = 50e3;
    let wheel = |y: f64| super::wheel_rail::WheelForce {
        contact_angle: gamma,
        force: Vector3::new(0.0, y, q),
        ..Default::default()
    };
    // The left wheel's flange is pushed to the right (−y) by the rail, the right one's to the left.
    assert!((contact.flange_climb_ratio(&wheel(-limit * q), 0) - 1.0).abs() < 1e-9);
    assert!((contact.flange_climb_ratio(&wheel(limit * q), 1) - 1.0).abs() < 1e-9);
    // On the tread (below 30°) the criterion does not apply.
    let tread = super::wheel_rail::WheelForce {
        contact_angle: 0.05,
        ..wheel(-0.5 * q)
    };
    assert_eq!(contact.flange_climb_ratio(&tread, 0), 0.0);
}

/// S1002 on UIC60 1:40, standard gauge, the given nominal radius, placed for searches.
fn placed_profiles(nominal_radius: f64) -> ContactGeometry<'static> {
    let wheel = s1002::wheel(&S1002Params::default()).unwrap();
    let rail = uic60::rail();
    let dims = WheelsetDims {
        nominal_rolling_radius: nominal_radius,
        ..WheelsetDims::default()
    };
    ContactGeometry::new(&wheel, &rail, &TrackGauge::default(), &dims)
        .unwrap()
        .into_owned()
}

#[test]
fn a_table_over_yaw_follows_the_online_search_at_a_yawed_pose() {
    // Poses 0.1 mm below the rigid contact, lateral −4…4 mm, yaw ±3 and ±6 mrad, one tread
    // point per wheel: the yaw moves the contact points forward and back; the zero-yaw table
    // keeps them in the axle plane, the table over yaw takes them from the rigid contact at
    // that yaw.
    let flat = contact(0.625);
    let yaws = [-0.008, -0.004, 0.0, 0.004, 0.008];
    let tables =
        YawContactTable::from_geometry(&placed_profiles(0.625), &yaws, -0.008, 0.008, 5e-5)
            .unwrap();
    let over_yaw = contact(0.625).with_yaw_table(tables.clone());
    let online = contact_searched(0.625, true, POLACH_DRY);
    let velocity = drifting_at_20_m_s();
    let (mut worst_flat, mut worst_yaw, mut compared) = (0.0f64, 0.0f64, 0);
    for i in 0..=16 {
        let lateral = -0.004 + i as f64 * 0.0005;
        for yaw in [-0.006, -0.003, 0.003, 0.006] {
            let rigid = tables.at(lateral, yaw).unwrap();
            let pose = crate::contact::geometry::WheelsetPose {
                lateral,
                vertical: rigid.vertical - 1e-4,
                roll: rigid.roll,
                yaw,
            };
            let reference = online.wrench(&pose, &velocity).unwrap();
            if reference.wheels.iter().any(|w| w.patches != 1) {
                continue;
            }
            compared += 1;
            let scale = reference.wheels[0].normal_force + reference.wheels[1].normal_force;
            // Force over ΣN, moment over ΣN times 1 m.
            let off = |w: &WheelsetWrench| {
                ((w.force - reference.force).norm() / scale)
                    .max((w.moment - reference.moment).norm() / scale)
            };
            worst_flat = worst_flat.max(off(&flat.wrench(&pose, &velocity).unwrap()));
            worst_yaw = worst_yaw.max(off(&over_yaw.wrench(&pose, &velocity).unwrap()));
        }
    }
    println!("{compared} poses: zero-yaw table {worst_flat:.2e}, table over yaw {worst_yaw:.2e}");
    assert!(compared > 30, "{compared} poses with one point per wheel");
    // Measured: 9.6e-4 against 1.2e-2 (the zero-yaw table's normal forces are off by up to
    // 2 %: it linearises the penetration about the rigid pose at zero yaw).
    assert!(worst_yaw < 2e-3, "table over yaw off by {worst_yaw:.2e}");
    assert!(
        worst_flat > 5e-3,
        "zero-yaw table off by only {worst_flat:.2e}"
    );
}

#[test]
fn semi_hertzian_patches_carry_a_conformal_tread_without_the_jumps_of_one_hertz_point() {
    // Poses 0.1 mm below the rigid contact, lateral −2…2 mm every 10 µm: near the centre the
    // S1002 overlaps the UIC60 over some 12 mm, where one Hertz ellipse at the search's
    // deepest point jumps as that point moves between distance minima (by 73 kN, 33 %, at
    // y = ±0.21 mm). The semi-Hertzian patch over the span follows the pose within its strip
    // discretisation (0.58 % measured; 0.8 % with each crest's condition at its strip, not
    // between its strips and their neighbours); with its displacement condition at the deepest strip
    // alone it jumped by 7 % there, where the deepest strip moves between the overlap's lobes.
    let table = contact(0.625);
    let hertz = contact_searched(0.625, true, POLACH_DRY);
    let semi = contact_searched(0.625, true, POLACH_DRY).with_semi_hertzian_patches(100);
    let velocity = drifting_at_20_m_s();
    let (mut jump_hertz, mut jump_semi) = (0.0f64, 0.0f64);
    let mut last: Option<(f64, f64)> = None;
    for i in 0..=400 {
        let lateral = -0.002 + i as f64 * 1e-5;
        let pose = pressed_in(&table, lateral, 0.0);
        let h = hertz.wrench(&pose, &velocity).unwrap().force.z;
        let s = semi.wrench(&pose, &velocity).unwrap().force.z;
        if let Some((h0, s0)) = last {
            jump_hertz = jump_hertz.max((h - h0).abs() / h);
            jump_semi = jump_semi.max((s - s0).abs() / s);
        }
        last = Some((h, s));
    }
    println!(
        "largest step of ΣF_z over 10 µm: Hertz {jump_hertz:.2e}, semi-Hertzian {jump_semi:.2e}"
    );
    assert!(jump_hertz > 0.2, "{jump_hertz}");
    assert!(jump_semi < 0.02, "{jump_semi}");
}

/// The largest departure of one step of `values` from the mean of its neighbours,
/// |Δ_i − (Δ_{i−1} + Δ_{i+1})/2| with Δ_i = v_{i+1} − v_i: a jump's size, at most half the
/// change of slope at a kink.
fn largest_jump(values: &[f64]) -> f64 {
    let steps: Vec<f64> = values.windows(2).map(|w| w[1] - w[0]).collect();
    steps
        .windows(3)
        .map(|d| (d[1] - 0.5 * (d[0] + d[2])).abs())
        .fold(0.0, f64::max)
}

#[test]
fn the_outer_wheels_two_point_semi_hertzian_patch_has_no_jumps_at_a_curve_entry_pose() {
    // The EU07's leading wheelset held at 60 km/h in the clothoid into the canted R1000 curve
    // (2.43 s into the run where its steps were rejected): y −4.74 mm, the outer (right)
    // wheel touching at its flange root and its tread, 10.6 mm apart, in one rigid overlap
    // at the threshold of the lobe combination rule. Its normal force over 1 µm of lateral
    // and 1 µrad of roll steps, ±50 of each: with the rule switched at the threshold it
    // jumped by 18.9 kN in roll (18 % of the wheel's load), and by 376 N in y where the
    // deepest strip passed to its neighbour; blended and with the crest between the strips,
    // measured 81 N in y and 167 N in roll (kinks: the level's min of its two bounds).
    let semi = contact_searched(0.625, true, POLACH_DRY).with_semi_hertzian_patches(100);
    let velocity = drifting_at_20_m_s();
    let pose = crate::contact::geometry::WheelsetPose {
        lateral: -4.738_862_819e-3,
        vertical: -8.976_526_7e-5,
        roll: -3.301_193_2e-4,
        yaw: -5.674_668e-4,
    };
    let right_normal = |lateral: f64, roll: f64| {
        let moved = crate::contact::geometry::WheelsetPose {
            lateral: pose.lateral + lateral,
            roll: pose.roll + roll,
            ..pose
        };
        semi.wrench(&moved, &velocity).unwrap().wheels[1].normal_force
    };
    let along_y: Vec<f64> = (-50..=50)
        .map(|i| right_normal(i as f64 * 1e-6, 0.0))
        .collect();
    let along_roll: Vec<f64> = (-50..=50)
        .map(|i| right_normal(0.0, i as f64 * 1e-6))
        .collect();
    let (jump_y, jump_roll) = (largest_jump(&along_y), largest_jump(&along_roll));
    println!("largest jump of N_R: {jump_y:.1} N in y, {jump_roll:.1} N in roll");
    assert!(jump_y < 200.0, "{jump_y} N");
    assert!(jump_roll < 500.0, "{jump_roll} N");
}

#[test]
fn off_the_centre_semi_hertzian_patches_give_the_hertz_forces_of_their_tread_points() {
    // Poses 0.1 mm below the rigid contact at 3 to 6 mm from the centre, one tread point per
    // wheel whose overlap is nearly Hertzian: the strip-wise normal forces along their own
    // normals and the creep forces agree with one Hertz ellipse within 1.5 % of the wheel loads
    // (measured 1.0 %; near the centre, conformal, they differ by 9 %).
    let table = contact(0.625);
    let hertz = contact_searched(0.625, true, POLACH_DRY);
    let semi = contact_searched(0.625, true, POLACH_DRY).with_semi_hertzian_patches(100);
    let velocity = drifting_at_20_m_s();
    for lateral in [-0.004, -0.003, 0.003, 0.004, 0.006] {
        let pose = pressed_in(&table, lateral, 0.0);
        let (h, s) = (
            hertz.wrench(&pose, &velocity).unwrap(),
            semi.wrench(&pose, &velocity).unwrap(),
        );
        let load = h.wheels[0].normal_force + h.wheels[1].normal_force;
        let off = (s.force - h.force).norm() / load;
        assert!(
            off < 0.015,
            "y {lateral}: {:?} against {:?}",
            s.force,
            h.force
        );
        assert!(s.wheels.iter().all(|w| w.patches == 1), "{:?}", s.wheels);
    }
}

#[test]
fn in_a_steady_curve_the_rails_do_on_each_wheelset_the_work_its_creep_dissipates() {
    // R = 1000 m without cant at 60 km/h: the leading wheelsets run out to the flange root
    // and yaw. The rails, fixed in space, do on a wheelset the work F·v_C + M·Ω of their
    // wrench about its centre C (Ω = ω a + φ̇ e_x + (ψ̇ + κv) e_z, a the yawed and rolled
    // axle), and that must be minus the friction power of its contacts: the normal forces do
    // no work (a yawed wheel touches ahead of its axle plane) and the spin takes the torque
    // about its axle.
    let curve = SteadyCurve {
        curvature: 1.0 / 1000.0,
        cant_angle: 0.0,
    };
    let v = 60.0 / 3.6;
    let mut vehicle = eu07(0.0);
    vehicle.hold_speed();
    let mut state = settle(&mut vehicle, &curve, 0.0).unwrap();
    state.v = v;
    for &w in vehicle.wheelsets() {
        state.bodies[w].u[PITCH] = v / vehicle.contact().centred_rolling_radius();
    }
    let mut system = Packed::new(&vehicle, &curve);
    let mut y = system.pack(&state);
    let mut solver = Integrator::new(y.len(), SolverOptions::default()).unwrap();
    let mut t = 0.0;
    advance(&mut solver, &mut system, &mut t, &mut y, 4.0);
    let mut dy = vec![0.0; y.len()];
    system.rhs(t, &y, &mut dy);
    let state = system.unpack(&y);
    let mut flanging = 0;
    for (j, &w) in vehicle.wheelsets().iter().enumerate() {
        let b = &state.bodies[w];
        let c = &system.out.contacts[j];
        let velocity = Vector3::new(
            v * (1.0 - curve.curvature * b.q[Y]) + b.u[X],
            b.u[Y],
            b.u[Z],
        );
        let axle = axle_direction(&WheelsetPose {
            lateral: 0.0,
            vertical: 0.0,
            roll: b.q[ROLL],
            yaw: b.q[YAW],
        });
        let omega =
            axle * b.u[PITCH] + Vector3::new(b.u[ROLL], 0.0, b.u[YAW] + curve.curvature * v);
        let work = c.force.dot(&velocity) + c.moment.dot(&omega);
        let friction: f64 = c.wheels.iter().map(|w| w.friction_power).sum();
        println!(
            "wheelset {}: y {:.2} mm, yaw {:.3} mrad, roll {:.3} mrad: rails' work {work:.1} W, \
             friction {friction:.1} W",
            j + 1,
            b.q[Y] * 1e3,
            b.q[YAW] * 1e3,
            b.q[ROLL] * 1e3
        );
        if c.wheels.iter().any(|w| w.contact_angle.abs() > 0.2) {
            flanging += 1;
        }
        assert!(friction > 100.0, "wheelset {}: {friction} W", j + 1);
        assert!(
            (work + friction).abs() < 2e-3 * friction,
            "wheelset {}: the rails do {work:.1} W, the contacts dissipate {friction:.1} W",
            j + 1
        );
    }
    assert!(flanging >= 1, "no wheel at its flange root");
}

#[test]
fn a_table_contact_blends_into_semi_hertzian_patches_without_a_jump() {
    // Wheelset 1 pressed left towards its flange, 3.5…6.1 mm every 10 µm, 0.1 mm below the
    // rigid pose. The S1002's flange root first comes within 0.3 mm of touching at 4.15 mm
    // (test `the_s1002_touches_its_flange_root_from_4_15_mm_and_a_cone_never`), so the left
    // wheel's table point blends into its semi-Hertzian patches from 3.65 to 3.95 mm, past
    // which the patches alone carry it through the tread and root contact up to the flange, as
    // the online semi-Hertzian contact does; the right wheel keeps its table point. Over the
    // blend the two agree within 1.5 % of the normal force.
    let r0 = 0.625;
    let hybrid = contact(r0).with_semi_hertzian_flanges(placed_profiles(r0), 100);
    let semi = contact_searched(r0, true, POLACH_DRY).with_semi_hertzian_patches(100);
    let velocity = drifting_at_20_m_s();
    let (mut forces, mut references) = (Vec::new(), Vec::new());
    let (mut worst_off, mut alone) = (0.0f64, 0);
    for i in 0..=260 {
        let lateral = 0.0035 + i as f64 * 1e-5;
        let pose = pressed_in(&hybrid, lateral, 0.0);
        let a = hybrid.wrench(&pose, &velocity).unwrap();
        let b = semi.wrench(&pose, &velocity).unwrap();
        let (left, reference) = (&a.wheels[0], &b.wheels[0]);
        let off = (left.force - reference.force).norm() / reference.normal_force;
        if lateral >= 0.00395 {
            alone += 1;
            assert!(off < 1e-9, "{off:.2e} off at {:.2} mm", lateral * 1e3);
        } else {
            worst_off = worst_off.max(off);
        }
        if lateral < 0.0041 {
            forces.push(left.force);
            references.push(reference.force);
        }
    }
    // A jump in the blend would be a step of the force far above the patches' own steps
    // there.
    let largest_step = |f: &[Vector3<f64>]| {
        f.windows(2)
            .map(|w| (w[1] - w[0]).norm())
            .fold(0.0, f64::max)
    };
    let (step, own) = (largest_step(&forces), largest_step(&references));
    println!("table off the patches by {worst_off:.2e} of N; largest step {step:.0} N, the patches' {own:.0} N");
    assert!(alone > 200, "{alone} poses on the patches alone");
    assert!(
        worst_off < 0.015,
        "the table is off the patches by {worst_off:.2e} of N"
    );
    assert!(
        step < 1.2 * own,
        "a step of {step:.0} N against the patches' {own:.0} N"
    );
}

/// The work of the left wheel's semi-Hertzian normal forces on a wheelset carried around a
/// rectangle of ±`half` (lateral, vertical; m) about `lateral` and 0.1 mm below the rigid
/// pose, at its rigid roll: ∮ (F_y dy + F_z dz) by the trapezoidal rule over `n` steps a side
/// (J), and the largest normal force on the way (N).
fn patch_loop_work(
    geometry: &ContactGeometry<'_>,
    table: &ContactTable,
    lateral: f64,
    half: (f64, f64),
    n: usize,
) -> (f64, f64) {
    use crate::contact::geometry::Side;
    use crate::contact::non_elliptic::wheel_patches;
    let rigid = table.at(lateral).unwrap();
    let (y0, z0) = (lateral, rigid.vertical - 1e-4);
    let force = |y: f64, z: f64| {
        let pose = WheelsetPose {
            lateral: y,
            vertical: z,
            roll: rigid.roll,
            yaw: 0.0,
        };
        let points = geometry.search_wheel(&pose, Side::Left);
        let patches = wheel_patches(
            geometry,
            &pose,
            Side::Left,
            &points,
            100,
            &Material::steel(),
        )
        .unwrap();
        let centre = Vector3::new(0.0, y, geometry.nominal_radius() + z);
        patches.iter().fold((Vector3::zeros(), 0.0), |(f, n), p| {
            (f + p.normal_wrench(&centre).0, n + p.patch.normal_force)
        })
    };
    let (dy, dz) = half;
    let corners = [
        (y0 - dy, z0 - dz),
        (y0 + dy, z0 - dz),
        (y0 + dy, z0 + dz),
        (y0 - dy, z0 + dz),
        (y0 - dy, z0 - dz),
    ];
    let (mut work, mut largest) = (0.0, 0.0f64);
    for side in corners.windows(2) {
        let ((ya, za), (yb, zb)) = (side[0], side[1]);
        let step = Vector3::new(0.0, yb - ya, zb - za) / n as f64;
        let mut previous = force(ya, za).0;
        for i in 1..=n {
            let s = i as f64 / n as f64;
            let (f, normal) = force(ya + s * (yb - ya), za + s * (zb - za));
            work += 0.5 * (previous + f).dot(&step);
            largest = largest.max(normal);
            previous = f;
        }
    }
    (work, largest)
}

#[test]
fn semi_hertzian_normal_forces_do_no_work_around_a_cycle_on_one_tread_patch_and_little_on_tread_and_root(
) {
    // A wheelset carried around a closed rectangle of ±0.1 mm lateral and ±0.04 mm vertical
    // motion gets back the work its wheel's normal forces did on the way if they derive from
    // an elastic potential, as Hertz's do. On one tread patch (3 mm out) the semi-Hertzian
    // ones do, to 1e-5 of N·2Δz (measured 6.5e-5 J against 13.1 J). Where tread and flange root
    // share one patch (4.7 and 5.2 mm) they do not: the method fits the strip pressures to
    // Hertz's over the patch as a whole, which has a potential only where the patch is nearly
    // Hertzian, and the cycle gives 0.44 J, 2.3 % and 3.2 % of N·2Δz; a wheelset vibrating there gains or loses that
    // per cycle, which is the wandering of the energy balance where the leading wheels run on
    // tread and root (test `held_at_speed_into_a_canted_curve_…` in tests/multibody.rs).
    let geometry = placed_profiles(0.625);
    let table = ContactTable::from_geometry(&geometry, -0.008, 0.008, 5e-5).unwrap();
    let half = (1e-4, 4e-5);
    let (work, normal) = patch_loop_work(&geometry, &table, 0.003, half, 400);
    let scale = normal * 2.0 * half.1;
    println!("3.0 mm: {work:.2e} J of {scale:.1} J");
    assert!(work.abs() < 1e-5 * scale, "{work:.2e} J of {scale:.1} J");
    for lateral in [0.0047, 0.0052] {
        let (work, normal) = patch_loop_work(&geometry, &table, lateral, half, 400);
        let scale = normal * 2.0 * half.1;
        println!("{:.1} mm: {work:.3} J of {scale:.1} J", lateral * 1e3);
        assert!(
            work.abs() > 1e-3 * scale && work.abs() < 0.05 * scale,
            "{work:.3} J of {scale:.1} J"
        );
    }
}
