//! Contact: profile.
