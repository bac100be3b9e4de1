//! The values components exchange during one evaluation: plain structs, one per kind of part.
//!
//! Every evaluation runs in three passes over the components (see [`super::component`]):
//! `publish` fills the kinematic values from the states (speeds, positions), `forward` the
//! forces, torques and attached inertias from the motors down to the body, `backward` the
//! accelerations from the body back up to the motors.

/// What the traction circuit reports.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CircuitPort {
    /// Current drawn from the line, A.
    pub line_current: f64,
    /// Largest armature current of any branch (the main current I_t), A.
    pub main_current: f64,
}

/// One motor's shaft.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MotorPort {
    /// Rotor angular velocity ω_m, rad/s (published by the drive).
    pub speed: f64,
    /// Electromagnetic torque M_e, N·m (written by the circuit).
    pub torque: f64,
}

/// One wheelset.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelsetPort {
    /// Angular velocity ω_w, rad/s (published by the wheelset); on the multibody vehicle the
    /// axle's relative to its motor's housing, ω_w − β̇_h, the speed the drive turns.
    pub speed: f64,
    /// Torque the drive applies, N·m, with any rotor inertia taken as rigidly attached (forward).
    pub drive_torque: f64,
    /// Inertia the drive attaches rigidly to the wheelset, kg·m² (forward).
    pub drive_inertia: f64,
    /// Angular acceleration ω̇_w, rad/s² (forward when the wheelset creeps, backward when it rolls).
    pub acceleration: f64,
    /// Longitudinal force of the rails on both wheels, N.
    pub contact_force: f64,
    /// Longitudinal force of the rail on the left wheel, N.
    pub left_contact_force: f64,
    /// Longitudinal creepage ξ of the left wheel, -.
    pub creepage: f64,
    /// The larger of the two wheels' Y/Q over Nadal's flange-climb limit, - (multibody vehicle).
    pub flange_climb_ratio: f64,
}

/// The vehicle body.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyPort {
    /// Chainage, m (published).
    pub position: f64,
    /// Speed, m/s (published).
    pub speed: f64,
    /// Σ forces the wheelsets apply along the track, N (forward).
    pub force: f64,
    /// Σ masses the other parts attach rigidly, kg (forward; rolling wheelsets, as J/r²).
    pub attached_mass: f64,
    /// Running, gradient and curve resistance of the body itself, N (forward).
    pub resistance: f64,
    /// Acceleration, m/s² (backward).
    pub acceleration: f64,
    /// Running, gradient and curve resistance of the whole train, N (for the output).
    pub train_resistance: f64,
    /// Pull of the first coupler behind the body, N (forward).
    pub coupler_force: f64,
}

/// Every port of an assembled system.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Ports {
    pub circuit: CircuitPort,
    pub motors: Vec<MotorPort>,
    pub wheelsets: Vec<WheelsetPort>,
    pub body: BodyPort,
}

impl Ports {
    /// Ports for a vehicle with the given numbers of motors and wheelsets.
    pub fn new(motors: usize, wheelsets: usize) -> Ports {
        Ports {
            motors: vec![MotorPort::default(); motors],
            wheelsets: vec![WheelsetPort::default(); wheelsets],
            ..Ports::default()
        }
    }

    /// Zero the sums that the forward pass accumulates.
    pub fn clear_loads(&mut self) {
        self.body.force = 0.0;
        self.body.attached_mass = 0.0;
        self.body.train_resistance = 0.0;
        self.body.resistance = 0.0;
        self.body.coupler_force = 0.0;
    }
}
