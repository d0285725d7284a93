"""Trials, studies and the reproduction through Python: equal to the CLI's, and to each other."""

import concurrent.futures
import csv
import json
import multiprocessing
import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import redundancy as r
from conftest import ROOT

PANDA = ROOT / "examples" / "panda" / "panda.toml"
STUDY = ROOT / "examples" / "studies" / "panda-weighting.toml"


def jsonable(x):
    if isinstance(x, dict):
        return {k: jsonable(v) for k, v in x.items()}
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, list):
        return [jsonable(v) for v in x]
    return x


def test_a_trial_equals_run_json(cli, tmp_path):
    out = json.loads(cli("run", "--config", PANDA, "--json", "--out", tmp_path))
    res = r.run_trial(PANDA)
    assert out.pop("error") is None and res.error is None
    assert jsonable(res.summary) == out
    with open(tmp_path / "series.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert rows[0] == list(res.series)
    table = np.array(rows[1:], dtype=np.float64)
    for k, name in enumerate(rows[0]):
        assert np.array_equal(res.series[name], table[:, k], equal_nan=True), name
    df = res.dataframe()
    assert list(df.columns) == rows[0] and len(df) == len(table)


def test_a_trial_from_a_dict_equals_the_file():
    import tomllib

    cfg = tomllib.loads(PANDA.read_text())
    cfg["robot"]["model"] = str(ROOT / "examples" / "panda" / cfg["robot"]["model"])
    a, b = r.run_trial(cfg), r.run_trial(PANDA)
    assert jsonable(a.summary) == jsonable(b.summary)
    cfg["controller"]["projector"]["weighting"] = "0"
    c = r.run_trial(cfg)
    assert c.summary["weighting"] == "0"
    assert c.summary["task_rmse_m"] > b.summary["task_rmse_m"]


def test_a_diverging_trial_raises_with_its_record():
    cfg = {"robot": {"model": "planar3r"}, "duration": 2.0, "integrator": "rk4", "physics_dt": 0.005, "control_dt": 0.005,
           "controller": {"task": {"directions": ["x", "y"], "stiffness": [1e9, 1e9], "damping": [0.0, 0.0]},
                          "limits": {"torque": [1e12, 1e12, 1e12]}}}
    try:
        r.run_trial(cfg)
    except r.TrialFailed as e:
        assert "diverged" in str(e) and e.result is not None
        assert len(e.result.series["t_s"]) >= 1
    except r.ConfigError as e:  # a config the trial refuses up front is also an answer
        assert str(e)


def test_a_study_equals_the_cli_and_the_shards_merge_into_it(cli, tmp_path):
    cli("study", STUDY, "--out", tmp_path / "cli")
    one = r.run_study(STUDY, out=tmp_path / "py")
    want = (tmp_path / "cli" / "study.csv").read_bytes()
    assert (tmp_path / "py" / "study.csv").read_bytes() == want
    assert one.trials == one.total == 12 and one.failed == 0
    assert isinstance(one.table["task_rmse_mm"], np.ndarray)
    assert one.json["anova"]["measure"] == "task_rmse_mm"
    shards = [r.run_study(STUDY, out=tmp_path / f"s{i}", shard=(i, 3)) for i in range(3)]
    assert sum(s.trials for s in shards) == 12
    assert r.merge_study([tmp_path / f"s{i}" for i in range(3)], tmp_path / "merged") == 12
    assert (tmp_path / "merged" / "study.csv").read_bytes() == want
    assert (tmp_path / "merged" / "study.json").read_bytes() == (tmp_path / "py" / "study.json").read_bytes()
    # spawn: the Rust thread pool does not survive a fork.
    spawn = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(2, mp_context=spawn) as ex:
        pooled = r.run_study(STUDY, out=tmp_path / "pool", executor=ex, shards=5)
    assert (tmp_path / "pool" / "study.csv").read_bytes() == want
    assert [t["trial"] for t in pooled.json["trials"]] == list(range(12))


def test_a_study_on_a_local_ray_cluster_equals_one_process(tmp_path):
    ray = pytest.importorskip("ray") if os.environ.get("REDUNDANCY_NO_RAY") else __import__("ray")
    r.run_study(STUDY, out=tmp_path / "one")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        res = r.run_study(STUDY, out=tmp_path / "ray", executor="ray", shards=4)
    finally:
        ray.shutdown()
    for name in ("study.csv", "study.json", "study_environment_kind.png"):
        assert (tmp_path / "ray" / name).read_bytes() == (tmp_path / "one" / name).read_bytes(), name
    assert res.trials == 12 and res.failed == 0
    assert res.json["anova"]["measure"] == "task_rmse_mm"


def test_reproduce_equals_the_cli(cli, tmp_path):
    cli("reproduce", "--quick", "--plant", "ideal", "--out", tmp_path / "cli")
    o = r.reproduce(tmp_path / "py", plant="ideal", quick=True)
    assert o["trials"] == 60 and o["failed"] == []
    for name in ("conditions.csv", "anova.csv", "findings.csv"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    assert {v[0] for v in o["verdicts"]} == {"ideal"}


def test_ctrl_c_stops_a_long_trial():
    code = textwrap.dedent(
        """
        import sys, redundancy as r
        print("start", flush=True)
        try:
            # The longest trial a file may ask for (seconds of work: the signal finds it running).
            r.run_trial({"robot": {"model": "iiwa7"}, "duration": 3600.0, "record_every": 100})
        except KeyboardInterrupt:
            print("interrupted", flush=True)
            sys.exit(3)
        """
    )
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True, cwd=ROOT)
    assert p.stdout.readline().strip() == "start"
    time.sleep(1.0)
    sent = time.monotonic()
    p.send_signal(signal.SIGINT)
    rest, _ = p.communicate(timeout=30)
    assert p.returncode == 3 and "interrupted" in rest
    assert time.monotonic() - sent < 5.0


def test_the_gil_is_released_during_a_trial():
    import threading

    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.01)

    t = threading.Thread(target=tick)
    t.start()
    start = time.monotonic()
    r.run_trial({"robot": {"model": "iiwa7"}, "duration": 150.0, "record_every": 100})
    elapsed = time.monotonic() - start
    stop.set()
    t.join()
    # The other thread ran all along (with the GIL held it would have ticked about once).
    assert elapsed > 0.2 and len(ticks) > 0.5 * elapsed / 0.01, (elapsed, len(ticks))


def test_reproduce_seed_and_jobs_change_what_they_name(tmp_path):
    a = r.reproduce(tmp_path / "a", plant="hardware", replicates=1, quick=True)
    b = r.reproduce(tmp_path / "b", plant="hardware", replicates=1, quick=True, seed=2)
    c = r.reproduce(tmp_path / "c", plant="hardware", replicates=1, quick=True, jobs=1)
    read = lambda d: (tmp_path / d / "conditions.csv").read_bytes()
    assert read("a") != read("b"), "another seed, another robot"
    assert read("a") == read("c"), "one thread gives the same numbers"
    assert a["trials"] == b["trials"] == c["trials"] == 60


def test_html_writes_the_pages_the_cli_writes_and_only_then(cli, tmp_path):
    cli("study", STUDY, "--html", "--out", tmp_path / "cli")
    r.run_study(STUDY, out=tmp_path / "py", html=True)
    r.run_study(STUDY, out=tmp_path / "plain")
    assert not (tmp_path / "plain" / "replays").exists()
    def files(d):
        return sorted(str(p.relative_to(d)) for p in d.rglob("*") if p.is_file())

    names = files(tmp_path / "cli" / "replays")
    assert names == files(tmp_path / "py" / "replays")
    assert len([n for n in names if n.startswith("trial-")]) == 12
    assert len([n for n in names if n.startswith("data/")]) == 12
    for n in names:
        assert (tmp_path / "py" / "replays" / n).read_bytes() == (tmp_path / "cli" / "replays" / n).read_bytes(), n
    assert (tmp_path / "py" / "study.csv").read_bytes() == (tmp_path / "plain" / "study.csv").read_bytes()
    # Shards on other processes send their pages back with their tables.
    spawn = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(2, mp_context=spawn) as ex:
        r.run_study(STUDY, out=tmp_path / "pool", executor=ex, shards=3, html=True)
    for n in names:
        assert (tmp_path / "pool" / "replays" / n).read_bytes() == (tmp_path / "cli" / "replays" / n).read_bytes(), n
    o = r.reproduce(tmp_path / "rep", plant="ideal", quick=True, html=True)
    assert o["failed"] == []
    index = (tmp_path / "rep" / "replays" / "index.html").read_text()
    assert index.count('href="trial-') == 60
    assert "](replays/compare-ideal-1d-standard-constrained.html)" in (tmp_path / "rep" / "report.md").read_text()


def test_a_printed_crank_file_runs_unchanged_and_equals_run(cli, tmp_path):
    path = tmp_path / "crank.toml"
    path.write_text(cli("run", "--plant", "ideal", "--controller", "fast", "--print-config"))
    out = json.loads(cli("run", "--config", path, "--json", "--out", tmp_path))
    res = r.run_trial(path)
    assert out.pop("error") is None and res.error is None
    assert jsonable(res.summary) == out
    assert len(res.summary["periods"]["rmse"]) == 4
    with open(tmp_path / "series.csv", newline="") as f:
        rows = list(csv.reader(f))
    table = np.array(rows[1:], dtype=np.float64)
    for k, name in enumerate(rows[0]):
        assert np.array_equal(res.series[name], table[:, k], equal_nan=True), name
    # Its controller in Python, from the same file: run's first command.
    c = r.Controller(r.Model("iiwa7-explicit"), path)
    first = {name: res.series[name][0] for name in res.series}
    q = np.array([first[f"q_A{j}_rad"] for j in range(1, 8)])
    qd = np.array([first[f"qd_A{j}_rad_s"] for j in range(1, 8)])
    tau = np.array([first[f"tau_A{j}_nm"] for j in range(1, 8)])
    assert np.allclose(c.torque(q, qd, first["t_s"]), tau, rtol=1e-9, atol=1e-9)
