//! Generated inputs to the scenario parser, the validator and `--set`: none panics, each bad one
//! is refused with the scenario path concerned, each good one loads.

use proptest::prelude::*;
use tractive::scenario::{Scenario, ScenarioError, DEFAULT_SCENARIO_TOML};

/// Every scalar or array value of the default scenario (not inside an array), with its path.
fn default_leaves() -> Vec<(String, toml::Value)> {
    fn walk(prefix: &str, table: &toml::Table, leaves: &mut Vec<(String, toml::Value)>) {
        for (key, value) in table {
            let path = if prefix.is_empty() {
                key.clone()
            } else {
                format!("{prefix}.{key}")
            };
            match value {
                toml::Value::Table(inner) => walk(&path, inner, leaves),
                other => leaves.push((path, other.clone())),
            }
        }
    }
    let table: toml::Table = DEFAULT_SCENARIO_TOML.parse().expect("the default is TOML");
    let mut leaves = Vec::new();
    walk("", &table, &mut leaves);
    leaves
}

fn load(text: Option<&str>, overrides: &[String]) -> Result<Scenario, ScenarioError> {
    Scenario::from_sources(text.map(|t| ("generated.toml".to_string(), t)), overrides)
}

/// A refusal says where: the file, the `--set` argument, or the scenario path of each value.
fn assert_names_where(error: &ScenarioError) {
    match error {
        ScenarioError::Read { path, .. } => assert!(!path.is_empty()),
        ScenarioError::Syntax { origin, .. } => assert_eq!(origin, "generated.toml"),
        ScenarioError::Override { assignment, .. } => assert!(!assignment.is_empty()),
        ScenarioError::Invalid(issues) => {
            assert!(!issues.is_empty());
            for issue in issues {
                assert!(
                    !issue.path.is_empty() && issue.path != "." && !issue.rule.is_empty(),
                    "{issue:?}"
                );
            }
        }
    }
}

/// Text meant as a value: numbers of every size and form, words, booleans, arrays, tables,
/// quoted strings and noise.
fn value_text() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<f64>().prop_map(|v| v.to_string()),
        any::<i64>().prop_map(|v| v.to_string()),
        (-500i32..500).prop_map(|e| format!("1e{e}")),
        (-500i32..500).prop_map(|e| format!("-2.5e{e}")),
        Just("nan".to_string()),
        Just("-inf".to_string()),
        Just("99999999999999999999999".to_string()),
        prop::sample::select(vec!["true", "false", "wet", "dry", "schedule", "automatic"])
            .prop_map(String::from),
        prop::collection::vec(-1.0e3f64..1.0e3, 0..5).prop_map(|v| format!("{v:?}")),
        Just("[{ t_s = 1.0, position = 2 }]".to_string()),
        "\"[ -~]{0,12}\"",
        "[ -~]{0,16}",
    ]
}

/// A dotted path: mostly those of the default scenario, sometimes made up.
fn set_path(leaves: &[(String, toml::Value)]) -> impl Strategy<Value = String> {
    let known: Vec<String> = leaves.iter().map(|(path, _)| path.clone()).collect();
    prop_oneof![
        4 => prop::sample::select(known),
        1 => "[a-z_]{1,8}(\\.[a-z_]{1,8}){0,3}",
        1 => "[ -~]{0,12}",
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn any_text_as_a_scenario_file_loads_or_is_refused_saying_where(text in "\\PC{0,300}") {
        if let Err(error) = load(Some(&text), &[]) {
            assert_names_where(&error);
        }
    }

    #[test]
    fn default_lines_with_any_values_load_or_are_refused_saying_where(
        lines in prop::collection::vec(
            (prop::sample::select(default_leaves()), value_text()),
            1..6,
        )
    ) {
        // One table header per line keeps the file valid TOML wherever the value is.
        let text: String = lines
            .iter()
            .map(|((path, _), value)| match path.rsplit_once('.') {
                Some((table, key)) => format!("[{table}]\n{key} = {value}\n"),
                None => format!("{path} = {value}\n"),
            })
            .collect();
        if let Err(error) = load(Some(&text), &[]) {
            assert_names_where(&error);
        }
    }

    #[test]
    fn any_set_loads_or_is_refused_naming_its_path(
        path in set_path(&default_leaves()),
        value in value_text(),
    ) {
        let assignment = format!("{path}={value}");
        match load(None, std::slice::from_ref(&assignment)) {
            Ok(_) => {}
            Err(ScenarioError::Override { assignment: named, .. }) => {
                prop_assert_eq!(named, assignment);
            }
            Err(error) => assert_names_where(&error),
        }
    }

    #[test]
    fn default_values_set_back_load_the_default_scenario(
        chosen in prop::sample::subsequence(default_leaves(), 0..12)
    ) {
        let overrides: Vec<String> = chosen
            .iter()
            .map(|(path, value)| match value {
                // Text is taken as text unquoted.
                toml::Value::String(text) => format!("{path}={text}"),
                other => format!("{path}={other}"),
            })
            .collect();
        let loaded = load(None, &overrides).expect("the default's own values load");
        let default = Scenario::eu07_default().expect("the default loads");
        prop_assert_eq!(loaded, default);
    }

    #[test]
    fn a_name_set_to_any_unquoted_text_is_that_name(text in "[^\"'\\n\\r]{0,40}") {
        let scenario = load(None, &[format!("name={text}")]).expect("any name loads");
        prop_assert_eq!(scenario.name, text.trim());
    }
}
