//! Vehicle models. The longitudinal model now; the multibody model plugs in beside it, using the
//! same contact module and turning the same drive and motor models.

pub mod adhesion;
pub mod multibody;
