//! Simulated signals held against measured ones.
//!
//! A measured trace and a simulated one rarely share a time origin. [`align`] finds the shift
//! `s` with `measured(t) ≈ simulated(t − s)` (a measured sample at time `t` belongs to the
//! simulation's time `t − s`) by cross-correlating the two on a common uniform grid
//! ([`resample`]); [`error_metrics`] then measures how far apart they are over the time both
//! cover. All are pure functions on slices of samples whose times strictly increase.

mod align;
mod interpolate;
mod mapping;
mod metrics;

pub use align::{align, Alignment, AlignmentError, SEARCH_FRACTION};
pub use interpolate::{interpolate, resample};
pub use mapping::{parse_mapping, Mapping};
pub use metrics::{error_metrics, ErrorMetrics};
