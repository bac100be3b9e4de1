//! The summary's metrics named for a person: the unit from the end of the field name (as
//! `summary.json` spells it, e.g. `_kmh` is km/h) and the rest as words.

/// Endings of metric names and the units they stand for (the energies per km and per tonne-km
/// end in `_kwh` and `_wh`).
const UNITS: [(&str, &str); 9] = [
    ("_kwh", "kWh/km"),
    ("_wh", "Wh/(t·km)"),
    ("_kmh", "km/h"),
    ("_rpm", "rpm"),
    ("_kn", "kN"),
    ("_mj", "MJ"),
    ("_a", "A"),
    ("_m", "m"),
    ("_s", "s"),
];

/// Words of a metric name written as the project writes them elsewhere.
const WORDS: [(&str, &str); 2] = [("kmh", "km/h"), ("rms", "RMS")];

/// The metric `key` without its unit ending, and that unit (`None` for a count or a ratio).
fn split(key: &str) -> (&str, Option<&'static str>) {
    UNITS
        .iter()
        .find_map(|(ending, unit)| Some((key.strip_suffix(ending)?, Some(*unit))))
        .unwrap_or((key, None))
}

/// The unit of the metric `key` as the project names it; empty for a count or a ratio.
pub fn unit(key: &str) -> &'static str {
    split(key).1.unwrap_or("")
}

/// The metric `key` as words, e.g. `time_to_40_kmh_s` is "Time to 40 km/h".
pub fn label(key: &str) -> String {
    let words: Vec<&str> = split(key)
        .0
        .split('_')
        .map(|word| {
            WORDS
                .iter()
                .find(|(spelt, _)| *spelt == word)
                .map_or(word, |(_, written)| written)
        })
        .collect();
    let text = words.join(" ");
    let mut chars = text.chars();
    chars.next().map_or(String::new(), |first| {
        first.to_uppercase().chain(chars).collect()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_come_from_the_name_endings_and_the_rest_reads_as_words() {
        let cases = [
            ("peak_main_current_a", "Peak main current", "A"),
            ("time_to_40_kmh_s", "Time to 40 km/h", "s"),
            ("distance_to_80_kmh_m", "Distance to 80 km/h", "m"),
            ("balancing_speed_kmh", "Balancing speed", "km/h"),
            ("peak_motor_speed_rpm", "Peak motor speed", "rpm"),
            ("peak_tractive_effort_kn", "Peak tractive effort", "kN"),
            ("energy_from_line_mj", "Energy from line", "MJ"),
            ("energy_per_km_kwh", "Energy per km", "kWh/km"),
            ("energy_per_tonne_km_wh", "Energy per tonne km", "Wh/(t·km)"),
            ("rms_main_current_a", "RMS main current", "A"),
            ("notches", "Notches", ""),
            ("peak_wheel_creepage", "Peak wheel creepage", ""),
            ("00", "00", ""),
        ];
        for (key, words, shown) in cases {
            assert_eq!((label(key).as_str(), unit(key)), (words, shown), "{key}");
        }
    }
}
