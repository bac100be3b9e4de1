//! Analytic partial derivatives that a component writes for its own derivative rows, in
//! place of finite differences (see [`super::component::Component::partials`]).

use nalgebra::DMatrix;

use super::states::{StateId, StateLayout};

/// Receives ∂(d row/dt)/∂column for the entries a component declared analytic.
pub struct Partials<'a> {
    jac: &'a mut DMatrix<f64>,
    layout: &'a StateLayout,
}

impl<'a> Partials<'a> {
    /// Partials written into the Jacobian `jac` of the state vector laid out by `layout`.
    pub fn new(jac: &'a mut DMatrix<f64>, layout: &'a StateLayout) -> Partials<'a> {
        Partials { jac, layout }
    }

    /// Set ∂(d row/dt)/∂column, in the unit of the row's derivative per unit of the column.
    pub fn set(&mut self, row: StateId, column: StateId, value: f64) {
        self.jac[(self.layout.index(row), self.layout.index(column))] = value;
    }
}
