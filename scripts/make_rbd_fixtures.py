#!/usr/bin/env python3
"""Reference values for the rbd crate, computed by Pinocchio (pip install pin).

Writes fixtures/rbd/<model>.json for the built-in iiwa7 URDF and the awkward test arm: for 25
random states, every link frame pose, the tool Jacobian (LOCAL_WORLD_ALIGNED and LOCAL), J̇q̇,
M, M⁻¹, g, RNEA, nonlinear effects, ABA, energies and task-space inertias. CI reads the JSON only.

    python3 scripts/make_rbd_fixtures.py
"""
import json
import os
import sys

import numpy as np
import pinocchio as pin

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# name: (URDF, the frame whose Jacobian is compared)
MODELS = {
    "iiwa7": (os.path.join(ROOT, "crates/rbd/models/iiwa7.urdf"), "tool"),
    "awkward": (os.path.join(ROOT, "crates/rbd/tests/models/awkward.urdf"), "tool"),
    # A tree with branches named out of file order, visuals, materials, gazebo, transmission.
    "branched": (os.path.join(ROOT, "crates/rbd/tests/models/branched.urdf"), "l_hand"),
}
STATES = 25


def mat(m):
    return [[float(x) for x in row] for row in np.asarray(m)]


def vec(v):
    return [float(x) for x in np.asarray(v).ravel()]


def make(name, path, tool_name, rng):
    model = pin.buildModelFromUrdf(path)
    data = model.createData()
    # One angle per degree of freedom; Pinocchio stores a continuous joint as (cos θ, sin θ).
    lo, hi = np.full(model.nv, -np.pi), np.full(model.nv, np.pi)
    for j in model.joints[1:]:
        if j.nq == 1:
            lo[j.idx_v] = model.lowerPositionLimit[j.idx_q]
            hi[j.idx_v] = model.upperPositionLimit[j.idx_q]

    def to_pin(theta):
        q = np.zeros(model.nq)
        for j in model.joints[1:]:
            t = theta[j.idx_v]
            q[j.idx_q : j.idx_q + j.nq] = [t] if j.nq == 1 else [np.cos(t), np.sin(t)]
        return q
    tool = model.getFrameId(tool_name)
    links = [f.name for f in model.frames if f.type == pin.FrameType.BODY]
    states = []
    for _ in range(STATES):
        theta = rng.uniform(lo, hi)
        q = to_pin(theta)
        v = rng.normal(0.0, 1.0, model.nv)
        a = rng.normal(0.0, 2.0, model.nv)
        tau = rng.normal(0.0, 10.0, model.nv)
        pin.forwardKinematics(model, data, q, v, 0 * v)
        pin.updateFramePlacements(model, data)
        frames = {
            n: {
                "position": vec(data.oMf[model.getFrameId(n)].translation),
                "rotation": mat(data.oMf[model.getFrameId(n)].rotation),
            }
            for n in links
        }
        jdot_qdot = np.concatenate(
            [
                pin.getFrameClassicalAcceleration(model, data, tool, pin.LOCAL_WORLD_ALIGNED).linear,
                pin.getFrameClassicalAcceleration(model, data, tool, pin.LOCAL_WORLD_ALIGNED).angular,
            ]
        )
        pin.computeJointJacobians(model, data, q)
        j_world = pin.getFrameJacobian(model, data, tool, pin.LOCAL_WORLD_ALIGNED).copy()
        j_local = pin.getFrameJacobian(model, data, tool, pin.LOCAL).copy()
        mass = pin.crba(model, data, q).copy()
        mass = np.triu(mass) + np.triu(mass, 1).T
        minv = pin.computeMinverse(model, data, q).copy()
        minv = np.triu(minv) + np.triu(minv, 1).T
        g = pin.computeGeneralizedGravity(model, data, q).copy()
        rnea = pin.rnea(model, data, q, v, a).copy()
        nle = pin.nonLinearEffects(model, data, q, v).copy()
        ddq = pin.aba(model, data, q, v, tau).copy()
        kinetic = pin.computeKineticEnergy(model, data, q, v)
        potential = pin.computePotentialEnergy(model, data, q)
        jx = j_world[:3]
        # Task inertias only where the task's rows are independent (a tree's hand has 4 DoF).
        a6 = j_world @ np.linalg.solve(mass, j_world.T)
        a3 = jx @ np.linalg.solve(mass, jx.T)
        extra = {}
        if np.linalg.cond(a6) < 1e10:
            extra["task_inertia_6d"] = mat(np.linalg.inv(a6))
        if np.linalg.cond(a3) < 1e10:
            extra["task_inertia_translation"] = mat(np.linalg.inv(a3))
        states.append(
            {
                **extra,
                "q": vec(theta),
                "v": vec(v),
                "a": vec(a),
                "tau": vec(tau),
                "frames": frames,
                "jacobian_base": mat(j_world),
                "jacobian_local": mat(j_local),
                "jdot_qdot": vec(jdot_qdot),
                "mass_matrix": mat(mass),
                "mass_inverse": mat(minv),
                "gravity": vec(g),
                "rnea": vec(rnea),
                "nonlinear_effects": vec(nle),
                "aba": vec(ddq),
                "kinetic_energy": float(kinetic),
                "potential_energy": float(potential),
            }
        )
    return {
        "generator": f"scripts/make_rbd_fixtures.py, pinocchio {pin.__version__}",
        "model": name,
        "urdf": os.path.relpath(path, ROOT),
        "joint_names": [model.names[i] for i in range(1, model.njoints)],
        "tool": tool_name,
        "states": states,
    }


def main():
    out = os.path.join(ROOT, "fixtures/rbd")
    os.makedirs(out, exist_ok=True)
    rng = np.random.default_rng(20211)
    for name, (path, tool) in MODELS.items():
        fx = make(name, path, tool, rng)
        with open(os.path.join(out, f"{name}.json"), "w") as f:
            json.dump(fx, f, indent=1)
        print(f"wrote fixtures/rbd/{name}.json ({len(fx['states'])} states)", file=sys.stderr)


if __name__ == "__main__":
    main()
