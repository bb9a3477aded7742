"""Shared fixtures: the shipped hulls, the CLI binary of the same build."""

import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("SEASTRIP_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
HULLS = SOURCE / "hulls"


@pytest.fixture(scope="session")
def hulls():
    return HULLS


@pytest.fixture(scope="session")
def cli():
    """Runs the seastrip CLI of this build; returns its CompletedProcess (text)."""
    binary = os.environ.get("SEASTRIP_CLI")
    if not binary:
        pytest.skip("SEASTRIP_CLI not set (run through ctest)")

    def run(*args, check=True):
        result = subprocess.run([binary, *map(str, args)], capture_output=True, text=True)
        if check and result.returncode != 0:
            raise AssertionError(f"seastrip {' '.join(map(str, args))} failed: {result.stderr}")
        return result

    return run
