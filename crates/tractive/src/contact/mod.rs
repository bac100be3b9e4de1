//! Wheel–rail contact: profiles, contact geometry, normal (Hertz) and tangential (creep)
//! contact, the kinematics of a moving wheelset at its contacts, the evaluation of a patch and the
//! semi-Hertzian (non-elliptic) patches of a wheel, and the report of every patch of one
//! wheelset state (`tractive contact point`).

pub mod geometry;
pub mod kinematics;
pub mod limits;
pub mod non_elliptic;
pub mod normal;
pub mod patch;
pub mod point;
pub mod profile;
pub mod report;
pub mod tangential;
