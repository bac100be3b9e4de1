"""Type stubs of the native module (Rust, PyO3); the package's public names re-export these."""

from typing import Any, List, Optional, Tuple, Union
import os

class TractiveError(Exception):
    """Every error of tractive."""

class ScenarioError(TractiveError):
    """A scenario that cannot be built."""

    path: str
    """The dotted scenario path of the first broken rule (e.g. ``train.mass_t``)."""
    rule: str
    """The rule it breaks (e.g. ``must be >= 0``)."""
    value: str
    """The offending value as written (empty when the rule names it)."""
    issues: List[Tuple[str, str, str]]
    """Every broken rule as (path, rule, value)."""

class StudyError(TractiveError):
    """A study that cannot run."""

    issues: List[Tuple[str, str]]
    """Every problem as (place in the study file, message)."""

class RunError(TractiveError):
    """A run that could not start: its vehicle cannot be built (e.g. stand at rest) or its
    solver refuses its options. A solver failure during the run ends it early instead, with
    its results so far and the reason in ``summary["problems"]``."""

class ContactError(TractiveError):
    """A wheelset state the contact tools refuse or cannot solve."""

class InternalError(TractiveError):
    """A fault inside tractive (a Rust panic)."""

class Scenario:
    """A scenario: the embedded EU07 default or a TOML file merged over it, with overrides."""

    @staticmethod
    def default() -> "Scenario":
        """The embedded EU07 default scenario."""
    @staticmethod
    def from_toml(source: Union[str, "os.PathLike[str]"]) -> "Scenario":
        """A scenario file (a path, or a one-line string ending in ``.toml``) or TOML text."""
    def set(self, path: str, value: Any) -> None:
        """Set the value at a dotted scenario path, as ``--set path=value``."""
    def get(self, path: str) -> Any:
        """The value at a dotted scenario path."""
    @property
    def overrides(self) -> List[str]:
        """The overrides set so far, ``path=value``."""
    @property
    def name(self) -> str:
        """The name a run reports, with the overrides."""
    def to_toml(self) -> str:
        """The fully resolved scenario as TOML."""
    def copy(self) -> "Scenario":
        """An independent copy."""
    def __copy__(self) -> "Scenario": ...

class RawRun:
    """A finished run as raw data (see ``tractive.Result``)."""

    def signals(self) -> List[Tuple[str, str, str]]:
        """(name, unit, meaning) of every recorded signal."""
    def rows(self) -> int:
        """Rows of the time series."""
    def samples(self) -> bytes:
        """The samples column after column, little-endian doubles."""
    def summary_json(self) -> str:
        """The summary as JSON."""
    def events(self) -> Tuple[List[float], List[str], List[int], List[int], List[float]]:
        """The events as columns: t, event, position, field_step, I_t."""

def run(scenario: Scenario) -> RawRun:
    """Run a scenario with the GIL released."""

Columns = List[Tuple[str, bool, List[Optional[Union[float, str]]]]]
Part = Tuple[str, List[str], List[List[str]]]

class Study:
    """A checked study."""

    @staticmethod
    def load(path: Union[str, "os.PathLike[str]"]) -> "Study":
        """Read and check a study file."""
    @staticmethod
    def of_scenarios(scenarios: List[Scenario]) -> "Study":
        """A study of one case per scenario."""
    def __len__(self) -> int: ...
    def shipped(self) -> List[Tuple[int, Optional[str], Optional[str], bool]]:
        """The cases as sent away: (number, scenario TOML, error, fail_on_overload_trip)."""
    def run(self, jobs: int) -> Columns:
        """Run every case here on ``jobs`` threads (0: every core)."""
    def merge(self, parts: List[Part]) -> Columns:
        """Join the rows of cases run elsewhere into the study's table."""

def run_shipped(
    number: int, scenario: Optional[str], error: Optional[str], fail_on_overload_trip: bool
) -> Part:
    """Run one shipped case and return its row."""

def contact_point(**kwargs: Any) -> str:
    """Every contact patch of one wheelset state, as JSON (see ``tractive.contact.point``)."""
