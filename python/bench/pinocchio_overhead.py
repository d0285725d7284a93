"""Time per call from Python: redundancy's binding against Pinocchio's own (``pip install pin``),
same iiwa7 URDF, same random states, same process, alternating sides.

    python python/bench/pinocchio_overhead.py            # prints a Markdown table
    python python/bench/pinocchio_overhead.py --write    # also updates BENCHMARKS.md

Each figure is the best of ``--repeat`` batches of ``--number`` calls cycling over 64 random
states (the loop's own cost included on both sides); the VM is noisy, so the batches of the two
sides are interleaved.
"""

import argparse
import platform
import re
import timeit
from pathlib import Path

import numpy as np

import redundancy as r

ROOT = Path(__file__).resolve().parents[2]
URDF = ROOT / "crates" / "rbd" / "models" / "iiwa7.urdf"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--number", type=int, default=20000)
    ap.add_argument("--repeat", type=int, default=9)
    ap.add_argument("--write", action="store_true")
    a = ap.parse_args()

    import pinocchio as pin

    pm = pin.buildModelFromUrdf(str(URDF))
    pd = pm.createData()
    model = r.Model("iiwa7")
    data = model.create_data()
    assert [pm.names[i] for i in range(1, pm.njoints)] == model.joint_names
    rng = np.random.default_rng(0)
    lo, hi = model.lower_limits, model.upper_limits
    states = [(rng.uniform(lo, hi), rng.normal(size=7), rng.normal(size=7)) for _ in range(64)]
    # Same answers first (Pinocchio's crba fills the upper triangle only).
    q, v, x = states[0]
    m_pin = pin.crba(pm, pd, q)
    assert np.allclose(np.triu(r.crba(model, data, q)), np.triu(m_pin), atol=1e-9)
    assert np.allclose(r.rnea(model, data, q, v, x), pin.rnea(pm, pd, q, v, x), atol=1e-9)
    assert np.allclose(r.aba(model, data, q, v, x), pin.aba(pm, pd, q, v, x), atol=1e-9)

    cases = [
        ("mass_matrix(q)", "crba", lambda: [r.crba(model, data, q) for q, _, _ in states],
         lambda: [pin.crba(pm, pd, q) for q, _, _ in states]),
        ("rnea(q, v, a)", "rnea", lambda: [r.rnea(model, data, q, v, a) for q, v, a in states],
         lambda: [pin.rnea(pm, pd, q, v, a) for q, v, a in states]),
        ("aba(q, v, tau)", "aba", lambda: [r.aba(model, data, q, v, t) for q, v, t in states],
         lambda: [pin.aba(pm, pd, q, v, t) for q, v, t in states]),
        ("M⁻¹(q)", "computeMinverse", lambda: [r.minv(model, data, q) for q, _, _ in states],
         lambda: [pin.computeMinverse(pm, pd, q) for q, _, _ in states]),
        ("g(q)", "computeGeneralizedGravity", lambda: [r.generalized_gravity(model, data, q) for q, _, _ in states],
         lambda: [pin.computeGeneralizedGravity(pm, pd, q) for q, _, _ in states]),
    ]
    per_batch = max(1, a.number // len(states))
    rows = []
    for name, pin_name, ours, theirs in cases:
        t_ours, t_pin = [], []
        for _ in range(a.repeat):
            t_ours.append(timeit.timeit(ours, number=per_batch) / (per_batch * len(states)))
            t_pin.append(timeit.timeit(theirs, number=per_batch) / (per_batch * len(states)))
        o, p = 1e9 * min(t_ours), 1e9 * min(t_pin)
        rows.append((name, pin_name, p, o, o / p))
    table = [
        "| call (iiwa7) | Pinocchio (Python) | Pinocchio [ns] | redundancy [ns] | ratio |",
        "|---|---|---|---|---|",
    ] + [f"| `{n}` | `pin.{pn}` | {p:.0f} | {o:.0f} | **{x:.2f}** |" for n, pn, p, o, x in rows]
    text = "\n".join(table)
    print(text)
    if a.write:
        bench = ROOT / "BENCHMARKS.md"
        body = bench.read_text()
        section = (
            "## Python call overhead against Pinocchio's binding — issue 10\n\n"
            f"`python python/bench/pinocchio_overhead.py --write` (Pinocchio {pin.__version__}, NumPy "
            f"{np.__version__}, Python {platform.python_version()}, redundancy {r.__version__} built by "
            "`pip install ./python`): time per call from Python including the argument checks and the "
            f"new result array, best of {a.repeat} interleaved batches of {per_batch * len(states)} calls "
            "over 64 random states. The goal: at most Pinocchio's time per call. Both sides pay Python's "
            "call, the conversion of q (ours: checked for dtype, shape, contiguity and finiteness, then "
            "copied into the preallocated `Data`) and a new result array; the algorithms alone are in the "
            "sections above (criterion, e.g. our CRBA 321 ns). Ours returns the full M and M⁻¹, "
            "Pinocchio's binding the upper triangle.\n\n" + text + "\n"
        )
        pattern = re.compile(r"## Python call overhead against Pinocchio's binding — issue 10\n.*?(?=\n## |\Z)", re.S)
        body = pattern.sub(section.rstrip("\n") + "\n", body) if pattern.search(body) else body.replace("## Machine", section + "\n## Machine")
        bench.write_text(body)


if __name__ == "__main__":
    main()
