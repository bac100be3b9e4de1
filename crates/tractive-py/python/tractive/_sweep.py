"""Studies: the cases of a study file (or a list of scenarios) run here or by an executor."""

from __future__ import annotations

import os
from concurrent.futures import Executor
from typing import List, Optional, Sequence, Union

import pyarrow as pa

from . import _native
from ._worker import run_case


def _table(columns: list) -> pa.Table:
    return pa.table(
        {
            name: pa.array(cells, pa.string() if text else pa.float64())
            for name, text, cells in columns
        }
    )


def sweep(
    study: Union[str, "os.PathLike[str]", Sequence[_native.Scenario]],
    executor: Optional[Executor] = None,
    jobs: int = 0,
) -> pa.Table:
    """Run every case of a study and return the results table.

    ``study`` is a study file, as ``tractive sweep`` takes it (checked as a whole first: a
    :class:`StudyError` names each problem), or a list of scenarios, one case each. The table
    has the columns of ``study.csv`` in the same order: ``case``, every varied path,
    ``status``, ``error`` and every numeric summary metric (empty cells are nulls).

    Without ``executor`` the cases run in this process on ``jobs`` threads (0: every core).
    With any :class:`concurrent.futures.Executor` (a ``ProcessPoolExecutor``, a dask
    ``Client.get_executor()``, ...) each case is submitted as its resolved scenario text and
    comes back as its row; the workers need only this package.
    """
    if isinstance(study, (str, os.PathLike)):
        native = _native.Study.load(os.fspath(study))
    else:
        native = _native.Study.of_scenarios(list(study))
    if executor is None:
        return _table(native.run(jobs))
    futures = [executor.submit(run_case, *case) for case in native.shipped()]
    parts: List[tuple] = [future.result() for future in futures]
    return _table(native.merge(parts))
