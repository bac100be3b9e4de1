"""tractive.run against `tractive run`: the same time series, summary and events, bit for bit."""

import csv
import json
import math
import struct

import pytest

import tractive


def bits(x: float) -> bytes:
    return struct.pack("<d", x)


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def same_bits(a: float, b: float) -> bool:
    return bits(a) == bits(b) or (math.isnan(a) and math.isnan(b))


@pytest.mark.parametrize(
    "source, overrides",
    [
        (None, [("train.mass_t", 400), ("adhesion.rail", "wet")]),
        ("scenarios/paper_fast_control.toml", []),
        ("scenarios/drawbar_gradient_curve.toml", [("simulation.duration_s", 60)]),
    ],
)
def test_a_run_equals_the_command_line_run_bit_for_bit(repo, cli, tmp_path, source, overrides):
    sc = tractive.Scenario.default() if source is None else tractive.Scenario.from_toml(repo / source)
    args = ["run", "--quiet", "--out", str(tmp_path)] + ([str(repo / source)] if source else [])
    for path, value in overrides:
        sc.set(path, value)
    for assignment in sc.overrides:
        args += ["--set", assignment]
    cli(*args)
    r = tractive.run(sc)

    header, rows = read_csv(tmp_path / "timeseries.csv")
    table = r.timeseries
    assert [f"{f.name} [{r.unit(f.name)}]" for f in table.schema] == header
    assert table.num_rows == len(rows) > 100
    columns = [table.column(k).to_pylist() for k in range(table.num_columns)]
    for i, row in enumerate(rows):
        for k, text in enumerate(row):
            assert same_bits(columns[k][i], float(text)), (header[k], i)

    assert r.summary == json.loads((tmp_path / "summary.json").read_text())
    _, events = read_csv(tmp_path / "events.csv")
    got = r.events.to_pylist()
    assert len(got) == len(events)
    for e, (t, kind, position, field_step, current) in zip(got, events):
        assert bits(e["t"]) == bits(float(t)) and e["event"] == kind
        assert (e["position"], e["field_step"]) == (int(position), int(field_step))
        assert bits(e["I_t"]) == bits(float(current))
    assert sc.to_toml() == (tmp_path / "scenario.toml").read_text()


def test_the_time_series_reads_into_pandas_and_polars_with_its_units():
    r = tractive.run(tractive.Scenario.from_toml("[simulation]\nduration_s = 10\n"))
    assert r.unit("I_t") == "A" and r.unit("t") == "s"
    frame = r.to_pandas()
    assert list(frame.columns) == r.timeseries.column_names
    assert frame["t"].iloc[-1] == 10.0
    polars_frame = r.to_polars()
    assert polars_frame.shape == (r.timeseries.num_rows, r.timeseries.num_columns)
    assert polars_frame["I_t"].to_list() == r.timeseries.column("I_t").to_pylist()


def test_a_scenario_reads_back_what_was_set_and_names_its_overrides():
    sc = tractive.Scenario.default()
    sc.set("drive.gear_ratio", 4.5)
    sc.set("control.schedule", [{"t_s": 0, "position": 1, "field_step": 0}])
    assert sc.get("drive.gear_ratio") == 4.5
    assert sc.get("control.schedule") == [{"t_s": 0.0, "position": 1, "field_step": 0}]
    assert sc.overrides == [
        "drive.gear_ratio=4.5",
        'control.schedule=[{ field_step = 0, position = 1, t_s = 0 }]',
    ]
    assert sc.name.endswith("(--set drive.gear_ratio=4.5 --set " + sc.overrides[1] + ")")
    copy = sc.copy()
    copy.set("drive.gear_ratio", 5.0)
    assert (sc.get("drive.gear_ratio"), copy.get("drive.gear_ratio")) == (4.5, 5.0)
    with pytest.raises(KeyError, match="no value at drive.nothing"):
        sc.get("drive.nothing")
