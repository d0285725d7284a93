#!/usr/bin/env python3
"""Writes examples/panda/panda.urdf, examples/ur5/ur5.urdf and examples/dual_panda/dual_panda.urdf.

Kinematics: the published joint origins and limits (Franka Emika's `franka_description`, Apache-2.0;
ROS-Industrial's `ur_description`, BSD-3-Clause: the numbers, not their files). Masses: Gaz et al.,
"Dynamic Identification of the Franka Emika Panda Robot", RA-L 2019 (Panda) and Universal Robots'
published UR5 masses. Centres of mass and inertia tensors are ours: each link a solid cylinder of
its own length and a radius typical of its housing, so these are example arms with plausible
dynamics, not calibrated models of the real robots. Rerun: python3 scripts/make_example_urdfs.py
"""
import math
import pathlib

ROOT = pathlib.Path(__file__).resolve().parent.parent


def cylinder(m, r, length, axis):
    """Inertia about the CoM of a solid cylinder along `axis` (x, y or z)."""
    a = m * r * r / 2.0
    b = m * (3 * r * r + length * length) / 12.0
    return {"x": (a, b, b), "y": (b, a, b), "z": (b, b, a)}[axis]


# The rotation taking a cylinder's z axis onto x, y or z.
AXIS_RPY = {"x": "0 1.570796327 0", "y": "-1.570796327 0 0", "z": "0 0 0"}


def visual(xyz, rpy, shape):
    """A <visual> element: `shape` is the <geometry>'s child element."""
    return (f'    <visual>\n      <origin xyz="{xyz[0]:g} {xyz[1]:g} {xyz[2]:g}" rpy="{rpy}"/>\n'
            f'      <geometry>\n        {shape}\n      </geometry>\n    </visual>\n')


def link(name, m, com, r, length, axis, extra=""):
    """A link whose inertia is a solid cylinder, drawn as that cylinder (and `extra` visuals)."""
    if m == 0:
        return f'  <link name="{name}"/>\n'
    ixx, iyy, izz = cylinder(m, r, length, axis)
    return (
        f'  <link name="{name}">\n    <inertial>\n'
        f'      <origin xyz="{com[0]:g} {com[1]:g} {com[2]:g}" rpy="0 0 0"/>\n'
        f'      <mass value="{m:g}"/>\n'
        f'      <inertia ixx="{ixx:.6g}" ixy="0" ixz="0" iyy="{iyy:.6g}" iyz="0" izz="{izz:.6g}"/>\n'
        f"    </inertial>\n"
        + visual(com, AXIS_RPY[axis], f'<cylinder radius="{r:g}" length="{length:g}"/>')
        + extra
        + "  </link>\n"
    )


def joint(name, kind, parent, child, xyz, rpy, axis=None, lim=None):
    s = f'  <joint name="{name}" type="{kind}">\n'
    s += f'    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
    s += f'    <origin xyz="{xyz[0]:g} {xyz[1]:g} {xyz[2]:g}" rpy="{rpy[0]:.10g} {rpy[1]:.10g} {rpy[2]:.10g}"/>\n'
    if axis:
        s += f'    <axis xyz="{axis[0]} {axis[1]} {axis[2]}"/>\n'
    if lim:
        s += f'    <limit lower="{lim[0]:.6g}" upper="{lim[1]:.6g}" effort="{lim[2]:g}" velocity="{lim[3]:g}"/>\n'
    return s + "  </joint>\n"


H = math.pi / 2


# (joint origin xyz, rpy), limits (lower, upper, effort, velocity)
PANDA_JOINTS = [
        ((0, 0, 0.333), (0, 0, 0), (-2.8973, 2.8973, 87, 2.175)),
        ((0, 0, 0), (-H, 0, 0), (-1.7628, 1.7628, 87, 2.175)),
        ((0, -0.316, 0), (H, 0, 0), (-2.8973, 2.8973, 87, 2.175)),
        ((0.0825, 0, 0), (H, 0, 0), (-3.0718, -0.0698, 87, 2.175)),
        ((-0.0825, 0.384, 0), (-H, 0, 0), (-2.8973, 2.8973, 12, 2.61)),
        ((0, 0, 0), (H, 0, 0), (-0.0175, 3.7525, 12, 2.61)),
        ((0.088, 0, 0), (H, 0, 0), (-2.8973, 2.8973, 12, 2.61)),
]
# Link mass after Gaz et al. 2019; CoM, cylinder radius, length and axis ours.
PANDA_LINKS = [
        (4.970684, (0, -0.04, -0.05), 0.06, 0.28, "z"),
        (0.646926, (0, -0.03, 0.0), 0.06, 0.12, "y"),
        (3.228604, (0.03, 0.04, -0.07), 0.06, 0.25, "z"),
        (3.587895, (-0.05, 0.10, 0.03), 0.06, 0.25, "y"),
        (1.225946, (0, 0.04, -0.10), 0.05, 0.25, "z"),
        (1.666555, (0.05, -0.01, 0), 0.05, 0.10, "x"),
        (0.735522, (0, 0, 0.06), 0.04, 0.10, "z"),
]


def panda():
    joints, links = PANDA_JOINTS, PANDA_LINKS
    out = ['<?xml version="1.0"?>\n', "<!-- Written by scripts/make_example_urdfs.py: an example arm with the Franka Emika\n"
           "     Panda's kinematics and limits; masses after Gaz et al. 2019, CoM and inertias ours (not a\n"
           "     calibrated model). -->\n", '<robot name="panda">\n']
    out.append(link("panda_link0", 2.9, (-0.025, 0, 0.06), 0.08, 0.15, "z"))
    for i, ((xyz, rpy, lim), (m, com, r, length, axis)) in enumerate(zip(joints, links), start=1):
        out.append(link(f"panda_link{i}", m, com, r, length, axis))
        out.append(joint(f"panda_joint{i}", "revolute", f"panda_link{i-1}", f"panda_link{i}", xyz, rpy, (0, 0, 1), lim))
    out.append(link("panda_link8", 0, None, 0, 0, "z"))
    out.append(joint("panda_joint8", "fixed", "panda_link7", "panda_link8", (0, 0, 0.107), (0, 0, 0)))
    out.append("</robot>\n")
    return "".join(out)


def panda_chain(prefix, parent, mount_xyz, mount_rpy):
    """One Panda arm's links and joints, its base fixed to `parent` at the mount."""
    out = []
    base = f"{prefix}_link0"
    out.append(link(base, 2.9, (-0.025, 0, 0.06), 0.08, 0.15, "z"))
    out.append(joint(f"{prefix}_mount", "fixed", parent, base, mount_xyz, mount_rpy))
    for i, ((xyz, rpy, lim), (m, com, r, length, axis)) in enumerate(zip(PANDA_JOINTS, PANDA_LINKS), start=1):
        out.append(link(f"{prefix}_link{i}", m, com, r, length, axis))
        out.append(joint(f"{prefix}_joint{i}", "revolute", f"{prefix}_link{i-1}", f"{prefix}_link{i}", xyz, rpy, (0, 0, 1), lim))
    out.append(link(f"{prefix}_hand", 0, None, 0, 0, "z"))
    out.append(joint(f"{prefix}_hand_joint", "fixed", f"{prefix}_link7", f"{prefix}_hand", (0, 0, 0.107), (0, 0, 0)))
    return out


def dual_panda():
    """A tree: a torso turning about z on a pedestal, two Panda arms on its shoulders."""
    out = ['<?xml version="1.0"?>\n', "<!-- Written by scripts/make_example_urdfs.py: a two-armed tree (15 joints), a torso\n"
           "     joint shared by two example Panda arms (see panda.urdf); not a real robot. -->\n",
           '<robot name="dual_panda">\n']
    out.append(link("pedestal", 20.0, (0, 0, 0.3), 0.15, 0.6, "z"))
    out.append(link("torso", 8.0, (0, 0, 0.15), 0.12, 0.3, "z"))
    out.append(joint("torso_joint", "revolute", "pedestal", "torso", (0, 0, 0.6), (0, 0, 0), (0, 0, 1), (-2.6, 2.6, 150, 1.5)))
    out += panda_chain("left", "torso", (0, 0.25, 0.3), (-H / 2, 0, 0))
    out += panda_chain("right", "torso", (0, -0.25, 0.3), (H / 2, 0, 0))
    out.append("</robot>\n")
    return "".join(out)


def ur5():
    lim_big = (-2 * math.pi, 2 * math.pi, 150, 3.15)
    lim_wrist = (-2 * math.pi, 2 * math.pi, 28, 3.2)
    lim_elbow = (-math.pi, math.pi, 150, 3.15)
    joints = [
        ("shoulder_pan_joint", "base_link", "shoulder_link", (0, 0, 0.089159), (0, 0, 0), (0, 0, 1), lim_big),
        ("shoulder_lift_joint", "shoulder_link", "upper_arm_link", (0, 0.13585, 0), (0, H, 0), (0, 1, 0), lim_big),
        ("elbow_joint", "upper_arm_link", "forearm_link", (0, -0.1197, 0.425), (0, 0, 0), (0, 1, 0), lim_elbow),
        ("wrist_1_joint", "forearm_link", "wrist_1_link", (0, 0, 0.39225), (0, H, 0), (0, 1, 0), lim_wrist),
        ("wrist_2_joint", "wrist_1_link", "wrist_2_link", (0, 0.093, 0), (0, 0, 0), (0, 0, 1), lim_wrist),
        ("wrist_3_joint", "wrist_2_link", "wrist_3_link", (0, 0, 0.09465), (0, 0, 0), (0, 1, 0), lim_wrist),
    ]
    # UR5 masses (Universal Robots); CoM at the middle of each link, cylinders ours.
    links = {
        "shoulder_link": (3.7, (0, 0, 0), 0.06, 0.15, "z"),
        "upper_arm_link": (8.393, (0, 0, 0.2125), 0.06, 0.425, "z"),
        "forearm_link": (2.275, (0, 0, 0.196), 0.05, 0.392, "z"),
        "wrist_1_link": (1.219, (0, 0.093, 0), 0.045, 0.12, "y"),
        "wrist_2_link": (1.219, (0, 0, 0.09465), 0.045, 0.12, "z"),
        "wrist_3_link": (0.1879, (0, 0.0823, 0), 0.0375, 0.0345, "y"),
    }
    out = ['<?xml version="1.0"?>\n', "<!-- Written by scripts/make_example_urdfs.py: an example arm with the Universal Robots\n"
           "     UR5's kinematics, limits and link masses; CoM and inertias ours (not a calibrated model). -->\n",
           '<robot name="ur5">\n']
    # The base a box, the shoulder's housing a sphere: every primitive URDF has, for the replay.
    out.append(link("base_link", 4.0, (0, 0, 0.03), 0.075, 0.06, "z",
                    visual((0, 0, 0.01), "0 0 0", '<box size="0.2 0.2 0.02"/>')))
    extra = {"shoulder_link": visual((0, 0.07, 0), "0 0 0", '<sphere radius="0.065"/>')}
    for name, parent, child, xyz, rpy, axis, lim in joints:
        out.append(link(child, *links[child], extra.get(child, "")))
        out.append(joint(name, "revolute", parent, child, xyz, rpy, axis, lim))
    out.append(link("tool0", 0, None, 0, 0, "z"))
    out.append(joint("wrist_3_link-tool0_fixed_joint", "fixed", "wrist_3_link", "tool0", (0, 0.0823, 0), (-H, 0, 0)))
    out.append("</robot>\n")
    return "".join(out)


if __name__ == "__main__":
    (ROOT / "examples/panda/panda.urdf").write_text(panda())
    (ROOT / "examples/ur5/ur5.urdf").write_text(ur5())
    (ROOT / "examples/dual_panda/dual_panda.urdf").write_text(dual_panda())
    print("wrote examples/panda/panda.urdf, examples/ur5/ur5.urdf, examples/dual_panda/dual_panda.urdf")
