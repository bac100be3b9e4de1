//! What a run keeps of the output samples the solver reports: the rows, handed to the sink as
//! they come, and the peaks between steps (the system itself tracks every accepted step).
//!
//! During an integration the solver holds the system, so the points are evaluated on a twin of
//! it ([`Streaming`]), a clone made once per run that takes the system's held inputs after the
//! controller and the track set them up for each integration: the same settings give the same
//! evaluation, and nothing waits in memory for the solver to return.

use std::io;

use super::signals::SignalSet;
use super::sink::RowSink;
use super::solver::Observer;
use super::system::System;
use super::tracker::Tracked;
use crate::control::Controller;

/// The rows handed on and the figures tracked so far.
pub(super) struct Recorder<S> {
    pub set: SignalSet,
    pub sink: S,
    /// Rows handed to the sink.
    pub rows: usize,
    /// Peaks over the samples (interpolated between steps).
    pub peaks: Tracked,
    /// The first failure of the sink; later rows are not handed on.
    pub failure: Option<io::Error>,
    scratch: Vec<f64>,
    row: Vec<f64>,
}

impl<S: RowSink> Recorder<S> {
    /// A recorder for systems of `states` states, recording `set` into `sink`.
    pub fn new(set: SignalSet, sink: S, states: usize) -> Recorder<S> {
        Recorder {
            set,
            sink,
            rows: 0,
            peaks: Tracked::default(),
            failure: None,
            scratch: vec![0.0; states],
            row: Vec::new(),
        }
    }

    /// Take in the peaks at sample y; `evaluated` when `system` was just evaluated there (by
    /// recording a row).
    pub fn observe_peaks(&mut self, system: &mut System, y: &[f64], evaluated: bool) {
        if !evaluated {
            system.evaluate(y, &mut self.scratch);
        }
        self.peaks.observe_peaks(system.ports());
    }

    /// Hand the row at (t, y) to the sink; whether `system` was evaluated at y for it.
    pub fn record(
        &mut self,
        system: &mut System,
        controller: &dyn Controller,
        t: f64,
        y: &[f64],
    ) -> bool {
        if self.set == SignalSet::SummaryOnly || self.failure.is_some() {
            return false;
        }
        self.row.push(t);
        if system.has_motors() {
            let state = controller.state();
            let setting = controller.setting();
            self.row.extend_from_slice(&[
                state.position as f64,
                state.field_step as f64,
                controller.table().grouping_code(state),
                setting.map_or(0.0, |s| s.starting_resistance),
            ]);
        }
        system.record(y, self.set, &mut self.scratch, &mut self.row);
        match self.sink.row(&self.row) {
            Ok(()) => self.rows += 1,
            Err(e) => self.failure = Some(e),
        }
        self.row.clear();
        true
    }
}

/// The observer of one integration: every sample recorded and its peaks tracked at once, on a
/// twin of the system the solver integrates.
pub(super) struct Streaming<'a, S> {
    pub recorder: &'a mut Recorder<S>,
    pub twin: &'a mut System,
    pub controller: &'a dyn Controller,
    pub progress: &'a mut dyn FnMut(f64),
}

impl<S: RowSink> Observer for Streaming<'_, S> {
    fn sample(&mut self, t: f64, y: &[f64]) {
        let evaluated = self.recorder.record(self.twin, self.controller, t, y);
        (self.progress)(t);
        self.recorder.observe_peaks(self.twin, y, evaluated);
    }
}
