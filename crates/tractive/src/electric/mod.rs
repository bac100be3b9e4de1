//! Traction circuit: magnetisation, motor groupings (paper eq. 2.1–2.6).
//!
//! - [`magnetisation`]: the curve k(I) = e/ω of one motor (monotone cubic table).
//! - [`fit`]: k(I) from a published speed–current characteristic (paper section 2.1).
//! - [`circuit`]: two groups of series motors in series or series-parallel grouping, with starting
//!   resistance and field shunts: current derivatives, EMFs, torques, power flows, switching.
//!
//! The module knows nothing of vehicles: motor angular velocities in, torques out.

pub mod circuit;
pub mod fit;
pub mod magnetisation;
