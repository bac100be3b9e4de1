//! The cases of a study: the cartesian grid of its dimensions, each case with the overrides
//! that make it and its scenario built before anything runs.

use super::dimension::Dimension;
use crate::scenario::Scenario;
use toml::Value;

/// One case of a study.
#[derive(Debug, Clone)]
pub struct Case {
    /// Number of the case, from 1, in the order of the grid.
    pub number: usize,
    /// The varied inputs of this case: scenario path and value, in the order of the study's
    /// dimensions.
    pub inputs: Vec<(String, Value)>,
    /// The case's scenario (the base, the study's `set`, then the inputs), or why it cannot be
    /// built: a bad value fails this case only.
    pub scenario: Result<Scenario, String>,
}

impl Case {
    /// The inputs as `path=value` overrides, as `--set` takes them.
    pub fn overrides(&self) -> Vec<String> {
        self.inputs
            .iter()
            .map(|(path, value)| format!("{path}={value}"))
            .collect()
    }
}

/// The inputs of every case: the cartesian product of the dimensions, the last one varying
/// fastest (as nested loops written in the order of the study file). No dimension gives one
/// case, the base scenario.
pub(super) fn grid(dimensions: &[Dimension]) -> Vec<Vec<(String, Value)>> {
    let mut cases = vec![Vec::new()];
    for dimension in dimensions {
        let mut longer = Vec::with_capacity(cases.len() * dimension.len());
        for case in &cases {
            for row in &dimension.values {
                let mut inputs: Vec<(String, Value)> = case.clone();
                inputs.extend(dimension.paths.iter().cloned().zip(row.iter().cloned()));
                longer.push(inputs);
            }
        }
        cases = longer;
    }
    cases
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dimension(path: &str, values: &[i64]) -> Dimension {
        Dimension {
            paths: vec![path.to_string()],
            values: values.iter().map(|&v| vec![Value::Integer(v)]).collect(),
        }
    }

    #[test]
    fn the_grid_is_the_cartesian_product_with_the_last_dimension_fastest() {
        let cases = grid(&[dimension("a", &[1, 2]), dimension("b", &[10, 20, 30])]);
        let text: Vec<String> = cases
            .iter()
            .map(|inputs| {
                inputs
                    .iter()
                    .map(|(p, v)| format!("{p}={v}"))
                    .collect::<Vec<_>>()
                    .join(" ")
            })
            .collect();
        assert_eq!(
            text,
            ["a=1 b=10", "a=1 b=20", "a=1 b=30", "a=2 b=10", "a=2 b=20", "a=2 b=30"]
        );
    }

    #[test]
    fn no_dimension_gives_the_base_case_alone() {
        assert_eq!(grid(&[]), vec![Vec::new()]);
    }
}
