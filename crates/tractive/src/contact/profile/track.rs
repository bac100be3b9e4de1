//! Track and wheelset dimensions that place the profiles: gauge, rail inclination, wheelset.

/// Rail inclination (cant of the rail towards the track centre), applied as a rotation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Inclination {
    /// 1:40, Poland and most of Europe \[pub\].
    #[default]
    OneIn40,
    /// 1:20, used in some networks \[pub\].
    OneIn20,
    /// Upright rail.
    None,
}

impl Inclination {
    /// Rotation angle (rad), atan of the inclination ratio.
    pub fn angle(self) -> f64 {
        match self {
            Inclination::OneIn40 => (1.0f64 / 40.0).atan(),
            Inclination::OneIn20 => (1.0f64 / 20.0).atan(),
            Inclination::None => 0.0,
        }
    }
}

/// Track gauge and how it is measured.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackGauge {
    /// Distance between the rails' gauge faces (m); standard 1.435 \[pub\].
    pub gauge: f64,
    /// Depth below the top of rail at which the gauge is measured (m); 0.014 \[pub\].
    pub measuring_depth: f64,
    /// Rail inclination applied to the rail profile (the profile itself must be upright).
    pub inclination: Inclination,
}

impl Default for TrackGauge {
    fn default() -> Self {
        Self {
            gauge: 1.435,
            measuring_depth: 0.014,
            inclination: Inclination::OneIn40,
        }
    }
}

/// Wheelset dimensions that place the wheel profiles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelsetDims {
    /// Distance between the inner faces (flange backs) of the wheels (m); 1.360 \[pub\].
    pub back_to_back: f64,
    /// Rolling radius at the tape circle (m); EU07 0.625 \[pub\].
    pub nominal_rolling_radius: f64,
    /// Lateral distance of the tape circle from the flange back (m); 0.070 \[pub\].
    pub tape_circle_from_flange_back: f64,
}

impl Default for WheelsetDims {
    fn default() -> Self {
        Self {
            back_to_back: 1.360,
            nominal_rolling_radius: 0.625,
            tape_circle_from_flange_back: 0.070,
        }
    }
}

impl WheelsetDims {
    /// Lateral distance between the two tape circles, 2e₀ = back-to-back + 2·offset (m).
    pub fn tape_circle_distance(&self) -> f64 {
        self.back_to_back + 2.0 * self.tape_circle_from_flange_back
    }
}
