//! `SignalTable`: the in-memory form of a run's `timeseries.csv`.
//!
//! File format: the first row holds one title per column, `name [unit]` (e.g. `t [s]`,
//! `R_D [Ω]`, `a [m/s²]`); every further row is one sample with one number per column.

use std::fmt::Write as _;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

use crate::atomic::write_file;

/// Named, unit-carrying columns of samples of equal length.
#[derive(Debug, Clone, PartialEq)]
pub struct SignalTable {
    /// Signal names, e.g. `I_t`.
    pub names: Vec<String>,
    /// Units, one per name, e.g. `A`; `-` for dimensionless signals.
    pub units: Vec<String>,
    /// Samples, one column per name.
    pub columns: Vec<Vec<f64>>,
}

/// What is wrong with a table file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TableProblem {
    /// The file has no title row.
    #[error("missing header row (expected column titles like `t [s]`)")]
    MissingHeader,
    /// A column title does not have the form `name [unit]`.
    #[error("column {column} title `{title}` is not of the form `name [unit]`")]
    BadTitle { column: usize, title: String },
    /// Two columns carry the same signal name.
    #[error("signal `{name}` appears in more than one column")]
    DuplicateName { name: String },
    /// A sample row has a different number of fields than the header.
    #[error("expected {expected} fields, found {found}")]
    FieldCount { expected: usize, found: usize },
    /// A field is not a number.
    #[error("value `{text}` in column `{column}` is not a number")]
    NotANumber { column: String, text: String },
    /// The CSV layer rejected the text (e.g. invalid UTF-8, unbalanced quotes).
    #[error("{0}")]
    Syntax(String),
}

/// Failure to read or write a table file; always names the file.
#[derive(Debug, thiserror::Error)]
pub enum TableError {
    /// The file could not be opened, read or written.
    #[error("{}: {source}", path.display())]
    Io { path: PathBuf, source: io::Error },
    /// The file content is malformed at the given 1-based line.
    #[error("{}, line {line}: {problem}", path.display())]
    Format {
        path: PathBuf,
        line: u64,
        problem: TableProblem,
    },
    /// The in-memory table is inconsistent and cannot be written.
    #[error("{}: cannot write table: {problem}", path.display())]
    Inconsistent { path: PathBuf, problem: String },
}

impl SignalTable {
    /// Reads a table written in the `name [unit]` CSV format.
    pub fn read_csv(path: &Path) -> Result<SignalTable, TableError> {
        let file = std::fs::File::open(path).map_err(|source| TableError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(false)
            .flexible(true)
            .trim(csv::Trim::All)
            .from_reader(io::BufReader::new(file));
        let format_error = |line: u64, problem: TableProblem| TableError::Format {
            path: path.to_path_buf(),
            line,
            problem,
        };
        let csv_error = |err: csv::Error| {
            let line = err.position().map_or(0, |p| p.line());
            if err.is_io_error() {
                if let csv::ErrorKind::Io(source) = err.into_kind() {
                    return TableError::Io {
                        path: path.to_path_buf(),
                        source,
                    };
                }
                return format_error(line, TableProblem::Syntax("read failure".into()));
            }
            format_error(line, TableProblem::Syntax(err.to_string()))
        };

        let mut record = csv::StringRecord::new();
        if !reader.read_record(&mut record).map_err(csv_error)? {
            return Err(format_error(1, TableProblem::MissingHeader));
        }
        let header_line = record.position().map_or(1, |p| p.line());
        let mut names = Vec::with_capacity(record.len());
        let mut units = Vec::with_capacity(record.len());
        for (index, title) in record.iter().enumerate() {
            let (name, unit) = split_title(title).ok_or_else(|| {
                format_error(
                    header_line,
                    TableProblem::BadTitle {
                        column: index + 1,
                        title: title.to_string(),
                    },
                )
            })?;
            if names.iter().any(|n| n == name) {
                return Err(format_error(
                    header_line,
                    TableProblem::DuplicateName {
                        name: name.to_string(),
                    },
                ));
            }
            names.push(name.to_string());
            units.push(unit.to_string());
        }

        let mut columns: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
        while reader.read_record(&mut record).map_err(csv_error)? {
            let line = record.position().map_or(0, |p| p.line());
            if record.len() != names.len() {
                return Err(format_error(
                    line,
                    TableProblem::FieldCount {
                        expected: names.len(),
                        found: record.len(),
                    },
                ));
            }
            for ((field, column), name) in record.iter().zip(&mut columns).zip(&names) {
                let value = field.parse::<f64>().map_err(|_| {
                    format_error(
                        line,
                        TableProblem::NotANumber {
                            column: name.clone(),
                            text: field.to_string(),
                        },
                    )
                })?;
                column.push(value);
            }
        }
        Ok(SignalTable {
            names,
            units,
            columns,
        })
    }

    /// Writes the table in the format read by [`SignalTable::read_csv`]; numbers use
    /// the shortest text that parses back to the identical `f64`.
    pub fn write_csv(&self, path: &Path) -> Result<(), TableError> {
        let rows = self.columns.first().map_or(0, Vec::len);
        let problem =
            if self.names.len() != self.units.len() || self.names.len() != self.columns.len() {
                Some(format!(
                    "{} names, {} units and {} columns",
                    self.names.len(),
                    self.units.len(),
                    self.columns.len()
                ))
            } else if let Some(i) = self.columns.iter().position(|c| c.len() != rows) {
                Some(format!(
                    "column `{}` has {} samples, expected {rows}",
                    self.names[i],
                    self.columns[i].len()
                ))
            } else {
                self.names
                    .iter()
                    .zip(&self.units)
                    .find(|(n, u)| split_title(&title(n, u)) != Some((n.as_str(), u.as_str())))
                    .map(|(n, u)| format!("`{n} [{u}]` would not read back as a column title"))
            };
        if let Some(problem) = problem {
            return Err(TableError::Inconsistent {
                path: path.to_path_buf(),
                problem,
            });
        }

        write_file(path, |w| {
            let header: Vec<String> = self
                .names
                .iter()
                .zip(&self.units)
                .map(|(n, u)| title(n, u))
                .collect();
            writeln!(w, "{}", header.join(","))?;
            let mut line = String::new();
            for row in 0..rows {
                line.clear();
                for (index, column) in self.columns.iter().enumerate() {
                    if index > 0 {
                        line.push(',');
                    }
                    push_number(&mut line, column[row]);
                }
                line.push('\n');
                w.write_all(line.as_bytes())?;
            }
            Ok(())
        })
        .map_err(|source| TableError::Io {
            path: path.to_path_buf(),
            source,
        })
    }

    /// Samples of the signal called `name`, if present.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        let index = self.names.iter().position(|n| n == name)?;
        self.columns.get(index).map(Vec::as_slice)
    }

    /// Unit of the signal called `name`, if present.
    pub fn unit(&self, name: &str) -> Option<&str> {
        let index = self.names.iter().position(|n| n == name)?;
        self.units.get(index).map(String::as_str)
    }
}

/// The column title of a signal: `name [unit]`.
pub fn title(name: &str, unit: &str) -> String {
    format!("{name} [{unit}]")
}

/// Splits a column title `name [unit]` into its parts; `None` if it has another form.
fn split_title(title: &str) -> Option<(&str, &str)> {
    let inner = title.strip_suffix(']')?;
    let open = inner.rfind('[')?;
    let name = inner[..open].trim_end();
    let unit = inner[open + 1..].trim();
    let well_formed = !name.is_empty()
        && !unit.is_empty()
        && !name.contains(['[', ']', ','])
        && !unit.contains(['[', ']', ',']);
    well_formed.then_some((name, unit))
}

/// Appends `value` as the shortest decimal text that parses back to exactly `value`.
pub fn push_number(out: &mut String, value: f64) {
    let magnitude = value.abs();
    // Rust's `{}` and `{:e}` both print the shortest round-trip digits; the exponent form
    // keeps very large and very small magnitudes compact.
    let result = if magnitude != 0.0 && magnitude.is_finite() && !(1e-5..1e16).contains(&magnitude)
    {
        write!(out, "{value:e}")
    } else {
        write!(out, "{value}")
    };
    // Writing into a String cannot fail.
    debug_assert!(result.is_ok());
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample_table() -> SignalTable {
        SignalTable {
            names: vec![
                "t".into(),
                "I_t".into(),
                "R_D".into(),
                "M_e1".into(),
                "a".into(),
            ],
            units: vec![
                "s".into(),
                "A".into(),
                "Ω".into(),
                "N·m".into(),
                "m/s²".into(),
            ],
            columns: vec![
                vec![0.0, 0.1, 0.2, 1e-300],
                vec![0.1 + 0.2, -1234.5678901234567, 1e300, f64::MIN_POSITIVE],
                vec![1.0 / 3.0, 2.0f64.sqrt(), -0.0, 5e-324],
                vec![12345678901234567890.0, 1e-7, 7.0, -2.5e16],
                vec![f64::MAX, f64::MIN, 0.5, 1e16 - 2.0],
            ],
        }
    }

    fn write_file(text: &str) -> (tempfile::TempDir, PathBuf) {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("timeseries.csv");
        std::fs::write(&path, text).unwrap();
        (dir, path)
    }

    fn format_error(text: &str) -> (u64, TableProblem, String) {
        let (_dir, path) = write_file(text);
        match SignalTable::read_csv(&path) {
            Err(err @ TableError::Format { .. }) => {
                let message = err.to_string();
                assert!(message.contains("timeseries.csv"), "{message}");
                let TableError::Format { line, problem, .. } = err else {
                    unreachable!()
                };
                (line, problem, message)
            }
            other => panic!("expected a format error, got {other:?}"),
        }
    }

    #[test]
    fn round_trip_preserves_headers_and_exact_bits() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("timeseries.csv");
        let table = sample_table();
        table.write_csv(&path).unwrap();
        let back = SignalTable::read_csv(&path).unwrap();
        assert_eq!(back.names, table.names);
        assert_eq!(back.units, table.units);
        for (a, b) in back.columns.iter().zip(&table.columns) {
            let bits_a: Vec<u64> = a.iter().map(|v| v.to_bits()).collect();
            let bits_b: Vec<u64> = b.iter().map(|v| v.to_bits()).collect();
            assert_eq!(bits_a, bits_b);
        }
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(
            text.starts_with("t [s],I_t [A],R_D [Ω],M_e1 [N·m],a [m/s²]\n"),
            "{text}"
        );
    }

    #[test]
    fn non_finite_values_round_trip() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("nan.csv");
        let table = SignalTable {
            names: vec!["x".into()],
            units: vec!["m".into()],
            columns: vec![vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY]],
        };
        table.write_csv(&path).unwrap();
        let back = SignalTable::read_csv(&path).unwrap();
        let x = back.column("x").unwrap();
        assert!(x[0].is_nan());
        assert_eq!(&x[1..], &[f64::INFINITY, f64::NEG_INFINITY]);
    }

    #[test]
    fn column_and_unit_look_up_by_name() {
        let table = sample_table();
        assert_eq!(table.column("R_D").unwrap()[0], 1.0 / 3.0);
        assert_eq!(table.unit("a"), Some("m/s²"));
        assert_eq!(table.column("v_w1"), None);
        assert_eq!(table.unit("v_w1"), None);
    }

    #[test]
    fn non_numeric_value_names_line_and_column() {
        let (line, problem, message) = format_error("t [s],v_w1 [m/s]\n0,1\n0.1,2\n0.2,fast\n");
        assert_eq!(line, 4);
        assert_eq!(
            problem,
            TableProblem::NotANumber {
                column: "v_w1".into(),
                text: "fast".into()
            }
        );
        assert!(message.contains("line 4"), "{message}");
    }

    #[test]
    fn wrong_field_count_names_line() {
        let (line, problem, _) = format_error("t [s],x [m]\n0,1\n0.1\n");
        assert_eq!(line, 3);
        assert_eq!(
            problem,
            TableProblem::FieldCount {
                expected: 2,
                found: 1
            }
        );
    }

    #[test]
    fn garbled_header_names_column() {
        let (line, problem, _) = format_error("t [s],speed km/h\n0,1\n");
        assert_eq!(line, 1);
        assert_eq!(
            problem,
            TableProblem::BadTitle {
                column: 2,
                title: "speed km/h".into()
            }
        );
        let (_, problem, _) = format_error("t [s],[A]\n");
        assert!(matches!(problem, TableProblem::BadTitle { column: 2, .. }));
    }

    #[test]
    fn duplicate_and_missing_header_are_reported() {
        let (line, problem, _) = format_error("t [s],t [ms]\n");
        assert_eq!(line, 1);
        assert_eq!(problem, TableProblem::DuplicateName { name: "t".into() });
        let (line, problem, _) = format_error("");
        assert_eq!(line, 1);
        assert_eq!(problem, TableProblem::MissingHeader);
    }

    #[test]
    fn missing_file_error_names_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("absent.csv");
        let err = SignalTable::read_csv(&path).unwrap_err();
        assert!(matches!(err, TableError::Io { .. }));
        assert!(err.to_string().contains("absent.csv"));
    }

    #[test]
    fn inconsistent_table_is_not_written() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("bad.csv");
        let mut table = sample_table();
        table.columns[2].pop();
        let err = table.write_csv(&path).unwrap_err();
        assert!(err.to_string().contains("R_D"), "{err}");
        assert!(!path.exists());
    }
}
