"""redundancy: impedance control of kinematically redundant arms, from Python.

Rigid-body algorithms as plain functions on a constant ``Model`` and a preallocated ``Data``
(as in Pinocchio: ``tau = rnea(model, data, q, v, a)``), the ``Controller`` of the paper
(Task 1 + N Task 2 with any weighting matrix), simulated trials on any arm and declared studies,
on one machine or a Ray cluster. Every array is a float64 NumPy array; see ``python/README.md``
for the table of Pinocchio and MuJoCo equivalents.
"""

from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _native
from ._native import (
    Controller,
    Data,
    Model,
    aba,
    coriolis_matrix,
    coriolis_torque,
    crba,
    forward_kinematics,
    frame_jacobian,
    frame_jdot_qdot,
    frame_pose,
    generalized_gravity,
    kinetic_energy,
    minv,
    natural_frequencies,
    nonlinear_effects,
    potential_energy,
    rnea,
    rust_allocations,
    task_inertia,
)
from .errors import ConfigError, ModelError, RedundancyError, TrialFailed

__version__ = _native.__version__

__all__ = [
    "Model", "Data", "Controller",
    "forward_kinematics", "frame_pose", "frame_jacobian", "frame_jdot_qdot", "rnea", "generalized_gravity", "nonlinear_effects",
    "coriolis_torque", "coriolis_matrix", "crba", "aba", "minv", "task_inertia",
    "kinetic_energy", "potential_energy", "natural_frequencies",
    "run_trial", "run_study", "merge_study", "reproduce", "TrialResult", "StudyResult",
    "RedundancyError", "ModelError", "ConfigError", "TrialFailed", "rust_allocations",
]

Config = Union[dict, str, "os.PathLike[str]"]


def _config(config: Config) -> Any:
    """A path-like as a str path (the native side takes dicts, TOML text and paths)."""
    if isinstance(config, os.PathLike):
        return os.fspath(config) if os.fspath(config).endswith(".toml") else _read(config)
    return config


def _read(path: "os.PathLike[str]") -> str:
    with open(path, encoding="utf-8") as f:
        return f.read()


@dataclass
class TrialResult:
    """One trial: ``summary`` (the keys of ``redundancy run --json``), ``series`` (one float64
    array per column of ``series.csv``, units in the names), ``error`` (None, or why it stopped
    early: then the series ends there)."""

    summary: Dict[str, Any]
    series: Dict[str, np.ndarray]
    error: Optional[str] = None

    def dataframe(self):
        """The series as a pandas DataFrame (needs pandas)."""
        import pandas as pd

        return pd.DataFrame(self.series)


def run_trial(config: Config) -> TrialResult:
    """Runs the general trial of any arm (``redundancy run --config``): ``config`` a dict, a TOML
    file (``pathlib.Path`` or a str ending in ``.toml``) or TOML text. Raises ``TrialFailed``
    (with the partial ``result``) if the simulation diverges. Releases the GIL; Ctrl-C stops
    it."""
    summary, columns, samples, error = _native.run_trial(_config(config))
    series = {c: np.ascontiguousarray(samples[:, k]) for k, c in enumerate(columns)}
    result = TrialResult(summary=summary, series=series, error=error)
    if error is not None:
        raise TrialFailed(f"the trial failed: {error}", result)
    return result


@dataclass
class StudyResult:
    """A study's table (``study.csv``: ``header`` and ``rows`` as text), ``study.json`` as a dict
    (``json``), the counts, and the directory it was written to (``out``)."""

    header: List[str]
    rows: List[List[str]]
    json: Dict[str, Any]
    trials: int
    total: int
    failed: int
    wall_s: float
    out: str
    table: Dict[str, Any] = field(default_factory=dict)

    def __post_init__(self):
        if not self.table:
            self.table = _columns(self.header, self.rows)

    def dataframe(self):
        """``study.csv`` as a pandas DataFrame (needs pandas)."""
        import pandas as pd

        return pd.read_csv(os.path.join(self.out, "study.csv"))


def _columns(header: Sequence[str], rows: Sequence[Sequence[str]]) -> Dict[str, Any]:
    """Each column as a float64 array where every cell is a number (empty cells NaN), else as a
    list of strings."""
    out: Dict[str, Any] = {}
    for k, name in enumerate(header):
        cells = [r[k] for r in rows]
        try:
            out[name] = np.array([float(c) if c != "" else np.nan for c in cells], dtype=np.float64)
        except ValueError:
            out[name] = cells
    return out


def run_study(
    study: Config,
    *,
    out: Optional[Union[str, "os.PathLike[str]"]] = None,
    shard: Optional[Tuple[int, int]] = None,
    executor: Any = None,
    shards: Optional[int] = None,
    html: bool = False,
) -> StudyResult:
    """Runs a declared study (``redundancy study FILE``): ``study`` a dict, a TOML file or TOML
    text with a ``[trial]`` base (any arm) or a ``[condition]`` base (the paper's crank).
    Writes ``study.csv``, ``study.json`` and, for a whole grid, the ANOVA and figures into
    ``out`` (a new temporary directory if None). ``shard=(i, n)`` runs every n-th trial from the
    i-th. ``executor`` spreads the grid over ``shards`` shards (default: 2 per worker) and merges
    them into exactly the table one process writes: ``"ray"`` (Ray tasks on the cluster
    ``ray.init`` connected to), any ``concurrent.futures.Executor``, or an object with
    ``map(fn, iterable)``; see :mod:`redundancy.distributed`. ``html`` also writes every
    trial's replay page and their index, ``out/replays/index.html`` (``study --html``)."""
    out = os.fspath(out) if out is not None else tempfile.mkdtemp(prefix="redundancy-study-")
    if executor is not None:
        if shard is not None:
            raise ValueError("give shard or executor, not both")
        from .distributed import run_distributed

        return run_distributed(_config(study), out, executor, shards, html)
    return StudyResult(**_native.run_study(_config(study), out, shard, html))


def merge_study(shards: Sequence[Union[str, "os.PathLike[str]"]], out: Union[str, "os.PathLike[str]"]) -> int:
    """Joins shard directories into what one run writes (``redundancy study merge``: the
    table, ``study.json`` with the ANOVA, the figures, and the shards' replay pages with their
    index); returns the number of trials."""
    return _native.merge_study([os.fspath(s) for s in shards], os.fspath(out))


def reproduce(
    out: Union[str, "os.PathLike[str]"] = "out",
    *,
    plant: str = "both",
    replicates: int = 2,
    seed: int = 1,
    quick: bool = False,
    sensitivity: bool = False,
    jobs: Optional[int] = None,
    html: bool = False,
) -> Dict[str, Any]:
    """The paper's reproduction (``redundancy reproduce``) into ``out``: report.md, the tables
    and figures; ``html`` also every trial's replay page and the comparisons the report then
    links (``--html``). Returns trials, wall_s, failed and the verdicts (plant, finding,
    verdict, knife-edge)."""
    return _native.reproduce(os.fspath(out), plant, replicates, seed, quick, sensitivity, jobs, html)
