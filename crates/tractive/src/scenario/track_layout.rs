//! Scenario types of the track's layout beyond gradient and radius: curve hand, cant,
//! transitions, gauge and rail inclination, and the track irregularities.

use serde::{Deserialize, Serialize};

/// Which way a curve turns, seen in the direction of increasing chainage (`curve_hand`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CurveHand {
    /// Turning left: positive curvature; the right rail is the outer one.
    #[default]
    Left,
    /// Turning right: negative curvature; the left rail is the outer one.
    Right,
}

impl CurveHand {
    /// +1 for a left curve, −1 for a right one (the sign of its curvature).
    pub fn sign(self) -> f64 {
        match self {
            CurveHand::Left => 1.0,
            CurveHand::Right => -1.0,
        }
    }

    /// Whether this is the default hand (left), which the resolved scenario leaves out.
    pub fn is_default(&self) -> bool {
        *self == CurveHand::Left
    }
}

/// A segment whose curvature and cant run between its neighbours' (`transition`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TransitionKind {
    /// Curvature and cant linear in chainage (a clothoid with a straight cant ramp).
    Clothoid,
}

/// Rail inclination towards the track centre (`track.rail_inclination`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum RailInclination {
    /// 1:40, Poland and most of Europe \[pub\].
    #[default]
    #[serde(rename = "1:40")]
    OneIn40,
    /// 1:20 \[pub\].
    #[serde(rename = "1:20")]
    OneIn20,
    /// Upright rails.
    #[serde(rename = "none")]
    Upright,
}

impl RailInclination {
    /// Whether this is the default (1:40), which the resolved scenario leaves out.
    pub fn is_default(&self) -> bool {
        *self == RailInclination::OneIn40
    }
}

/// A named spectrum of track irregularities (`track.irregularities.spectrum`), as
/// `reference/vehicle.md` gives them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SpectrumName {
    /// ORE/ERRI B176 low level \[pub\]: all four channels.
    #[serde(rename = "erri_low")]
    ErriLow,
    /// ORE/ERRI B176 high level \[pub\]: all four channels.
    #[serde(rename = "erri_high")]
    ErriHigh,
    /// FRA class 1 (worst) \[pub\]: vertical level only.
    #[serde(rename = "fra_1")]
    Fra1,
    /// FRA class 2 \[pub\]: vertical level only.
    #[serde(rename = "fra_2")]
    Fra2,
    /// FRA class 3 \[pub\]: vertical level only.
    #[serde(rename = "fra_3")]
    Fra3,
    /// FRA class 4 \[pub\]: vertical level only.
    #[serde(rename = "fra_4")]
    Fra4,
    /// FRA class 5 \[pub\]: vertical level only.
    #[serde(rename = "fra_5")]
    Fra5,
    /// FRA class 6 (best) \[pub\]: vertical level only.
    #[serde(rename = "fra_6")]
    Fra6,
}

/// Where the track irregularities come from (`[track.irregularities]`): a measured file or a
/// spectrum; `seed`, the wavelength band and the step apply to a spectrum only.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IrregularitySource {
    /// CSV file of irregularities against chainage (format in the README); relative to the
    /// scenario file's directory (the working directory for a scenario without a file).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
    /// A spectrum to draw irregularities from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spectrum: Option<SpectrumName>,
    /// Seed of the random phases (default 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// Shortest wavelength drawn, m (default 0.5).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wavelength_min_m: Option<f64>,
    /// Longest wavelength drawn, m (default 80).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wavelength_max_m: Option<f64>,
    /// Chainage step of the samples the irregularity is interpolated between, m (default 0.1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step_m: Option<f64>,
}

impl IrregularitySource {
    /// Seed of the random phases when none is given.
    pub const DEFAULT_SEED: u64 = 1;
    /// Shortest wavelength when none is given, m: vehicle.md's band for ERRI B176 \[pub\].
    pub const DEFAULT_WAVELENGTH_MIN_M: f64 = 0.5;
    /// Longest wavelength when none is given, m: vehicle.md's band for ERRI B176 \[pub\].
    pub const DEFAULT_WAVELENGTH_MAX_M: f64 = 80.0;
    /// Sampling step when none is given, m: 5 samples on the shortest default wavelength.
    pub const DEFAULT_STEP_M: f64 = 0.1;
}

/// Default track gauge, mm: standard gauge \[pub\].
pub(super) fn standard_gauge_mm() -> f64 {
    1435.0
}

/// Default distance between the rail centres over which cant is measured, mm \[pub\].
pub(super) fn standard_rail_centre_distance_mm() -> f64 {
    1500.0
}

/// Whether `v` is the standard gauge (left out of the resolved scenario).
pub(super) fn is_standard_gauge(v: &f64) -> bool {
    *v == standard_gauge_mm()
}

/// Whether `v` is the standard rail-centre distance (left out of the resolved scenario).
pub(super) fn is_standard_rail_centre_distance(v: &f64) -> bool {
    *v == standard_rail_centre_distance_mm()
}

/// Whether a cant is zero (left out of the resolved scenario).
pub(super) fn is_zero(v: &f64) -> bool {
    *v == 0.0
}
