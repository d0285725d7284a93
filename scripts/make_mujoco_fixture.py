#!/usr/bin/env python3
"""Reference free-swinging trajectory of the iiwa7 by MuJoCo (pip install mujoco).

The built-in URDF loaded by MuJoCo's own URDF importer, joint limits off, the plant's armature
(3 % of the reflected rotor inertia), gravity, no damping, no torque; RK4 at 1 ms, the same
integrator and step as the sim crate. Writes fixtures/sim/mujoco_free_swing.json with q(t) every
10 ms for 3 s and MuJoCo's total energy.

    python3 scripts/make_mujoco_fixture.py
"""
import json
import os

import mujoco
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
URDF = os.path.join(ROOT, "crates/rbd/models/iiwa7.urdf")
ROTOR = np.array([7.171875e-5, 1.737109e-4, 1.266406e-4, 7.09765e-5, 5.4375e-5, 5.4765e-5, 5.4375e-5]) * 160**2
ARMATURE = 0.03 * ROTOR
Q_START = np.radians([-56.16, -47.4, 87.7, 83.2, -42.1, -71.9, 28.8])
QD_START = np.array([0.3, -0.2, 0.4, 0.1, -0.5, 0.6, -0.8])


def load():
    model = mujoco.MjModel.from_xml_path(URDF)
    model.jnt_limited[:] = 0
    model.dof_armature[:] = ARMATURE
    model.dof_damping[:] = 0
    model.dof_frictionloss[:] = 0
    model.opt.timestep = 0.001
    model.opt.enableflags |= mujoco.mjtEnableBit.mjENBL_ENERGY
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
    return model


def main():
    model = load()
    model.opt.integrator = mujoco.mjtIntegrator.mjINT_RK4
    data = mujoco.MjData(model)
    data.qpos[:] = Q_START
    data.qvel[:] = QD_START
    mujoco.mj_forward(model, data)
    samples = []
    for k in range(3001):
        if k % 10 == 0:
            mujoco.mj_forward(model, data)
            samples.append({"t": k * 0.001, "q": data.qpos.tolist(), "qd": data.qvel.tolist(), "energy": float(data.energy.sum())})
        mujoco.mj_step(model, data)
    os.makedirs(os.path.join(ROOT, "fixtures/sim"), exist_ok=True)
    out = {
        "generator": f"scripts/make_mujoco_fixture.py, mujoco {mujoco.__version__}",
        "dt": 0.001,
        "integrator": "RK4",
        "armature": ARMATURE.tolist(),
        "q0": Q_START.tolist(),
        "qd0": QD_START.tolist(),
        "samples": samples,
    }
    with open(os.path.join(ROOT, "fixtures/sim/mujoco_free_swing.json"), "w") as f:
        json.dump(out, f, indent=1)
    print("energy drift over 3 s:", samples[-1]["energy"] - samples[0]["energy"])


if __name__ == "__main__":
    main()
