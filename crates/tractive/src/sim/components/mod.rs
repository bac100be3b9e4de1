//! The physical parts of the longitudinal vehicle, each a [`Component`](super::component::Component).

pub mod body;
pub mod circuit;
pub mod drive;
pub mod multibody;
pub mod resistance;
pub mod train;
pub mod wheelset;

pub use body::Body;
pub use circuit::TractionCircuit;
pub use drive::Drive;
pub use multibody::Multibody;
pub use train::CoupledTrain;
pub use wheelset::Wheelset;
