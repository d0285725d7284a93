#!/usr/bin/env python3
"""MuJoCo's joint limit on a pendulum swung onto it (pip install mujoco): the reference for the
sim crate's joint stops (crates/sim/src/stops.rs, test crates/sim/tests/stops.rs).

fixtures/sim/pendulum_stop.urdf through MuJoCo's URDF importer: the limit [-1.2, 1.0] rad with
MuJoCo's default soft constraint (solref 0.02 s, damping ratio 1; solimp 0.9, 0.95, 0.001), no
contacts, no damping, RK4 at 1 ms; from q = 0 (hanging) with q̇ = 5 rad/s the pendulum reaches
the upper limit at about 2.6 rad/s. Writes fixtures/sim/mujoco_stop.json: q(t), q̇(t) and the
limit's joint torque every 2 ms for 2 s.

    python3 scripts/make_stop_fixture.py
"""
import json
import os

import mujoco

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
URDF = os.path.join(ROOT, "fixtures/sim/pendulum_stop.urdf")
QD_START = 5.0


def main():
    model = mujoco.MjModel.from_xml_path(URDF)
    model.jnt_limited[:] = 1
    model.jnt_range[0] = [-1.2, 1.0]
    model.dof_damping[:] = 0
    model.dof_frictionloss[:] = 0
    model.dof_armature[:] = 0
    model.opt.timestep = 0.001
    model.opt.integrator = mujoco.mjtIntegrator.mjINT_RK4
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
    data = mujoco.MjData(model)
    data.qpos[0] = 0.0
    data.qvel[0] = QD_START
    mujoco.mj_forward(model, data)
    samples = []
    for k in range(0, 2001):
        mujoco.mj_forward(model, data)
        if k % 2 == 0:
            samples.append({"t": round(k * 0.001, 6), "q": float(data.qpos[0]), "qd": float(data.qvel[0]), "stop_torque": float(data.qfrc_constraint[0])})
        mujoco.mj_step(model, data)
    out = {
        "generator": f"scripts/make_stop_fixture.py, mujoco {mujoco.__version__}",
        "urdf": "fixtures/sim/pendulum_stop.urdf",
        "dt": 0.001,
        "every": 0.002,
        "integrator": "RK4",
        "solref": model.jnt_solref[0].tolist(),
        "solimp": model.jnt_solimp[0].tolist(),
        "range": model.jnt_range[0].tolist(),
        "qd0": QD_START,
        "samples": samples,
    }
    with open(os.path.join(ROOT, "fixtures/sim/mujoco_stop.json"), "w") as f:
        json.dump(out, f, separators=(",", ":"))
    qmax = max(s["q"] for s in samples)
    after = [s for s in samples if s["t"] > 0.6]
    print(f"peak q {qmax:.4f} rad (penetration {qmax - 1.0:.4f}), min q after {min(s['q'] for s in after):.4f}, peak stop torque {min(s['stop_torque'] for s in samples):.2f}")


if __name__ == "__main__":
    main()
