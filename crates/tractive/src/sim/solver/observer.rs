//! What an integrator reports while it runs: output samples and accepted points.

/// What the integrator reports while it runs.
pub trait Observer {
    /// An output sample due on the clock, from the dense output.
    fn sample(&mut self, t: f64, y: &[f64]);
    /// The end point of every accepted step, and the located event point.
    fn accepted(&mut self, t: f64, y: &[f64]) {
        let _ = (t, y);
    }
}

/// A closure observes the output samples only.
impl<F: FnMut(f64, &[f64])> Observer for F {
    fn sample(&mut self, t: f64, y: &[f64]) {
        self(t, y);
    }
}

/// The observer that ignores everything: integrate for the end state alone.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoObserver;

impl Observer for NoObserver {
    fn sample(&mut self, _t: f64, _y: &[f64]) {}
}
