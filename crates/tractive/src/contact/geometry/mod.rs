//! Wheel–rail contact geometry: contact search, contact tables and wheelset geometry functions.
//!
//! # Frames
//! Track axes: x forward, y to the left, z up; origin on the track centre line in the
//! top-of-rail plane (the highest point of each inclined rail is at z = 0), x = 0 at the axle
//! centre. The left rail's upright profile frame (see [`crate::contact::profile`]) is turned by
//! the inclination α (top towards the track centre) and shifted so that its gauge point, at the
//! measuring depth below the top on the gauge side, lies at y = gauge/2; the right rail is the
//! mirror image about the centre line. The wheels' profile y runs towards the field side, i.e.
//! +y for the left wheel and −y for the right one; the tape circles are back-to-back/2 +
//! tape offset from the centre. The pose is [`WheelsetPose`].
//!
//! # Pieces
//! - [`ContactGeometry::search`]: all local minima of the wheel–rail distance per wheel (tread,
//!   flange, two-point), with yaw (method in `search.rs`).
//! - [`ContactGeometry::rigid_contact`]: height and roll with both wheels just touching.
//! - [`ContactTable`]: rigid contact over a lateral grid (zero yaw), with Δr(y), contact-angle
//!   difference, roll, [`ContactTable::equivalent_conicity`] (EN 15302 harmonic linearisation)
//!   and [`ContactTable::kinematic_wavelength`] (Klingel).
//! - [`ContactGeometry::vertical_equilibrium`]: height and roll carrying given wheel loads with
//!   Hertz contact forces (`contact::normal`); [`ContactGeometry::balance_vertical`] the same for
//!   any vertical force model (semi-Hertzian patches, normal and creep forces together).
//! - [`ContactGeometry::separation`]: the undeformed wheel–rail separation across the profile,
//!   for the semi-Hertzian patches of `contact::non_elliptic`.

mod conicity;
mod contact_point;
mod equilibrium;
mod layout;
mod rigid;
mod search;
mod table;
mod yaw_table;

pub use contact_point::{
    ContactPoint, PatchKind, PrincipalCurvatures, Side, WheelContacts, WheelsetContacts,
    WheelsetPose, FLANGE_CONTACT_ANGLE, MAX_CONTACTS_PER_WHEEL,
};
pub use equilibrium::{Equilibrium, WheelLoads, BALANCE_STEP, LOAD_TOLERANCE};
pub use layout::{GeometryError, RailPlacement};
pub use rigid::RIGID_TOLERANCE;
pub use search::{search, ContactGeometry, FlangeCrest, SeparationSample, COARSE_STEP, REPORT_GAP};
pub use table::{ContactTable, TableSample, FOLD_SLOPE};
pub use yaw_table::YawContactTable;

#[cfg(test)]
mod tests;
