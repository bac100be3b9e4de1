"""The Parquet files of `tractive run --format both` and `tractive sweep` read back in pyarrow
and polars with the values and units of the CSV files beside them."""

import csv
import struct

import polars as pl
import pyarrow.parquet as pq


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def bits(x):
    return struct.pack("<d", x)


def test_the_time_series_as_parquet_has_the_csv_values_and_units(cli, tmp_path):
    cli("run", "--quiet", "--format", "both", "--set", "train.mass_t=300", "--out", str(tmp_path))
    header, rows = read_csv(tmp_path / "timeseries.csv")
    table = pq.read_table(tmp_path / "timeseries.parquet")
    titles = [f"{f.name} [{f.metadata[b'unit'].decode()}]" for f in table.schema]
    assert titles == header
    frame = pl.read_parquet(tmp_path / "timeseries.parquet")
    assert frame.columns == table.column_names
    for k, name in enumerate(table.column_names):
        expected = [bits(float(row[k])) for row in rows]
        assert [bits(x) for x in table.column(name).to_pylist()] == expected, name
        assert [bits(x) for x in frame[name].to_list()] == expected, name


def test_the_study_table_as_parquet_has_the_csv_cells(cli, repo, tmp_path):
    cli("sweep", str(repo / "studies" / "gear_ratio.toml"), "--quiet", "--out", str(tmp_path))
    header, rows = read_csv(tmp_path / "study.csv")
    table = pq.read_table(tmp_path / "study.parquet")
    frame = pl.read_parquet(tmp_path / "study.parquet")
    assert table.column_names == header == frame.columns
    for k, name in enumerate(header):
        for got in (table.column(name).to_pylist(), frame[name].to_list()):
            for value, row in zip(got, rows):
                if value is None:
                    assert row[k] == ""
                elif isinstance(value, float):
                    assert bits(value) == bits(float(row[k])), name
                else:
                    assert value == row[k], name
