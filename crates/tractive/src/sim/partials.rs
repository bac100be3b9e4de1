//! Analytic partial derivatives that a component writes for its own derivative rows, in
//! place of finite differences (see [`super::component::Component::partials`]).

use nalgebra::DMatrix;

use super::states::StateId;

/// Receives ∂(d row/dt)/∂column for the entries a component declared analytic.
pub struct Partials<'a> {
    jac: &'a mut DMatrix<f64>,
}

impl<'a> Partials<'a> {
    /// Partials written into the Jacobian `jac` of the state vector.
    pub fn new(jac: &'a mut DMatrix<f64>) -> Partials<'a> {
        Partials { jac }
    }

    /// Set ∂(d row/dt)/∂column, in the unit of the row's derivative per unit of the column
    /// (both ids placed).
    pub fn set(&mut self, row: StateId, column: StateId, value: f64) {
        self.jac[(row.placed_index(), column.placed_index())] = value;
    }
}
