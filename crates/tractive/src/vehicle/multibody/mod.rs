//! The vehicle as a multibody system in track-following frames.
//!
//! # Coordinates
//! Every body rides in its own frame, which moves along the track centre line at the
//! vehicle's reference speed v, at the chainage s + x_c of the body's nominal position (s the
//! reference chainage, that of the carbody when there is one). The frame is rolled by the
//! track's cant and turns with its curvature (see [`track_frame`]). Relative to its frame a
//! body has the coordinates q = (x, y, z, φ, θ, ψ): x forward, y left, z up from its nominal
//! centre, small roll, pitch and yaw. The carbody's x is zero by definition (its chainage is
//! the reference); a wheelset's pitch is its spin, of which only the rate ω is a state.
//!
//! # Equations of motion
//! With F and M the resultant force and moment on a body (own frame axes, about its centre),
//! ρ = (0, 0, h) + r its centre in the frame, and the frame's angular velocity ω_f, angular
//! acceleration α_f and origin acceleration a_O (from v, v̇, κ, κ′, φ_t, φ_t′):
//!
//! ```text
//! m (r̈ + a_O + α_f × ρ + ω_f × (ω_f × ρ) + 2 ω_f × ṙ) = F + m g_f
//! I_x (φ̈ + α_f,x) = M_x,   I_y (θ̈ + α_f,y) = M_y,   I_z (ψ̈ + α_f,z) = M_z
//! ```
//!
//! with principal inertias (the bodies' own gyroscopic terms ω × Iω are of second order in
//! the small rotations and left out), except for a wheelset, which spins at ω about its axle:
//!
//! ```text
//! I_x (φ̈ + α_f,x) = M_x + I_y ω Ω_z,   I_z (ψ̈ + α_f,z) = M_z − I_y ω Ω_x,
//! (I_y + J_drive) ω̇ = T_drive + M_contact·a,
//! ```
//!
//! Ω_z = ψ̇ + ω_f,z and Ω_x = φ̇ + ω_f,x its absolute yaw and roll rates (so the gyroscopic
//! pair does no work), a = (−sin ψ cos φ, cos ψ cos φ, sin φ) its axle: the spin takes the
//! rails' moment about the axle, whose power M·a ω is the one the contact's slip velocities
//! draw from it. The axleboxes' moments about the axle go into the bearings, not into the
//! spin. The reference acceleration v̇ is the x-equation of the carbody (a_O,x =
//! v̇), or zero when the speed is prescribed; every other body's x-equation then gives its
//! ẍ relative to the moving frame.
//!
//! # Energy
//! The bodies' kinetic energy is counted in absolute velocities, ½ m |v e_x + ω_f × ρ + ρ̇|² +
//! ½ Σ_k I_k (ω_f,k + θ̇_k)² (a wheelset's spin without ω_f,y, which its equation leaves out),
//! their gravitational energy as m g (sin φ_t ρ_y + cos φ_t ρ_z) in the rolled frame (the
//! gradient's share is booked as gradient work), so that the frames' turning and rolling
//! exchange no energy with the bodies unaccounted. A motor's reaction on its housing does work
//! as the housing turns, −T β̇_h for a housing turning at β̇_h about the axle's direction
//! ([`vehicle::MultibodyVehicle::housing_rate`]); the motor pays it by turning its axle at
//! ω_w − β̇_h relative to its housing, the speed its drive is given. (A rigid drive's
//! rotor is accelerated with the axle's ω̇_w, not with ω̇_w − β̈_h: a bounded error in its
//! kinetic energy, of order J_m i² ω_w β̇_h.)
//!
//! # Forces
//! Gravity in each frame; the suspension elements ([`suspension`]) between pairs of bodies,
//! preloaded by the static equilibrium ([`statics`]); the wheel–rail contact of every wheel
//! ([`wheel_rail`]), along a cant ramp with the longitudinal pull −φ_t′ M_O,x of the rail
//! heads' slope (M_O,x the rails' moment about the track axis); each motor's torque on its
//! wheelset and its reaction −T on its housing, a body of its own that its mounting's
//! elements hang on the axle and the frame (nose-suspended) or in the frame ([`build`]); the running resistance at the carbody's centre and the
//! train's pull at the coupler. The load transfer between axles during a start-up is not
//! added anywhere: it follows from these forces and the heights at which they act.
//!
//! # Approximations, stated once
//! Rotations are small: attachment points move by θ × p. Each element's force acts on both
//! bodies at B's attachment point as it lies, so a deflected, preloaded spring shifts the
//! load it carries (the P-δ effect of a secondary spring sheared by the tractive effort); its
//! work then differs from the spring's energy change by terms of second order in the
//! rotations. The contact geometry comes from a rigid-contact table
//! over the wheelset's lateral position at zero yaw; a yawed wheel's point moves ahead of its
//! axle plane by the first-order lead x_c = a_x r n_y/n_z (where the wheel's surface normal
//! has no x part, as the rail's has none), its penetration stays the zero-yaw one. Frames relative to each other are taken to first order in their relative angle
//! (at most the angle a curve turns over the vehicle's length).

pub mod body;
pub mod build;
pub mod bump_stop;
pub mod statics;
pub mod suspension;
pub mod track_frame;
pub mod vehicle;
pub mod wheel_rail;

#[cfg(test)]
mod tests;

pub use body::{BodyKind, BodyState, RigidBody};
pub use bump_stop::BumpStop;
pub use statics::{settle, StaticsError};
pub use suspension::{ElementLoad, Suspension};
pub use track_frame::{FramePoint, SteadyCurve, StraightTrack, TrackLine};
pub use vehicle::{
    MultibodyVehicle, VehicleError, VehicleEvaluation, VehicleLoads, VehicleState, WheelsetDrive,
};
pub use wheel_rail::{ContactLoss, WheelForce, WheelRail, WheelsetWrench};
