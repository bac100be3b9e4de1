//! The vehicle at rest: its static equilibrium on its wheels, and the suspension preloads that
//! make that equilibrium the nominal position.
//!
//! Newton's method on every position coordinate (velocities zero) drives the resultant force
//! and moment of every body to zero, starting from the nominal position with each wheelset
//! pressed into its rails by the penetration of its share of the weight. The deflected
//! equilibrium q* found with unloaded springs is then moved back to the nominal position: each
//! element gets the preload f₀ = f(q*) − f(q₀) (and m₀ likewise), q₀ being q* with every body
//! but the wheelsets at zero. Element forces and moments are linear in the coordinates, so q₀
//! holds the same element forces and wheel loads as q*; the forces act at the attachment
//! points as they lie, which differ between q* and q₀ by the sag, so a Newton solve from q₀
//! settles the bodies a little away from it, and the correction is repeated from there until
//! the sag is negligible.

use nalgebra::{DMatrix, DVector, Vector3};

use super::body::{BodyKind, BodyState, ROLL, Y, Z};
use super::track_frame::TrackLine;
use super::vehicle::{MultibodyVehicle, VehicleEvaluation, VehicleLoads, VehicleState};

/// Newton iterations allowed.
const MAX_ITERATIONS: usize = 60;
/// Converged when every body's resultant is below this fraction of the vehicle's weight (-):
/// above the online contact search's force noise, of order 10⁻⁹ of the weight (its points'
/// refinement is not smooth at that level), far below any load a user reads.
const FORCE_TOLERANCE: f64 = 1e-8;
/// Finite-difference step of the static Jacobian (m or rad).
const STEP: f64 = 1e-8;
/// Passes of the preload correction: each leaves a sag about 10⁻³ of the one before.
const PRELOAD_PASSES: usize = 3;

/// Why no static equilibrium was found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StaticsError {
    /// Newton's method did not converge (an unrestrained body, or a mechanism).
    #[error("no static equilibrium found after {MAX_ITERATIONS} Newton iterations (largest residual force {residual:.3e} N): is a body without support in some direction?")]
    NotConverged {
        /// Largest residual force or moment (N, N·m).
        residual: f64,
    },
    /// A body sinks so far under the weight it carries that its centre of gravity would lie
    /// below the rails: its springs are far too soft for its load.
    #[error("the {body} sinks {sag_m:.3} m at rest under the weight it carries, which puts its centre of gravity ({height_m} m above the rails) below them: the springs that carry it are too soft for its mass")]
    Sinks {
        /// Name of the body.
        body: String,
        /// Its static sag (m, downwards).
        sag_m: f64,
        /// Height of its centre of gravity above the rails at the nominal position (m).
        height_m: f64,
    },
}

/// The track seen from chainage s₀: the statics place the vehicle at s = 0 of it.
struct FromChainage<'a> {
    track: &'a dyn TrackLine,
    start: f64,
}

impl TrackLine for FromChainage<'_> {
    fn at(&self, s: f64) -> super::track_frame::FramePoint {
        self.track.at(self.start + s)
    }
}

/// The free position coordinates as (body, coordinate) pairs.
fn coordinates(vehicle: &MultibodyVehicle) -> Vec<(usize, usize)> {
    vehicle
        .bodies()
        .iter()
        .enumerate()
        .flat_map(|(i, b)| {
            (0..6)
                .filter(move |&k| b.kind.has_position(k))
                .map(move |k| (i, k))
        })
        .collect()
}

/// Resultant force or moment on every free coordinate at the positions `x` (N, N·m).
fn residual(
    vehicle: &MultibodyVehicle,
    track: &dyn TrackLine,
    free: &[(usize, usize)],
    x: &DVector<f64>,
    scratch: &mut VehicleEvaluation,
) -> DVector<f64> {
    let state = place(vehicle, free, x);
    let n = vehicle.drives().len();
    let zeros = vec![0.0; n];
    let loads = VehicleLoads {
        drive_torque: &zeros,
        drive_inertia: &zeros,
        ..VehicleLoads::default()
    };
    vehicle.evaluate(track, &state, &loads, scratch);
    DVector::from_iterator(
        free.len(),
        free.iter().map(|&(i, k)| {
            let (force, moment) = &scratch.wrenches[i];
            if k < 3 {
                force[k]
            } else {
                moment[k - 3]
            }
        }),
    )
}

fn place(vehicle: &MultibodyVehicle, free: &[(usize, usize)], x: &DVector<f64>) -> VehicleState {
    let mut state = vehicle.nominal_state(0.0, 0.0);
    for (&(i, k), value) in free.iter().zip(x.iter()) {
        state.bodies[i].q[k] = *value;
    }
    state
}

/// The static equilibrium q* with unloaded springs, by damped Newton.
fn equilibrium(
    vehicle: &MultibodyVehicle,
    track: &dyn TrackLine,
    free: &[(usize, usize)],
) -> Result<DVector<f64>, StaticsError> {
    let weight = vehicle.total_mass() * crate::track::GRAVITY;
    let mut x = DVector::zeros(free.len());
    let per_wheel = weight / (2.0 * vehicle.wheelsets().len().max(1) as f64);
    let stiffness = vehicle.contact().centred_hertz_constants()[0];
    let touching = vehicle
        .contact()
        .table()
        .at(0.0)
        .map_or(0.0, |s| s.vertical);
    let sink = if stiffness > 0.0 {
        (per_wheel / stiffness).powf(2.0 / 3.0)
    } else {
        0.0
    };
    // Each wheelset starts on its own rails, where the irregularities put them.
    for (row, &(i, k)) in free.iter().enumerate() {
        let body = &vehicle.bodies()[i];
        if body.kind == BodyKind::Wheelset {
            let rails = track.at(body.centre.x).irregularity;
            x[row] = match k {
                Y => rails.lateral,
                Z => rails.vertical + touching - sink,
                ROLL => rails.roll,
                _ => 0.0,
            };
        }
    }
    newton(vehicle, track, free, x)
}

/// Damped Newton iterations from `x` to a vanishing resultant on every free coordinate.
fn newton(
    vehicle: &MultibodyVehicle,
    track: &dyn TrackLine,
    free: &[(usize, usize)],
    mut x: DVector<f64>,
) -> Result<DVector<f64>, StaticsError> {
    let mut scratch = VehicleEvaluation::default();
    let weight = vehicle.total_mass() * crate::track::GRAVITY;
    let mut r = residual(vehicle, track, free, &x, &mut scratch);
    for _ in 0..MAX_ITERATIONS {
        if r.amax() < FORCE_TOLERANCE * weight {
            return Ok(x);
        }
        let mut jac = DMatrix::zeros(free.len(), free.len());
        for c in 0..free.len() {
            let mut shifted = x.clone();
            shifted[c] += STEP;
            let column = (residual(vehicle, track, free, &shifted, &mut scratch) - &r) / STEP;
            jac.set_column(c, &column);
        }
        let Some(step) = jac.lu().solve(&(-&r)) else {
            break;
        };
        let mut scale = 1.0;
        loop {
            let trial = &x + &step * scale;
            let r_trial = residual(vehicle, track, free, &trial, &mut scratch);
            if r_trial.norm() < r.norm() || scale < 1e-3 {
                x = trial;
                r = r_trial;
                break;
            }
            scale *= 0.5;
        }
    }
    if r.amax() < FORCE_TOLERANCE * weight {
        Ok(x)
    } else {
        Err(StaticsError::NotConverged { residual: r.amax() })
    }
}

/// Refuses an equilibrium `x` that has a body other than a wheelset sunk below the rails (the
/// lowest such body is named, its springs being the likeliest cause).
fn check_sag(
    vehicle: &MultibodyVehicle,
    free: &[(usize, usize)],
    x: &DVector<f64>,
) -> Result<(), StaticsError> {
    for (&(i, k), &z) in free.iter().zip(x.iter()).rev() {
        let body = &vehicle.bodies()[i];
        if k == Z && body.kind != BodyKind::Wheelset && -z > body.centre.z {
            return Err(StaticsError::Sinks {
                body: body.name.clone(),
                sag_m: -z,
                height_m: body.centre.z,
            });
        }
    }
    Ok(())
}

/// Finds the static equilibrium, sets every element's preload so that it is the nominal
/// position (see the module docs), and returns that state at chainage s, at rest.
pub fn settle(
    vehicle: &mut MultibodyVehicle,
    track: &dyn TrackLine,
    s: f64,
) -> Result<VehicleState, StaticsError> {
    let free = coordinates(vehicle);
    let shifted = FromChainage { track, start: s };
    let track: &dyn TrackLine = &shifted;
    for e in vehicle.suspensions_mut() {
        e.preload = Vector3::zeros();
        e.moment_preload = Vector3::zeros();
    }
    let mut deflected = equilibrium(vehicle, track, &free)?;
    check_sag(vehicle, &free, &deflected)?;
    let mut scratch = VehicleEvaluation::default();
    for _ in 0..PRELOAD_PASSES {
        let mut nominal = deflected.clone();
        for (row, &(i, _)) in free.iter().enumerate() {
            if vehicle.bodies()[i].kind != BodyKind::Wheelset {
                nominal[row] = 0.0;
            }
        }
        residual(vehicle, track, &free, &deflected, &mut scratch);
        let at_deflected = scratch.elements.clone();
        residual(vehicle, track, &free, &nominal, &mut scratch);
        for ((e, d), n) in vehicle
            .suspensions_mut()
            .iter_mut()
            .zip(&at_deflected)
            .zip(&scratch.elements)
        {
            e.preload += d.force - n.force;
            e.moment_preload += d.moment - n.moment;
        }
        deflected = newton(vehicle, track, &free, nominal)?;
    }
    let settled = deflected;
    let mut state = place(vehicle, &free, &settled);
    state.s = s;
    state
        .bodies
        .iter_mut()
        .for_each(|b: &mut BodyState| b.u = [0.0; 6]);
    Ok(state)
}
