//! JSON read with the members of each object in the order of the file (serde_json's own map
//! sorts them by name), so that the report lists a summary as `summary.json` has it.

use serde::de::{Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};
use std::fmt;

/// A JSON value whose objects keep their members in file order.
#[derive(Debug, PartialEq)]
pub enum Json {
    /// `null`.
    Null,
    /// `true` or `false`.
    Bool(bool),
    /// Any number (a count converts exactly up to 2^53).
    Number(f64),
    /// A string.
    Text(String),
    /// An array.
    List(Vec<Json>),
    /// An object: its members, in file order.
    Object(Vec<(String, Json)>),
}

/// Builds a [`Json`] from whatever the deserializer finds.
struct JsonVisitor;

impl<'de> Visitor<'de> for JsonVisitor {
    type Value = Json;

    /// What was expected, for error messages.
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a JSON value")
    }

    /// `true` or `false`.
    fn visit_bool<E>(self, v: bool) -> Result<Json, E> {
        Ok(Json::Bool(v))
    }

    /// A negative whole number.
    fn visit_i64<E>(self, v: i64) -> Result<Json, E> {
        Ok(Json::Number(v as f64))
    }

    /// A non-negative whole number.
    fn visit_u64<E>(self, v: u64) -> Result<Json, E> {
        Ok(Json::Number(v as f64))
    }

    /// A number with a fraction or an exponent.
    fn visit_f64<E>(self, v: f64) -> Result<Json, E> {
        Ok(Json::Number(v))
    }

    /// A string.
    fn visit_str<E>(self, v: &str) -> Result<Json, E> {
        Ok(Json::Text(v.to_string()))
    }

    /// `null`.
    fn visit_unit<E>(self) -> Result<Json, E> {
        Ok(Json::Null)
    }

    /// An array, item by item.
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Json, A::Error> {
        let mut items = Vec::new();
        while let Some(item) = seq.next_element()? {
            items.push(item);
        }
        Ok(Json::List(items))
    }

    /// An object, member by member in file order.
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Json, A::Error> {
        let mut members = Vec::new();
        while let Some(member) = map.next_entry()? {
            members.push(member);
        }
        Ok(Json::Object(members))
    }
}

impl<'de> Deserialize<'de> for Json {
    /// Any JSON value, by [`JsonVisitor`].
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Json, D::Error> {
        deserializer.deserialize_any(JsonVisitor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn members_stay_in_file_order_and_every_kind_is_read() {
        let json: Json = serde_json::from_str(
            r#"{"z": 1, "a": [true, null, -2, 0.5], "m": {"y": "text", "b": {}}}"#,
        )
        .unwrap();
        assert_eq!(
            json,
            Json::Object(vec![
                ("z".into(), Json::Number(1.0)),
                (
                    "a".into(),
                    Json::List(vec![
                        Json::Bool(true),
                        Json::Null,
                        Json::Number(-2.0),
                        Json::Number(0.5)
                    ])
                ),
                (
                    "m".into(),
                    Json::Object(vec![
                        ("y".into(), Json::Text("text".into())),
                        ("b".into(), Json::Object(vec![]))
                    ])
                ),
            ])
        );
    }
}
