"""Bad input raises a clear exception naming the problem, never a crash or a NaN passed on."""

import numpy as np
import pytest

import redundancy as r
from conftest import ROOT


@pytest.fixture
def iiwa():
    m = r.Model("iiwa7")
    return m, m.create_data()


@pytest.mark.parametrize(
    "bad, exc, words",
    [
        (np.zeros(7, dtype=np.float32), TypeError, "dtype float32"),
        (np.zeros(7, dtype=np.int64), TypeError, "dtype int64"),
        (np.array([object()] * 7, dtype=object), TypeError, "dtype object"),
        ([0.0] * 7, TypeError, "got a list"),
        (np.zeros(6), ValueError, "shape (6,), expected (7,)"),
        (np.zeros((7, 1)), ValueError, "shape (7, 1)"),
        (np.zeros(14)[::2], ValueError, "not contiguous"),
        (np.array([0, 0, 0, np.nan, 0, 0, 0.0]), ValueError, "q[3] = NaN is not finite"),
        (np.array([0, 0, 0, 0, np.inf, 0, 0.0]), ValueError, "q[4] = inf is not finite"),
    ],
)
def test_bad_arrays(iiwa, bad, exc, words):
    m, d = iiwa
    for call in (
        lambda: r.crba(m, d, bad),
        lambda: r.rnea(m, d, bad, np.zeros(7), np.zeros(7)),
        lambda: r.frame_jacobian(m, d, bad, "tool"),
    ):
        with pytest.raises(exc, match=None) as e:
            call()
        assert words in str(e.value), str(e.value)


def test_bad_velocity_names_its_argument(iiwa):
    m, d = iiwa
    with pytest.raises(ValueError, match=r"v\[1\] = NaN"):
        r.rnea(m, d, m.home, np.array([0, np.nan, 0, 0, 0, 0, 0.0]), np.zeros(7))
    with pytest.raises(ValueError, match="tau: shape"):
        r.aba(m, d, m.home, np.zeros(7), np.zeros(3))


def test_names_and_indices(iiwa):
    m, d = iiwa
    with pytest.raises(r.ModelError, match='unknown frame "hand".*flange, tool'):
        r.frame_jacobian(m, d, m.home, "hand")
    with pytest.raises(ValueError, match="neither a frame name nor an index below 10"):
        r.frame_pose(m, d, m.home, 99)
    with pytest.raises(ValueError, match='reference: .*"world_aligned"'):
        r.frame_jacobian(m, d, m.home, "tool", "global")
    with pytest.raises(ValueError, match="is not one of x, y, z"):
        r.task_inertia(m, d, m.home, "tool", ["x", "w"])
    assert isinstance(r.ModelError("x"), ValueError)


def test_data_of_another_model(iiwa):
    m, _ = iiwa
    other = r.Model("planar3r").create_data()
    with pytest.raises(ValueError, match="made for another model"):
        r.crba(m, other, m.home)


def test_models_from_bad_files(tmp_path):
    with pytest.raises(FileNotFoundError, match="neither a built-in model"):
        r.Model("no/such/arm.urdf")
    with pytest.raises(FileNotFoundError, match="no URDF file"):
        r.Model.from_urdf(tmp_path / "missing.urdf")
    bad = tmp_path / "bad.urdf"
    bad.write_text('<robot name="x">\n  <link name="a"/>\n  <joint name="j" type="revolute">\n    <parent link="a"/><child link="nope"/>\n  </joint>\n</robot>\n')
    with pytest.raises(r.ModelError) as e:
        r.Model.from_urdf(bad)
    assert "bad.urdf" in str(e.value) and "nope" in str(e.value), str(e.value)
    empty = tmp_path / "empty.urdf"
    empty.write_text("")
    with pytest.raises(r.ModelError, match="empty"):
        r.Model.from_urdf(empty)
    with pytest.raises(r.ModelError, match="malformed"):
        r.Model.from_urdf_string("<robot", "inline.urdf")
    with pytest.raises(ValueError, match="tool_length"):
        r.Model("iiwa7", tool_length=float("nan"))


def test_bad_controllers(iiwa):
    m, _ = iiwa
    with pytest.raises(r.ConfigError, match="unknown preset; expected one of paper-1d"):
        r.Controller(m, preset="paper-2d")
    with pytest.raises(r.ConfigError, match="weighting"):
        r.Controller(m, weighting="Q")
    with pytest.raises(r.ConfigError, match="line 1"):
        r.Controller(m, "task = 3")
    with pytest.raises(r.ConfigError, match="unknown field"):
        r.Controller(m, {"task": {"stiffnes": [1, 2, 3]}})
    with pytest.raises(FileNotFoundError):
        r.Controller(m, "no/such/controller.toml")
    with pytest.raises(ValueError, match="not both"):
        r.Controller(m, {}, preset="paper-1d")
    c = r.Controller(m)
    with pytest.raises(ValueError, match="t: NaN is not a finite time"):
        c.step(m.home, np.zeros(7), float("nan"))
    with pytest.raises(ValueError, match=r"qd\[0\] = NaN"):
        c.torque(m.home, np.array([np.nan] + [0.0] * 6))


def test_bad_trials_and_studies(tmp_path):
    with pytest.raises(r.ConfigError, match="duration"):
        r.run_trial({"robot": {"model": "planar3r"}, "duration": -1.0})
    with pytest.raises(r.ConfigError, match="unknown field"):
        r.run_trial({"robot": {"model": "planar3r"}, "duratoin": 1.0})
    with pytest.raises(r.ConfigError, match="robot.model = \"nope.urdf\" is neither a built-in model"):
        r.run_trial({"robot": {"model": "nope.urdf"}, "duration": 1.0})
    with pytest.raises(FileNotFoundError):
        r.run_trial(tmp_path / "missing.toml")
    with pytest.raises(r.ConfigError):
        r.run_study({"trial": {"robot": {"model": "planar3r"}}, "factors": {"nope.path": [1, 2]}}, out=tmp_path)
    with pytest.raises(r.ConfigError, match="plant"):
        r.reproduce(tmp_path, plant="perfect")
    with pytest.raises(r.ConfigError, match="replicates"):
        r.reproduce(tmp_path, replicates=0)


def test_natural_frequencies_need_a_positive_definite_mass():
    with pytest.raises(ValueError, match="positive definite"):
        r.natural_frequencies(-np.eye(3), np.eye(3))
    with pytest.raises(ValueError, match="square"):
        r.natural_frequencies(np.zeros((2, 3)), np.eye(2))
