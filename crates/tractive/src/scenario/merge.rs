//! Merging a user scenario over the default, and `--set path=value` overrides.

use super::ScenarioError;
use toml::{Table, Value};

/// Parse TOML text into a table, naming the origin in errors.
pub(super) fn parse_toml(origin: &str, text: &str) -> Result<Value, ScenarioError> {
    text.parse::<Table>()
        .map(Value::Table)
        .map_err(|e| ScenarioError::Syntax {
            origin: origin.to_string(),
            reason: e.to_string().trim_end().to_string(),
        })
}

/// Merge `over` into `base`: tables key by key, everything else replaced.
pub(super) fn merge_into(base: &mut Value, over: Value) {
    match (base, over) {
        (Value::Table(base_table), Value::Table(over_table)) => {
            for (key, value) in over_table {
                match base_table.get_mut(&key) {
                    Some(existing) => merge_into(existing, value),
                    None => {
                        base_table.insert(key, value);
                    }
                }
            }
        }
        (base, over) => *base = over,
    }
}

/// Apply one `a.b.c=value` override.
///
/// The value is read as TOML (a number, `true`/`false`, an array, an inline table, a quoted
/// string). Where the scenario holds text at that path, the value is that text, with or without
/// quotes (`name=2024` is the name "2024"). Elsewhere a value that is not TOML is text, except a
/// number too large for a 64-bit float, which is an error.
pub(super) fn apply_override(tree: &mut Value, assignment: &str) -> Result<(), ScenarioError> {
    let fail = |reason: &str| ScenarioError::Override {
        assignment: assignment.to_string(),
        reason: reason.to_string(),
    };
    let (path, raw) = assignment
        .split_once('=')
        .ok_or_else(|| fail("expected path=value"))?;
    let path = path.trim();
    if path.is_empty() || path.split('.').any(|k| k.trim().is_empty()) {
        return Err(fail("the path must be dotted keys such as train.mass_t"));
    }
    let keys: Vec<&str> = path.split('.').map(str::trim).collect();
    if keys.len() > MAX_PATH_KEYS {
        return Err(fail(&format!(
            "the path has {} keys; a scenario path has at most {MAX_PATH_KEYS}",
            keys.len()
        )));
    }
    let (last, parents) = keys
        .split_last()
        .ok_or_else(|| fail("the path must be dotted keys such as train.mass_t"))?;
    let mut node = tree;
    for key in parents {
        let table = node
            .as_table_mut()
            .ok_or_else(|| fail(&format!("`{key}` is inside a value that is not a table")))?;
        node = table
            .entry(key.to_string())
            .or_insert_with(|| Value::Table(Table::new()));
    }
    let table = node
        .as_table_mut()
        .ok_or_else(|| fail("the parent of the last key is not a table"))?;
    let replaces_text = matches!(table.get(*last), Some(Value::String(_)));
    let value = parse_value(raw.trim(), replaces_text)
        .map_err(|reason| fail(&format!("{path}: {reason}, got {}", raw.trim())))?;
    table.insert(last.to_string(), value);
    Ok(())
}

/// Most keys in a `--set` path. The scenario's own paths have three at most; without a bound a
/// made-up path nests tables deep enough to overflow the stack when they are read or dropped.
const MAX_PATH_KEYS: usize = 8;

/// Why an override value cannot be used.
#[derive(Debug, thiserror::Error)]
enum ValueError {
    /// Numeric text beyond the range of `f64`.
    #[error("the number is out of range (a 64-bit float reaches about ±1.8e308)")]
    OutOfRange,
}

/// Read an override value: TOML, or text (see [`apply_override`]).
fn parse_value(raw: &str, replaces_text: bool) -> Result<Value, ValueError> {
    let toml = format!("v = {raw}")
        .parse::<Table>()
        .ok()
        .and_then(|mut t| t.remove("v"));
    match toml {
        Some(Value::String(text)) => Ok(Value::String(text)),
        _ if replaces_text => Ok(Value::String(raw.to_string())),
        // TOML reads `-1e400` as −∞ but rejects `1e400`: both are out of range.
        Some(Value::Float(number)) if number.is_infinite() && looks_numeric(raw) => {
            Err(ValueError::OutOfRange)
        }
        Some(value) => Ok(value),
        None if looks_numeric(raw) => match raw.replace('_', "").parse::<f64>() {
            Ok(number) if number.is_finite() => Ok(Value::Float(number)),
            _ => Err(ValueError::OutOfRange),
        },
        None => Ok(Value::String(raw.to_string())),
    }
}

/// Digits with at most a sign, a decimal point, an exponent and `_` separators: text that is
/// meant as a number even where TOML cannot hold it (`1e400`, an integer beyond 64 bits).
fn looks_numeric(raw: &str) -> bool {
    raw.chars().any(|c| c.is_ascii_digit())
        && raw
            .chars()
            .all(|c| c.is_ascii_digit() || matches!(c, '+' | '-' | '.' | 'e' | 'E' | '_'))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn merge_keeps_untouched_keys_and_replaces_given_ones() {
        let mut base = parse_toml("a", "[x]\np = 1\nq = 2\n[y]\nr = [1, 2]").unwrap();
        let over = parse_toml("b", "[x]\nq = 5\n[y]\nr = [3]").unwrap();
        merge_into(&mut base, over);
        assert_eq!(base["x"]["p"].as_integer(), Some(1));
        assert_eq!(base["x"]["q"].as_integer(), Some(5));
        assert_eq!(base["y"]["r"].as_array().map(|a| a.len()), Some(1));
    }

    #[test]
    fn override_reads_numbers_and_bare_strings() {
        let mut tree = parse_toml("a", "[train]\nmass_t = 1.0").unwrap();
        apply_override(&mut tree, "train.mass_t=300").unwrap();
        apply_override(&mut tree, "adhesion.rail=wet").unwrap();
        assert_eq!(tree["train"]["mass_t"].as_integer(), Some(300));
        assert_eq!(tree["adhesion"]["rail"].as_str(), Some("wet"));
        assert!(apply_override(&mut tree, "no_equals_sign").is_err());
        assert!(apply_override(&mut tree, "train..mass=1").is_err());
    }

    #[test]
    fn a_value_replacing_text_is_that_text_quoted_or_not() {
        let mut tree = parse_toml("a", "name = \"x\"\n[adhesion]\nrail = \"dry\"").unwrap();
        apply_override(&mut tree, "name=2024").unwrap();
        assert_eq!(tree["name"].as_str(), Some("2024"));
        apply_override(&mut tree, "name=\"EU07 [test]\"").unwrap();
        assert_eq!(tree["name"].as_str(), Some("EU07 [test]"));
        apply_override(&mut tree, "name=true").unwrap();
        assert_eq!(tree["name"].as_str(), Some("true"));
        apply_override(&mut tree, "adhesion.rail= wet ").unwrap();
        assert_eq!(tree["adhesion"]["rail"].as_str(), Some("wet"));
    }

    #[test]
    fn a_number_beyond_f64_is_out_of_range_with_its_path() {
        let mut tree = parse_toml("a", "[simulation]\nduration_s = 1.0").unwrap();
        let error = apply_override(&mut tree, "simulation.duration_s=1e400").unwrap_err();
        assert_eq!(
            error.to_string(),
            "--set simulation.duration_s=1e400: simulation.duration_s: the number is out of \
             range (a 64-bit float reaches about ±1.8e308), got 1e400"
        );
        assert!(apply_override(&mut tree, "simulation.duration_s=-1e400").is_err());
        apply_override(&mut tree, "simulation.duration_s=100000000000000000000").unwrap();
        assert_eq!(tree["simulation"]["duration_s"].as_float(), Some(1e20));
        apply_override(&mut tree, "simulation.duration_s=1e300").unwrap();
        assert_eq!(tree["simulation"]["duration_s"].as_float(), Some(1e300));
    }

    #[test]
    fn a_path_of_too_many_keys_is_refused_before_it_nests_tables() {
        // Found by fuzzing: `--set a.a.…=1` with 65 000 keys overflowed the stack (exit 134).
        let mut tree = parse_toml("a", "[simulation]\nduration_s = 1.0").unwrap();
        let path = vec!["a"; 100_000].join(".");
        let error = apply_override(&mut tree, &format!("{path}=1")).unwrap_err();
        assert!(
            error
                .to_string()
                .ends_with(": the path has 100000 keys; a scenario path has at most 8"),
            "{error}"
        );
        assert!(tree.get("a").is_none());
        apply_override(&mut tree, "a.b.c.d.e.f.g.h=1").unwrap();
        assert_eq!(
            tree["a"]["b"]["c"]["d"]["e"]["f"]["g"]["h"].as_integer(),
            Some(1)
        );
    }
}
