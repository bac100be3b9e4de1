//! A run's time series and a study's results table as Parquet files: `timeseries.parquet`
//! written a row group at a time as the run records its rows (memory stays bounded however
//! long the run), a float64 column per signal with its `unit` and `meaning` in the column's
//! metadata; and `study.parquet`, the columns of `study.csv` typed as the table says (numbers
//! as float64, text as UTF-8, empty cells null).

use std::collections::HashMap;
use std::io::{self, BufWriter};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use arrow_array::{ArrayRef, Float64Array, RecordBatch, StringArray};
use arrow_schema::{DataType, Field, Schema, SchemaRef};
use parquet::arrow::ArrowWriter;
use tractive::sim::{RowSink, Signal};
use tractive::study::{Cell, ColumnKind, StudyTable};

use crate::atomic::{create_file, finish_file, Checkpointed};

/// Rows per row group of the time series.
const ROW_GROUP: usize = 65_536;

/// The time series file being written; [`ParquetRows::finish`] completes it.
pub struct ParquetRows {
    path: PathBuf,
    /// The file, until the columns arrive and the writer is made.
    file: Option<BufWriter<Checkpointed>>,
    writer: Option<ArrowWriter<BufWriter<Checkpointed>>>,
    schema: SchemaRef,
    /// The rows since the last row group, column by column.
    columns: Vec<Vec<f64>>,
}

fn failed(path: &Path, e: impl std::fmt::Display) -> io::Error {
    let name = path.file_name().unwrap_or_default().to_string_lossy();
    io::Error::other(format!("{name}: {e}"))
}

impl ParquetRows {
    /// Create the file at `path` (written once the columns arrive).
    pub fn create(path: &Path) -> io::Result<ParquetRows> {
        Ok(ParquetRows {
            path: path.to_path_buf(),
            file: Some(create_file(path).map_err(|e| failed(path, e))?),
            writer: None,
            schema: Arc::new(Schema::empty()),
            columns: Vec::new(),
        })
    }

    /// Write the buffered rows as one row group.
    fn flush(&mut self) -> io::Result<()> {
        let Some(writer) = self.writer.as_mut() else {
            return Ok(());
        };
        if self.columns.first().is_none_or(Vec::is_empty) {
            return Ok(());
        }
        let arrays: Vec<ArrayRef> = self
            .columns
            .iter_mut()
            .map(|c| Arc::new(Float64Array::from(std::mem::take(c))) as ArrayRef)
            .collect();
        let batch =
            RecordBatch::try_new(self.schema.clone(), arrays).map_err(|e| failed(&self.path, e))?;
        writer.write(&batch).map_err(|e| failed(&self.path, e))?;
        writer.flush().map_err(|e| failed(&self.path, e))
    }

    /// Write the last rows and the footer, and wait until the file is on disk.
    /// A run that records no time series (`simulation.signals = "summary_only"`) gives a file
    /// without columns.
    pub fn finish(mut self) -> io::Result<()> {
        if self.writer.is_none() {
            self.columns(&[])?;
        }
        self.flush()?;
        let path = self.path.clone();
        let writer = self
            .writer
            .take()
            .ok_or_else(|| failed(&path, "no columns were written"))?;
        let file = writer.into_inner().map_err(|e| failed(&path, e))?;
        finish_file(file).map_err(|e| failed(&path, e))
    }
}

impl RowSink for ParquetRows {
    fn columns(&mut self, signals: &[Signal]) -> io::Result<()> {
        let fields: Vec<Field> = signals
            .iter()
            .map(|s| {
                let metadata = HashMap::from([
                    ("unit".to_string(), s.unit.to_string()),
                    ("meaning".to_string(), s.meaning.clone()),
                ]);
                Field::new(&s.name, DataType::Float64, false).with_metadata(metadata)
            })
            .collect();
        self.schema = Arc::new(Schema::new(fields));
        self.columns = vec![Vec::new(); signals.len()];
        let file = self
            .file
            .take()
            .ok_or_else(|| failed(&self.path, "columns given twice"))?;
        let writer = ArrowWriter::try_new(file, self.schema.clone(), None)
            .map_err(|e| failed(&self.path, e))?;
        self.writer = Some(writer);
        Ok(())
    }

    fn row(&mut self, values: &[f64]) -> io::Result<()> {
        for (column, &v) in self.columns.iter_mut().zip(values) {
            column.push(v);
        }
        if self.columns[0].len() >= ROW_GROUP {
            self.flush()?;
        }
        Ok(())
    }
}

/// `study.parquet`: the results table, a column per column of `study.csv`.
pub fn write_study(path: &Path, table: &StudyTable) -> io::Result<()> {
    let kinds = table.column_kinds();
    let mut fields = Vec::new();
    let mut arrays: Vec<ArrayRef> = Vec::new();
    for (j, (name, kind)) in table.columns.iter().zip(kinds).enumerate() {
        let cells = table.rows.iter().map(|row| &row[j]);
        match kind {
            ColumnKind::Number => {
                let values: Float64Array = cells
                    .map(|cell| match cell {
                        Cell::Number(x) => Some(*x),
                        _ => None,
                    })
                    .collect();
                fields.push(Field::new(name, DataType::Float64, true));
                arrays.push(Arc::new(values));
            }
            ColumnKind::Text => {
                let values: StringArray = cells
                    .map(|cell| match cell {
                        Cell::Empty => None,
                        other => Some(other.to_string()),
                    })
                    .collect();
                fields.push(Field::new(name, DataType::Utf8, true));
                arrays.push(Arc::new(values));
            }
        }
    }
    let schema = Arc::new(Schema::new(fields));
    let batch = RecordBatch::try_new(schema.clone(), arrays).map_err(|e| failed(path, e))?;
    let file = create_file(path).map_err(|e| failed(path, e))?;
    let mut writer = ArrowWriter::try_new(file, schema, None).map_err(|e| failed(path, e))?;
    writer.write(&batch).map_err(|e| failed(path, e))?;
    let file = writer.into_inner().map_err(|e| failed(path, e))?;
    finish_file(file).map_err(|e| failed(path, e))
}
