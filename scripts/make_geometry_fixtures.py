#!/usr/bin/env python3
"""Reference link shapes for the rbd crate, read by Pinocchio (pip install pin) from URDF.

Writes fixtures/rbd/geometry.json: for each URDF, Pinocchio's visual and collision geometry
models — each object's link, its parent joint, its placement in that joint's frame and its
shape (coal's Box half sides, Cylinder / Capsule radius and half length, Sphere radius, a mesh's
file). rbd places a shape in its body's frame, which is Pinocchio's parent joint frame. CI reads
the JSON only.

    python3 scripts/make_geometry_fixtures.py
"""
import json
import os
import tempfile

import coal
import numpy as np
import pinocchio as pin

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODELS = {
    "shapes": "crates/rbd/tests/models/shapes.urdf",
    "branched": "crates/rbd/tests/models/branched.urdf",
    "ur5": "examples/ur5/ur5.urdf",
    "panda": "examples/panda/panda.urdf",
}


def shape(g):
    s = g.geometry
    if isinstance(s, coal.Box):
        return {"kind": "box", "size": [float(2 * x) for x in s.halfSide]}
    if isinstance(s, coal.Cylinder):
        return {"kind": "cylinder", "radius": float(s.radius), "length": float(2 * s.halfLength)}
    if isinstance(s, coal.Capsule):
        return {"kind": "capsule", "radius": float(s.radius), "length": float(2 * s.halfLength)}
    if isinstance(s, coal.Sphere):
        return {"kind": "sphere", "radius": float(s.radius)}
    return {"kind": "mesh", "scale": [float(x) for x in g.meshScale]}


def objects(model, geom):
    out = []
    for g in geom.geometryObjects:
        out.append({
            "link": model.frames[g.parentFrame].name,
            # Pinocchio numbers the universe 0: rbd's body index is joint − 1, the base None.
            "body": None if g.parentJoint == 0 else int(g.parentJoint) - 1,
            "translation": [float(x) for x in g.placement.translation],
            "rotation": [[float(x) for x in row] for row in np.asarray(g.placement.rotation)],
            "shape": shape(g),
        })
    return out


def main():
    out = {}
    for name, rel in MODELS.items():
        path = os.path.join(ROOT, rel)
        # rbd keeps a mesh's file name only; Pinocchio loads the file: a copy of the URDF whose
        # package:// meshes are one small tetrahedron.
        tmp = tempfile.mkdtemp()
        stl = os.path.join(tmp, "mesh.stl")
        tris = [("0 0 0", "1 0 0", "0 1 0"), ("0 0 0", "0 1 0", "0 0 1"),
                ("0 0 0", "0 0 1", "1 0 0"), ("1 0 0", "0 1 0", "0 0 1")]
        facets = "".join("facet normal 0 0 0\nouter loop\n" + "".join("vertex " + v + "\n" for v in t)
                         + "endloop\nendfacet\n" for t in tris)
        with open(stl, "w") as f:
            f.write("solid t\n" + facets + "endsolid t\n")
        text = open(path).read()
        for part in text.split('filename="')[1:]:
            mesh = part.split('"')[0]
            if mesh.endswith(".stl"):
                text = text.replace(f'filename="{mesh}"', f'filename="{stl}"')
        path = os.path.join(tmp, "model.urdf")
        with open(path, "w") as f:
            f.write(text)
        model = pin.buildModelFromUrdf(path)
        entry = {"urdf": rel}
        for kind, gt in [("visual", pin.GeometryType.VISUAL), ("collision", pin.GeometryType.COLLISION)]:
            try:
                geom = pin.buildGeomFromUrdf(model, path, gt)
                entry[kind] = objects(model, geom)
            except (ValueError, RuntimeError) as e:
                entry[kind + "_error"] = str(e)
        out[name] = entry
    dst = os.path.join(ROOT, "fixtures/rbd/geometry.json")
    with open(dst, "w") as f:
        json.dump({"generator": f"pinocchio {pin.__version__}, coal {coal.__version__}", "models": out}, f, indent=1)
    print("wrote", dst)


if __name__ == "__main__":
    main()
