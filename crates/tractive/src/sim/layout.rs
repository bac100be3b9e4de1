//! The named state vector: which index holds which quantity, for the chosen model options.

/// Energies integrated alongside the motion (quadratures), J.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EnergyTerm {
    /// ∫ U·I_line dt, drawn from the line.
    Line,
    /// ∫ Σ R·I² dt in every resistor of the circuit, supply resistance included.
    CircuitLoss,
    /// The part of `CircuitLoss` in the starting resistors.
    StartingLoss,
    /// ∫ frictional power in the wheel–rail contacts.
    CreepLoss,
    /// ∫ gear mesh losses.
    GearLoss,
    /// ∫ power in the drive and drawbar dampers.
    DampingLoss,
    /// ∫ running-resistance power.
    RunningWork,
    /// ∫ gradient force × speed (potential energy gained).
    GradientWork,
    /// ∫ curve-resistance power.
    CurveWork,
}

impl EnergyTerm {
    /// Every term, in state order.
    pub const ALL: [EnergyTerm; 9] = [
        EnergyTerm::Line,
        EnergyTerm::CircuitLoss,
        EnergyTerm::StartingLoss,
        EnergyTerm::CreepLoss,
        EnergyTerm::GearLoss,
        EnergyTerm::DampingLoss,
        EnergyTerm::RunningWork,
        EnergyTerm::GradientWork,
        EnergyTerm::CurveWork,
    ];
}

/// Indices into the state vector.
#[derive(Debug, Clone, PartialEq)]
pub struct StateLayout {
    /// Armature currents of pairs 1–2 and 3–4, then their field currents, A.
    pub currents: [usize; 4],
    /// Motor angular velocities, rad/s (flexible drive only).
    pub motor_speed: Option<[usize; 4]>,
    /// Drive twist referred to the wheelset, rad (flexible drive only).
    pub twist: Option<[usize; 4]>,
    /// Wheelset angular velocities, rad/s (creep-force adhesion only).
    pub wheel_speed: Option<[usize; 4]>,
    /// Locomotive chainage, m, and speed, m/s.
    pub position: usize,
    pub speed: usize,
    /// Trailing mass chainage and speed (drawbar coupling only).
    pub train_position: Option<usize>,
    pub train_speed: Option<usize>,
    /// First of the `EnergyTerm::ALL` quadratures.
    pub energy: usize,
    names: Vec<String>,
}

impl StateLayout {
    /// Lay out the states for the given options.
    pub fn new(flexible_drive: bool, creep_adhesion: bool, drawbar: bool) -> StateLayout {
        let mut names = Vec::new();
        let mut add = |name: String| {
            names.push(name);
            names.len() - 1
        };
        let currents = [
            add("I_a12".into()),
            add("I_a34".into()),
            add("I_sz12".into()),
            add("I_sz34".into()),
        ];
        let mut four =
            |prefix: &str, on: bool| on.then(|| [1, 2, 3, 4].map(|j| add(format!("{prefix}{j}"))));
        let motor_speed = four("omega_m", flexible_drive);
        let twist = four("twist", flexible_drive);
        let wheel_speed = four("omega_w", creep_adhesion);
        let speed = add("v".into());
        let train_position = drawbar.then(|| add("x_train".into()));
        let train_speed = drawbar.then(|| add("v_train".into()));
        // Last before the energies: without a drawbar nothing depends on the chainage (the
        // track segment is discrete state), so it joins the trailing quadratures.
        let position = add("x".into());
        let energy_indices = EnergyTerm::ALL.map(|term| add(format!("E_{term:?}")));
        let energy = energy_indices[0];
        StateLayout {
            currents,
            motor_speed,
            twist,
            wheel_speed,
            position,
            speed,
            train_position,
            train_speed,
            energy,
            names,
        }
    }

    /// Number of states.
    pub fn len(&self) -> usize {
        self.names.len()
    }

    /// Whether the layout is empty (never: there are always currents).
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    /// Number of trailing states that feed back into no derivative: the energies, and the
    /// chainage unless a drawbar reads it.
    pub fn quadratures(&self) -> usize {
        EnergyTerm::ALL.len() + usize::from(self.train_position.is_none())
    }

    /// Index of an energy quadrature.
    pub fn energy_index(&self, term: EnergyTerm) -> usize {
        self.energy + term as usize
    }

    /// State names in order.
    pub fn names(&self) -> &[String] {
        &self.names
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layouts_have_distinct_indices_for_every_option() {
        for &(f, c, d) in &[
            (false, false, false),
            (true, true, true),
            (true, false, false),
        ] {
            let l = StateLayout::new(f, c, d);
            let mut names = l.names().to_vec();
            names.sort();
            names.dedup();
            assert_eq!(names.len(), l.len());
            assert_eq!(l.energy_index(EnergyTerm::CurveWork), l.len() - 1);
            assert_eq!(l.position, l.energy - 1);
            assert_eq!(l.quadratures(), 9 + usize::from(!d));
        }
        assert_eq!(StateLayout::new(true, true, true).len(), 4 + 12 + 4 + 9);
    }
}
