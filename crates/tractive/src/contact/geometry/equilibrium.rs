//! Vertical equilibrium: the wheelset height and roll at which the elastic (Hertz) contact
//! forces carry the given wheel loads, and the same for any vertical force model (another
//! normal contact, or normal and creep forces together).

use crate::contact::normal::Material;

use super::contact_point::{
    ContactPoint, WheelContacts, WheelsetContacts, WheelsetPose, MAX_CONTACTS_PER_WHEEL,
};
use super::layout::GeometryError;
use super::search::ContactGeometry;

/// Relative tolerance on the carried loads; the search's rounding noise in the penetration
/// (~1e−13 m against ~5e−5 m) limits it to a few 1e−9.
pub const LOAD_TOLERANCE: f64 = 1e-8;

/// Pose step of the finite-difference Jacobian of [`ContactGeometry::balance_vertical`] (m).
pub const BALANCE_STEP: f64 = 1e-8;

/// Vertical loads on the wheels, positive downwards onto the rails (N).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelLoads {
    /// Left wheel load (N).
    pub left: f64,
    /// Right wheel load (N).
    pub right: f64,
}

/// The loaded wheelset: pose, contact points and their normal forces.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Equilibrium {
    /// Wheelset pose carrying the loads.
    pub pose: WheelsetPose,
    /// Contact points at that pose (penetration > 0 where loaded).
    pub contacts: WheelsetContacts,
    /// Normal force of each contact, in the order of `contacts.left.iter()` and
    /// `contacts.right.iter()` (N); zero where not penetrating.
    pub normal_forces: [[f64; MAX_CONTACTS_PER_WHEEL]; 2],
}

impl Equilibrium {
    /// Vertical force carried by the left (index 0) or right (1) wheel, Σ N·cos δ (N).
    pub fn vertical_force(&self, side: usize) -> f64 {
        let wheel = if side == 0 {
            &self.contacts.left
        } else {
            &self.contacts.right
        };
        wheel
            .iter()
            .zip(self.normal_forces[side])
            .map(|(p, n)| n * p.contact_angle.cos())
            .sum()
    }
}

/// Vertical force of one wheel and its derivatives with respect to the height and roll of the
/// wheelset: rigid-body motion moves a contact's wheel point along the common normal by
/// n·δP with δP = δz e_z + δφ e_x × (P − C), lowering the penetration by as much (N, N/m, N/rad).
fn wheel_force(
    wheel: &WheelContacts,
    pose: &WheelsetPose,
    r0: f64,
    material: &Material,
    forces: &mut [f64; MAX_CONTACTS_PER_WHEEL],
) -> Result<(f64, f64, f64), GeometryError> {
    let (mut f, mut df_dz, mut df_dphi) = (0.0, 0.0, 0.0);
    for (slot, p) in forces.iter_mut().zip(wheel.iter()) {
        let (n, dn) = p.hertz_force(material)?;
        *slot = n;
        let (s, c) = p.contact_angle.sin_cos();
        let (ny, nz) = (-p.side.sign() * s, c);
        let dy = p.position[1] - pose.lateral;
        let dz = p.position[2] - (r0 + pose.vertical);
        let gap_phi = -ny * dz + nz * dy;
        f += n * nz;
        df_dz -= dn * nz * nz;
        df_dphi -= dn * nz * gap_phi;
    }
    Ok((f, df_dz, df_dphi))
}

impl ContactGeometry<'_> {
    /// Height and roll at which Hertz contact forces carry `loads` at the given lateral
    /// displacement and yaw: Newton on (z, φ) for Σ N_k cos δ_k = Q per wheel, starting from the
    /// rigid contact lowered by the single-contact Hertz approach (N > 0 on both wheels).
    pub fn vertical_equilibrium(
        &self,
        lateral: f64,
        yaw: f64,
        loads: WheelLoads,
        material: &Material,
    ) -> Result<Equilibrium, GeometryError> {
        for value in [loads.left, loads.right] {
            if !(value.is_finite() && value > 0.0) {
                return Err(GeometryError::Dimension {
                    name: "wheel load",
                    value,
                });
            }
        }
        let r0 = self.nominal_radius();
        let (mut pose, rigid) = self.rigid_contact(lateral, yaw, None)?;
        // Start: lower by the approach of the deepest contact carrying the mean load alone.
        if let Some(p) = rigid.left.deepest() {
            let probe = ContactPoint {
                penetration: 1.0,
                ..*p
            };
            let (k, _) = probe.hertz_force(material)?;
            pose.vertical -= (0.5 * (loads.left + loads.right) / k).powf(2.0 / 3.0);
        }
        let fail = GeometryError::LoadsNotCarried { lateral };
        for _ in 0..100 {
            let contacts = self.search(&pose);
            let mut forces = [[0.0; MAX_CONTACTS_PER_WHEEL]; 2];
            let (fl, al, bl) = wheel_force(&contacts.left, &pose, r0, material, &mut forces[0])?;
            let (fr, ar, br) = wheel_force(&contacts.right, &pose, r0, material, &mut forces[1])?;
            let (rl, rr) = (fl - loads.left, fr - loads.right);
            if rl.abs() <= LOAD_TOLERANCE * loads.left && rr.abs() <= LOAD_TOLERANCE * loads.right {
                return Ok(Equilibrium {
                    pose,
                    contacts,
                    normal_forces: forces,
                });
            }
            if fl <= 0.0 || fr <= 0.0 {
                // A wheel is off its rail: lower that side (height and roll).
                let lift = 1e-5;
                pose.vertical -= lift;
                pose.roll += if fl <= 0.0 { -lift } else { lift } / self.half_tape_distance();
                continue;
            }
            let det = al * br - bl * ar;
            if det.abs() < f64::MIN_POSITIVE {
                return Err(fail);
            }
            let dz = -(rl * br - bl * rr) / det;
            let dphi = -(al * rr - ar * rl) / det;
            // Damping: at most a tenth of a millimetre / milliradian per step.
            pose.vertical += dz.clamp(-1e-4, 1e-4);
            pose.roll += dphi.clamp(-1e-4, 1e-4);
        }
        Err(fail)
    }

    /// Height and roll from `start` at which `vertical(pose)`, the vertical forces (left,
    /// right) of any contact model (N), equal `loads` within `tolerance` (relative): Newton on
    /// (z, φ) with a forward-difference Jacobian (steps [`BALANCE_STEP`] and
    /// [`BALANCE_STEP`]/e₀), steps of at most 0.1 mm / 0.1 mrad; a wheel carrying nothing is
    /// lowered onto its rail first.
    pub fn balance_vertical<E: From<GeometryError>>(
        &self,
        start: WheelsetPose,
        loads: WheelLoads,
        tolerance: f64,
        mut vertical: impl FnMut(&WheelsetPose) -> Result<(f64, f64), E>,
    ) -> Result<WheelsetPose, E> {
        let mut pose = start;
        let e0 = self.half_tape_distance();
        for _ in 0..100 {
            let (fl, fr) = vertical(&pose)?;
            let (rl, rr) = (fl - loads.left, fr - loads.right);
            if rl.abs() <= tolerance * loads.left && rr.abs() <= tolerance * loads.right {
                return Ok(pose);
            }
            if fl <= 0.0 || fr <= 0.0 {
                let lift = 1e-5;
                pose.vertical -= lift;
                pose.roll += if fl <= 0.0 { -lift } else { lift } / e0;
                continue;
            }
            let dz = WheelsetPose {
                vertical: pose.vertical + BALANCE_STEP,
                ..pose
            };
            let dphi = WheelsetPose {
                roll: pose.roll + BALANCE_STEP / e0,
                ..pose
            };
            let (zl, zr) = vertical(&dz)?;
            let (pl, pr) = vertical(&dphi)?;
            let (al, ar) = ((zl - fl) / BALANCE_STEP, (zr - fr) / BALANCE_STEP);
            let (bl, br) = ((pl - fl) * e0 / BALANCE_STEP, (pr - fr) * e0 / BALANCE_STEP);
            let det = al * br - bl * ar;
            if det.is_nan() || det.abs() < f64::MIN_POSITIVE {
                break;
            }
            let step_z = -(rl * br - bl * rr) / det;
            let step_phi = -(al * rr - ar * rl) / det;
            pose.vertical += step_z.clamp(-1e-4, 1e-4);
            pose.roll += step_phi.clamp(-1e-4, 1e-4);
        }
        Err(GeometryError::LoadsNotCarried {
            lateral: pose.lateral,
        }
        .into())
    }
}
