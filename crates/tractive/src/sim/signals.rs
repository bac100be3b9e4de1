//! Output signals: each component names its own, with unit and meaning; the recorder takes the
//! columns from the assembled system.

/// One recorded signal.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Signal {
    /// Column name, e.g. `I_t`.
    pub name: String,
    /// Unit, e.g. `A`.
    pub unit: &'static str,
    /// What it is.
    pub meaning: String,
}

impl Signal {
    /// A signal from its three parts.
    pub fn new(name: impl Into<String>, unit: &'static str, meaning: impl Into<String>) -> Signal {
        Signal {
            name: name.into(),
            unit,
            meaning: meaning.into(),
        }
    }
}

/// Which figures need a signal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SignalGroup {
    /// Drawn in the paper's figures or the standard plots.
    Figures,
    /// Recorded for a closer look only.
    Detail,
}

pub use crate::scenario::SignalSet;

impl SignalSet {
    /// Whether a signal of `group` is recorded.
    pub fn includes(self, group: SignalGroup) -> bool {
        match self {
            SignalSet::All => true,
            SignalSet::Figures => group == SignalGroup::Figures,
            SignalSet::SummaryOnly => false,
        }
    }
}

/// Receives a component's outputs: a signal list when assembling, a row when recording.
pub trait OutputSink {
    /// One output: its group, how to describe it (called only when listing), its value.
    fn put(&mut self, group: SignalGroup, describe: &dyn Fn() -> Signal, value: f64);
}

/// Collects the descriptions of the signals in a set.
#[derive(Debug)]
pub(super) struct SignalList {
    pub set: SignalSet,
    pub signals: Vec<Signal>,
}

impl OutputSink for SignalList {
    fn put(&mut self, group: SignalGroup, describe: &dyn Fn() -> Signal, _value: f64) {
        if self.set.includes(group) {
            self.signals.push(describe());
        }
    }
}

/// Appends the values of the signals in a set to a row.
#[derive(Debug)]
pub(super) struct RowWriter<'a> {
    pub set: SignalSet,
    pub row: &'a mut Vec<f64>,
}

impl OutputSink for RowWriter<'_> {
    fn put(&mut self, group: SignalGroup, _describe: &dyn Fn() -> Signal, value: f64) {
        if self.set.includes(group) {
            self.row.push(value);
        }
    }
}
