//! The normal-contact model as a user chooses it: Hertz's ellipse per contact point (the fast
//! default) or the semi-Hertzian patches of [`super::semi_hertz`], with the rule its setting must
//! keep. Scenario files (`normal = "hertz" | "semi_hertzian"`) and the command line
//! (`--normal hertz|semi-hertzian`, `--strips`) go through [`NormalContactChoice::validate`].

use serde::{Deserialize, Serialize};

/// Fewest and most strips across one rigid-overlap span of a semi-Hertzian patch.
pub const SEMI_HERTZ_STRIPS: std::ops::RangeInclusive<usize> = 20..=1000;

/// Strips across a span unless chosen otherwise (Hertz's a, b, p_max within 1.5 % on the
/// built-in profiles).
pub const DEFAULT_SEMI_HERTZ_STRIPS: usize = 100;

/// Which normal contact.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NormalContactChoice {
    /// Hertz's ellipse at each contact point (Hertz 1882).
    #[default]
    Hertz,
    /// Semi-Hertzian patches by virtual penetration (Kik & Piotrowski; see `semi_hertz`).
    SemiHertzian,
}

/// A validated normal-contact model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NormalContact {
    /// Hertz's ellipse per contact point.
    Hertz,
    /// Semi-Hertzian patches with this many strips per rigid-overlap span.
    SemiHertzian {
        /// Strips across one span.
        strips: usize,
    },
}

/// A setting of the normal contact that breaks its rule.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{field} = {value}: {rule}")]
pub struct NormalContactError {
    /// The setting at fault (`strips`).
    pub field: &'static str,
    /// The rule it breaks.
    pub rule: String,
    /// Its value.
    pub value: usize,
}

impl NormalContactChoice {
    /// The model when its rule holds: the semi-Hertzian method takes `strips` per span within
    /// [`SEMI_HERTZ_STRIPS`] (Hertz ignores it).
    pub fn validate(&self, strips: usize) -> Result<NormalContact, NormalContactError> {
        match self {
            NormalContactChoice::Hertz => Ok(NormalContact::Hertz),
            NormalContactChoice::SemiHertzian => {
                if SEMI_HERTZ_STRIPS.contains(&strips) {
                    Ok(NormalContact::SemiHertzian { strips })
                } else {
                    Err(NormalContactError {
                        field: "strips",
                        rule: format!(
                            "must be from {} to {}",
                            SEMI_HERTZ_STRIPS.start(),
                            SEMI_HERTZ_STRIPS.end()
                        ),
                        value: strips,
                    })
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strips_outside_their_range_are_rejected_with_the_value() {
        let semi = NormalContactChoice::SemiHertzian;
        assert_eq!(
            semi.validate(100),
            Ok(NormalContact::SemiHertzian { strips: 100 })
        );
        for bad in [0, 19, 1001] {
            let e = semi.validate(bad).unwrap_err();
            assert_eq!((e.field, e.value), ("strips", bad));
            assert!(e.to_string().contains("from 20 to 1000"), "{e}");
        }
        assert_eq!(
            NormalContactChoice::Hertz.validate(0),
            Ok(NormalContact::Hertz)
        );
    }

    #[test]
    fn names_are_those_of_the_scenario() {
        #[derive(Deserialize)]
        struct Doc {
            normal: NormalContactChoice,
        }
        let doc: Doc = toml::from_str("normal = \"semi_hertzian\"").unwrap();
        assert_eq!(doc.normal, NormalContactChoice::SemiHertzian);
        let doc: Doc = toml::from_str("normal = \"hertz\"").unwrap();
        assert_eq!(doc.normal, NormalContactChoice::Hertz);
        assert!(toml::from_str::<Doc>("normal = \"kik\"").is_err());
    }
}
