//! The named state vector: components declare their states, the assembly fixes their order.
//!
//! Order rule: states that some derivative reads come first, in declaration order; states that no
//! derivative reads (the energy accounts, and the chainage on a uniform track with no coupler)
//! come last, as the trailing quadratures the solver treats block-triangularly. The rule follows
//! from the declared dependencies, so a component that starts reading a state moves it forward.

/// A declared state: its declaration number, resolved to an index by the [`StateLayout`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct StateId(usize);

/// One declared state.
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpec {
    /// Name, e.g. `omega_w1`.
    pub name: String,
    /// SI unit.
    pub unit: &'static str,
    /// Typical magnitude: the solver's absolute tolerance of this state is `scale` × the
    /// scenario's absolute tolerance.
    pub scale: f64,
}

/// Collects the declarations of every component.
#[derive(Debug, Default)]
pub struct StateDeclarations {
    specs: Vec<StateSpec>,
}

impl StateDeclarations {
    /// Declare a state with its name, unit and scale.
    pub fn add(&mut self, name: impl Into<String>, unit: &'static str, scale: f64) -> StateId {
        self.specs.push(StateSpec {
            name: name.into(),
            unit,
            scale,
        });
        StateId(self.specs.len() - 1)
    }

    /// Number of declared states.
    pub fn len(&self) -> usize {
        self.specs.len()
    }

    /// Whether nothing is declared.
    pub fn is_empty(&self) -> bool {
        self.specs.is_empty()
    }

    /// Fix the order from the (row, column) dependencies: states some row reads first, the
    /// others (quadratures) last.
    pub fn into_layout(self, dependencies: &[(StateId, StateId)]) -> StateLayout {
        let mut read = vec![false; self.specs.len()];
        for &(_, column) in dependencies {
            read[column.0] = true;
        }
        let mut order: Vec<usize> = (0..self.specs.len()).filter(|&k| read[k]).collect();
        let quadratures = self.specs.len() - order.len();
        order.extend((0..self.specs.len()).filter(|&k| !read[k]));
        let mut index = vec![0; self.specs.len()];
        for (position, &k) in order.iter().enumerate() {
            index[k] = position;
        }
        let mut placed: Vec<(usize, StateSpec)> = self
            .specs
            .into_iter()
            .enumerate()
            .map(|(k, spec)| (index[k], spec))
            .collect();
        placed.sort_by_key(|(position, _)| *position);
        let specs = placed.into_iter().map(|(_, spec)| spec).collect();
        StateLayout {
            specs,
            index,
            quadratures,
        }
    }
}

/// The final state vector: where each declared state sits.
#[derive(Debug, Clone, PartialEq)]
pub struct StateLayout {
    /// Specs in state-vector order.
    specs: Vec<StateSpec>,
    /// State-vector index of each declaration.
    index: Vec<usize>,
    quadratures: usize,
}

impl StateLayout {
    /// Index of a declared state in the state vector.
    pub fn index(&self, id: StateId) -> usize {
        self.index[id.0]
    }

    /// Number of states.
    pub fn len(&self) -> usize {
        self.specs.len()
    }

    /// Whether there are no states.
    pub fn is_empty(&self) -> bool {
        self.specs.is_empty()
    }

    /// Number of trailing states that no derivative reads.
    pub fn quadratures(&self) -> usize {
        self.quadratures
    }

    /// Specs in state-vector order.
    pub fn specs(&self) -> &[StateSpec] {
        &self.specs
    }

    /// Index of the state with the given name.
    pub fn find(&self, name: &str) -> Option<usize> {
        self.specs.iter().position(|s| s.name == name)
    }
}

/// Read access to a state vector through declared ids.
#[derive(Clone, Copy)]
pub struct StateView<'a> {
    values: &'a [f64],
    /// State-vector index of each declaration (the layout's).
    index: &'a [usize],
}

impl<'a> StateView<'a> {
    /// A view of `values` laid out by `layout`.
    pub fn new(values: &'a [f64], layout: &'a StateLayout) -> StateView<'a> {
        StateView {
            values,
            index: &layout.index,
        }
    }

    /// Value of a declared state.
    pub fn get(&self, id: StateId) -> f64 {
        self.values[self.index[id.0]]
    }
}

/// Write access to the derivative vector through declared ids.
pub struct Derivatives<'a> {
    values: &'a mut [f64],
    /// State-vector index of each declaration (the layout's).
    index: &'a [usize],
}

impl<'a> Derivatives<'a> {
    /// Derivatives written into `values`, laid out by `layout`.
    pub fn new(values: &'a mut [f64], layout: &'a StateLayout) -> Derivatives<'a> {
        Derivatives {
            values,
            index: &layout.index,
        }
    }

    /// Set the time derivative of a declared state.
    pub fn set(&mut self, id: StateId, value: f64) {
        self.values[self.index[id.0]] = value;
    }
}

/// Read and write access to a state vector through declared ids (for event maps).
pub struct StatesMut<'a> {
    pub(super) values: &'a mut [f64],
    pub(super) layout: &'a StateLayout,
}

impl StatesMut<'_> {
    /// Value of a declared state.
    pub fn get(&self, id: StateId) -> f64 {
        self.values[self.layout.index(id)]
    }

    /// Overwrite a declared state.
    pub fn set(&mut self, id: StateId, value: f64) {
        self.values[self.layout.index(id)] = value;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn states_nobody_reads_go_last_in_declaration_order() {
        let mut d = StateDeclarations::default();
        let a = d.add("a", "m", 1.0);
        let q1 = d.add("q1", "J", 1.0);
        let b = d.add("b", "m/s", 1.0);
        let q2 = d.add("q2", "J", 1.0);
        let layout = d.into_layout(&[(a, b), (q1, a), (b, a), (q2, b)]);
        assert_eq!(
            [a, b, q1, q2].map(|id| layout.index(id)),
            [0, 1, 2, 3],
            "read states first, then the quadratures"
        );
        assert_eq!(layout.quadratures(), 2);
        assert_eq!(layout.find("q1"), Some(2));
        assert_eq!(layout.specs()[1].unit, "m/s");
    }
}
