//! Contact: normal.
