//! Which states each derivative reads: the components declare it through the ports they read
//! and write, and the graph resolves ports down to states (the sparsity of the Jacobian).

use super::ledger::EnergyTerm;
use super::states::StateId;
use std::collections::HashMap;

/// A value one component writes for others during an evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PortKey {
    /// Electromagnetic torque of motor j.
    MotorTorque(usize),
    /// Angular velocity of motor j.
    MotorSpeed(usize),
    /// Angular velocity of wheelset j.
    WheelsetSpeed(usize),
    /// Drive torque and rigidly attached inertia acting on wheelset j.
    WheelsetDrive(usize),
    /// Angular acceleration of wheelset j.
    WheelsetAcceleration(usize),
    /// Chainage of the vehicle body.
    BodyPosition,
    /// Speed of the vehicle body.
    BodySpeed,
    /// Forces and attached masses acting on the body.
    BodyLoad,
    /// Acceleration of the body.
    BodyAcceleration,
}

/// What a value is computed from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Source {
    State(StateId),
    Port(PortKey),
}

/// The declared dependencies of an assembled system.
#[derive(Debug, Default)]
pub struct DependencyGraph {
    ports: HashMap<PortKey, Vec<Source>>,
    rows: Vec<(StateId, Vec<Source>)>,
    flows: [Vec<Source>; EnergyTerm::ALL.len()],
}

/// A port that is read but that no component writes, ports that depend on each other, or an
/// analytic partial outside the declared dependencies.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum DependencyError {
    #[error("port {0:?} is read but no component writes it")]
    Unwritten(PortKey),
    #[error("port {0:?} depends on itself")]
    Cycle(PortKey),
    #[error(
        "the analytic partial of d{row}/dt by {column} is not among the declared dependencies"
    )]
    AnalyticUndeclared { row: String, column: String },
    #[error("state {0} is declared but no component holds it")]
    Unheld(String),
}

impl DependencyGraph {
    /// A component writes `key` from `sources` (several writers of one port add up).
    pub fn port(&mut self, key: PortKey, sources: &[Source]) {
        self.ports
            .entry(key)
            .or_default()
            .extend_from_slice(sources);
    }

    /// The derivative of `state` is computed from `sources`.
    pub fn row(&mut self, state: StateId, sources: &[Source]) {
        self.rows.push((state, sources.to_vec()));
    }

    /// A component books a power flow on `term` computed from `sources`.
    pub fn books(&mut self, term: EnergyTerm, sources: &[Source]) {
        self.flows[term as usize].extend_from_slice(sources);
    }

    /// The energy accounts are states too: each one's rate reads what its flows read.
    pub fn account_rows(&mut self, accounts: &[(EnergyTerm, StateId)]) {
        for &(term, id) in accounts {
            let sources = std::mem::take(&mut self.flows[term as usize]);
            self.rows.push((id, sources));
        }
    }

    /// Every (row, column) pair of declared states: the derivative of `row` reads `column`.
    pub fn resolve(&self) -> Result<Vec<(StateId, StateId)>, DependencyError> {
        let mut resolved: HashMap<PortKey, Vec<StateId>> = HashMap::new();
        let mut pairs = Vec::new();
        for (row, sources) in &self.rows {
            let mut columns = Vec::new();
            for source in sources {
                self.collect(*source, &mut resolved, &mut Vec::new(), &mut columns)?;
            }
            columns.sort();
            columns.dedup();
            pairs.extend(columns.into_iter().map(|c| (*row, c)));
        }
        Ok(pairs)
    }

    fn collect(
        &self,
        source: Source,
        resolved: &mut HashMap<PortKey, Vec<StateId>>,
        visiting: &mut Vec<PortKey>,
        out: &mut Vec<StateId>,
    ) -> Result<(), DependencyError> {
        let key = match source {
            Source::State(id) => {
                out.push(id);
                return Ok(());
            }
            Source::Port(key) => key,
        };
        if let Some(states) = resolved.get(&key) {
            out.extend_from_slice(states);
            return Ok(());
        }
        if visiting.contains(&key) {
            return Err(DependencyError::Cycle(key));
        }
        let sources = self
            .ports
            .get(&key)
            .ok_or(DependencyError::Unwritten(key))?;
        visiting.push(key);
        let mut states = Vec::new();
        for s in sources {
            self.collect(*s, resolved, visiting, &mut states)?;
        }
        visiting.pop();
        out.extend_from_slice(&states);
        resolved.insert(key, states);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::states::StateDeclarations;

    #[test]
    fn ports_resolve_to_the_states_behind_them() {
        let mut d = StateDeclarations::default();
        let current = d.add("I", "A", 1.0);
        let speed = d.add("omega", "rad/s", 1.0);
        let energy = d.add("E", "J", 1.0);
        let mut g = DependencyGraph::default();
        g.port(PortKey::MotorTorque(0), &[Source::State(current)]);
        g.port(PortKey::MotorSpeed(0), &[Source::State(speed)]);
        g.row(
            current,
            &[Source::State(current), Source::Port(PortKey::MotorSpeed(0))],
        );
        g.row(
            speed,
            &[Source::Port(PortKey::MotorTorque(0)), Source::State(speed)],
        );
        g.row(energy, &[Source::Port(PortKey::MotorTorque(0))]);
        let pairs = g.resolve().unwrap();
        assert!(pairs.contains(&(current, speed)) && pairs.contains(&(speed, current)));
        assert!(pairs.contains(&(energy, current)));
        assert!(!pairs.iter().any(|&(_, c)| c == energy));
    }

    #[test]
    fn unwritten_and_cyclic_ports_are_errors() {
        let mut d = StateDeclarations::default();
        let x = d.add("x", "m", 1.0);
        let mut g = DependencyGraph::default();
        g.row(x, &[Source::Port(PortKey::BodySpeed)]);
        assert_eq!(
            g.resolve(),
            Err(DependencyError::Unwritten(PortKey::BodySpeed))
        );
        g.port(PortKey::BodySpeed, &[Source::Port(PortKey::BodyLoad)]);
        g.port(PortKey::BodyLoad, &[Source::Port(PortKey::BodySpeed)]);
        assert!(matches!(g.resolve(), Err(DependencyError::Cycle(_))));
    }
}
