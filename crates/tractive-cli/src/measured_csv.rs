//! A measured record: a CSV file with a header row, a time column and numeric signal columns.
//!
//! Titles are plain names (`t_s`, `current_A`) or, as in a run's time series, `name [unit]`,
//! which is then found by its name. Only the columns asked for are read; the times strictly
//! increase and every value read is a finite number.

use std::io;
use std::path::Path;

use crate::error::CliError;

/// The columns read from a measured file.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredRecord {
    /// Sample times, s, strictly increasing.
    pub time: Vec<f64>,
    /// The columns asked for, in the order asked, each as long as `time`.
    pub columns: Vec<Vec<f64>>,
}

/// Reads the time column `time_column` and the columns `wanted` of the CSV file at `path`;
/// any breach of the rules is an input error naming the file, the line, the column and the value.
pub fn read_measured(
    path: &Path,
    time_column: &str,
    wanted: &[&str],
) -> Result<MeasuredRecord, CliError> {
    let shown = path.display();
    let file = std::fs::File::open(path)
        .map_err(|e| CliError::Input(format!("--measured {shown}: cannot read it: {e}")))?;
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .trim(csv::Trim::All)
        .from_reader(io::BufReader::new(file));
    let syntax = |e: csv::Error| {
        let line = e.position().map_or(0, |p| p.line());
        CliError::Input(format!("{shown}, line {line}: {e}"))
    };
    let mut record = csv::StringRecord::new();
    if !reader.read_record(&mut record).map_err(syntax)? {
        return Err(CliError::Input(format!(
            "{shown}: empty: expected a header row naming the columns (`{time_column}`, …)"
        )));
    }
    let titles: Vec<String> = record.iter().map(str::to_string).collect();
    let find = |name: &str| {
        titles
            .iter()
            .position(|title| title == name || title_name(title) == Some(name))
    };
    let index_of = |name: &str, role: &str| {
        find(name).ok_or_else(|| {
            CliError::Input(format!(
                "{shown}: no column `{name}` ({role}); the columns are {}",
                titles.join(", ")
            ))
        })
    };
    let time_index = index_of(time_column, "the time column, --time-column")?;
    let indices = wanted
        .iter()
        .map(|name| index_of(name, "named by --map"))
        .collect::<Result<Vec<_>, _>>()?;

    let mut time: Vec<f64> = Vec::new();
    let mut columns: Vec<Vec<f64>> = vec![Vec::new(); wanted.len()];
    while reader.read_record(&mut record).map_err(syntax)? {
        let line = record.position().map_or(0, |p| p.line());
        let value = |index: usize, name: &str| {
            let text = record.get(index).unwrap_or("");
            text.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    CliError::Input(format!(
                        "{shown}, line {line}: value `{text}` in column `{name}` is not a \
                         finite number"
                    ))
                })
        };
        let t = value(time_index, time_column)?;
        if let Some(&previous) = time.last() {
            if t <= previous {
                return Err(CliError::Input(format!(
                    "{shown}, line {line}: time {t} in column `{time_column}` does not come \
                     after the previous {previous}: the times must strictly increase"
                )));
            }
        }
        time.push(t);
        for ((column, &index), name) in columns.iter_mut().zip(&indices).zip(wanted) {
            column.push(value(index, name)?);
        }
    }
    if time.len() < 2 {
        return Err(CliError::Input(format!(
            "{shown}: {} sample(s): at least two are needed to compare",
            time.len()
        )));
    }
    Ok(MeasuredRecord { time, columns })
}

/// The name in a title of the form `name [unit]`.
fn title_name(title: &str) -> Option<&str> {
    let open = title.strip_suffix(']')?.rfind('[')?;
    Some(title[..open].trim_end())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reads `text` as a measured file with the time column `t_s`.
    fn read(text: &str, wanted: &[&str]) -> Result<MeasuredRecord, String> {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("measured.csv");
        std::fs::write(&path, text).unwrap();
        read_measured(&path, "t_s", wanted).map_err(|e| e.to_string())
    }

    #[test]
    fn reads_the_time_and_the_columns_asked_for_in_their_order() {
        let record = read(
            "t_s,v_kmh,note,current_A\n0,1,x,10\n0.5,2,y,20\n",
            &["current_A", "v_kmh"],
        )
        .unwrap();
        assert_eq!(record.time, [0.0, 0.5]);
        assert_eq!(record.columns, [vec![10.0, 20.0], vec![1.0, 2.0]]);
        let titled = read("t_s,I [A]\n0,1\n1,2\n", &["I"]).unwrap();
        assert_eq!(titled.columns, [vec![1.0, 2.0]]);
    }

    #[test]
    fn each_rule_broken_names_file_line_column_and_value() {
        let missing = read("t_s,a\n0,1\n1,2\n", &["current_A"]).unwrap_err();
        assert!(missing.contains("no column `current_A`"), "{missing}");
        assert!(missing.contains("measured.csv"), "{missing}");
        let back = read("t_s,a\n0,1\n1,2\n0.5,3\n", &["a"]).unwrap_err();
        assert!(back.contains("line 4: time 0.5"), "{back}");
        assert!(back.contains("strictly increase"), "{back}");
        let nan = read("t_s,a\n0,1\nNaN,2\n", &["a"]).unwrap_err();
        assert!(nan.contains("line 3: value `NaN` in column `t_s`"), "{nan}");
        let text = read("t_s,a\n0,1\n1,high\n", &["a"]).unwrap_err();
        assert!(text.contains("`high` in column `a`"), "{text}");
        let short = read("t_s,a\n0,1\n", &["a"]).unwrap_err();
        assert!(short.contains("at least two"), "{short}");
        let no_time = read("time,a\n0,1\n", &["a"]).unwrap_err();
        assert!(
            no_time.contains("no column `t_s` (the time column"),
            "{no_time}"
        );
    }
}
