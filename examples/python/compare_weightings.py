# %% [markdown]
# # Superposition against nullspace projection on a URDF arm
#
# Loads the Panda-like example arm from its URDF, looks at its dynamics at the rest pose, runs
# the same 13 s circle in free space with the joint spring superposed (W = 0) and projected
# (W = I, W = M), and plots the tool's deviation from the target and the joint level's conflict
# power. Run it as a script (`python examples/python/compare_weightings.py`) or cell by cell
# (`# %%`) in VS Code / Jupyter. Needs `pip install "./python[test]"` (matplotlib, pandas).

# %%
import os
import tomllib
from pathlib import Path

import matplotlib

if "MPLBACKEND" not in os.environ and not os.environ.get("DISPLAY"):
    matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import redundancy as r

HERE = Path(__file__).resolve().parent if "__file__" in globals() else Path("examples/python").resolve()
ARM = HERE.parent / "panda"
OUT = Path(os.environ.get("REDUNDANCY_EXAMPLE_OUT", "out/python-example"))
OUT.mkdir(parents=True, exist_ok=True)

# %% The model: joints, mass matrix and task inertia at the rest pose
model = r.Model.from_urdf(ARM / "panda.urdf")
data = model.create_data()
q0 = np.radians([0.0, -45.0, 0.0, -135.0, 0.0, 90.0, 45.0])
M = r.crba(model, data, q0)
J = r.frame_jacobian(model, data, q0, "panda_link8")
print(model)
print("M(q0) eigenvalues [kg m²]:", np.round(np.linalg.eigvalsh(M), 4))
print("translational task inertia [kg]:", np.round(np.linalg.eigvalsh(r.task_inertia(model, data, q0, "panda_link8", "translation")), 3))

# %% One trial config (the commented example next to the URDF), three weighting matrices
config = tomllib.loads((ARM / "panda.toml").read_text())
config["robot"]["model"] = str(ARM / config["robot"]["model"])
results = {}
for w in ["0", "I", "M"]:
    config["controller"]["projector"]["weighting"] = w
    results[w] = r.run_trial(config)
    s = results[w].summary
    print(f"W = {w}: task RMSE {1e3 * s['task_rmse_m']:.2f} mm, conflict energy {s['conflict_energy_j']:.4f} J")

# %% Plot: tool deviation from the target, and the conflict power
fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
labels = {"0": "superposition (W = 0)", "I": "projection, W = I", "M": "projection, W = M"}
for w, res in results.items():
    df = res.dataframe()
    err = np.linalg.norm(df[["target_x_m", "target_y_m", "target_z_m"]].to_numpy() - df[["frame_x_m", "frame_y_m", "frame_z_m"]].to_numpy(), axis=1)
    ax1.plot(df["t_s"], 1e3 * err, label=labels[w])
    ax2.plot(df["t_s"], df["conflict_power_w"], label=labels[w])
ax1.set_ylabel("|x0 − x| [mm]")
ax1.set_title("Panda-like arm, 0.1 m circle in 13 s, free space")
ax1.legend()
ax2.set_ylabel("conflict power P_conf [W]")
ax2.set_xlabel("t [s]")
fig.tight_layout()
fig.savefig(OUT / "compare_weightings.png", dpi=120)
print("wrote", OUT / "compare_weightings.png")

# %% What the example shows (checked, so the example cannot silently go stale)
rmse = {w: res.summary["task_rmse_m"] for w, res in results.items()}
assert rmse["I"] < rmse["0"] and rmse["M"] < rmse["0"], rmse
assert results["M"].summary["conflict_energy_j"] < 1e-6
