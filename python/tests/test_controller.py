"""The controller through Python: equal to `redundancy torque --json`, and its physics."""

import json

import numpy as np
import pytest

import redundancy as r
from conftest import ROOT


def csv(x):
    return ",".join(repr(float(v)) for v in x)


def same(py, cli):
    assert set(py) == set(cli), set(py) ^ set(cli)
    for k, want in cli.items():
        got = py[k]
        if isinstance(got, np.ndarray):
            assert np.array_equal(got, np.asarray(want, dtype=np.float64)), k
        else:
            assert got == want, k


@pytest.mark.parametrize(
    "model, args",
    [
        ("iiwa7", {"preset": "paper-1d"}),
        ("iiwa7", {"preset": "paper-4d", "weighting": "M"}),
        ("iiwa7", {"preset": "paper-1d-low", "weighting": "0"}),
        ("examples/panda/panda.urdf", {"weighting": "M"}),
        ("examples/ur5/ur5.urdf", {}),
        ("planar3r", {"preset": "generic", "weighting": "I"}),
    ],
)
def test_a_step_equals_the_cli(cli, model, args):
    m = r.Model(str(ROOT / model)) if model.endswith(".urdf") else r.Model(model)
    rng = np.random.default_rng(7)
    q = m.home + rng.normal(scale=0.1, size=m.nv)
    qd = rng.normal(scale=0.2, size=m.nv)
    t = 0.7
    flags = [f"--{k}={v}" for k, v in args.items()]
    out = json.loads(
        cli("torque", "--model", ROOT / model if model.endswith(".urdf") else model, *flags,
            f"--q={csv(q)}", f"--qd={csv(qd)}", "--rad", f"--t={t}", "--json")
    )
    c = r.Controller(m, **args)
    same(c.step(q, qd, t), out)
    assert np.array_equal(c.torque(q, qd, t), out["tau"])


def test_configs_as_dict_text_and_file_are_the_same(tmp_path):
    m = r.Model("iiwa7")
    text = (ROOT / "examples" / "panda" / "panda.toml").read_text()
    # The controller section of a trial file, as TOML text, as a file and as a dict.
    cfg = {
        "task": {"frame": "tool", "directions": ["x", "y", "z"], "stiffness": [800.0, 800.0, 800.0], "damping_ratio": 0.7},
        "joint": {"stiffness": [10.0] * 7, "damping_ratio": 0.7},
        "projector": {"weighting": "M"},
    }
    toml = """
[task]
frame = "tool"
directions = ["x", "y", "z"]
stiffness = [800.0, 800.0, 800.0]
damping_ratio = 0.7
[joint]
stiffness = [10.0, 10.0, 10.0, 10.0, 10.0, 10.0, 10.0]
damping_ratio = 0.7
[projector]
weighting = "M"
"""
    path = tmp_path / "c.toml"
    path.write_text(toml)
    q, qd = m.home + 0.05, np.full(7, 0.1)
    taus = [r.Controller(m, c).torque(q, qd, 0.3) for c in (cfg, toml, path, str(path))]
    for tau in taus[1:]:
        assert np.array_equal(tau, taus[0])
    assert text  # the example exists


def test_projected_joint_torque_makes_no_task_force_with_w_equal_m():
    # Λ J M⁻¹ N τ_q = 0 for the dynamically consistent projector (W = M): the joint level
    # accelerates nothing in the task.
    m = r.Model("iiwa7")
    d = m.create_data()
    c = r.Controller(m, preset="paper-1d", weighting="M")
    rng = np.random.default_rng(1)
    for _ in range(5):
        q = m.home + rng.normal(scale=0.2, size=7)
        s = c.step(q, rng.normal(scale=0.3, size=7), 0.4)
        jac = r.frame_jacobian(m, d, q, c.frame)
        f = jac @ r.minv(m, d, q) @ s["tau_joint_projected"]
        assert np.max(np.abs(f)) < 1e-9 * max(1.0, np.max(np.abs(s["tau_joint"])))
        n = s["nullspace_projector"]
        assert np.allclose(n @ n, n, atol=1e-9)


def test_the_torque_is_finite_and_within_the_limits_far_from_rest():
    m = r.Model("iiwa7")
    c = r.Controller(m, preset="paper-1d")
    tau = c.torque(m.home + 1.5, np.full(7, 5.0), 0.0)
    assert np.all(np.isfinite(tau))
    assert np.all(np.abs(tau) <= m.effort_limits + 1e-12)


def test_every_keyword_changes_what_it_names():
    m = r.Model("iiwa7")
    q, qd = m.home + 0.05, np.full(7, 0.1)
    tool = r.Controller(m, preset="paper-1d")
    flange = r.Controller(m, preset="paper-1d", frame="flange")
    assert tool.frame == "tool" and flange.frame == "flange"
    assert not np.array_equal(tool.torque(q, qd, 0.3), flange.torque(q, qd, 0.3))
    assert r.Controller(m, preset="paper-1d", weighting="M").weighting == "M"
    # tool_length moves the tool frame along the flange's z axis.
    d = m.create_data()
    long = r.Model("iiwa7", tool_length=0.2)
    p0 = r.frame_pose(m, d, m.home, "tool")
    p1 = r.frame_pose(long, long.create_data(), m.home, "tool")
    assert abs(np.linalg.norm(p1[:3, 3] - p0[:3, 3]) - (0.2 - 0.06)) < 1e-12
