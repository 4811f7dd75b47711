#!/usr/bin/env python3
"""The oracle of tests/unit/test_stats_robust.cpp: inputs, and the values scipy and numpy (and, for
the t quantile, mpmath) give for them.

Run once, from the repository root, and commit its output (the C++ test reads the file, not Python):
    python3 tests/data/stats/make_oracle.py > tests/data/stats/oracle.json
Needs numpy, scipy and mpmath (Debian 12: apt-get install python3-numpy python3-scipy
python3-mpmath); this file was made with numpy 1.24.2, scipy 1.10.1 and mpmath 1.2.1. JSON numbers
are written by Python's repr, the shortest text that reads back as the same double, so the C++
side sees exactly the inputs used here.
"""
import json

import mpmath
import numpy as np
import scipy
import scipy.stats

rng = np.random.default_rng(20211010)  # any fixed seed: the values are stored, not regenerated


def floats(a):
    return [float(v) for v in a]


# Inputs: hand-picked lists (ties, negatives, tiny n) and random ones of many sizes, since the IQM's
# cut floor(n / 4) changes with n mod 4.
lists = [
    [3.0],
    [2.0, -1.0],
    [5.0, 1.0, 3.0],
    [4.0, 1.0, 3.0, 2.0],
    [10.0, 1.0, 2.0, 3.0, 4.0],
    [1.0, 1.0, 1.0, 2.0, 2.0, 9.0, -7.0],
    [0.1, 0.1, 0.1, 0.1],
    [1e9 + 1, 1e9 + 2, 1e9 + 3, 1e9 + 4, 1e9 + 5, 1e9 + 6],
]
for n in [6, 8, 9, 10, 11, 13, 16, 50]:
    lists.append(floats(rng.normal(1000.0, 300.0, size=n)))
lists.append(floats(rng.integers(0, 5, size=20)))  # many ties

qs = [0.0, 2.5, 5.0, 25.0, 1.0 / 3.0 * 100.0, 50.0, 75.0, 95.0, 97.5, 100.0]

oracle = {
    "generator": "tests/data/stats/make_oracle.py",
    "numpy": np.__version__,
    "scipy": scipy.__version__,
    "mpmath": mpmath.__version__,
    "trim_mean": [{"x": x, "expected": float(scipy.stats.trim_mean(x, 0.25))} for x in lists],
    "percentile": [{"x": x, "q": qs, "expected": floats(np.percentile(x, qs))} for x in lists],
    "std": [{"x": x, "ddof": d, "expected": float(np.std(x, ddof=d))}
            for x in lists for d in (0, 1) if len(x) > d],
}

# Probability of improvement: per task the Mann-Whitney U of x over y (scipy returns x's U) / (n m),
# then the mean over tasks. Tasks of different seed counts, ties across x and y, and a task where
# x and y are the same list.
def poi_case(x, y):
    per_task = [float(scipy.stats.mannwhitneyu(a, b, method="asymptotic").statistic) / (len(a) * len(b))
                for a, b in zip(x, y)]
    return {"x": x, "y": y, "per_task": per_task, "expected": float(np.mean(per_task))}


poi = [
    poi_case([[1.0, 2.0, 3.0]], [[2.0, 2.0]]),
    poi_case([[5.0]], [[4.0]]),
    poi_case([[1.0, 2.0], [7.0, 7.0, 7.0]], [[1.0, 2.0], [7.0, 8.0]]),
]
for tasks, n, m in [(3, 5, 5), (6, 10, 7), (2, 4, 12)]:
    x = [floats(rng.normal(1.0, 1.0, size=n)) for _ in range(tasks)]
    y = [floats(rng.normal(0.5, 1.0, size=m)) for _ in range(tasks)]
    poi.append(poi_case(x, y))
ties_x = [floats(rng.integers(0, 4, size=9)) for _ in range(4)]
ties_y = [floats(rng.integers(0, 4, size=6)) for _ in range(4)]
poi.append(poi_case(ties_x, ties_y))
oracle["probability_of_improvement"] = poi

# Performance profiles: numpy.mean(scores > tau), taus on, between and beyond the scores.
profile = []
for scores in [lists[5], lists[10], lists[-1]]:
    taus = sorted(set(scores[:4])) + [min(scores) - 1.0, max(scores), max(scores) + 1.0, float(np.median(scores))]
    profile.append({"scores": scores, "taus": taus,
                    "expected": [float(np.mean(np.asarray(scores) > t)) for t in taus]})
oracle["performance_profile"] = profile

# The t interval of a mean, mean -/+ t sem with the standard error of ddof 1 (scipy.stats.sem). Not
# scipy.stats.t.interval: scipy 1.10's t quantile (cephes' stdtrit) is off by up to about 1e-9
# relative (df 2, p 0.975: 4.302652729911275, where the closed form (2p - 1) / sqrt(2p(1 - p)) gives
# 4.302652729749464), so the quantile is solved here with mpmath at 40 digits from the t
# distribution function, 1 - I_{df / (df + t^2)}(df / 2, 1 / 2) / 2 for t > 0 (I: the regularized
# incomplete beta function), started from scipy's value.
mpmath.mp.dps = 40


def t_quantile(p, df):
    cdf = lambda t: 1 - mpmath.betainc(mpmath.mpf(df) / 2, mpmath.mpf(1) / 2, 0, df / (df + t * t), regularized=True) / 2
    return float(mpmath.findroot(lambda t: cdf(t) - mpmath.mpf(p), mpmath.mpf(scipy.stats.t.ppf(p, df))))


t_cases = []
for x in lists:
    if len(x) < 2 or len(set(x)) == 1:
        continue
    for c in (0.9, 0.95):
        m, half = float(np.mean(x)), t_quantile((1 + c) / 2, len(x) - 1) * float(scipy.stats.sem(x))
        t_cases.append({"x": x, "confidence": c, "expected": [m, m - half, m + half]})
oracle["t_interval"] = t_cases

# Table 1's per-seed number: numpy.std(returns[-k:], ddof), k smaller and larger than the list.
per_seed = []
for k in (3, 10, 100):
    for d in (0, 1):
        seeds = [lists[9], lists[12], lists[15]]
        stds = [float(np.std(np.asarray(r)[-k:], ddof=d)) for r in seeds]
        per_seed.append({"returns_per_seed": seeds, "last_k": k, "ddof": d, "per_seed": stds,
                         "max": max(stds)})
oracle["per_seed_std"] = per_seed

# Drops after first reaching a threshold, counted with numpy: the first index at or above it, then
# the number of later values below it.
drops = []
for x, thr in [(lists[12], 1000.0), (lists[15], 1100.0), (lists[-1], 3.0), (lists[-1], 99.0)]:
    a = np.asarray(x)
    reached = np.flatnonzero(a >= thr)
    count = 0 if reached.size == 0 else int(np.sum(a[reached[0] + 1:] < thr))
    drops.append({"x": x, "threshold": thr, "expected": count})
oracle["count_drops_after_reaching"] = drops

print(json.dumps(oracle, indent=1))
