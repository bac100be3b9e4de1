"""tractive.sweep against `tractive sweep`: the same table whether the cases run in this
process, in a process pool or on a dask cluster of two worker processes."""

import csv
import struct
from concurrent.futures import ProcessPoolExecutor

import pytest

import tractive

STUDY = """set = ["simulation.duration_s=30"]
[[vary]]
path = "adhesion.rail"
values = ["dry", "wet"]
[[vary]]
path = "drive.gear_ratio"
values = [4.0, -1.0, 5.0]
"""


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    path = tmp_path_factory.mktemp("study") / "study.toml"
    path.write_text(STUDY)
    return path


@pytest.fixture(scope="module")
def cli_table(study, cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep")
    cli("sweep", str(study), "--quiet", "--out", str(out))
    with open(out / "study.csv", newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def assert_same_table(table, cli_table):
    header, rows = cli_table
    assert table.column_names == header
    assert table.num_rows == len(rows)
    columns = [table.column(k).to_pylist() for k in range(table.num_columns)]
    for i, row in enumerate(rows):
        for k, text in enumerate(row):
            value = columns[k][i]
            if value is None:
                assert text == "", (header[k], i)
            elif isinstance(value, float):
                assert struct.pack("<d", value) == struct.pack("<d", float(text)), (header[k], i)
            else:
                assert value == text, (header[k], i)


def test_a_sweep_in_process_gives_the_command_line_table(study, cli_table):
    table = tractive.sweep(study, jobs=2)
    assert table.column("status").to_pylist().count("failed") == 2
    assert_same_table(table, cli_table)


def test_a_sweep_through_a_process_pool_gives_the_command_line_table(study, cli_table):
    with ProcessPoolExecutor(max_workers=2) as pool:
        assert_same_table(tractive.sweep(study, executor=pool), cli_table)


def test_a_sweep_on_a_dask_cluster_of_two_worker_processes_gives_the_command_line_table(
    study, cli_table
):
    distributed = pytest.importorskip("dask.distributed")
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster, distributed.Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        assert_same_table(tractive.sweep(study, executor=client.get_executor()), cli_table)


def test_a_list_of_scenarios_is_a_study_of_one_case_each():
    scenarios = []
    for ratio in (4.0, 5.0):
        sc = tractive.Scenario.from_toml("[simulation]\nduration_s = 30\n")
        sc.set("drive.gear_ratio", ratio)
        scenarios.append(sc)
    table = tractive.sweep(scenarios)
    assert table.column_names[:3] == ["case", "status", "error"]
    single = tractive.run(scenarios[1]).summary
    assert table.column("final_speed_kmh").to_pylist()[1] == single["final_speed_kmh"]
    with ProcessPoolExecutor(max_workers=2) as pool:
        assert tractive.sweep(scenarios, executor=pool).equals(table)


def test_three_command_line_shares_merged_give_the_table_of_a_sweep(study, cli, tmp_path):
    shares = []
    for index in (1, 2, 3):
        out = tmp_path / f"share{index}"
        # Share 2 holds cases 2 and 5, the two that fail: a sweep of only failed cases exits 1.
        exit_code = 1 if index == 2 else 0
        cli("sweep", str(study), "--quiet", "--shard", f"{index}/3", "--out", str(out),
            exit_code=exit_code)
        shares.append(str(out))
    cli("sweep", "merge", *shares, "--quiet", "--out", str(tmp_path / "merged"))
    with open(tmp_path / "merged" / "study.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert_same_table(tractive.sweep(study), (rows[0], rows[1:]))
