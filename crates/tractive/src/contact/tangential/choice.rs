//! A creep-force law as a user chooses it, and the rules that make it physical. [`PolachChoice`]
//! is Polach's law by named parameter set and optional static friction; [`CreepLawChoice`] is
//! any of the laws (Polach, Kalker's linear theory, FASTSIM) with its settings. Scenario files
//! (`[adhesion]`: `rail`, `friction_coefficient`) and the command line (`--creep`, `--mu`,
//! `--fastsim-grid`, `--fastsim-bound`) both go through these `validate` functions, so a rule
//! holds wherever the law is used.

use serde::{Deserialize, Serialize};

use super::fastsim::{Fastsim, TractionBound};
use super::kalker::KalkerLinear;
use super::polach::{Polach, PolachParams};
use super::CreepForceLaw;
use crate::contact::limits::FRICTION_COEFFICIENT;
use crate::contact::normal::Material;

/// A named set of Polach's parameters.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PolachSet {
    /// Dry rail, [`PolachParams::dry`].
    Dry,
    /// Wet rail, [`PolachParams::wet`].
    Wet,
    /// Wet rail by linear fits in μ0, [`PolachParams::wet_linear_fit`].
    WetLinearFit,
}

/// Polach's law chosen by parameter set, with the set's static friction μ0 optionally replaced.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PolachChoice {
    /// Parameter set.
    pub rail: PolachSet,
    /// Static friction μ0 instead of the set's own (for the linear fit: the μ0 the fits take).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub friction_coefficient: Option<f64>,
}

/// A choice whose parameters break a rule; `field` names the setting that causes it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{field} = {value}: {rule}")]
pub struct CreepLawError {
    /// The setting at fault, as named in [`PolachChoice`] (`friction_coefficient`).
    pub field: &'static str,
    /// The rule it breaks.
    pub rule: String,
    /// Its value.
    pub value: f64,
}

impl PolachChoice {
    /// The parameters as chosen, unchecked: the set, with μ0 replaced (the linear fit refitted
    /// at μ0, by default the wet set's μ0 = 0.30).
    pub fn params(&self) -> PolachParams {
        let set = match self.rail {
            PolachSet::Dry => PolachParams::dry(),
            PolachSet::Wet => PolachParams::wet(),
            PolachSet::WetLinearFit => {
                return PolachParams::wet_linear_fit(
                    self.friction_coefficient.unwrap_or(PolachParams::wet().mu0),
                )
            }
        };
        self.friction_coefficient
            .map_or(set, |mu0| set.with_friction(mu0))
    }

    /// The parameters when every rule holds: μ0 within [`FRICTION_COEFFICIENT`], then
    /// [`PolachParams::check`]; the error names the friction coefficient that breaks it.
    pub fn validate(&self) -> Result<PolachParams, CreepLawError> {
        let params = self.params();
        let broken = |rule: String| CreepLawError {
            field: "friction_coefficient",
            rule,
            value: params.mu0,
        };
        FRICTION_COEFFICIENT
            .check(params.mu0)
            .map_err(|e| broken(e.rule))?;
        params.check().map_err(|rule| {
            broken(match self.rail {
                PolachSet::WetLinearFit => format!(
                    "the wet linear fit needs μ0 > {:.4} ({rule})",
                    PolachParams::WET_FIT_MIN_FRICTION
                ),
                _ => rule,
            })
        })?;
        Ok(params)
    }
}

/// Largest FASTSIM grid dimension: 1000 elements per strip or strips.
pub const FASTSIM_MAX_GRID: usize = 1000;

/// Any of the creep-force laws, with its settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "law", rename_all = "snake_case", deny_unknown_fields)]
pub enum CreepLawChoice {
    /// Polach's saturating law (Polach 1999, 2005).
    Polach(PolachChoice),
    /// Kalker's linear theory: unsaturated, valid for small creepages only.
    KalkerLinear,
    /// Kalker's FASTSIM strip method with Coulomb friction.
    Fastsim {
        /// Coulomb friction coefficient μ.
        friction_coefficient: f64,
        /// Elements per strip, 1 to [`FASTSIM_MAX_GRID`].
        grid_x: usize,
        /// Strips across the patch, 1 to [`FASTSIM_MAX_GRID`].
        grid_y: usize,
        /// Pressure shape of the traction bound.
        bound: TractionBound,
    },
}

/// The creep laws by name, as `tractive contact --creep` and the Python package take them.
pub const CREEP_LAW_NAMES: [&str; 5] = [
    "polach-dry",
    "polach-wet",
    "polach-wet-fit",
    "kalker",
    "fastsim",
];

/// Friction coefficient of FASTSIM when none is given \[est\].
pub const FASTSIM_DEFAULT_MU: f64 = 0.3;

impl CreepLawChoice {
    /// The law named `name` (one of [`CREEP_LAW_NAMES`], `None` for any other) with the
    /// friction coefficient `mu` (for Polach the set's own μ0 without it, for FASTSIM
    /// [`FASTSIM_DEFAULT_MU`]; Kalker's linear law has none), and FASTSIM's grid (elements per
    /// strip, strips) and traction bound.
    pub fn named(
        name: &str,
        mu: Option<f64>,
        (grid_x, grid_y): (usize, usize),
        bound: TractionBound,
    ) -> Option<CreepLawChoice> {
        let polach = |rail: PolachSet| {
            CreepLawChoice::Polach(PolachChoice {
                rail,
                friction_coefficient: mu,
            })
        };
        match name {
            "polach-dry" => Some(polach(PolachSet::Dry)),
            "polach-wet" => Some(polach(PolachSet::Wet)),
            "polach-wet-fit" => Some(polach(PolachSet::WetLinearFit)),
            "kalker" => Some(CreepLawChoice::KalkerLinear),
            "fastsim" => Some(CreepLawChoice::Fastsim {
                friction_coefficient: mu.unwrap_or(FASTSIM_DEFAULT_MU),
                grid_x,
                grid_y,
                bound,
            }),
            _ => None,
        }
    }

    /// The law when every rule holds, for wheel and rail of `material`, with its static friction
    /// coefficient (`None` for Kalker's linear law, which has none).
    pub fn validate(
        &self,
        material: Material,
    ) -> Result<(Box<dyn CreepForceLaw>, Option<f64>), CreepLawError> {
        match *self {
            CreepLawChoice::Polach(choice) => {
                let params = choice.validate()?;
                Ok((Box::new(Polach { params, material }), Some(params.mu0)))
            }
            CreepLawChoice::KalkerLinear => Ok((Box::new(KalkerLinear { material }), None)),
            CreepLawChoice::Fastsim {
                friction_coefficient,
                grid_x,
                grid_y,
                bound,
            } => {
                FRICTION_COEFFICIENT
                    .check(friction_coefficient)
                    .map_err(|e| CreepLawError {
                        field: "friction_coefficient",
                        rule: e.rule,
                        value: friction_coefficient,
                    })?;
                for (field, n) in [("grid_x", grid_x), ("grid_y", grid_y)] {
                    if !(1..=FASTSIM_MAX_GRID).contains(&n) {
                        return Err(CreepLawError {
                            field,
                            rule: format!("must be from 1 to {FASTSIM_MAX_GRID}"),
                            value: n as f64,
                        });
                    }
                }
                let law = Fastsim {
                    material,
                    friction_coefficient,
                    grid_x,
                    grid_y,
                    bound,
                };
                Ok((Box::new(law), Some(friction_coefficient)))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn choice(rail: PolachSet, mu: Option<f64>) -> PolachChoice {
        PolachChoice {
            rail,
            friction_coefficient: mu,
        }
    }

    #[test]
    fn sets_give_their_published_parameters() {
        assert_eq!(
            choice(PolachSet::Dry, None).validate(),
            Ok(PolachParams::dry())
        );
        assert_eq!(
            choice(PolachSet::Wet, Some(0.2)).validate(),
            Ok(PolachParams::wet().with_friction(0.2))
        );
        // The fit at the wet set's μ0 = 0.30 gives k_S = 0.10, B = 0.20 s/m [pub, as quoted].
        let fit = choice(PolachSet::WetLinearFit, None).validate().unwrap();
        assert!((fit.k_s - 0.10).abs() < 1e-12 && (fit.fall_rate - 0.20).abs() < 1e-12);
    }

    #[test]
    fn the_wet_fit_below_its_friction_bound_is_rejected_with_the_value() {
        // μ0 = 0.2 gives k_S = 1.2·0.2 − 0.26 = −0.02 < 0: a force against the creepage.
        let e = choice(PolachSet::WetLinearFit, Some(0.2))
            .validate()
            .unwrap_err();
        assert_eq!((e.field, e.value), ("friction_coefficient", 0.2));
        assert!(e.rule.contains("k_S"), "{}", e.rule);
        let just_above = PolachParams::WET_FIT_MIN_FRICTION + 1e-9;
        assert!(choice(PolachSet::WetLinearFit, Some(just_above))
            .validate()
            .is_ok());
    }

    #[test]
    fn friction_outside_zero_to_one_is_rejected_for_every_set() {
        for rail in [PolachSet::Dry, PolachSet::Wet, PolachSet::WetLinearFit] {
            for mu in [0.0, -0.1, 1.5, 5.0, f64::NAN] {
                let e = choice(rail, Some(mu)).validate().unwrap_err();
                assert!(e.rule.contains("(0, 1]"), "{rail:?} {mu}: {}", e.rule);
            }
        }
    }

    #[test]
    fn keys_are_those_of_the_scenario() {
        let c: PolachChoice =
            toml::from_str("rail = \"wet_linear_fit\"\nfriction_coefficient = 0.35").unwrap();
        assert_eq!(c, choice(PolachSet::WetLinearFit, Some(0.35)));
        assert!(toml::from_str::<PolachChoice>("rail = \"dry\"\nmu = 0.3").is_err());
    }

    #[test]
    fn every_law_validates_its_settings() {
        let steel = Material::steel();
        let polach = CreepLawChoice::Polach(choice(PolachSet::Dry, None));
        assert_eq!(
            polach.validate(steel).unwrap().1,
            Some(PolachParams::dry().mu0)
        );
        assert_eq!(
            CreepLawChoice::KalkerLinear.validate(steel).unwrap().1,
            None
        );
        let fastsim = |mu: f64, nx: usize| CreepLawChoice::Fastsim {
            friction_coefficient: mu,
            grid_x: nx,
            grid_y: 25,
            bound: TractionBound::Elliptic,
        };
        assert_eq!(fastsim(0.3, 25).validate(steel).unwrap().1, Some(0.3));
        let e = fastsim(5.0, 25).validate(steel).err().unwrap();
        assert_eq!((e.field, e.value), ("friction_coefficient", 5.0));
        let e = fastsim(0.3, 0).validate(steel).err().unwrap();
        assert_eq!((e.field, e.value), ("grid_x", 0.0));
        let wet_fit = CreepLawChoice::Polach(choice(PolachSet::WetLinearFit, Some(0.2)));
        assert!(wet_fit.validate(steel).is_err());
    }

    #[test]
    fn a_law_reads_from_toml_with_its_name() {
        let c: CreepLawChoice = toml::from_str(
            "law = \"fastsim\"\nfriction_coefficient = 0.3\ngrid_x = 20\ngrid_y = 10\nbound = \"parabolic\"",
        )
        .unwrap();
        assert_eq!(
            c,
            CreepLawChoice::Fastsim {
                friction_coefficient: 0.3,
                grid_x: 20,
                grid_y: 10,
                bound: TractionBound::Parabolic,
            }
        );
        let p: CreepLawChoice = toml::from_str("law = \"polach\"\nrail = \"wet\"").unwrap();
        assert_eq!(p, CreepLawChoice::Polach(choice(PolachSet::Wet, None)));
    }
}
