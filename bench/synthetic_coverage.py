#!/usr/bin/env python3
"""Do the claims' total errors cover the truth? (issue 37, deliverable 2)

Synthetic sweeps of fig8 and fig10's settle grid (M/m 10-400, nine masses, one group) are
drawn from laws L*(M/m) that neither estimator can represent exactly, with the settle
profile's errors (L* 0.076%, sigma* and T_P* 0.6-1.2% as measured at alpha 0.95) as Gaussian
noise, and analyzed by `vibropiston analyze` exactly as real sweeps are. For kappa's exponent
over the grid, each mass's T_eff and the plateau b (M/m >= 60), by both derivatives, it counts
how often the truth lies within 1 and 2 total errors (statistical and systematic) of the
estimate, and within 2 statistical errors alone (what the systematic error adds).

The laws (sigma* is set so that T_eff* = b T_P* exactly, b = 0.6, T_P* = 0.3):
  drift:     kappa with the exponent drift of the settle data: ln kappa a parabola in ln(M/m)
             fitted to fig10's model-free kappa at alpha 0.95 (local exponent -0.55 to -0.80);
  psi:       the equilibrium column's shape, L* = A [psi(N + 1 + M/m) - psi(M/m)], N = 420;
  corrected: the research's law with two corrections, A ln(1 + B m/M) (1 + C m/M + D (m/M)^2).

Usage: python3 bench/synthetic_coverage.py [SWEEPS_PER_LAW (200)] [--bin build/app/vibropiston]
Writes bench/results/synthetic_coverage.txt (and .csv: one row per sweep and quantity).
"""
import argparse
import json
import math
import os
import random
import subprocess
import sys
import tempfile

from equilibrium_coverage import digamma  # (bench/, beside this script)

MASSES = [10, 15, 24, 36, 60, 90, 150, 240, 400]
# the settle profile's relative errors at alpha 0.95 (bench/results/settle/fig10_kappa)
L_REL = 0.00076
SIGMA_REL = {10: 0.0061, 15: 0.0059, 24: 0.0063, 36: 0.0070, 60: 0.0080, 90: 0.0085, 150: 0.0105, 240: 0.0110, 400: 0.0123}
TP_STAR, B_TRUE, PLATEAU_FROM = 0.3, 0.6, 60
UNIT = 1600.0  # v_W = 40, g0 = 1, m = 1: lengths and temperatures in units of 1600


def drift_law(settle_analysis):
    """ln kappa = a + s x + c x^2 (x = ln mu) through fig10's model-free kappa at alpha 0.95;
    L* = L0 exp(-integral kappa dmu), with L0 the data's L* at M/m 60."""
    fig = settle_analysis["fig10"]
    xs, ys = [], []
    for mu in MASSES:
        k = fig[f"alpha=0.95_mass_ratio={mu}"]["kappa"]["model_free"]["value"]
        xs.append(math.log(mu))
        ys.append(math.log(k))
    # least squares parabola
    n = len(xs)
    s = [sum(x ** p for x in xs) for p in range(5)]
    t = [sum(y * x ** p for x, y in zip(xs, ys)) for p in range(3)]
    m = [[s[i + j] for j in range(3)] for i in range(3)]
    coef = solve3(m, t)
    kappa = lambda mu: math.exp(coef[0] + coef[1] * math.log(mu) + coef[2] * math.log(mu) ** 2)
    L0 = 4.8  # about the data's L* at M/m 60

    def integral(mu):  # of kappa from 60 to mu, by Simpson's rule in ln mu
        a, b, steps = math.log(60), math.log(mu), 2000
        h = (b - a) / steps
        total = 0.0
        for i in range(steps + 1):
            x = a + i * h
            w = 1 if i in (0, steps) else (4 if i % 2 else 2)
            total += w * kappa(math.exp(x)) * math.exp(x)
        return total * h / 3

    L = lambda mu: L0 * math.exp(-integral(mu))
    return L, lambda mu: -kappa(mu) * L(mu), kappa


def solve3(m, t):
    import copy
    a = copy.deepcopy(m)
    b = list(t)
    for i in range(3):
        p = max(range(i, 3), key=lambda r: abs(a[r][i]))
        a[i], a[p], b[i], b[p] = a[p], a[i], b[p], b[i]
        for r in range(i + 1, 3):
            f = a[r][i] / a[i][i]
            for c in range(i, 3):
                a[r][c] -= f * a[i][c]
            b[r] -= f * b[i]
    x = [0.0] * 3
    for i in reversed(range(3)):
        x[i] = (b[i] - sum(a[i][c] * x[c] for c in range(i + 1, 3))) / a[i][i]
    return x


def psi_law():
    N, A = 420, 0.75
    L = lambda mu: A * (digamma(N + 1 + mu) - digamma(mu))
    h = 1e-4
    slope = lambda mu: (L(mu * (1 + h)) - L(mu * (1 - h))) / (2 * h * mu)
    return L, slope, lambda mu: -slope(mu) / L(mu)


def corrected_law():
    A, B, C, D = 0.5, 400.0, 6.0, -40.0
    L = lambda mu: A * math.log(1 + B / mu) * (1 + C / mu + D / mu ** 2)
    h = 1e-5
    slope = lambda mu: (L(mu * (1 + h)) - L(mu * (1 - h))) / (2 * h * mu)
    return L, slope, lambda mu: -slope(mu) / L(mu)


def true_exponent(kappa):
    xs = [math.log(mu) for mu in MASSES]
    ys = [math.log(kappa(mu)) for mu in MASSES]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


def write_sweep(root, figure, L, slope, rng):
    os.makedirs(os.path.join(root, "points"))
    points = []
    for mu in MASSES:
        name = f"mass_ratio={mu}"
        points.append({"name": name, "params": {"mass_ratio": str(mu)}})
        sigma = math.sqrt(B_TRUE * TP_STAR * -slope(mu))
        Lv = L(mu) * (1 + L_REL * rng.gauss(0, 1))
        sv = sigma * (1 + SIGMA_REL[mu] * rng.gauss(0, 1))
        tv = TP_STAR * (1 + SIGMA_REL[mu] * rng.gauss(0, 1))
        summary = {
            "params": {"mass": 1.0, "gravity": 1.0, "v_wall": 40.0, "wall": "sawtooth", "alpha": 0.95,
                       "alpha_p": 0.99, "mass_ratio": mu, "wall_temperature": 1.0, "n": 420, "width": 70,
                       "diameter": 1.0},
            "piston": {"L": {"value": Lv * UNIT, "error": L_REL * L(mu) * UNIT},
                       "sigma": {"value": sv * UNIT, "error": SIGMA_REL[mu] * sigma * UNIT},
                       "T_P": {"value": tv * UNIT, "error": SIGMA_REL[mu] * TP_STAR * UNIT}},
            "gas": {"max_packing_fraction": 0.001},
            "errors": {"blocks": 400},
        }
        os.makedirs(os.path.join(root, "points", name))
        with open(os.path.join(root, "points", name, "summary.json"), "w") as f:
            json.dump(summary, f)
    plan = {"plan": f"synthetic_fig{figure}", "figure": figure, "profile": "settle", "title": "synthetic",
            "max_packing_fraction": 0.01, "analysis": {"law": "log", "plateau_mass_ratio": PLATEAU_FROM},
            "grid": {"mass_ratio": [str(m) for m in MASSES]}, "points": points}
    with open(os.path.join(root, "plan.json"), "w") as f:
        json.dump(plan, f)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("sweeps", nargs="?", type=int, default=200)
    ap.add_argument("--bin", default=os.environ.get("VIBROPISTON", "build/app/vibropiston"))
    ap.add_argument("--settle-analysis", default="bench/results/settle_report/analysis.json")
    args = ap.parse_args()
    settle = json.load(open(args.settle_analysis))
    laws = {"drift": drift_law(settle), "psi": psi_law(), "corrected": corrected_law()}
    rows, lines = [], []
    for law, (L, slope, kappa) in laws.items():
        truth_exponent = true_exponent(kappa)
        counts = {}
        for seed in range(args.sweeps):
            rng = random.Random(f"{law}-{seed}")
            with tempfile.TemporaryDirectory() as tmp:
                write_sweep(os.path.join(tmp, "s8"), "8", L, slope, rng)
                # the same draws for both figures: fig10 analyzes the same points
                rng = random.Random(f"{law}-{seed}")
                write_sweep(os.path.join(tmp, "s10"), "10", L, slope, rng)
                subprocess.run([args.bin, "analyze", os.path.join(tmp, "s8"), os.path.join(tmp, "s10"), "--out",
                                os.path.join(tmp, "r"), "--no-plots", "--quiet"], check=True,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                a = json.load(open(os.path.join(tmp, "r", "analysis.json")))
            estimates = []
            for method in ("fit", "model_free"):
                estimates.append(("kappa exponent", method, a["fig10"]["kappa_slopes"][0]["slope"][method], truth_exponent))
                for mu in MASSES:
                    estimates.append(("T_eff*", method, a["fig8"][f"mass_ratio={mu}"]["Teff_star"][method], B_TRUE * TP_STAR))
                th = [t for t in a["fig8"]["trends"][0]["thresholds"] if t["from_mass_ratio"] == PLATEAU_FROM][0]
                estimates.append(("b (M/m >= 60)", method, th["plateau"][method], B_TRUE))
            for quantity, method, e, truth in estimates:
                key = (quantity, method)
                c = counts.setdefault(key, {"n": 0, "total1": 0, "total2": 0, "stat2": 0, "unknown": 0})
                c["n"] += 1
                if e["total"] is None:
                    c["unknown"] += 1
                    continue
                dev = abs(e["value"] - truth)
                c["total1"] += dev <= e["total"]
                c["total2"] += dev <= 2 * e["total"]
                c["stat2"] += dev <= 2 * e["error"]
                rows.append(f"{law},{seed},{quantity},{method},{e['value']!r},{e['error']!r},{e['systematic']!r},{truth!r}")
            if (seed + 1) % 50 == 0:
                print(f"{law}: {seed + 1} of {args.sweeps} sweeps", file=sys.stderr)
        for (quantity, method), c in counts.items():
            known = c["n"] - c["unknown"]
            lines.append(f"| {law} | {quantity} | {method} | {c['n']} | {c['unknown']} | "
                         f"{c['total1'] / known:.3f} | {c['total2'] / known:.3f} | {c['stat2'] / known:.3f} |")
        lines.append(f"| {law} | (true exponent over the grid: {truth_exponent:.4f}) | | | | | | |")
    with open("bench/results/synthetic_coverage.csv", "w") as f:
        f.write("law,seed,quantity,method,value,error,systematic,truth\n" + "\n".join(rows) + "\n")
    text = ("# Synthetic coverage of the claims' total errors (bench/synthetic_coverage.py, "
            f"{args.sweeps} sweeps per law)\n\n"
            "Fraction of estimates whose truth lies within 1 and 2 total errors (statistical and\n"
            "systematic), and within 2 statistical errors alone; `unknown`: estimates whose\n"
            "systematic error could not be estimated (counted nowhere else). T_eff* pools the nine\n"
            "masses of each sweep.\n\n"
            "| law | quantity | derivative | estimates | unknown | within 1 total | within 2 total | within 2 stat |\n"
            "|---|---|---|---|---|---|---|---|\n" + "\n".join(lines) + "\n")
    with open("bench/results/synthetic_coverage.txt", "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
