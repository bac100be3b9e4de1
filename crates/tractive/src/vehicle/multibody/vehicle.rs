//! The assembled multibody vehicle: bodies, suspension elements, wheel–rail contact and the
//! motors' reactions, and the accelerations of every body (see the module docs of
//! [`super`] for the equations of motion).

use nalgebra::Vector3;

use super::body::{BodyKind, BodyState, RigidBody, PITCH, ROLL, X, Y, YAW, Z};
use super::suspension::{Attachment, ElementLoad, Suspension};
use super::track_frame::{FrameMotion, FramePoint, RelativeFrame, TrackLine};
use super::wheel_rail::{ContactLoss, WheelRail, WheelsetWrench};
use crate::contact::geometry::WheelsetPose;
use crate::contact::kinematics::{axle_direction, WheelsetVelocity};
use crate::track::GRAVITY;

/// A load on one body: its index, the force and the moment in its frame axes (N, N·m).
type BodyLoad = (usize, Vector3<f64>, Vector3<f64>);

/// One motor's wheelset and the housing that takes its reaction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelsetDrive {
    /// Body index of the driven wheelset.
    pub wheelset: usize,
    /// Body index of the motor's housing (a motor body), which hangs as its elements hang it.
    pub housing: usize,
}

/// Why a vehicle cannot be assembled.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum VehicleError {
    /// An element or drive names a body that does not exist.
    #[error("{what} names body {index}, but the vehicle has {count} bodies")]
    MissingBody {
        /// The element or drive.
        what: String,
        /// The index named.
        index: usize,
        /// Number of bodies.
        count: usize,
    },
    /// An element joins a body to itself.
    #[error("suspension element {0} joins a body to itself")]
    SelfJoined(String),
    /// A body with a mass or inertia that is not positive and finite.
    #[error("body {name}: {what} must be positive and finite, got {value}")]
    NotPositive {
        /// Body name.
        name: String,
        /// The quantity.
        what: &'static str,
        /// Its value.
        value: f64,
    },
    /// More than one carbody.
    #[error("a vehicle has at most one carbody (the reference of its chainage), found {0}")]
    Carbodies(usize),
    /// A drive on a body that is not a wheelset, or reacting on one that is not a motor.
    #[error("drive {0}: the driven body must be a wheelset and its housing a motor body")]
    Drive(usize),
}

/// The external loads on the vehicle at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct VehicleLoads<'a> {
    /// Torque of each drive on its wheelset about the axle (N·m, + driving forward).
    pub drive_torque: &'a [f64],
    /// Inertia each drive attaches rigidly to its wheelset's spin (kg·m²).
    pub drive_inertia: &'a [f64],
    /// Running resistance on the carbody, at its centre of gravity, backwards (N).
    pub resistance: f64,
    /// Pull of the train at the coupler besides its inertia, backwards (N).
    pub coupler_pull: f64,
    /// Mass of a train lumped onto the vehicle, pulling at the coupler with its inertia (kg).
    pub trailing_mass: f64,
}

/// State of the whole vehicle: the reference chainage s and speed v, and every body's
/// coordinates relative to its frame at s + x_c (x_c its nominal position).
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleState {
    /// Reference chainage s (m).
    pub s: f64,
    /// Reference speed v (m/s).
    pub v: f64,
    /// Per body.
    pub bodies: Vec<BodyState>,
}

/// Everything one evaluation finds.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct VehicleEvaluation {
    /// Reference acceleration v̇ (m/s²).
    pub acceleration: f64,
    /// The force along the track that holds a vehicle at its prescribed speed, at the
    /// carbody's centre (N); zero for a free vehicle.
    pub holding_force: f64,
    /// Power the rails put into the wheelsets by moving under them (irregularities):
    /// Σ v (F_y y_r′ + F_z z_r′ + M_x φ_r′) (W).
    pub track_power: f64,
    /// Per body: q̇ in `q`, u̇ in `u`.
    pub rates: Vec<BodyState>,
    /// Per wheelset (in the order of [`MultibodyVehicle::wheelsets`]): the rails' wrench.
    pub contacts: Vec<WheelsetWrench>,
    /// Per wheelset: the contact torque about the axle (N·m).
    pub contact_torque: Vec<f64>,
    /// Per suspension element.
    pub elements: Vec<ElementLoad>,
    /// Per body: force and moment on it, own frame axes (N, N·m).
    pub wrenches: Vec<(Vector3<f64>, Vector3<f64>)>,
    /// The first wheelset whose contact was lost, with why.
    pub loss: Option<(usize, ContactLoss)>,
    /// Per body: the track at its frame.
    pub frames: Vec<FramePoint>,
    /// Per body: what its frame's motion adds.
    motions: Vec<FrameMotion>,
}

/// A multibody vehicle on its track.
#[derive(Debug, Clone)]
pub struct MultibodyVehicle {
    bodies: Vec<RigidBody>,
    suspensions: Vec<Suspension>,
    attachments: Vec<Attachment>,
    contact: WheelRail,
    drives: Vec<WheelsetDrive>,
    wheelsets: Vec<usize>,
    /// Per body: its place among the wheelsets and the drive turning it, if any.
    spin_slots: Vec<Option<(usize, Option<usize>)>>,
    reference: Option<usize>,
    coupler_point: Vector3<f64>,
    prescribed_speed: bool,
}

fn check_body(b: &RigidBody) -> Result<(), VehicleError> {
    let positive = |what, value: f64| {
        if value.is_finite() && value > 0.0 {
            Ok(())
        } else {
            Err(VehicleError::NotPositive {
                name: b.name.clone(),
                what,
                value,
            })
        }
    };
    positive("mass", b.mass)?;
    for (what, value) in ["roll inertia", "pitch inertia", "yaw inertia"]
        .into_iter()
        .zip(b.inertia.iter())
    {
        positive(what, *value)?;
    }
    Ok(())
}

/// The rotational part (φ, θ, ψ components) of a body's six coordinates or rates.
fn angular(u: &[f64; 6]) -> Vector3<f64> {
    Vector3::new(u[ROLL], u[PITCH], u[YAW])
}

impl MultibodyVehicle {
    /// Assembles the vehicle; with `prescribed_speed` the reference moves at a constant speed
    /// whatever the forces (a vehicle held at speed), else the carbody's x-equation gives v̇.
    pub fn new(
        bodies: Vec<RigidBody>,
        suspensions: Vec<Suspension>,
        contact: WheelRail,
        drives: Vec<WheelsetDrive>,
        coupler_point: Vector3<f64>,
        prescribed_speed: bool,
    ) -> Result<Self, VehicleError> {
        let count = bodies.len();
        bodies.iter().try_for_each(check_body)?;
        let carbodies: Vec<usize> = (0..count)
            .filter(|&i| bodies[i].kind == BodyKind::Carbody)
            .collect();
        if carbodies.len() > 1 {
            return Err(VehicleError::Carbodies(carbodies.len()));
        }
        for e in &suspensions {
            for index in [e.body_a, e.body_b] {
                if index >= count {
                    return Err(VehicleError::MissingBody {
                        what: format!("suspension element {}", e.name),
                        index,
                        count,
                    });
                }
            }
            if e.body_a == e.body_b {
                return Err(VehicleError::SelfJoined(e.name.clone()));
            }
        }
        for (j, d) in drives.iter().enumerate() {
            let kind = |i: usize| bodies.get(i).map(|b| b.kind);
            if kind(d.wheelset) != Some(BodyKind::Wheelset)
                || kind(d.housing) != Some(BodyKind::Motor)
            {
                return Err(VehicleError::Drive(j));
            }
        }
        let attachments = suspensions.iter().map(|e| e.attachment(&bodies)).collect();
        let wheelsets: Vec<usize> = (0..count)
            .filter(|&i| bodies[i].kind == BodyKind::Wheelset)
            .collect();
        let spin_slots = (0..count)
            .map(|i| {
                let j = wheelsets.iter().position(|&w| w == i)?;
                Some((j, drives.iter().position(|d| d.wheelset == i)))
            })
            .collect();
        Ok(Self {
            bodies,
            suspensions,
            attachments,
            contact,
            drives,
            wheelsets,
            spin_slots,
            reference: carbodies.first().copied(),
            coupler_point,
            prescribed_speed,
        })
    }

    /// The bodies.
    pub fn bodies(&self) -> &[RigidBody] {
        &self.bodies
    }

    /// The suspension elements.
    pub fn suspensions(&self) -> &[Suspension] {
        &self.suspensions
    }

    /// Mutable suspension elements (for their static preloads).
    pub(crate) fn suspensions_mut(&mut self) -> &mut [Suspension] {
        &mut self.suspensions
    }

    /// Body indices of the wheelsets, front to back as given.
    pub fn wheelsets(&self) -> &[usize] {
        &self.wheelsets
    }

    /// The drives.
    pub fn drives(&self) -> &[WheelsetDrive] {
        &self.drives
    }

    /// The wheel–rail contact.
    pub fn contact(&self) -> &WheelRail {
        &self.contact
    }

    /// Total mass Σ m (kg).
    pub fn total_mass(&self) -> f64 {
        self.bodies.iter().map(|b| b.mass).sum()
    }

    /// Hold the reference speed constant from now on (a vehicle driven at a set speed).
    pub fn hold_speed(&mut self) {
        self.prescribed_speed = true;
    }

    /// Whether the reference speed is held constant.
    pub fn prescribed_speed(&self) -> bool {
        self.prescribed_speed
    }

    /// The state at rest in the nominal position at chainage s, moving at v with every
    /// wheelset rolling at v/r, r its centred rolling radius.
    pub fn nominal_state(&self, s: f64, v: f64) -> VehicleState {
        let mut bodies = vec![BodyState::default(); self.bodies.len()];
        for &w in &self.wheelsets {
            bodies[w].u[PITCH] = v / self.contact.centred_rolling_radius();
        }
        VehicleState { s, v, bodies }
    }

    /// Evaluates the forces on and the accelerations of every body into `out` (its vectors are
    /// resized as needed, so one evaluation can be reused without allocating).
    pub fn evaluate(
        &self,
        track: &dyn TrackLine,
        state: &VehicleState,
        loads: &VehicleLoads,
        out: &mut VehicleEvaluation,
    ) {
        let v = state.v;
        let mut points = std::mem::take(&mut out.frames);
        points.clear();
        points.extend(self.bodies.iter().map(|b| track.at(state.s + b.centre.x)));
        let mut motions = std::mem::take(&mut out.motions);
        motions.clear();
        motions.extend(points.iter().map(|p| FrameMotion::of(p, v)));
        out.wrenches.clear();
        out.wrenches.extend(
            self.bodies
                .iter()
                .zip(&motions)
                .map(|(b, m)| (m.gravity * b.mass, Vector3::zeros())),
        );
        out.loss = None;
        self.add_suspensions(state, &points, out);
        self.add_contacts(state, &points, &motions, out);
        self.add_drives(loads, out);
        (out.acceleration, out.holding_force) =
            self.reference_acceleration(state, &motions, loads, out);
        if let Some(c) = self.reference {
            let arm = self.coupler_point - self.bodies[c].centre;
            let pull = loads.coupler_pull + loads.trailing_mass * out.acceleration;
            let pull = Vector3::new(-pull, 0.0, 0.0);
            let (force, moment) = &mut out.wrenches[c];
            *force += pull + Vector3::new(out.holding_force - loads.resistance, 0.0, 0.0);
            *moment += arm.cross(&pull);
        }
        let mut rates = std::mem::take(&mut out.rates);
        rates.clear();
        rates.extend(
            motions
                .iter()
                .enumerate()
                .map(|(i, motion)| self.body_rates(i, state, motion, loads, out)),
        );
        out.rates = rates;
        out.frames = points;
        out.motions = motions;
    }

    /// Centre of body i in its frame at state `b`, ρ = (0, 0, h) + r, and its velocity ṙ.
    fn centre(&self, i: usize, b: &BodyState) -> (Vector3<f64>, Vector3<f64>) {
        (
            Vector3::new(0.0, 0.0, self.bodies[i].centre.z) + b.translation(),
            b.velocity(),
        )
    }

    /// Kinetic and gravitational energy of the bodies in `state`, on the frames of the
    /// evaluation `out` at that state: Σ ½ m |v e_x + ω_f × ρ + ρ̇|² + ½ Σ_k I_k (ω_f,k + θ̇_k)²
    /// (a wheelset's spin without ω_f,y, as its equation has no α_f,y) + m g (sin φ_t ρ_y +
    /// cos φ_t ρ_z), ρ the centre in its frame; the gradient's share is the gradient work
    /// (J).
    pub fn body_energy(&self, state: &VehicleState, out: &VehicleEvaluation) -> f64 {
        self.free_bodies(out)
            .map(|(i, motion, point)| {
                let body = &self.bodies[i];
                let (rho, rho_dot) = self.centre(i, &state.bodies[i]);
                let absolute = motion.absolute_velocity(state.v, &rho, &rho_dot);
                let (turning, _) = self.frame_turning(i, motion, out.acceleration);
                let spin = turning + angular(&state.bodies[i].u);
                let (s, c) = point.cant_angle.sin_cos();
                0.5 * body.mass * absolute.norm_squared()
                    + 0.5 * body.inertia.component_mul(&spin).dot(&spin)
                    + body.mass * GRAVITY * (s * rho.y + c * rho.z)
            })
            .sum()
    }

    /// The rate of [`Self::body_energy`] from the accelerations of `out`: Σ m v_a·(v̇ e_x +
    /// α_f × ρ + ω_f × ρ̇ + ρ̈) + Σ_k I_k (ω_f,k + θ̇_k)(α_f,k + θ̈_k) + m g (φ̇_t (cos φ_t ρ_y −
    /// sin φ_t ρ_z) + sin φ_t ρ̇_y + cos φ_t ρ̇_z), φ̇_t = φ_t′ v (W).
    pub fn body_energy_rate(&self, state: &VehicleState, out: &VehicleEvaluation) -> f64 {
        let (v, v_dot) = (state.v, out.acceleration);
        self.free_bodies(out)
            .map(|(i, motion, point)| {
                let body = &self.bodies[i];
                let b = &state.bodies[i];
                let r = &out.rates[i];
                let (rho, rho_dot) = self.centre(i, &state.bodies[i]);
                let absolute = motion.absolute_velocity(v, &rho, &rho_dot);
                let acceleration = Vector3::new(v_dot, 0.0, 0.0)
                    + motion.angular_acceleration(v_dot).cross(&rho)
                    + motion.angular_velocity.cross(&rho_dot)
                    + Vector3::new(r.u[X], r.u[Y], r.u[Z]);
                let (turning, turning_rate) = self.frame_turning(i, motion, v_dot);
                let spin = turning + angular(&b.u);
                let spin_rate = turning_rate + angular(&r.u);
                let (s, c) = point.cant_angle.sin_cos();
                let cant_rate = point.cant_rate * v;
                let climb = cant_rate * (c * rho.y - s * rho.z) + s * b.u[Y] + c * b.u[Z];
                body.mass * absolute.dot(&acceleration)
                    + body.inertia.component_mul(&spin).dot(&spin_rate)
                    + body.mass * GRAVITY * climb
            })
            .sum()
    }

    /// The bodies with coordinates of their own, with their frames' motion and track point.
    fn free_bodies<'a>(
        &'a self,
        out: &'a VehicleEvaluation,
    ) -> impl Iterator<Item = (usize, &'a FrameMotion, &'a FramePoint)> + 'a {
        out.motions
            .iter()
            .zip(&out.frames)
            .enumerate()
            .filter(|(i, _)| self.bodies[*i].kind != BodyKind::Guided)
            .map(|(i, (motion, point))| (i, motion, point))
    }

    /// The frame's share of body i's angular velocity and acceleration, ω_f and α_f at v̇,
    /// but none about a wheelset's spin axis, whose equation has no α_f,y (rad/s, rad/s²).
    fn frame_turning(
        &self,
        i: usize,
        motion: &FrameMotion,
        v_dot: f64,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let (mut rate, mut acceleration) =
            (motion.angular_velocity, motion.angular_acceleration(v_dot));
        if self.bodies[i].kind == BodyKind::Wheelset {
            (rate.y, acceleration.y) = (0.0, 0.0);
        }
        (rate, acceleration)
    }

    /// v̇ and the holding force H from the reference body's x-equation
    /// m (v̇ + a_t,x) = F_x − R − P − m_t v̇ + H (a_t,x linear in v̇, P the coupler pull, m_t a
    /// lumped train): H = 0 for a free vehicle, v̇ = 0 for one held at speed; both zero
    /// without a carbody.
    fn reference_acceleration(
        &self,
        state: &VehicleState,
        motions: &[FrameMotion],
        loads: &VehicleLoads,
        out: &VehicleEvaluation,
    ) -> (f64, f64) {
        let Some(c) = self.reference else {
            return (0.0, 0.0);
        };
        let m = self.bodies[c].mass;
        let (rho, rho_dot) = self.centre(c, &state.bodies[c]);
        let rest = motions[c].transport_acceleration(&rho, &rho_dot, 0.0).x;
        let force = out.wrenches[c].0.x - loads.resistance - loads.coupler_pull;
        if self.prescribed_speed {
            return (0.0, m * rest - force);
        }
        let per = motions[c].transport_per_acceleration(&rho).x;
        (
            (force - m * rest) / (m * (1.0 + per) + loads.trailing_mass),
            0.0,
        )
    }

    fn add_suspensions(
        &self,
        state: &VehicleState,
        points: &[FramePoint],
        out: &mut VehicleEvaluation,
    ) {
        out.elements.clear();
        for (e, at) in self.suspensions.iter().zip(&self.attachments) {
            let (a, b) = (e.body_a, e.body_b);
            let frames = RelativeFrame::between(&points[a], &points[b]);
            let kinds = (self.bodies[a].kind, self.bodies[b].kind);
            let load = e.load(
                at,
                kinds,
                &state.bodies[a],
                &state.bodies[b],
                &frames,
                state.v,
            );
            let on_b = load.force - frames.rotation.cross(&load.force);
            let turn_b = load.moment - frames.rotation.cross(&load.moment);
            // Both bodies take the force at B's attachment point as it now lies, so that the
            // pair exerts no net couple however far the element is deflected.
            let theta_a = state.bodies[a].rotation(kinds.0);
            let theta_b = state.bodies[b].rotation(kinds.1);
            let arm_a = at.arm_a + theta_a.cross(&at.arm_a) + load.deflection;
            let arm_b = at.arm_b + theta_b.cross(&at.arm_b);
            let (fa, ma) = &mut out.wrenches[a];
            *fa -= load.force;
            *ma -= arm_a.cross(&load.force) + load.moment;
            let (fb, mb) = &mut out.wrenches[b];
            *fb += on_b;
            *mb += arm_b.cross(&on_b) + turn_b;
            out.elements.push(load);
        }
    }

    fn add_contacts(
        &self,
        state: &VehicleState,
        points: &[FramePoint],
        motions: &[FrameMotion],
        out: &mut VehicleEvaluation,
    ) {
        out.contacts.clear();
        out.contact_torque.clear();
        out.track_power = 0.0;
        for (j, &w) in self.wheelsets.iter().enumerate() {
            let b = &state.bodies[w];
            // Relative to the rails, which the irregularities displace from the frame.
            let rails = &points[w].irregularity;
            let v = state.v;
            let pose = WheelsetPose {
                lateral: b.q[Y] - rails.lateral,
                vertical: b.q[Z] - rails.vertical,
                roll: b.q[ROLL] - rails.roll,
                yaw: b.q[YAW],
            };
            let velocity = WheelsetVelocity {
                forward: v * (1.0 - points[w].curvature * b.q[Y]) + b.u[X],
                lateral: b.u[Y] - v * rails.lateral_rate,
                rolling: b.u[PITCH],
                yaw_rate: b.u[YAW] + motions[w].angular_velocity.z,
                vertical: b.u[Z] - v * rails.vertical_rate,
                roll_rate: b.u[ROLL] - v * rails.roll_rate,
            };
            let mut wrench = match self.contact.wrench(&pose, &velocity) {
                Ok(wrench) => wrench,
                Err(loss) => {
                    out.loss.get_or_insert((j, loss));
                    WheelsetWrench::default()
                }
            };
            wrench.force.x += self.cant_ramp_force(w, state, &points[w], &wrench);
            out.track_power += v
                * (wrench.force.y * rails.lateral_rate
                    + wrench.force.z * rails.vertical_rate
                    + wrench.moment.x * rails.roll_rate);
            let (force, moment) = &mut out.wrenches[w];
            *force += wrench.force;
            *moment += wrench.moment;
            // The spin turns about the axle, so the rails' torque on it is M·a, whose power
            // M·a ω is the one the contact's slip velocities take from the spin.
            out.contact_torque
                .push(wrench.moment.dot(&axle_direction(&pose)));
            out.contacts.push(wrench);
        }
    }

    /// Along a cant ramp the rail heads rise and fall along x at dz/dx = φ_t′ y_P, so the
    /// rails' surface normals lean back by that slope and the normal forces pull on the
    /// wheelset along the track by F_x = −φ_t′ (ρ_P × F)_x summed over its contacts, i.e.
    /// −φ_t′ times the moment of the rails' wrench about the track's x axis (the frame's,
    /// through the centre line in the rail plane) (N). Its power −ω_f,x M_O,x is what the
    /// rolling frame's lift of the contact points takes from the bodies.
    fn cant_ramp_force(
        &self,
        w: usize,
        state: &VehicleState,
        point: &FramePoint,
        wrench: &WheelsetWrench,
    ) -> f64 {
        let (rho, _) = self.centre(w, &state.bodies[w]);
        let about_axis = wrench.moment.x + rho.cross(&wrench.force).x;
        -point.cant_rate * about_axis
    }

    /// Each motor's reaction on its housing.
    fn add_drives(&self, loads: &VehicleLoads, out: &mut VehicleEvaluation) {
        for (d, &torque) in self.drives.iter().zip(loads.drive_torque) {
            let (i, force, moment) = self.reaction(d, torque);
            let wrench = &mut out.wrenches[i];
            wrench.0 += force;
            wrench.1 += moment;
        }
    }

    /// The load by which drive d's motor, turning its axle with torque T (N·m), reacts on its
    /// housing: the couple −T about the axle's direction, (housing, 0, (0, −T, 0)) in the
    /// housing's frame axes (N, N·m). The housing's mounting elements carry it on.
    fn reaction(&self, d: &WheelsetDrive, torque: f64) -> BodyLoad {
        (d.housing, Vector3::zeros(), Vector3::new(0.0, -torque, 0.0))
    }

    /// The rate β̇_h at which the housing of drive j's motor turns about its axle's direction,
    /// at chainage s and speed v (m, m/s), `body(i)` the state of body i: minus the power of
    /// the motor's reaction to a unit torque, its reaction's power being −T β̇_h (rad/s). The
    /// motor turns its axle at ω_w − β̇_h relative to its housing.
    pub fn housing_rate(
        &self,
        j: usize,
        track: &dyn TrackLine,
        s: f64,
        v: f64,
        body: impl Fn(usize) -> BodyState,
    ) -> f64 {
        let (i, force, moment) = self.reaction(&self.drives[j], 1.0);
        let motion = FrameMotion::of(&track.at(s + self.bodies[i].centre.x), v);
        -self.wrench_power(i, &body(i), v, &motion, &force, &moment)
    }

    /// Power of the wrench (F, M) on body i in state `b` at speed v (m/s), F·v_a + M·ω_a,
    /// with the absolute velocity of its centre and its angular velocity as
    /// [`Self::body_energy`] takes them (W).
    fn wrench_power(
        &self,
        i: usize,
        b: &BodyState,
        v: f64,
        motion: &FrameMotion,
        force: &Vector3<f64>,
        moment: &Vector3<f64>,
    ) -> f64 {
        if self.bodies[i].kind == BodyKind::Guided {
            return 0.0;
        }
        let (rho, rho_dot) = self.centre(i, b);
        let velocity = motion.absolute_velocity(v, &rho, &rho_dot);
        let (turning, _) = self.frame_turning(i, motion, 0.0);
        force.dot(&velocity) + moment.dot(&(turning + angular(&b.u)))
    }

    /// q̇ = u and u̇ of body i: m (u̇ + a_t) = F (with v̇ along x unless it is the reference),
    /// I (θ̈ + α_f) = M, and for a wheelset the gyroscopic moments I_y ω (Ω_z, −φ̇) about x and
    /// z and the spin (I_y + J_drive) ω̇ = T_drive + M_contact,y.
    fn body_rates(
        &self,
        i: usize,
        state: &VehicleState,
        motion: &FrameMotion,
        loads: &VehicleLoads,
        out: &VehicleEvaluation,
    ) -> BodyState {
        let body = &self.bodies[i];
        if body.kind == BodyKind::Guided {
            return BodyState::default();
        }
        let b = &state.bodies[i];
        let v_dot = out.acceleration;
        let (force, moment) = &out.wrenches[i];
        let (rho, rho_dot) = self.centre(i, &state.bodies[i]);
        let linear = force / body.mass - motion.transport_acceleration(&rho, &rho_dot, v_dot);
        let alpha = motion.angular_acceleration(v_dot);
        let mut rates = BodyState::default();
        for k in 0..6 {
            if body.kind.has_position(k) {
                rates.q[k] = b.u[k];
            }
        }
        rates.u[X] = linear.x - v_dot;
        rates.u[Y] = linear.y;
        rates.u[Z] = linear.z;
        let inertia = &body.inertia;
        match (body.kind, self.spin_slots[i]) {
            (BodyKind::Wheelset, Some((j, drive))) => {
                let torque = drive
                    .and_then(|d| loads.drive_torque.get(d))
                    .copied()
                    .unwrap_or(0.0);
                let attached = drive
                    .and_then(|d| loads.drive_inertia.get(d))
                    .copied()
                    .unwrap_or(0.0);
                let spin = b.u[PITCH];
                let yaw_rate = b.u[YAW] + motion.angular_velocity.z;
                rates.u[ROLL] = (moment.x + inertia.y * spin * yaw_rate) / inertia.x - alpha.x;
                let roll_rate = b.u[ROLL] + motion.angular_velocity.x;
                rates.u[YAW] = (moment.z - inertia.y * spin * roll_rate) / inertia.z - alpha.z;
                rates.u[PITCH] = (torque + out.contact_torque[j]) / (inertia.y + attached);
            }
            _ => {
                rates.u[ROLL] = moment.x / inertia.x - alpha.x;
                rates.u[PITCH] = moment.y / inertia.y - alpha.y;
                rates.u[YAW] = moment.z / inertia.z - alpha.z;
            }
        }
        if body.kind == BodyKind::Carbody {
            rates.u[X] = 0.0;
        }
        rates
    }
}
