//! Irregularities of the rails along the chainage, in the track frame: samples (read from a
//! file or drawn from a spectrum) interpolated by natural cubic splines, so that each channel
//! and its derivative d/ds are continuous and consistent.
//!
//! Channels and signs (track axes x forward, y left, z up): `lateral`, the alignment of the
//! track centre line along y (m); `vertical`, its level along z (m); `roll`, the cross-level
//! angle (z_left − z_right)/e about x over the rail-centre distance e (rad, + lifts the left
//! rail); `gauge`, the deviation of the gauge from its nominal value (m, + wider). Before the
//! first sample and beyond the last, the end values are held and the rates are zero.

pub mod csv;
mod fft;
pub mod spectrum;
mod spline;
pub mod synthesis;

use crate::scenario::IrregularitySource;
pub use csv::IrregularityFileError;
pub use synthesis::{Synthesis, SynthesisError};

/// One channel of the irregularities.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Channel {
    /// Alignment of the centre line, m (+ left).
    Lateral,
    /// Level of the centre line, m (+ up).
    Vertical,
    /// Cross-level angle, rad (+ lifts the left rail).
    Roll,
    /// Gauge deviation, m (+ wider).
    Gauge,
}

impl Channel {
    /// Every channel, in the order of the samples and of the CSV columns.
    pub const ALL: [Channel; 4] = [
        Channel::Lateral,
        Channel::Vertical,
        Channel::Roll,
        Channel::Gauge,
    ];

    fn index(self) -> usize {
        self as usize
    }
}

/// The irregularities at one chainage, and their derivatives along it (a body moving at v
/// sees the rate v·d/ds).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Irregularity {
    /// Alignment of the centre line, m (+ left).
    pub lateral: f64,
    /// Level of the centre line, m (+ up).
    pub vertical: f64,
    /// Cross-level angle (z_left − z_right)/e, rad (+ lifts the left rail).
    pub roll: f64,
    /// Gauge deviation, m (+ wider).
    pub gauge: f64,
    /// d(lateral)/ds, m/m.
    pub lateral_rate: f64,
    /// d(vertical)/ds, m/m.
    pub vertical_rate: f64,
    /// d(roll)/ds, rad/m.
    pub roll_rate: f64,
    /// d(gauge)/ds, m/m.
    pub gauge_rate: f64,
}

impl Irregularity {
    /// Lateral and vertical displacement of the left and of the right rail, m, to first order in
    /// the roll: y = lateral ± gauge/2, z = vertical ± roll·e/2 over rail-centre distance e (m).
    pub fn rails(&self, e: f64) -> [[f64; 2]; 2] {
        let (dy, dz) = (0.5 * self.gauge, 0.5 * self.roll * e);
        [
            [self.lateral + dy, self.vertical + dz],
            [self.lateral - dy, self.vertical - dz],
        ]
    }
}

/// Why the irregularities of a scenario cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum IrregularityError {
    /// The file is missing or malformed.
    #[error(transparent)]
    File(#[from] IrregularityFileError),
    /// The spectrum's settings cannot be sampled.
    #[error(transparent)]
    Synthesis(#[from] SynthesisError),
    /// Neither or both of `file` and `spectrum` are given.
    #[error("track.irregularities needs exactly one of `file` and `spectrum`")]
    Source,
}

/// Samples of the four channels at increasing chainages, with their splines.
#[derive(Debug, Clone, PartialEq)]
pub struct Irregularities {
    chainage: Vec<f64>,
    values: [Vec<f64>; 4],
    second: [Vec<f64>; 4],
}

impl Irregularities {
    /// From samples at strictly increasing chainages (m), SI values in channel order; at least
    /// two samples (the readers and the generator check both).
    pub(crate) fn from_samples(chainage: Vec<f64>, values: [Vec<f64>; 4]) -> Irregularities {
        let second = std::array::from_fn(|k| spline::second_derivatives(&chainage, &values[k]));
        Irregularities {
            chainage,
            values,
            second,
        }
    }

    /// The irregularities a scenario's `[track.irregularities]` describes, over the track's
    /// chainages [start, end] (m), the cross-level of a file over rail-centre distance `e` (m).
    pub fn from_source(
        source: &IrregularitySource,
        start: f64,
        end: f64,
        e: f64,
    ) -> Result<Irregularities, IrregularityError> {
        match (&source.file, Synthesis::from_source(source)) {
            (Some(file), None) => Ok(csv::read(std::path::Path::new(file), e)?),
            (None, Some(synthesis)) => Ok(synthesis.generate(start, end)?),
            _ => Err(IrregularityError::Source),
        }
    }

    /// Chainages of the samples, m.
    pub fn chainage(&self) -> &[f64] {
        &self.chainage
    }

    /// The samples of one channel (m, or rad for the roll).
    pub fn samples(&self, channel: Channel) -> &[f64] {
        &self.values[channel.index()]
    }

    /// The irregularities at chainage `s` (m): the splines and their derivatives.
    pub fn at(&self, s: f64) -> Irregularity {
        let x = &self.chainage;
        let last = x.len() - 1;
        let held = |k: usize| self.values.each_ref().map(|v| (v[k], 0.0));
        let c = if s.is_nan() || s <= x[0] {
            held(0)
        } else if s >= x[last] {
            held(last)
        } else {
            let k = x.partition_point(|&v| v <= s) - 1;
            std::array::from_fn(|ch| {
                let (y, m) = (&self.values[ch], &self.second[ch]);
                spline::piece([x[k], x[k + 1]], [y[k], y[k + 1]], [m[k], m[k + 1]], s)
            })
        };
        Irregularity {
            lateral: c[0].0,
            vertical: c[1].0,
            roll: c[2].0,
            gauge: c[3].0,
            lateral_rate: c[0].1,
            vertical_rate: c[1].1,
            roll_rate: c[2].1,
            gauge_rate: c[3].1,
        }
    }
}
