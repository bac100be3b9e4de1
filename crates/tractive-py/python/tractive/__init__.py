"""tractive from Python: scenarios, runs and studies of an electric locomotive's start-up.

Everything is computed by the tractive library (Rust); this package hands its results over as
pyarrow tables and dictionaries::

    import tractive
    sc = tractive.Scenario.default()
    sc.set("train.mass_t", 400)
    r = tractive.run(sc)
    r.timeseries          # pyarrow.Table, the unit of each column in its field metadata
    r.summary["final_speed_kmh"]
    tractive.sweep("studies/gear_ratio.toml")
    tractive.contact.point(y_mm=3.0, load_kn=98)
"""

from . import contact
from ._native import (
    ContactError,
    InternalError,
    RunError,
    Scenario,
    ScenarioError,
    StudyError,
    TractiveError,
)
from ._result import Result, run
from ._sweep import sweep

__all__ = [
    "ContactError",
    "InternalError",
    "Result",
    "RunError",
    "Scenario",
    "ScenarioError",
    "StudyError",
    "TractiveError",
    "contact",
    "run",
    "sweep",
]
