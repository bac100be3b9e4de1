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

/// Apply one `a.b.c=value` override; the value is read as TOML, or as a string if it is not.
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
    let value = parse_value(raw.trim());
    let keys: Vec<&str> = path.split('.').map(str::trim).collect();
    let mut node = tree;
    for key in &keys[..keys.len() - 1] {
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
    table.insert(keys[keys.len() - 1].to_string(), value);
    Ok(())
}

/// Read an override value as a TOML value (number, bool, array, quoted string) or a bare string.
fn parse_value(raw: &str) -> Value {
    format!("v = {raw}")
        .parse::<Table>()
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| Value::String(raw.to_string()))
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
}
