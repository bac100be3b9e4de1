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

/// Receives the components' outputs: their descriptions when the columns are listed, their
/// values when a row is recorded. A concrete type rather than a trait object, so that each
/// `put` of a recorded row compiles to a push, with no dynamic call and no description built.
#[derive(Debug)]
pub struct OutputSink<'a> {
    set: SignalSet,
    target: Target<'a>,
}

/// Where the outputs go.
#[derive(Debug)]
enum Target<'a> {
    /// The descriptions of the signals, in column order.
    List(&'a mut Vec<Signal>),
    /// The values of one row.
    Row(&'a mut Vec<f64>),
}

impl<'a> OutputSink<'a> {
    /// Collects the descriptions of the signals in `set` into `signals`.
    pub(super) fn listing(set: SignalSet, signals: &'a mut Vec<Signal>) -> OutputSink<'a> {
        OutputSink {
            set,
            target: Target::List(signals),
        }
    }

    /// Appends the values of the signals in `set` to `row`.
    pub(super) fn row(set: SignalSet, row: &'a mut Vec<f64>) -> OutputSink<'a> {
        OutputSink {
            set,
            target: Target::Row(row),
        }
    }

    /// One output: its group, how to describe it (called only when listing), its value.
    #[inline]
    pub fn put(&mut self, group: SignalGroup, describe: impl FnOnce() -> Signal, value: f64) {
        if !self.set.includes(group) {
            return;
        }
        match &mut self.target {
            Target::Row(row) => row.push(value),
            Target::List(signals) => signals.push(describe()),
        }
    }
}
