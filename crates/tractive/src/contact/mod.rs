//! Wheel–rail contact: profiles, contact geometry, normal (Hertz) and tangential (creep)
//! contact, the kinematics of a moving wheelset at its contacts and the evaluation of a patch.

pub mod geometry;
pub mod kinematics;
pub mod limits;
pub mod normal;
pub mod patch;
pub mod profile;
pub mod tangential;
