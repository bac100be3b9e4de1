//! Contact: geometry.
