//! Wheel and rail profiles: smooth curves z(y) with value, slope and curvature.
//!
//! # Conventions
//! All lengths are metres inside; files and published definitions in mm are converted at the
//! boundary.
//! - **Wheel** profile, in the wheel's own frame: y lateral from the tape circle (y = 0),
//!   positive towards the field side (the outer face), so the flange lies at y < 0 and the flange
//!   back of S1002 at y = −70 mm; z is the radius increase over the tape-circle radius (positive
//!   up the flange: the flange tip is at z ≈ +28 mm). Rolling radius at y is r₀ + z(y).
//! - **Rail** profile, in the rail's own upright frame: y lateral from the head centre line,
//!   positive towards the field side (the gauge corner lies at y < 0); z upward, the crown at
//!   z = 0. Inclination is not part of the profile: the contact geometry rotates the rail frame
//!   by [`Inclination`] (top tilted towards the track centre). A rail that is already inclined
//!   (e.g. the Manchester benchmark file) is used with [`Inclination::None`].
//!
//! # Representation
//! Generated profiles (S1002, UIC60) keep their exact piecewise definition (lines, arcs,
//! polynomials): values are the definition itself, and slope is continuous to the definition's
//! own accuracy (S1002 joins agree to ~1e−5 in slope, UIC60 joins are tangencies). Imported
//! profiles are natural cubic splines through the points (continuous slope and curvature). Where
//! an arc ends in a vertical tangent (S1002 at y = −70 mm) the slope is large but finite.

mod curve;
mod error;
pub mod import;
pub mod s1002;
mod segment;
pub mod simpack;
pub mod smoothing;
mod spline;
mod track;
pub mod uic60;

pub use curve::{Profile, ProfileKind, MAX_SPAN, MIN_POINTS, MIN_SPAN};
pub use error::{Problem, ProfileError};
pub use s1002::S1002Params;
pub use segment::ProfileSample;
pub use track::{Inclination, TrackGauge, WheelsetDims};
