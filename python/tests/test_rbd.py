"""The rigid-body algorithms through Python: against Pinocchio 4.1's committed values (1e-9,
fixtures/rbd, made by scripts/make_rbd_fixtures.py) and against the physics."""

import numpy as np
import pytest

import redundancy as r
from conftest import ROOT, arr, fixture

TOL = 1e-9


def close(what, got, want, tol=TOL):
    got, want = np.asarray(got), np.asarray(want)
    assert got.shape == want.shape, f"{what}: shape {got.shape} vs {want.shape}"
    err = np.abs(got - want) - tol * np.maximum(1.0, np.abs(want))
    assert np.all(err <= 0), f"{what}: off by {np.max(np.abs(got - want)):.3e}"


def model_of(name):
    fx = fixture(name)
    if name == "iiwa7":
        return r.Model("iiwa7"), fx
    return r.Model.from_urdf(ROOT / fx["urdf"]), fx


@pytest.mark.parametrize("name", ["iiwa7", "awkward", "branched"])
def test_agrees_with_pinocchio(name):
    model, fx = model_of(name)
    data = model.create_data()
    assert model.joint_names == fx["joint_names"]
    tool = fx["tool"]
    assert len(fx["states"]) >= 20
    for s, st in enumerate(fx["states"]):
        q, v, a, tau = arr(st["q"]), arr(st["v"]), arr(st["a"]), arr(st["tau"])
        poses = r.forward_kinematics(model, data, q)
        for frame, pose in st["frames"].items():
            h = r.frame_pose(model, data, q, frame)
            assert np.array_equal(poses[model.frame_id(frame)], h)
            close(f"{s} {frame} position", h[:3, 3], arr(pose["position"]))
            close(f"{s} {frame} rotation", h[:3, :3], arr(pose["rotation"]))
        close(f"{s} J base", r.frame_jacobian(model, data, q, tool), arr(st["jacobian_base"]))
        close(f"{s} J local", r.frame_jacobian(model, data, q, tool, "local"), arr(st["jacobian_local"]))
        close(f"{s} Jdot qdot", r.frame_jdot_qdot(model, data, q, v, tool), arr(st["jdot_qdot"]))
        close(f"{s} M", r.crba(model, data, q), arr(st["mass_matrix"]))
        close(f"{s} Minv", r.minv(model, data, q), arr(st["mass_inverse"]))
        close(f"{s} g", r.generalized_gravity(model, data, q), arr(st["gravity"]))
        close(f"{s} rnea", r.rnea(model, data, q, v, a), arr(st["rnea"]))
        close(f"{s} nle", r.nonlinear_effects(model, data, q, v), arr(st["nonlinear_effects"]))
        close(f"{s} C qd", r.coriolis_torque(model, data, q, v), arr(st["nonlinear_effects"]) - arr(st["gravity"]))
        close(f"{s} C(q, qd) qd", r.coriolis_matrix(model, data, q, v) @ v, arr(st["nonlinear_effects"]) - arr(st["gravity"]))
        close(f"{s} aba", r.aba(model, data, q, v, tau), arr(st["aba"]))
        close(f"{s} T", r.kinetic_energy(model, data, q, v), st["kinetic_energy"])
        close(f"{s} U", r.potential_energy(model, data, q), st["potential_energy"])
        for dirs, key in [("all", "task_inertia_6d"), ("translation", "task_inertia_translation")]:
            if key not in st:
                continue
            want = arr(st[key])
            lam = r.task_inertia(model, data, q, tool, dirs)
            kappa = np.linalg.cond(want)
            assert np.max(np.abs(lam - want)) <= TOL * kappa * np.max(np.abs(want)), key


def random_states(model, n=10, seed=3):
    rng = np.random.default_rng(seed)
    lo, hi = model.lower_limits, model.upper_limits
    for _ in range(n):
        q = rng.uniform(np.maximum(lo, -3), np.minimum(hi, 3))
        yield q, rng.normal(size=model.nv), rng.normal(size=model.nv)


def test_mass_matrix_is_symmetric_positive_definite_and_aba_undoes_rnea():
    model = r.Model("iiwa7")
    data = model.create_data()
    for q, v, a in random_states(model):
        m = r.crba(model, data, q)
        assert np.allclose(m, m.T, atol=1e-12)
        assert np.all(np.linalg.eigvalsh(m) > 0)
        tau = r.rnea(model, data, q, v, a)
        assert np.allclose(r.aba(model, data, q, v, tau), a, atol=1e-9)
        assert np.allclose(r.minv(model, data, q) @ m, np.eye(model.nv), atol=1e-9)


def test_jacobian_matches_finite_differences_of_the_pose():
    model = r.Model.from_urdf(ROOT / "examples" / "panda" / "panda.urdf")
    data = model.create_data()
    frame = model.tip_frame
    h = 1e-6
    for q, _, _ in random_states(model, 5):
        jac = r.frame_jacobian(model, data, q, frame)
        for k in range(model.nv):
            dq = np.zeros(model.nv)
            dq[k] = h
            p1, p0 = r.frame_pose(model, data, q + dq, frame), r.frame_pose(model, data, q - dq, frame)
            assert np.allclose((p1[:3, 3] - p0[:3, 3]) / (2 * h), jac[:3, k], atol=1e-7)
            w = (p1[:3, :3] - p0[:3, :3]) / (2 * h) @ r.frame_pose(model, data, q, frame)[:3, :3].T
            assert np.allclose([w[2, 1], w[0, 2], w[1, 0]], jac[3:, k], atol=1e-7)


def test_natural_frequencies_of_table_ii_on_the_explicit_model():
    # rbd::builtin::iiwa7_explicit's doc: 0.292 0.399 0.743 1.004 2.483 3.690 7.133 Hz.
    model = r.Model("iiwa7-explicit")
    data = model.create_data()
    kq = np.diag([10.0, 10.0, 10.0, 10.0, 5.0, 5.0, 1.0])
    q0 = np.radians([-56.16, -47.4, 87.7, 83.2, -42.1, -71.9, 28.8])  # Table II's q0 (hermus2021::experiment::table2)
    f = r.natural_frequencies(r.crba(model, data, q0), kq)
    assert np.allclose(f, [0.292, 0.399, 0.743, 1.004, 2.483, 3.690, 7.133], atol=6e-4), f


def test_a_loop_of_calls_allocates_nothing_in_rust():
    model = r.Model("iiwa7")
    data = model.create_data()
    q, v, a = model.home, np.full(7, 0.1), np.full(7, 0.2)
    calls = [
        lambda: r.crba(model, data, q),
        lambda: r.rnea(model, data, q, v, a),
        lambda: r.aba(model, data, q, v, a),
        lambda: r.minv(model, data, q),
        lambda: r.generalized_gravity(model, data, q),
        lambda: r.nonlinear_effects(model, data, q, v),
        lambda: r.frame_jacobian(model, data, q, "tool"),
        lambda: r.frame_pose(model, data, q, "tool"),
        lambda: r.forward_kinematics(model, data, q),
        lambda: r.frame_jdot_qdot(model, data, q, v, "tool"),
        lambda: r.task_inertia(model, data, q, "tool"),
    ]
    controller = r.Controller(model)
    calls.append(lambda: controller.torque(q, v, 0.5))
    for call in calls:
        call()  # warm-up (lazy one-time set-up)
        before = r.rust_allocations()
        for _ in range(200):
            call()
        assert r.rust_allocations() - before == 0, call


def test_the_stubs_and_docs_cover_the_native_module():
    import ast

    import redundancy._native as native

    tree = ast.parse((ROOT / "python" / "redundancy" / "_native.pyi").read_text())
    stubbed = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    public = {n for n in dir(native) if not n.startswith("_")}
    assert public == stubbed, public ^ stubbed
    for name in public:
        assert getattr(native, name).__doc__, name
    for name in ("crba", "rnea", "aba", "minv", "run_trial", "run_study", "reproduce"):
        assert getattr(r, name).__doc__


def test_the_gravity_vector_and_the_gravity_torque_have_two_names():
    model = r.Model("iiwa7")
    data = model.create_data()
    assert np.allclose(model.gravity, [0.0, 0.0, -9.81])
    assert not hasattr(r, "gravity"), "the torque is generalized_gravity (Pinocchio's computeGeneralizedGravity)"
    q = model.home
    tau = r.generalized_gravity(model, data, q)
    close("g(q) = rnea(q, 0, 0)", tau, r.rnea(model, data, q, np.zeros(7), np.zeros(7)))
    with pytest.raises(ValueError, match="v: shape"):
        r.rnea(model, data, q, np.zeros(6), np.zeros(7))
    with pytest.raises(ValueError, match="tau: shape"):
        r.aba(model, data, q, np.zeros(7), np.zeros(3))


def test_the_model_exposes_its_geometry():
    panda = r.Model.from_urdf(ROOT / "fixtures" / "rbd" / "panda_fingers.urdf")
    g = panda.geometry
    visual = [s for s in g if s["source"] == "visual"]
    collision = [s for s in g if s["source"] == "collision"]
    # Every link's visual is a COLLADA mesh; its collision STL is kept to fall back on.
    assert all(s["kind"] == "mesh" and s["filename"].endswith(".dae") for s in visual)
    assert any(s["kind"] == "mesh" and s["filename"].endswith(".stl") for s in collision)
    assert {s["link"] for s in visual} >= {"panda_link0", "panda_link7", "panda_hand"}
    for s in g:
        p = np.array(s["placement"])
        assert p.shape == (4, 4)
        np.testing.assert_allclose(p[:3, :3] @ p[:3, :3].T, np.eye(3), atol=1e-12)
    ur5 = r.Model.from_urdf(ROOT / "examples" / "ur5" / "ur5.urdf")
    kinds = {s["kind"] for s in ur5.geometry}
    assert kinds == {"box", "cylinder", "sphere"}
    assert all(s["body"] is None or 0 <= s["body"] < ur5.nv for s in ur5.geometry)
