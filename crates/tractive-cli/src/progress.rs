//! A progress bar that appears only for runs longer than a second, and then names each phase
//! of writing the results.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::time::{Duration, Instant};

/// Progress over simulated time.
pub struct Progress {
    bar: ProgressBar,
    started: Instant,
    visible: bool,
    quiet: bool,
}

impl Progress {
    /// A hidden bar over `duration_s` of simulated time; `quiet` keeps it hidden.
    pub fn new(duration_s: f64, quiet: bool) -> Progress {
        let bar = ProgressBar::with_draw_target(
            Some((duration_s * 1000.0).ceil() as u64),
            ProgressDrawTarget::hidden(),
        );
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {msg} simulated, {elapsed} elapsed, ETA {eta}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        Progress {
            bar,
            started: Instant::now(),
            visible: false,
            quiet,
        }
    }

    /// Report simulated time t; the bar shows itself after the first second of wall time.
    pub fn update(&mut self, t: f64) {
        if !self.visible && !self.quiet && self.started.elapsed() > Duration::from_secs(1) {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
            self.visible = true;
        }
        if self.visible {
            self.bar.set_position((t * 1000.0) as u64);
            self.bar.set_message(format!("{t:.1} s"));
        }
    }

    /// Show, in place of the bar, what the program is doing after the simulation (writing a
    /// file, drawing the plots), with the time it has taken so far.
    pub fn phase(&self, what: &str) {
        if self.visible {
            self.bar.set_style(
                ProgressStyle::with_template("{spinner} {msg}, {elapsed} elapsed")
                    .unwrap_or_else(|_| ProgressStyle::default_spinner()),
            );
            self.bar.set_message(what.to_string());
            self.bar.enable_steady_tick(Duration::from_millis(100));
        }
    }

    /// Remove the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

/// Progress over the cases of a study: cases done of all, and the time left. Updated from the
/// worker threads.
pub struct CaseProgress {
    bar: ProgressBar,
}

impl CaseProgress {
    /// A bar over `cases` cases on standard error; `quiet` hides it.
    pub fn new(cases: usize, quiet: bool) -> CaseProgress {
        let target = if quiet {
            ProgressDrawTarget::hidden()
        } else {
            ProgressDrawTarget::stderr()
        };
        let bar = ProgressBar::with_draw_target(Some(cases as u64), target);
        bar.set_style(
            ProgressStyle::with_template(
                "{bar:40} {pos}/{len} cases, {elapsed} elapsed, {eta} left",
            )
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        CaseProgress { bar }
    }

    /// One more case is done.
    pub fn case_done(&self) {
        self.bar.inc(1);
    }

    /// Remove the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}
