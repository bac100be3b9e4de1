//! The energy ledger: every component books its power flows; their integrals are the energy
//! accounts of the run, and their instantaneous sum closes to zero (the power balance).

/// Energy accounts integrated alongside the motion (quadratures), J.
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
    /// ∫ H·v dt, the work of the force that holds a vehicle without motors at its speed.
    HoldingWork,
    /// ∫ work of the rails on the wheelsets as their irregularities move under them.
    TrackWork,
}

impl EnergyTerm {
    /// Every account, in state order.
    pub const ALL: [EnergyTerm; 11] = [
        EnergyTerm::Line,
        EnergyTerm::CircuitLoss,
        EnergyTerm::StartingLoss,
        EnergyTerm::CreepLoss,
        EnergyTerm::GearLoss,
        EnergyTerm::DampingLoss,
        EnergyTerm::RunningWork,
        EnergyTerm::GradientWork,
        EnergyTerm::CurveWork,
        EnergyTerm::HoldingWork,
        EnergyTerm::TrackWork,
    ];

    /// Name of the account's state, e.g. `E_CreepLoss`.
    pub fn state_name(self) -> String {
        format!("E_{self:?}")
    }

    /// What the account holds, for messages.
    pub fn meaning(self) -> &'static str {
        match self {
            EnergyTerm::Line => "energy drawn from the line",
            EnergyTerm::CircuitLoss => "heat in the circuit's resistors",
            EnergyTerm::StartingLoss => "heat in the starting resistors",
            EnergyTerm::CreepLoss => "heat of the wheel–rail creep",
            EnergyTerm::GearLoss => "gear mesh loss",
            EnergyTerm::DampingLoss => "heat in the drive and drawbar dampers",
            EnergyTerm::RunningWork => "work against the running resistance",
            EnergyTerm::GradientWork => "work against the gradient",
            EnergyTerm::CurveWork => "work against the curve resistance",
            EnergyTerm::HoldingWork => "work of the force holding the speed",
            EnergyTerm::TrackWork => "work of the rails' irregularities on the wheelsets",
        }
    }

    /// Whether the account can only grow: a dissipation (heat) or work against a resistance.
    pub fn never_negative(self) -> bool {
        !(self.is_source() || self == EnergyTerm::GradientWork)
    }

    /// Whether the account is energy put into the vehicle: from the line, by the holding
    /// force or by the moving rails.
    pub fn is_source(self) -> bool {
        matches!(
            self,
            EnergyTerm::Line | EnergyTerm::HoldingWork | EnergyTerm::TrackWork
        )
    }

    /// Whether the account is a part of another one (the starting resistors of the circuit).
    fn is_part(self) -> bool {
        self == EnergyTerm::StartingLoss
    }
}

/// Power flows of one evaluation, W.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PowerLedger {
    rates: [f64; EnergyTerm::ALL.len()],
    /// d/dt of the energy stored in masses, rotors, springs and inductances.
    storage: f64,
}

impl PowerLedger {
    /// Add a power flow to an account, W.
    pub fn book(&mut self, term: EnergyTerm, power: f64) {
        self.rates[term as usize] += power;
    }

    /// Add the rate of change of stored energy, W.
    pub fn store(&mut self, rate: f64) {
        self.storage += rate;
    }

    /// The power booked on one account, W.
    pub fn rate(&self, term: EnergyTerm) -> f64 {
        self.rates[term as usize]
    }

    /// Rate of change of the stored energy, W.
    pub fn storage_rate(&self) -> f64 {
        self.storage
    }

    /// Power put in (line, holding force) minus every way it goes (losses, work, storage), W:
    /// zero up to rounding.
    pub fn imbalance(&self) -> f64 {
        let (put_in, spent) = EnergyTerm::ALL.iter().filter(|t| !t.is_part()).fold(
            (0.0, 0.0),
            |(put_in, spent), t| {
                if t.is_source() {
                    (put_in + self.rate(*t), spent)
                } else {
                    (put_in, spent + self.rate(*t))
                }
            },
        );
        put_in - spent - self.storage
    }

    /// Sum of the magnitudes of every flow, W: the scale that `imbalance` is rounding against.
    pub fn magnitude(&self) -> f64 {
        self.rates.iter().map(|r| r.abs()).sum::<f64>() + self.storage.abs()
    }
}
