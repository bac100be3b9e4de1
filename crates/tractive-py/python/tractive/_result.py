"""One run's results: the time series, the summary and the events."""

from __future__ import annotations

import json
from functools import cached_property
from typing import Any, Dict

import pyarrow as pa

from . import _native


class Result:
    """The results of :func:`run`.

    ``timeseries`` has a column per recorded signal (``tractive signals`` lists them), one row
    per output sample, each field's metadata holding its ``unit`` and ``meaning``; ``summary``
    is the dictionary of ``summary.json``; ``events`` the table of ``events.csv`` (columns
    ``t``, ``event``, ``position``, ``field_step``, ``I_t``). The time series is made into a
    table when it is first read.
    """

    summary: Dict[str, Any]
    events: pa.Table

    def __init__(self, raw: _native.RawRun) -> None:
        self._raw = raw
        self.summary = json.loads(raw.summary_json())
        t, kind, position, field_step, current = raw.events()
        self.events = pa.table(
            {
                "t": pa.array(t, pa.float64()),
                "event": pa.array(kind, pa.string()),
                "position": pa.array(position, pa.uint32()),
                "field_step": pa.array(field_step, pa.uint32()),
                "I_t": pa.array(current, pa.float64()),
            }
        )

    @cached_property
    def timeseries(self) -> pa.Table:
        """The time series, a float64 column per signal; ``unit`` and ``meaning`` are in each
        field's metadata."""
        rows = self._raw.rows()
        samples = pa.py_buffer(self._raw.samples())
        signals = self._raw.signals()
        fields = [
            pa.field(name, pa.float64(), metadata={"unit": unit, "meaning": meaning})
            for name, unit, meaning in signals
        ]
        arrays = [
            pa.Array.from_buffers(pa.float64(), rows, [None, samples.slice(k * rows * 8, rows * 8)])
            for k in range(len(signals))
        ]
        return pa.Table.from_arrays(arrays, schema=pa.schema(fields))

    def to_pandas(self) -> "Any":
        """The time series as a pandas DataFrame (needs pandas)."""
        return self.timeseries.to_pandas()

    def to_polars(self) -> "Any":
        """The time series as a polars DataFrame (needs polars)."""
        import polars

        return polars.from_arrow(self.timeseries)

    def unit(self, signal: str) -> str:
        """The unit of a recorded signal, e.g. ``"A"`` for ``I_t``."""
        return self.timeseries.schema.field(signal).metadata[b"unit"].decode()

    def __repr__(self) -> str:
        return (
            f"Result({self.summary['scenario']!r}: {self._raw.rows()} rows, "
            f"{self.events.num_rows} events)"
        )


def run(scenario: _native.Scenario) -> Result:
    """Run a scenario, as ``tractive run`` does, with the time series kept in memory.

    The interpreter's lock is released while it runs. A run that failed its own checks, or
    that its solver stopped early, still returns, its reasons in ``summary["problems"]``; a
    bad scenario raises :class:`ScenarioError`, a run that cannot start :class:`RunError`.
    """
    return Result(_native.run(scenario))
