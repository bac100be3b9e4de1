"""Shared fixtures: the repository, and the `tractive` command the results are compared with."""

import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[3]


@pytest.fixture(scope="session")
def repo() -> Path:
    return REPO


@pytest.fixture(scope="session")
def cli() -> "callable":
    """Run the `tractive` binary (TRACTIVE_BIN, or the workspace's release build)."""
    binary = Path(os.environ.get("TRACTIVE_BIN", REPO / "target" / "release" / "tractive"))
    if not binary.is_file():
        pytest.fail(f"no tractive binary at {binary}: build it with `cargo build --release`")

    def run(*args: str, exit_code: int = 0) -> subprocess.CompletedProcess:
        done = subprocess.run([str(binary), *args], capture_output=True, text=True)
        assert done.returncode == exit_code, done.stderr
        return done

    return run
