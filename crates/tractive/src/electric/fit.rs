//! Magnetisation curve from a motor's published speed–current characteristic (paper section 2.1).
//!
//! At full field and constant motor voltage U, the EMF is e = U − I·R (R: the resistance of the
//! motor's circuit) and the speed is ω = 2π·n/60, so k(I) = e/ω. The points must be given in
//! strictly increasing current (as a characteristic is drawn); the result is the table
//! (0, 0), (I₁, k₁), … ready for [`Magnetisation::from_table`](super::magnetisation::Magnetisation::from_table).

use std::f64::consts::PI;
use thiserror::Error;

/// One point of a full-field speed–current characteristic at constant voltage.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CharacteristicPoint {
    /// Motor current, A.
    pub current: f64,
    /// Motor speed, rev/min.
    pub speed_rpm: f64,
}

/// Why a characteristic could not be turned into a magnetisation table.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FitError {
    /// No data points.
    #[error("the characteristic has no points")]
    Empty,
    /// Motor voltage not finite and positive.
    #[error("motor voltage must be finite and > 0 V, got {value}")]
    InvalidVoltage {
        /// The value given, V.
        value: f64,
    },
    /// Circuit resistance not finite and non-negative.
    #[error("circuit resistance must be finite and >= 0 Ω, got {value}")]
    InvalidResistance {
        /// The value given, Ω.
        value: f64,
    },
    /// A current that is not finite and positive.
    #[error("point {index}: current must be finite and > 0 A, got {value}")]
    NonPositiveCurrent {
        /// Index of the point.
        index: usize,
        /// The current, A.
        value: f64,
    },
    /// Currents not strictly increasing.
    #[error("point {index}: current {value} A must exceed the previous point's {previous} A")]
    CurrentNotIncreasing {
        /// Index of the point.
        index: usize,
        /// Previous point's current, A.
        previous: f64,
        /// This point's current, A.
        value: f64,
    },
    /// A speed that is not finite and positive.
    #[error("point {index}: speed must be finite and > 0 rpm, got {value}")]
    NonPositiveSpeed {
        /// Index of the point.
        index: usize,
        /// The speed, rpm.
        value: f64,
    },
    /// U − I·R is not positive: the resistance drop eats the whole voltage.
    #[error("point {index}: EMF U - I·R = {emf} V at {current} A is not positive")]
    NonPositiveEmf {
        /// Index of the point.
        index: usize,
        /// The current, A.
        current: f64,
        /// The EMF, V.
        emf: f64,
    },
    /// The fitted k decreases with current: not a magnetisation curve.
    #[error("point {index}: k = {k} V·s/rad at {current} A is below the previous point's {previous} V·s/rad")]
    KDecreasing {
        /// Index of the point.
        index: usize,
        /// The current, A.
        current: f64,
        /// k at this point, V·s/rad.
        k: f64,
        /// k at the previous point, V·s/rad.
        previous: f64,
    },
    /// A CSV line without exactly two columns.
    #[error("line {line}: expected 2 comma-separated columns (current_A,speed_rpm), got {found}")]
    CsvColumns {
        /// 1-based line number.
        line: usize,
        /// Number of columns found.
        found: usize,
    },
    /// A first line that is neither the header nor numbers.
    #[error("line {line}: expected the header `current_A,speed_rpm` or two numbers, got `{text}`")]
    CsvHeader {
        /// 1-based line number.
        line: usize,
        /// The line's content (comment removed).
        text: String,
    },
    /// A CSV field that is not a finite number.
    #[error("line {line}: {column} `{text}` is not a finite number")]
    CsvNumber {
        /// 1-based line number.
        line: usize,
        /// Column name.
        column: &'static str,
        /// The field's text.
        text: String,
    },
}

/// k(I) = (U − I·R)/(2π n/60) per motor in V·s/rad from a full-field characteristic (paper
/// section 2.1); U in V, R in Ω per motor; returns (I \[A\], k \[V·s/rad\]) with (0, 0) first.
pub fn magnetisation_from_characteristic(
    points: &[CharacteristicPoint],
    motor_voltage: f64,
    circuit_resistance: f64,
) -> Result<Vec<(f64, f64)>, FitError> {
    if points.is_empty() {
        return Err(FitError::Empty);
    }
    if !(motor_voltage.is_finite() && motor_voltage > 0.0) {
        return Err(FitError::InvalidVoltage {
            value: motor_voltage,
        });
    }
    if !(circuit_resistance.is_finite() && circuit_resistance >= 0.0) {
        return Err(FitError::InvalidResistance {
            value: circuit_resistance,
        });
    }
    let mut table = Vec::with_capacity(points.len() + 1);
    table.push((0.0, 0.0));
    for (index, point) in points.iter().enumerate() {
        let current = point.current;
        if !(current.is_finite() && current > 0.0) {
            return Err(FitError::NonPositiveCurrent {
                index,
                value: current,
            });
        }
        if index > 0 && current <= points[index - 1].current {
            return Err(FitError::CurrentNotIncreasing {
                index,
                previous: points[index - 1].current,
                value: current,
            });
        }
        if !(point.speed_rpm.is_finite() && point.speed_rpm > 0.0) {
            return Err(FitError::NonPositiveSpeed {
                index,
                value: point.speed_rpm,
            });
        }
        let emf = motor_voltage - current * circuit_resistance;
        if emf <= 0.0 {
            return Err(FitError::NonPositiveEmf {
                index,
                current,
                emf,
            });
        }
        let omega = 2.0 * PI * point.speed_rpm / 60.0;
        let k = emf / omega;
        let previous = table[table.len() - 1].1;
        if k < previous {
            return Err(FitError::KDecreasing {
                index,
                current,
                k,
                previous,
            });
        }
        table.push((current, k));
    }
    Ok(table)
}

/// Reads a characteristic from CSV text: columns `current_A,speed_rpm`, an optional header line
/// with exactly those names, `#` starting a comment, blank lines ignored.
pub fn parse_characteristic_csv(text: &str) -> Result<Vec<CharacteristicPoint>, FitError> {
    let mut points = Vec::new();
    let mut first_content_line = true;
    for (number, raw) in text.lines().enumerate() {
        let line = number + 1;
        let content = raw.split('#').next().unwrap_or("").trim();
        if content.is_empty() {
            continue;
        }
        let fields: Vec<&str> = content.split(',').map(str::trim).collect();
        if fields.len() != 2 {
            return Err(FitError::CsvColumns {
                line,
                found: fields.len(),
            });
        }
        let is_first = first_content_line;
        first_content_line = false;
        let looks_numeric = fields[0].parse::<f64>().is_ok() || fields[1].parse::<f64>().is_ok();
        if is_first && !looks_numeric {
            if fields[0] == "current_A" && fields[1] == "speed_rpm" {
                continue;
            }
            return Err(FitError::CsvHeader {
                line,
                text: content.to_string(),
            });
        }
        let current = parse_field(fields[0], line, "current_A")?;
        let speed_rpm = parse_field(fields[1], line, "speed_rpm")?;
        points.push(CharacteristicPoint { current, speed_rpm });
    }
    if points.is_empty() {
        return Err(FitError::Empty);
    }
    Ok(points)
}

/// Parses one finite number of a CSV field, naming line and column on failure.
fn parse_field(text: &str, line: usize, column: &'static str) -> Result<f64, FitError> {
    match text.parse::<f64>() {
        Ok(value) if value.is_finite() => Ok(value),
        _ => Err(FitError::CsvNumber {
            line,
            column,
            text: text.to_string(),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::electric::circuit::test_support;
    use crate::electric::magnetisation::Magnetisation;

    /// Speed in rpm of a motor with curve `m` at current `i`, voltage `u`, resistance `r`.
    fn speed_rpm(m: &Magnetisation, i: f64, u: f64, r: f64) -> f64 {
        (u - i * r) / m.k(i) * 60.0 / (2.0 * PI)
    }

    #[test]
    fn round_trip_recovers_eu07_curve() {
        let m = test_support::eu07().magnetisation;
        let (table_current, table_k) = m.table();
        let mut currents: Vec<f64> = table_current[1..].to_vec();
        currents.extend([60.0, 333.0, 910.0]);
        currents.sort_by(f64::total_cmp);
        let points: Vec<CharacteristicPoint> = currents
            .iter()
            .map(|&current| CharacteristicPoint {
                current,
                speed_rpm: speed_rpm(&m, current, 1500.0, 0.14),
            })
            .collect();
        let fitted = magnetisation_from_characteristic(&points, 1500.0, 0.14).unwrap();
        assert_eq!(fitted[0], (0.0, 0.0));
        assert_eq!(fitted.len(), currents.len() + 1);
        for &(i, k) in &fitted[1..] {
            assert!(
                (k - m.k(i)).abs() <= 1e-9,
                "k({i}): fitted {k}, true {}",
                m.k(i)
            );
        }
        let (c, k): (Vec<f64>, Vec<f64>) = fitted.into_iter().unzip();
        let refit = Magnetisation::from_table(&c, &k).unwrap();
        for (&i, &k) in table_current.iter().zip(table_k) {
            assert!((refit.k(i) - k).abs() <= 1e-9);
        }
    }

    #[test]
    fn fit_rejects_bad_points() {
        let ok = CharacteristicPoint {
            current: 100.0,
            speed_rpm: 1000.0,
        };
        let with =
            |current: f64, speed_rpm: f64| vec![ok, CharacteristicPoint { current, speed_rpm }];
        let fit = |p: &[CharacteristicPoint]| magnetisation_from_characteristic(p, 1500.0, 0.14);
        assert_eq!(fit(&[]), Err(FitError::Empty));
        assert!(matches!(
            fit(&with(-5.0, 900.0)),
            Err(FitError::NonPositiveCurrent { index: 1, .. })
        ));
        assert!(matches!(
            fit(&with(100.0, 900.0)),
            Err(FitError::CurrentNotIncreasing { index: 1, .. })
        ));
        assert!(matches!(
            fit(&with(200.0, 0.0)),
            Err(FitError::NonPositiveSpeed { index: 1, .. })
        ));
        assert!(matches!(
            fit(&with(20_000.0, 10.0)),
            Err(FitError::NonPositiveEmf { index: 1, .. })
        ));
        // A series motor slows down as current rises; a faster point means k fell.
        assert!(matches!(
            fit(&with(200.0, 2000.0)),
            Err(FitError::KDecreasing { index: 1, .. })
        ));
        assert!(matches!(
            magnetisation_from_characteristic(&[ok], f64::NAN, 0.14),
            Err(FitError::InvalidVoltage { .. })
        ));
        assert!(matches!(
            magnetisation_from_characteristic(&[ok], 1500.0, -1.0),
            Err(FitError::InvalidResistance { .. })
        ));
    }

    #[test]
    fn csv_with_header_comments_and_blank_lines() {
        let text = "# EE541 at 1500 V\ncurrent_A,speed_rpm\n\n100, 1500 # low\n  200,1100\n";
        let points = parse_characteristic_csv(text).unwrap();
        assert_eq!(
            points,
            vec![
                CharacteristicPoint {
                    current: 100.0,
                    speed_rpm: 1500.0
                },
                CharacteristicPoint {
                    current: 200.0,
                    speed_rpm: 1100.0
                },
            ]
        );
        assert_eq!(parse_characteristic_csv("5,6\n").unwrap().len(), 1);
    }

    #[test]
    fn csv_errors_name_line_and_value() {
        let bad_number = parse_characteristic_csv("current_A,speed_rpm\n100,1500\n200,fast\n");
        assert_eq!(
            bad_number,
            Err(FitError::CsvNumber {
                line: 3,
                column: "speed_rpm",
                text: "fast".into()
            })
        );
        let nan = parse_characteristic_csv("100,1500\nNaN,1000\n");
        assert!(matches!(
            nan,
            Err(FitError::CsvNumber {
                line: 2,
                column: "current_A",
                ..
            })
        ));
        let columns = parse_characteristic_csv("# c\n100,1500,7\n");
        assert_eq!(columns, Err(FitError::CsvColumns { line: 2, found: 3 }));
        let header = parse_characteristic_csv("current,rpm\n100,1500\n");
        assert!(matches!(header, Err(FitError::CsvHeader { line: 1, .. })));
        assert_eq!(
            parse_characteristic_csv("# nothing\n\n"),
            Err(FitError::Empty)
        );
        let message = bad_number.unwrap_err().to_string();
        assert!(
            message.contains("line 3") && message.contains("fast"),
            "{message}"
        );
    }
}
