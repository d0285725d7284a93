"""Shared fixtures: the repository's paths, the committed Pinocchio fixtures and the CLI."""

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
FIXTURES = ROOT / "fixtures"


def cli_path() -> Path:
    """The release CLI, built if missing (CI builds it in `cargo test --release` before)."""
    exe = ROOT / "target" / "release" / "redundancy"
    if not exe.exists():
        subprocess.run(["cargo", "build", "--release", "-p", "redundancy"], cwd=ROOT, check=True)
    return exe


@pytest.fixture(scope="session")
def cli():
    exe = cli_path()

    def run(*args, cwd=None):
        r = subprocess.run([str(exe), *map(str, args)], cwd=cwd or ROOT, capture_output=True, text=True)
        assert r.returncode == 0, f"redundancy {' '.join(map(str, args))}: {r.stderr}"
        return r.stdout

    return run


@pytest.fixture(scope="session")
def root():
    return ROOT


def fixture(name: str) -> dict:
    with open(FIXTURES / "rbd" / f"{name}.json", encoding="utf-8") as f:
        return json.load(f)


def arr(x) -> np.ndarray:
    return np.asarray(x, dtype=np.float64)
