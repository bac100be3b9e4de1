//! Joining parts of a study's results table into the table one run of the whole study gives:
//! the shares of `tractive sweep --shard` (read back from their `study.csv`) and the one-row
//! tables of cases run elsewhere ([`super::ShippedCase::run`]). A part is the table as text,
//! as `study.csv` holds it; the cells get their kinds back from the study itself (the varied
//! inputs from its cases, the metrics as numbers), so the joined table equals the single run's
//! cell for cell.

use super::table::{input_cell, Cell, StudyTable};
use super::Study;

/// Part of a results table, as text: columns and rows as `study.csv` holds them.
#[derive(Debug, Clone, PartialEq)]
pub struct TablePart {
    /// Where the part comes from, as named in messages (a file, a case).
    pub origin: String,
    /// Column names: `case`, the varied paths (or none), `status`, `error`, the metrics.
    pub columns: Vec<String>,
    /// Rows, a cell per column.
    pub rows: Vec<Vec<String>>,
}

/// Parts that do not join into the study's table.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{origin}: {message}")]
pub struct MergeError {
    /// The part (or the study) concerned.
    pub origin: String,
    /// What is wrong.
    pub message: String,
}

impl TablePart {
    /// A table as text, numbers in the shortest form that reads back to the same double.
    pub fn of(origin: &str, table: &StudyTable) -> TablePart {
        TablePart {
            origin: origin.to_string(),
            columns: table.columns.clone(),
            rows: table
                .rows
                .iter()
                .map(|row| row.iter().map(Cell::to_string).collect())
                .collect(),
        }
    }
}

/// One row of a part with its cells read.
struct ReadRow {
    number: usize,
    status: String,
    error: Cell,
    metrics: Vec<Cell>,
}

impl StudyTable {
    /// Join `parts` into the table of `study`: every case must be in exactly one part, and the
    /// parts that have metric columns must have the same ones.
    pub fn merge(study: &Study, parts: &[TablePart]) -> Result<StudyTable, MergeError> {
        let varied: Vec<String> = study.varied_paths().into_iter().map(String::from).collect();
        let mut metrics: Option<&[String]> = None;
        let mut rows: Vec<Option<ReadRow>> = study.cases.iter().map(|_| None).collect();
        for part in parts {
            let fail = |message: String| MergeError {
                origin: part.origin.clone(),
                message,
            };
            let position = |name: &str| {
                part.columns
                    .iter()
                    .position(|c| c == name)
                    .ok_or_else(|| fail(format!("has no column `{name}`")))
            };
            let (case, status, error) =
                (position("case")?, position("status")?, position("error")?);
            let inputs = &part.columns[case + 1..status];
            if case != 0 || error != status + 1 || !(inputs.is_empty() || inputs == varied) {
                return Err(fail(format!(
                    "its columns do not begin with case, the study's varied paths ({}), status, \
                     error",
                    varied.join(", ")
                )));
            }
            let own = &part.columns[error + 1..];
            match metrics {
                Some(known) if !own.is_empty() && own != known => {
                    return Err(fail(
                        "its metric columns differ from those of the other parts".to_string(),
                    ))
                }
                None if !own.is_empty() => metrics = Some(own),
                _ => {}
            }
            for (r, row) in part.rows.iter().enumerate() {
                if row.len() != part.columns.len() {
                    return Err(fail(format!(
                        "row {} has {} cells for {} columns",
                        r + 1,
                        row.len(),
                        part.columns.len()
                    )));
                }
                let number = row[case]
                    .parse::<usize>()
                    .ok()
                    .filter(|n| (1..=rows.len()).contains(n))
                    .ok_or_else(|| {
                        fail(format!(
                            "row {}: case must be a case number of the study, 1 to {}, got `{}`",
                            r + 1,
                            rows.len(),
                            row[case]
                        ))
                    })?;
                if rows[number - 1].is_some() {
                    return Err(fail(format!("case {number} is also in another part")));
                }
                if !["ok", "failed"].contains(&row[status].as_str()) {
                    return Err(fail(format!(
                        "case {number}: status must be ok or failed, got `{}`",
                        row[status]
                    )));
                }
                let cells = row[error + 1..]
                    .iter()
                    .zip(own)
                    .map(|(text, column)| match text.as_str() {
                        "" => Ok(Cell::Empty),
                        number_text => number_text.parse::<f64>().map(Cell::Number).map_err(|_| {
                            fail(format!(
                                "case {number}, {column}: must be a number or empty, got \
                                 `{number_text}`"
                            ))
                        }),
                    })
                    .collect::<Result<Vec<Cell>, MergeError>>()?;
                rows[number - 1] = Some(ReadRow {
                    number,
                    status: row[status].clone(),
                    error: match row[error].as_str() {
                        "" => Cell::Empty,
                        text => Cell::Text(text.to_string()),
                    },
                    metrics: cells,
                });
            }
        }
        let missing: Vec<String> = rows
            .iter()
            .enumerate()
            .filter(|(_, row)| row.is_none())
            .map(|(i, _)| (i + 1).to_string())
            .collect();
        if !missing.is_empty() {
            return Err(MergeError {
                origin: study.origin.clone(),
                message: format!(
                    "{} of {} cases are in no part: {}",
                    missing.len(),
                    rows.len(),
                    missing.join(", ")
                ),
            });
        }
        let metrics = metrics.unwrap_or_default();
        let mut columns = vec!["case".to_string()];
        columns.extend(varied);
        columns.extend(["status".to_string(), "error".to_string()]);
        columns.extend(metrics.iter().cloned());
        let rows = study
            .cases
            .iter()
            .zip(rows.into_iter().flatten())
            .map(|(case, read)| {
                let mut row = vec![Cell::Number(read.number as f64)];
                row.extend(case.inputs.iter().map(|(_, value)| input_cell(value)));
                row.push(Cell::Text(read.status));
                row.push(read.error);
                match read.metrics.len() {
                    0 => row.extend(metrics.iter().map(|_| Cell::Empty)),
                    _ => row.extend(read.metrics),
                }
                row
            })
            .collect();
        Ok(StudyTable { columns, rows })
    }
}
