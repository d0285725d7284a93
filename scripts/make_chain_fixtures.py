#!/usr/bin/env python3
"""Reference values for the generated planar chains (rbd::builtin::planar_chain), by Pinocchio.

Writes fixtures/rbd/planar_chains.json: for n = 3, 10, 30 (total length 1 m, mass 1 kg, thin
rods), 5 random states each: tip position, M(q), RNEA(q, v, a) with no gravity; and the spatial
chains of the scaling benchmarks (n = 7, 60, from `cargo run -p rbd --example chain_urdf`) with
gravity: tip, M, RNEA, ABA. The URDF is
generated here the same way as in Rust; the Rust test compares the two models' dynamics.

    pip install pin && python3 scripts/make_chain_fixtures.py
"""
import json
import os

import numpy as np
import pinocchio as pin

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def chain_urdf(n, length=1.0, mass=1.0):
    l, m = length / n, mass / n
    i = m * l * l / 12.0
    s = f'<robot name="planar{n}">\n  <link name="base"/>\n'
    for k in range(1, n + 1):
        parent = "base" if k == 1 else f"link{k - 1}"
        offset = 0.0 if k == 1 else l
        s += (f'  <link name="link{k}"><inertial><origin xyz="{l / 2!r} 0 0"/><mass value="{m!r}"/>'
              f'<inertia ixx="0" ixy="0" ixz="0" iyy="{i!r}" iyz="0" izz="{i!r}"/></inertial></link>\n')
        s += (f'  <joint name="joint{k}" type="revolute"><parent link="{parent}"/><child link="link{k}"/>'
              f'<origin xyz="{offset!r} 0 0"/><axis xyz="0 0 1"/><limit lower="-10" upper="10" effort="0" velocity="0"/></joint>\n')
    s += f'  <link name="tip"/>\n  <joint name="tip_joint" type="fixed"><parent link="link{n}"/><child link="tip"/><origin xyz="{l!r} 0 0"/></joint>\n</robot>\n'
    return s


def main():
    rng = np.random.default_rng(2026)
    out = {"generator": f"scripts/make_chain_fixtures.py, pinocchio {pin.__version__}", "chains": []}
    for n in (3, 10, 30):
        # Revolute with wide limits instead of continuous: the same dynamics, one coordinate.
        model = pin.buildModelFromXML(chain_urdf(n))
        model.gravity.linear[:] = 0.0
        data = model.createData()
        tip = model.getFrameId("tip")
        states = []
        for _ in range(5):
            q = rng.uniform(-1.0, 1.0, n)
            v = rng.normal(0.0, 1.0, n)
            a = rng.normal(0.0, 1.0, n)
            pin.forwardKinematics(model, data, q)
            pin.updateFramePlacements(model, data)
            mass = pin.crba(model, data, q).copy()
            mass = np.triu(mass) + np.triu(mass, 1).T
            states.append({
                "q": q.tolist(), "v": v.tolist(), "a": a.tolist(),
                "tip": data.oMf[tip].translation.tolist(),
                "mass_matrix": mass.tolist(),
                "rnea": pin.rnea(model, data, q, v, a).tolist(),
            })
        out["chains"].append({"n": n, "states": states})
    # The spatial chains of the scaling benchmarks, from our own generator's URDF.
    import subprocess
    out["spatial_chains"] = []
    for n in (7, 60):
        urdf = subprocess.run(["cargo", "run", "-q", "--release", "-p", "rbd", "--example", "chain_urdf", "--", str(n)],
                              cwd=ROOT, check=True, capture_output=True, text=True).stdout
        model = pin.buildModelFromXML(urdf)
        data = model.createData()
        tip = model.getFrameId("tip")
        states = []
        for _ in range(5):
            q = rng.uniform(-2.0, 2.0, n)
            v = rng.normal(0.0, 1.0, n)
            a = rng.normal(0.0, 1.0, n)
            tau = rng.normal(0.0, 1.0, n)
            pin.forwardKinematics(model, data, q)
            pin.updateFramePlacements(model, data)
            mass = pin.crba(model, data, q).copy()
            mass = np.triu(mass) + np.triu(mass, 1).T
            states.append({
                "q": q.tolist(), "v": v.tolist(), "a": a.tolist(), "tau": tau.tolist(),
                "tip": data.oMf[tip].translation.tolist(),
                "mass_matrix": mass.tolist(),
                "rnea": pin.rnea(model, data, q, v, a).tolist(),
                "aba": pin.aba(model, data, q, v, tau).tolist(),
            })
        out["spatial_chains"].append({"n": n, "states": states})
    with open(os.path.join(ROOT, "fixtures/rbd/planar_chains.json"), "w") as f:
        json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
