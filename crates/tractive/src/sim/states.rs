//! The named state vector: components declare their states, the assembly fixes their order.
//!
//! Order rule: states that some derivative reads come first, in declaration order; states that no
//! derivative reads (the energy accounts, and the chainage on a uniform track with no coupler)
//! come last, as the trailing quadratures the solver treats block-triangularly. The rule follows
//! from the declared dependencies, so a component that starts reading a state moves it forward.

/// A declared state: its declaration number and, once the assembly has fixed the
/// [`StateLayout`], its index in the state vector ([`StateLayout::place`]), so that an
/// evaluation reads and writes it without going through the layout. Identity (equality, order,
/// hash) is the declaration alone: a placed id is the same state as before.
#[derive(Debug, Clone, Copy)]
pub struct StateId {
    declared: usize,
    /// Index in the state vector; [`UNPLACED`] until the layout places the id.
    index: usize,
}

/// The index of a state id no layout has placed yet: out of every state vector's range.
const UNPLACED: usize = usize::MAX;

impl StateId {
    fn declared(declared: usize) -> StateId {
        StateId {
            declared,
            index: UNPLACED,
        }
    }

    /// Index in the state vector of a placed id.
    pub(super) fn placed_index(self) -> usize {
        self.index
    }
}

impl PartialEq for StateId {
    fn eq(&self, other: &StateId) -> bool {
        self.declared == other.declared
    }
}

impl Eq for StateId {}

impl PartialOrd for StateId {
    fn partial_cmp(&self, other: &StateId) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for StateId {
    fn cmp(&self, other: &StateId) -> std::cmp::Ordering {
        self.declared.cmp(&other.declared)
    }
}

impl std::hash::Hash for StateId {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.declared.hash(state);
    }
}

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
    /// Declared pairs (q, u) with q′ = u exactly.
    kinematic: Vec<(StateId, StateId)>,
}

impl StateDeclarations {
    /// Declare a state with its name, unit and scale.
    pub fn add(&mut self, name: impl Into<String>, unit: &'static str, scale: f64) -> StateId {
        self.specs.push(StateSpec {
            name: name.into(),
            unit,
            scale,
        });
        StateId::declared(self.specs.len() - 1)
    }

    /// Declare that the derivative of state q is exactly state u and nothing else (a position
    /// and its velocity): the solver then eliminates q from its linear systems.
    pub fn kinematic(&mut self, q: StateId, u: StateId) {
        self.kinematic.push((q, u));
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
            read[column.declared] = true;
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
        let kinematic = self
            .kinematic
            .iter()
            .map(|(q, u)| (index[q.declared], index[u.declared]))
            .collect();
        StateLayout {
            specs,
            index,
            quadratures,
            kinematic,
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
    /// State-vector indices of the declared kinematic pairs (q, u), q′ = u.
    kinematic: Vec<(usize, usize)>,
}

impl StateLayout {
    /// Index of a declared state in the state vector.
    pub fn index(&self, id: StateId) -> usize {
        self.index[id.declared]
    }

    /// Give `id` its index in the state vector (again the same one when it has it already).
    pub fn place(&self, id: &mut StateId) {
        id.index = self.index(*id);
    }

    /// Whether `id` holds its index in this layout's state vector (the tests' check of
    /// [`StateLayout::place`]; assembly checks that every state is held instead).
    #[cfg(test)]
    fn has_placed(&self, id: StateId) -> bool {
        id.index == self.index(id)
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

    /// State-vector indices of the pairs (q, u) declared with q′ = u.
    pub fn kinematic_pairs(&self) -> &[(usize, usize)] {
        &self.kinematic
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

/// Read access to a state vector through placed ids (see [`StateId`]).
#[derive(Clone, Copy)]
pub struct StateView<'a> {
    values: &'a [f64],
}

impl<'a> StateView<'a> {
    /// A view of the state vector `values`.
    pub fn new(values: &'a [f64]) -> StateView<'a> {
        StateView { values }
    }

    /// Value of a declared state.
    pub fn get(&self, id: StateId) -> f64 {
        self.values[id.placed_index()]
    }
}

/// Write access to the derivative vector through placed ids.
pub struct Derivatives<'a> {
    values: &'a mut [f64],
}

impl<'a> Derivatives<'a> {
    /// Derivatives written into `values`, laid out as the state vector.
    pub fn new(values: &'a mut [f64]) -> Derivatives<'a> {
        Derivatives { values }
    }

    /// Set the time derivative of a declared state.
    pub fn set(&mut self, id: StateId, value: f64) {
        self.values[id.placed_index()] = value;
    }
}

/// Read and write access to a state vector through placed ids (for event maps).
pub struct StatesMut<'a> {
    pub(super) values: &'a mut [f64],
}

impl StatesMut<'_> {
    /// Value of a declared state.
    pub fn get(&self, id: StateId) -> f64 {
        self.values[id.placed_index()]
    }

    /// Overwrite a declared state.
    pub fn set(&mut self, id: StateId, value: f64) {
        self.values[id.placed_index()] = value;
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
        let mut placed = q1;
        assert!(!layout.has_placed(placed));
        layout.place(&mut placed);
        layout.place(&mut placed);
        assert!(layout.has_placed(placed));
        assert_eq!(placed, q1, "the same state, placed");
        let mut values = [0.0; 4];
        Derivatives::new(&mut values).set(placed, 5.0);
        assert_eq!(StateView::new(&values).get(placed), 5.0);
        assert_eq!(values[2], 5.0);
        assert_eq!(layout.find("q1"), Some(2));
        assert_eq!(layout.specs()[1].unit, "m/s");
    }
}
