//! `tractive run --format`: the time series as Parquet holds the values of the CSV bit for bit
//! with each signal's unit in its column's metadata, and `tractive sweep` writes
//! `study.parquet` beside `study.csv`; a build without Parquet support refuses the format.

use std::process::{Command, Output};

fn tractive(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tractive"))
        .args(args)
        .output()
        .expect("the binary starts")
}

#[cfg(feature = "parquet")]
fn read_parquet(path: &std::path::Path) -> Vec<arrow_array::RecordBatch> {
    let file = std::fs::File::open(path).expect("the Parquet file exists");
    parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder::try_new(file)
        .expect("a Parquet file")
        .build()
        .expect("a reader")
        .collect::<Result<Vec<_>, _>>()
        .expect("its batches")
}

#[cfg(feature = "parquet")]
#[test]
fn the_parquet_time_series_holds_the_csv_values_and_units() {
    use arrow_array::cast::AsArray;
    use arrow_array::types::Float64Type;
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let o = tractive(
        &[
            "run",
            "--quiet",
            "--format",
            "both",
            "--set",
            "simulation.duration_s=20",
        ]
        .into_iter()
        .chain(["--out", out.to_str().unwrap()])
        .collect::<Vec<_>>(),
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    let batches = read_parquet(&out.join("timeseries.parquet"));
    let schema = batches[0].schema();
    let titles: Vec<String> = schema
        .fields()
        .iter()
        .map(|f| format!("{} [{}]", f.name(), f.metadata()["unit"]))
        .collect();
    assert_eq!(titles, header);
    let mut row = 0;
    for batch in &batches {
        for i in 0..batch.num_rows() {
            for (k, column) in batch.columns().iter().enumerate() {
                let value = column.as_primitive::<Float64Type>().value(i);
                assert_eq!(
                    value.to_bits(),
                    rows[row][k].to_bits(),
                    "{} row {row}",
                    header[k]
                );
            }
            row += 1;
        }
    }
    assert_eq!(row, rows.len());
}

#[cfg(feature = "parquet")]
#[test]
fn a_sweep_writes_its_table_as_parquet_too() {
    use arrow_array::cast::AsArray;
    let dir = tempfile::tempdir().unwrap();
    let study = dir.path().join("study.toml");
    std::fs::write(
        &study,
        "set = [\"simulation.duration_s=20\"]\n[[vary]]\npath = \"adhesion.rail\"\n\
         values = [\"dry\", \"wet\"]\n",
    )
    .unwrap();
    let out = dir.path().join("out");
    let o = tractive(&[
        "sweep",
        study.to_str().unwrap(),
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let batches = read_parquet(&out.join("study.parquet"));
    let csv = std::fs::read_to_string(out.join("study.csv")).unwrap();
    let names: Vec<String> = batches[0]
        .schema()
        .fields()
        .iter()
        .map(|f| f.name().clone())
        .collect();
    assert_eq!(names.join(","), csv.lines().next().unwrap());
    let rails = batches[0].column(1).as_string::<i32>();
    assert_eq!((rails.value(0), rails.value(1)), ("dry", "wet"));
}

#[cfg(not(feature = "parquet"))]
#[test]
fn a_build_without_parquet_support_refuses_the_format() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let o = tractive(&[
        "run",
        "--quiet",
        "--format",
        "parquet",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("built without Parquet support"));
    assert!(!out.exists());
}
