#!/usr/bin/env python3
"""Reference statistics by statsmodels and scipy (pip install scipy statsmodels pandas).

Balanced two-way ANOVAs with replication (2×3×4 and 3×3×4, the paper's designs, plus one with a
strong interaction) by statsmodels' OLS + anova_lm (type II, equal to type I and III for
balanced data), and one-sample, Student and Welch two-sample t tests by scipy.stats. Writes
fixtures/stats/reference.json.

    python3 scripts/make_stats_fixtures.py
"""
import json
import os

import numpy as np
import pandas as pd
import scipy.stats as st
import statsmodels.api as sm
from statsmodels.formula.api import ols

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def anova(rng, a, b, n, effect):
    cells = [[list(rng.normal(effect * (i - j * 0.5) + 0.3 * i * j, 1.0, n)) for j in range(b)] for i in range(a)]
    rows = [{"A": i, "B": j, "y": y} for i in range(a) for j in range(b) for y in cells[i][j]]
    df = pd.DataFrame(rows)
    table = sm.stats.anova_lm(ols("y ~ C(A) * C(B)", data=df).fit(), typ=2)
    sse = float(table.loc["Residual", "sum_sq"])
    get = lambda k: {"ss": float(table.loc[k, "sum_sq"]), "df": int(table.loc[k, "df"]), "f": float(table.loc[k, "F"]), "p": float(table.loc[k, "PR(>F)"]),
                     "partial_eta_squared": float(table.loc[k, "sum_sq"]) / (float(table.loc[k, "sum_sq"]) + sse)}
    return {"cells": cells, "a": get("C(A)"), "b": get("C(B)"), "interaction": get("C(A):C(B)"),
            "ss_error": float(table.loc["Residual", "sum_sq"]), "df_error": int(table.loc["Residual", "df"])}


def ci(result):
    """scipy's 95 % confidence interval of the mean (one-sample: of x̄ itself, not x̄ − μ₀)."""
    c = result.confidence_interval(0.95)
    return [float(c.low), float(c.high)]


def main():
    rng = np.random.default_rng(2021)
    anovas = [anova(rng, 2, 3, 4, 0.8), anova(rng, 3, 3, 4, 0.3), anova(rng, 3, 3, 4, 0.0), anova(rng, 2, 3, 4, 3.0)]
    ttests = []
    for k in range(6):
        x = rng.normal(0.4 * k, 1.0 + 0.2 * k, 4 + k)
        y = rng.normal(0.0, 0.5 + k, 4 + 2 * k)
        one = st.ttest_1samp(x, 0.1)
        student = st.ttest_ind(x, y, equal_var=True)
        welch = st.ttest_ind(x, y, equal_var=False)
        ttests.append({
            "x": list(x), "y": list(y), "mu0": 0.1,
            "one_sample": {"t": float(one.statistic), "p": float(one.pvalue), "df": float(one.df), "ci95": ci(one)},
            "student": {"t": float(student.statistic), "p": float(student.pvalue), "df": float(student.df), "ci95": ci(student)},
            "welch": {"t": float(welch.statistic), "p": float(welch.pvalue), "df": float(welch.df), "ci95": ci(welch)},
        })
    os.makedirs(os.path.join(ROOT, "fixtures/stats"), exist_ok=True)
    import scipy, statsmodels
    with open(os.path.join(ROOT, "fixtures/stats/reference.json"), "w") as f:
        json.dump({"generator": f"scripts/make_stats_fixtures.py, scipy {scipy.__version__}, statsmodels {statsmodels.__version__}",
                   "anova": anovas, "ttests": ttests}, f, indent=1)


if __name__ == "__main__":
    main()
