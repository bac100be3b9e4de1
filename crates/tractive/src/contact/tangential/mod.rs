//! Contact: tangential.
