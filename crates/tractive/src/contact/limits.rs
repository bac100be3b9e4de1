//! Plausibility limits of wheel–rail contact inputs, shared by every front end (scenario files,
//! the command line, programs): a value outside its limit describes no railway wheel on a rail,
//! and the models would turn it into confident nonsense instead of an error.
//!
//! Each limit is a closed or half-open range in SI units with the reason it exists; checking a
//! value gives the broken rule as text, so a caller only prefixes where the value came from.

/// A range of plausible values of one quantity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limit {
    /// What the value is, for messages (e.g. `friction coefficient`).
    pub quantity: &'static str,
    /// Smallest plausible value, in SI units.
    pub min: f64,
    /// Whether `min` itself is allowed.
    pub min_allowed: bool,
    /// Largest plausible value (allowed), in SI units.
    pub max: f64,
    /// Unit the rule is written in and its factor from SI (e.g. `("kN", 1e-3)`).
    pub display_unit: (&'static str, f64),
    /// Why the range is what it is.
    pub reason: &'static str,
}

/// A value outside its [`Limit`]: the rule it breaks, readable without further context.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{rule}")]
pub struct Implausible {
    /// The rule, e.g. `friction coefficient must be in (0, 1] (…)`.
    pub rule: String,
}

impl Limit {
    /// The value itself when it is finite and within the range, else the broken rule.
    pub fn check(&self, value: f64) -> Result<f64, Implausible> {
        let above_min = if self.min_allowed {
            value >= self.min
        } else {
            value > self.min
        };
        if value.is_finite() && above_min && value <= self.max {
            Ok(value)
        } else {
            Err(Implausible { rule: self.rule() })
        }
    }

    /// The rule as text, in the display unit: `{quantity} must be in [min, max] unit ({reason})`.
    pub fn rule(&self) -> String {
        let (unit, factor) = self.display_unit;
        let open = if self.min_allowed { '[' } else { '(' };
        let unit = if unit.is_empty() {
            String::new()
        } else {
            format!(" {unit}")
        };
        format!(
            "{} must be in {open}{}, {}]{unit} ({})",
            self.quantity,
            self.min * factor,
            self.max * factor,
            self.reason
        )
    }
}

/// Static friction coefficient of wheel on rail: (0, 1]; dry clean steel reaches about 0.6 \[est\].
pub const FRICTION_COEFFICIENT: Limit = Limit {
    quantity: "friction coefficient",
    min: 0.0,
    min_allowed: false,
    max: 1.0,
    display_unit: ("", 1.0),
    reason: "steel on steel stays well below 1",
};

/// Vertical load of one wheel: (0, 500] kN; heavy-haul wheels carry about 200 kN static \[est\].
pub const WHEEL_LOAD: Limit = Limit {
    quantity: "wheel load",
    min: 0.0,
    min_allowed: false,
    max: 500e3,
    display_unit: ("kN", 1e-3),
    reason: "heavy-haul wheels carry about 200 kN, dynamic peaks about twice that",
};

/// Normal penetration of wheel into rail: [0, 1] mm; 98 kN on S1002/UIC60 gives 0.1 mm \[der\].
pub const PENETRATION: Limit = Limit {
    quantity: "penetration",
    min: 0.0,
    min_allowed: true,
    max: 1e-3,
    display_unit: ("mm", 1e3),
    reason: "a wheel load of 100 kN presses a wheel about 0.1 mm into the rail",
};

/// Track gauge: [500, 2000] mm; railways run from 600 mm to 1676 mm \[pub\].
pub const TRACK_GAUGE: Limit = Limit {
    quantity: "track gauge",
    min: 0.5,
    min_allowed: true,
    max: 2.0,
    display_unit: ("mm", 1e3),
    reason: "railway gauges run from 600 to 1676 mm",
};

/// Depth below the top of rail at which the gauge is measured: [0.5, 30] mm; 14 mm is the
/// standard \[pub\], a rail head is about 40 mm deep \[est\].
pub const GAUGE_DEPTH: Limit = Limit {
    quantity: "gauge measuring depth",
    min: 0.5e-3,
    min_allowed: true,
    max: 30e-3,
    display_unit: ("mm", 1e3),
    reason: "the standard depth is 14 mm and the rail head is about 40 mm deep",
};

/// Lateral distance of the tape circle from the flange back: [20, 150] mm; 70 mm is the
/// standard \[pub\].
pub const TAPE_CIRCLE_OFFSET: Limit = Limit {
    quantity: "tape circle offset",
    min: 20e-3,
    min_allowed: true,
    max: 150e-3,
    display_unit: ("mm", 1e3),
    reason: "the standard is 70 mm on wheels about 135 mm wide",
};

/// Shear modulus of wheel and rail: [10, 500] GPa; steel 82 GPa \[pub\].
pub const SHEAR_MODULUS: Limit = Limit {
    quantity: "shear modulus",
    min: 10e9,
    min_allowed: true,
    max: 500e9,
    display_unit: ("GPa", 1e-9),
    reason: "wheel and rail steel have 82 GPa",
};

/// Nominal rolling radius of a railway wheel: [0.15, 1.0] m \[est\].
pub const WHEEL_RADIUS: Limit = Limit {
    quantity: "wheel radius",
    min: 0.15,
    min_allowed: true,
    max: 1.0,
    display_unit: ("mm", 1e3),
    reason: "railway wheels are 0.3 to 2 m in diameter",
};

/// Yaw angle of a wheelset against the track: |ψ| ≤ 100 mrad; curving needs about 10 mrad \[est\].
pub const YAW_ANGLE: Limit = Limit {
    quantity: "yaw angle magnitude",
    min: 0.0,
    min_allowed: true,
    max: 0.1,
    display_unit: ("mrad", 1e3),
    reason: "a wheelset in the tightest curve yaws about 10 mrad",
};

/// Distance of a profile point from the chord of its two neighbours: [0, 5] mm; a 13 mm corner
/// sampled every 5 mm stands 1 mm off it \[der\].
pub const PROFILE_SPIKE: Limit = Limit {
    quantity: "distance from the chord",
    min: 0.0,
    min_allowed: true,
    max: 5e-3,
    display_unit: ("mm", 1e3),
    reason: "measured wheels and rails carry no such spikes; it is a misread point",
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_follow_the_declared_openness() {
        assert!(FRICTION_COEFFICIENT.check(0.0).is_err());
        assert_eq!(FRICTION_COEFFICIENT.check(1.0), Ok(1.0));
        assert!(FRICTION_COEFFICIENT.check(1.0 + 1e-12).is_err());
        assert_eq!(PENETRATION.check(0.0), Ok(0.0));
        assert!(PENETRATION.check(-1e-9).is_err());
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(WHEEL_LOAD.check(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn the_rule_is_written_in_the_display_unit() {
        let rule = WHEEL_LOAD.check(1e12).unwrap_err().rule;
        assert!(
            rule.starts_with("wheel load must be in (0, 500] kN ("),
            "{rule}"
        );
        let rule = FRICTION_COEFFICIENT.check(5.0).unwrap_err().rule;
        assert!(
            rule.starts_with("friction coefficient must be in (0, 1] ("),
            "{rule}"
        );
        assert!(PENETRATION.rule().contains("[0, 1] mm"));
    }
}
