#!/usr/bin/env python3
"""The independent derivative (issue 37, deliverable 3): dL*/dmu at four masses from independent
runs at mu (1 - delta), mu, mu (1 + delta) (bench/plans/derivative_check.toml, delta = 0.1, each
run to L* within 0.08%, v_W = 40 at every mass), against the model-free derivative of a fig10
sweep at alpha = 0.95 (its analysis.json, from `vibropiston analyze`).

Central difference: (L*(mu+) - L*(mu-)) / (mu+ - mu-), its error from the two runs' errors. Its
curvature bias, L''' (delta mu)^2 / 6, is bounded with the third derivative of the research's law
A ln(1 + B/mu) fitted to the fig10 sweep (any smooth law near the data gives the same order).
The model-free derivative is of L* measured at each point's own v_W = 40 (mu/60)^(1/2) (the
plan's dilution rule), which carries the excluded-volume shift (d + N B2/W) g0/v_W^2 = c/mu
(c = 0.3909 for N = 420, W = 70, d = 1): its derivative, -c/mu^2, is removed before comparing.

  python3 bench/derivative_check.py FIG10_SWEEP FIG10_ANALYSIS_JSON [--sweep DERIVATIVE_SWEEP]
"""
import argparse
import glob
import json
import math
import os


def points(sweep):
    out = {}
    for path in glob.glob(os.path.join(sweep, "points", "*", "summary.json")):
        s = json.load(open(path))
        if s.get("complete", True):
            out[s["params"]["mass_ratio"]] = (s["scaled"]["L_star"]["value"], s["scaled"]["L_star"]["error"])
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("fig10_sweep", help="a fig10 sweep at alpha 0.95 (its points' L*)")
    parser.add_argument("fig10_analysis", help="its analysis.json (vibropiston analyze)")
    parser.add_argument("--sweep", default="bench/results/settle/derivative_check")
    args = parser.parse_args()
    runs = points(args.sweep)
    fig10_points = points(args.fig10_sweep)
    fig10 = json.load(open(args.fig10_analysis))["fig10"]
    fit = fig10["fits"][0]
    A, B = fit["A"]["value"], fit["B"]["value"]

    def third_derivative(mu):
        """The third derivative of the law A ln(1 + B/mu), by differences of its closed form."""
        f = lambda x: A * math.log(1 + B / x)  # noqa: E731
        h = 1e-2 * mu
        return (f(mu + 2 * h) - 2 * f(mu + h) + 2 * f(mu - h) - f(mu - 2 * h)) / (2 * h**3)

    shift = 1 + 420 * math.pi / 2 / 70  # d + N B2/W, in d
    c = shift * 60 / 40**2  # fig10's shift of L* at each point's own v_W: c / mu
    print("dL*/dmu at alpha 0.95, alpha_P 0.99: independent runs at mu (1 -+ 0.1), v_W = 40, against the model-free")
    print("derivative of fig10's sweep (its shift's derivative -c/mu^2 removed); errors are one standard error;")
    print("dilute L* at mu from both (each shift removed) in the last columns")
    print("%6s %13s %9s %10s %13s %9s %9s %9s %10s %10s" % ("M/m", "independent", "stat", "curv.bias", "model-free",
                                                             "stat", "sys", "diff/tot", "L* runs", "L* fig10"))
    rows = []
    for mu in sorted(runs):
        lo = next((m for m in runs if abs(m - 0.9 * mu) < 1e-6 * mu), None)
        hi = next((m for m in runs if abs(m - 1.1 * mu) < 1e-6 * mu), None)
        key = "mass_ratio=%g" % mu
        if lo is None or hi is None or key not in fig10 or mu not in fig10_points:
            continue
        (l_lo, e_lo), (l_hi, e_hi) = runs[lo], runs[hi]
        d = (l_hi - l_lo) / (hi - lo)
        d_err = math.hypot(e_lo, e_hi) / (hi - lo)
        bias = third_derivative(mu) * (0.1 * mu) ** 2 / 6  # the central difference's leading error
        k = fig10[key]["kappa"]["model_free"]
        L_meas = fig10_points[mu][0]
        mf = -k["value"] * L_meas + c / mu**2
        mf_stat = k["error"] * L_meas
        mf_sys = k["systematic"] * L_meas if k.get("systematic") is not None else float("nan")
        total = math.sqrt(d_err**2 + bias**2 + mf_stat**2 + mf_sys**2)
        rows.append((mu, d, d_err, bias, mf, mf_stat, mf_sys, (d - mf) / total, runs[mu][0] - shift / 40**2,
                     L_meas - c / mu))
        print("%6g %13.6g %9.2g %10.2g %13.6g %9.2g %9.2g %+9.2f %10.5f %10.5f" % rows[-1])
    chi2 = sum(r[7] ** 2 for r in rows)
    print("chi2 of the differences in total errors: %.2f over %d (95%% limit %s)" % (
        chi2, len(rows), {1: 3.84, 2: 5.99, 3: 7.81, 4: 9.49}.get(len(rows), "?")))


if __name__ == "__main__":
    main()
