//! Wheel–rail contact: profiles, contact geometry, normal (Hertz) and tangential (creep) contact.

pub mod geometry;
pub mod normal;
pub mod profile;
pub mod tangential;
