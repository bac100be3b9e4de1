"""What a worker runs: one shipped case, from its resolved scenario text to its table row."""

from typing import List, Optional, Tuple

from . import _native


def run_case(
    number: int, scenario: Optional[str], error: Optional[str], fail_on_overload_trip: bool
) -> Tuple[str, List[str], List[List[str]]]:
    """Run case ``number`` of a study from its resolved scenario TOML (or record ``error``,
    why the study could not build it) and return its row as (origin, columns, rows)."""
    return _native.run_shipped(number, scenario, error, fail_on_overload_trip)
