#!/usr/bin/env python3
# Pairs two corners results (mslsim.corners/1) of the same seed and episodes played by two home
# teams: per strategy the four paired cells, Wilson intervals, the exact McNemar p and Newcombe's
# interval of the difference, as matches/statistics.cpp computes them within one run.
# Usage: tools/pair_results.py A.json B.json
import json, math, sys
def goals(path):
    return {(e["episode"], e["strategy"]): e["outcome"] == "goal" for e in json.load(open(path))["episode_results"]}
def wilson(k, n, z=1.96):
    p = k / n; d = 1 + z * z / n; c = p + z * z / (2 * n); h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return (c - h) / d, (c + h) / d
def mcnemar(b, c):  # exact two-sided
    n = b + c
    return 1.0 if n == 0 else min(1.0, 2 * sum(math.comb(n, i) for i in range(min(b, c) + 1)) / 2 ** n)
def newcombe(a, b, c, d):  # method 10 with the continuity-adjusted phi, as matches/statistics.cpp
    n = a + b + c + d; p1, p2 = (a + b) / n, (a + c) / n
    (l1, u1), (l2, u2) = wilson(a + b, n), wilson(a + c, n)
    m = (a + b) * (c + d) * (a + c) * (b + d); x = a * d - b * c
    x = x - n / 2 if x > n / 2 else min(x, 0); phi = x / math.sqrt(m) if m > 0 else 0
    dl1, du1, dl2, du2 = p1 - l1, u1 - p1, p2 - l2, u2 - p2; df = p1 - p2
    return (df - math.sqrt(max(0, dl1**2 - 2*phi*dl1*du2 + du2**2)), df + math.sqrt(max(0, dl2**2 - 2*phi*dl2*du1 + du1**2)))
A, B = goals(sys.argv[1]), goals(sys.argv[2])
for s in ("push", "handle", "auto"):
    keys = [k for k in A if k[1] == s and k in B]
    if not keys: continue
    n = len(keys); both = sum(A[k] and B[k] for k in keys); a_only = sum(A[k] and not B[k] for k in keys)
    b_only = sum(B[k] and not A[k] for k in keys); neither = n - both - a_only - b_only
    ka, kb = both + a_only, both + b_only; wa, wb = wilson(ka, n), wilson(kb, n); lo, hi = newcombe(both, a_only, b_only, neither)
    print(f"{s}: {ka} [{wa[0]:.3f}, {wa[1]:.3f}] vs {kb} [{wb[0]:.3f}, {wb[1]:.3f}] of {n}; A only {a_only}, B only {b_only}, "
          f"difference {100*(ka-kb)/n:.1f}% [{100*lo:.1f}, {100*hi:.1f}], exact McNemar p = {mcnemar(a_only, b_only):.4g}")
