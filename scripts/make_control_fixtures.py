#!/usr/bin/env python3
"""Reference torques of the paper's controllers, computed independently with Pinocchio.

For random iiwa7 states and times, the commanded torque of (15a) and (15b) for every weighting
matrix of Table I with the Table II gains: τ = Jᵀf + N τ_q + g(q), f from (9), (10) with the crank
target of SPEC §2 (centre and R0 from the tool frame at q0, radius 0.1 m, period 13 s), N from
(16a/b) with J# = W⁻¹Jᵀ(JW⁻¹Jᵀ)⁻¹, saturated at the URDF effort limits. Writes
fixtures/control/iiwa7_torques.json.

    python3 scripts/make_control_fixtures.py
"""
import json
import os

import numpy as np
import pinocchio as pin

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
URDF = os.path.join(ROOT, "crates/rbd/models/iiwa7.urdf")
Q0 = np.radians([-56.16, -47.4, 87.7, 83.2, -42.1, -71.9, 28.8])
KX = np.array([1800.0, 1800.0, 2000.0, 260.0, 260.0, 100.0])
BX = np.array([43.3, 31.68, 37.19, 3.0, 3.4, 1.6])
KQ = np.array([10.0, 10, 10, 10, 5, 5, 1])
BQ = np.array([2.5, 3.6, 2.1, 2.1, 0.3, 0.2, 0.1])
RADIUS, PERIOD = 0.1, 13.0


def main():
    model = pin.buildModelFromUrdf(URDF)
    data = model.createData()
    tool = model.getFrameId("tool")
    pin.framesForwardKinematics(model, data, Q0)
    centre = data.oMf[tool].translation.copy()
    r_q0 = data.oMf[tool].rotation.copy()
    x = np.array([r_q0[0, 0], r_q0[1, 0], 0.0])
    x /= np.linalg.norm(x)
    z = np.array([0.0, 0.0, -1.0])
    r0 = np.column_stack([x, np.cross(z, x), z])
    rng = np.random.default_rng(7)
    cases = []
    for _ in range(25):
        q = Q0 + rng.normal(0, 0.3, 7)
        qd = rng.normal(0, 0.3, 7)
        t = float(rng.uniform(0, 30))
        phi = 2 * np.pi * t / PERIOD
        x0 = centre + RADIUS * np.array([np.cos(phi), np.sin(phi), 0.0])
        pin.framesForwardKinematics(model, data, q)
        pin.computeJointJacobians(model, data, q)
        pose = data.oMf[tool]
        jac = pin.getFrameJacobian(model, data, tool, pin.LOCAL_WORLD_ALIGNED)
        mass = pin.crba(model, data, q)
        mass = np.triu(mass) + np.triu(mass, 1).T
        g = pin.computeGeneralizedGravity(model, data, q)
        twist = jac @ qd
        err = np.concatenate([x0 - pose.translation, pin.log3(r0 @ pose.rotation.T)])
        wrench = KX * err - BX * twist
        tau_q = KQ * (Q0 - q) - BQ * qd
        out = {"q": q.tolist(), "qd": qd.tolist(), "t": t, "gravity": g.tolist(), "torques": {}}
        for dims, name in [(6, "1d"), (3, "4d")]:
            j = jac[:dims]
            tau_task = j.T @ wrench[:dims]
            for w in ["0", "I", "M", "B", "K"]:
                if w == "0":
                    n = np.eye(7)
                else:
                    winv = {"I": np.eye(7), "M": np.linalg.inv(mass), "B": np.diag(1 / BQ), "K": np.diag(1 / KQ)}[w]
                    jsharp = winv @ j.T @ np.linalg.inv(j @ winv @ j.T)
                    n = np.eye(7) - j.T @ jsharp.T
                tau = tau_task + n @ tau_q + g
                lim = model.effortLimit
                out["torques"][f"{name}_{w}"] = {
                    "tau": np.clip(tau, -lim, lim).tolist(),
                    "tau_task": tau_task.tolist(),
                    "tau_joint_projected": (n @ tau_q).tolist(),
                }
        cases.append(out)
    os.makedirs(os.path.join(ROOT, "fixtures/control"), exist_ok=True)
    with open(os.path.join(ROOT, "fixtures/control/iiwa7_torques.json"), "w") as f:
        json.dump({"generator": f"scripts/make_control_fixtures.py, pinocchio {pin.__version__}", "cases": cases}, f, indent=1)


if __name__ == "__main__":
    main()
