#!/usr/bin/env python3
"""Reference values for rbd::lock_joints from Pinocchio's buildReducedModel (pip install pin).

fixtures/rbd/panda_fingers.urdf and fixtures/rbd/talos_left_arm.urdf are example-robot-data's
Panda (with its two prismatic fingers, the second a <mimic> of the first) and TALOS left arm
(with its revolute gripper joint), copied verbatim (pip install example-robot-data; BSD-3).
Each is reduced by locking its gripper joints at stated positions; at eight seeded random
configurations of the remaining joints the script stores M(q), g(q) and the placements of a few
frames. Writes fixtures/rbd/reduce.json.

    python3 scripts/make_reduce_fixture.py
"""
import json
import os

import numpy as np
import pinocchio as pin

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASES = [
    ("panda_fingers.urdf", {"panda_finger_joint1": 0.02, "panda_finger_joint2": 0.035},
     ["panda_hand", "panda_hand_tcp", "panda_leftfinger", "panda_rightfinger"]),
    ("talos_left_arm.urdf", {"gripper_left_joint": -0.4},
     ["gripper_left_base_link", "gripper_left_fingertip_1_link", "arm_left_7_link"]),
]


def main():
    rng = np.random.default_rng(7)
    out = {"generator": f"scripts/make_reduce_fixture.py, pinocchio {pin.__version__}", "cases": []}
    for urdf, locked, frames in CASES:
        model = pin.buildModelFromUrdf(os.path.join(ROOT, "fixtures/rbd", urdf))
        q_ref = pin.neutral(model)
        ids = []
        for name, q in locked.items():
            jid = model.getJointId(name)
            q_ref[model.joints[jid].idx_q] = q
            ids.append(jid)
        reduced = pin.buildReducedModel(model, ids, q_ref)
        data = reduced.createData()
        names = [reduced.names[i] for i in range(1, reduced.njoints)]
        lo, hi = reduced.lowerPositionLimit, reduced.upperPositionLimit
        samples = []
        for _ in range(8):
            q = lo + (hi - lo) * rng.uniform(0.1, 0.9, reduced.nq)
            m = pin.crba(reduced, data, q)
            m = np.triu(m) + np.triu(m, 1).T
            g = pin.computeGeneralizedGravity(reduced, data, q)
            pin.framesForwardKinematics(reduced, data, q)
            poses = {}
            for f in frames:
                oMf = data.oMf[reduced.getFrameId(f)]
                poses[f] = {"translation": oMf.translation.tolist(), "rotation": oMf.rotation.tolist()}
            samples.append({"q": q.tolist(), "mass_matrix": m.tolist(), "gravity": g.tolist(), "frames": poses})
        out["cases"].append({"urdf": f"fixtures/rbd/{urdf}", "locked": locked, "joints": names, "samples": samples})
        print(urdf, "reduced to", reduced.nq, "joints:", names)
    with open(os.path.join(ROOT, "fixtures/rbd/reduce.json"), "w") as f:
        json.dump(out, f, separators=(",", ":"))


if __name__ == "__main__":
    main()
