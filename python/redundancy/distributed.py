"""Studies over many processes or machines: the grid is cut into deterministic shards (every
n-th trial from the i-th, as ``redundancy study --shard i/n``), each shard runs as one task,
returns its ``study.csv`` as text (and with ``html=True`` its replay pages), and the driver merges them into exactly the table one
process writes (``merge_study``: the table, ``study.json`` with the ANOVA, the figures). A shard's trials are the same wherever they run (the seed is
in the configuration), so the merge is byte-identical to a single run.

Ray (``pip install "redundancy[ray]"``)::

    import ray, redundancy
    ray.init()                      # or ray.init(address="auto") on a cluster
    r = redundancy.run_study("studies/weighting-by-speed.toml", executor="ray", shards=64)

On a multi-node cluster every node needs the package installed (``pip install ./python``, or
a ``runtime_env``); the driver writes the merged ``study.csv`` into ``out`` on its own disk.
"""

from __future__ import annotations

import os
import tempfile
import time
from typing import Any, Dict, List, Optional, Tuple

from . import StudyResult, _native


def _shard(study: Any, i: int, n: int, html: bool = False) -> Tuple[int, str, str, Dict[str, str]]:
    """Runs shard i of n in a scratch directory; returns (i, study.csv text, study.json text,
    its replay pages and their shared data files by path in ``replays``: none unless ``html``)."""
    with tempfile.TemporaryDirectory(prefix=f"redundancy-shard-{i}-") as d:
        _native.run_study(study, d, (i, n), html)
        texts = []
        for name in ("study.csv", "study.json"):
            with open(os.path.join(d, name), encoding="utf-8", newline="") as f:
                texts.append(f.read())
        pages: Dict[str, str] = {}
        replays = os.path.join(d, "replays")
        if html:
            # The pages, and the trials' data and meshes they share (replays/data, /meshes).
            for sub in ("", "data", "meshes"):
                folder = os.path.join(replays, sub)
                if not os.path.isdir(folder):
                    continue
                for name in sorted(os.listdir(folder)):
                    path = os.path.join(folder, name)
                    if os.path.isfile(path) and (sub or name.startswith("trial-")):
                        with open(path, encoding="utf-8") as f:
                            pages[os.path.join(sub, name) if sub else name] = f.read()
        return i, texts[0], texts[1], pages


def _ray_map(fn, items: List[Tuple[Any, int, int, bool]]):
    import ray

    if not ray.is_initialized():
        ray.init()
    task = ray.remote(fn)
    return ray.get([task.remote(*x) for x in items])


def _workers(executor: Any) -> int:
    if executor == "ray":
        import ray

        if not ray.is_initialized():
            ray.init()
        return max(1, int(ray.cluster_resources().get("CPU", 1)))
    return max(1, int(getattr(executor, "_max_workers", os.cpu_count() or 1)))


def run_distributed(study: Any, out: str, executor: Any, shards: Optional[int], html: bool = False) -> StudyResult:
    """``run_study(..., executor=...)``: see the module's doc."""
    if isinstance(study, str) and study.endswith(".toml") and "\n" not in study:
        # Workers may not share the driver's disk or working directory: send the text, with the
        # file's relative paths made absolute (the native side resolves them for files only).
        study_arg: Any = os.path.abspath(study)
    else:
        study_arg = study
    start = time.monotonic()
    n = shards if shards is not None else 2 * _workers(executor)
    if n < 1:
        raise ValueError(f"shards: {n} must be at least 1")
    items = [(study_arg, i, n, html) for i in range(n)]
    if executor == "ray":
        results = _ray_map(_shard, items)
    else:
        results = list(executor.map(_shard, *zip(*items)))
    os.makedirs(out, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="redundancy-merge-") as scratch:
        dirs = []
        for i, csv_text, json_text, pages in sorted(results, key=lambda r: r[0]):
            d = os.path.join(scratch, f"shard-{i}")
            os.makedirs(os.path.join(d, "replays"))
            files = {"study.csv": csv_text, "study.json": json_text}
            files.update({os.path.join("replays", k): v for k, v in pages.items()})
            for name, text in files.items():
                os.makedirs(os.path.dirname(os.path.join(d, name)), exist_ok=True)
                with open(os.path.join(d, name), "w", encoding="utf-8", newline="") as f:
                    f.write(text)
            dirs.append(d)
        total = _native.merge_study(dirs, out)
    import csv
    import json

    with open(os.path.join(out, "study.csv"), encoding="utf-8", newline="") as f:
        table = list(csv.reader(f))
    with open(os.path.join(out, "study.json"), encoding="utf-8") as f:
        merged = json.load(f)
    failed = sum(1 for t in merged["trials"] if t.get("error") is not None)
    return StudyResult(
        header=table[0], rows=table[1:], json=merged, trials=total, total=total,
        failed=failed, wall_s=time.monotonic() - start, out=out,
    )
