#!/usr/bin/env python3
"""Do the error bars cover? (issue 37, deliverable 4.) Reads the finished points of
bench/plans/equilibrium_coverage.toml's sweep (the exact thermal-wall equilibrium, 20 seeds per
mass) and compares every estimate that has an exact value with its own error bar:

  L        (T_w/(m g0)) [psi(N + 1 + M/m) - psi(M/m)] + d + N B2/W (B2 = pi d^2/2; first order in density)
  sigma_Z  (T_w/(m g0)) sqrt(psi1(M/m) - psi1(N + 1 + M/m))          (point particles)
  T_P, T_L, T_L_x, T_L_z   T_w
  wall force / weight      1

For each: the fraction of runs within 1 and 2 of their errors (a Gaussian: 0.683, 0.954), the
chi2 per degree of freedom of the deviations in errors, and the same with the error from the
scatter between each run's trajectories (`error_trajectories`), and the mean ratio of the two
errors. Writes a table to stdout and, with --out, a CSV.

  python3 bench/equilibrium_coverage.py [SWEEP_DIR (default bench/results/settle/equilibrium_coverage)] [--out CSV]
"""
import argparse
import glob
import json
import math
import os


def digamma(x):
    """psi(x) for x > 0: recurrence up to 6, then the asymptotic series."""
    r = 0.0
    while x < 6:
        r -= 1 / x
        x += 1
    f = 1 / (x * x)
    return r + math.log(x) - 0.5 / x - f * (1 / 12 - f * (1 / 120 - f * (1 / 252 - f * (1 / 240 - f / 132))))


def trigamma(x):
    """psi1(x) for x > 0: recurrence up to 6, then the asymptotic series."""
    r = 0.0
    while x < 6:
        r += 1 / (x * x)
        x += 1
    f = 1 / (x * x)
    return r + 1 / x + f / 2 + (1 / x) * f * (1 / 6 - f * (1 / 30 - f * (1 / 42 - f / 30)))


def exact_values(p):
    """Every estimate's exact value for a point's parameters (thermal wall, elastic)."""
    tw, m, g, n, w, d = p["wall_temperature"], p["mass"], p["gravity"], p["n"], p["width"], p["diameter"]
    mu = p["mass_ratio"]
    unit = tw / (m * g)
    b2 = math.pi * d * d / 2
    return {
        "piston.L": unit * (digamma(n + 1 + mu) - digamma(mu)) + d + n * b2 / w,
        "piston.sigma": unit * math.sqrt(trigamma(mu) - trigamma(n + 1 + mu)),
        "piston.T_P": tw,
        "gas.T_L": tw,
        "gas.T_L_x": tw,
        "gas.T_L_z": tw,
        "balance.wall_force_over_weight": 1.0,
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sweep", nargs="?", default="bench/results/settle/equilibrium_coverage")
    parser.add_argument("--out", help="a CSV of every point's deviations")
    args = parser.parse_args()
    points = []
    for path in sorted(glob.glob(os.path.join(args.sweep, "points", "*", "summary.json"))):
        s = json.load(open(path))
        if s.get("complete", True):
            points.append((os.path.basename(os.path.dirname(path)), s))
    if not points:
        raise SystemExit("equilibrium_coverage: no finished points in %s" % args.sweep)
    rows = []
    for name, s in points:
        for key, exact in exact_values(s["params"]).items():
            group, field = key.split(".")
            e = s[group][field]
            rows.append({"point": name, "mass_ratio": s["params"]["mass_ratio"], "estimate": key, "exact": exact,
                         "value": e["value"], "error": e["error"], "error_trajectories": e.get("error_trajectories"),
                         "deviation": (e["value"] - exact) / e["error"] if e["error"] else float("nan")})
    masses = sorted({r["mass_ratio"] for r in rows})
    print("Error bars against exact values: %d runs (%s), each of %s trajectories" %
          (len(points), ", ".join("M/m %g: %d" % (mu, sum(1 for _, s in points if s["params"]["mass_ratio"] == mu))
                                  for mu in masses), points[0][1]["params"]["trajectories"]))
    print("%-32s %6s %7s %7s %9s %9s %9s %8s" % ("estimate", "M/m", "within1", "within2", "chi2/dof",
                                                   "mean dev", "chi2 traj", "err/traj"))
    for key in exact_values(points[0][1]["params"]):
        for mu in masses + [None]:
            sel = [r for r in rows if r["estimate"] == key and (mu is None or r["mass_ratio"] == mu)]
            dev = [r["deviation"] for r in sel]
            k = len(dev)
            traj = [(r["value"] - r["exact"]) / r["error_trajectories"] for r in sel if r["error_trajectories"]]
            ratio = [r["error"] / r["error_trajectories"] for r in sel if r["error_trajectories"]]
            mean = sum(dev) / k
            print("%-32s %6s %7.2f %7.2f %9.2f %+9.2f %9.2f %8.2f" % (
                key, "all" if mu is None else "%g" % mu, sum(abs(x) <= 1 for x in dev) / k,
                sum(abs(x) <= 2 for x in dev) / k, sum(x * x for x in dev) / k, mean,
                sum(x * x for x in traj) / len(traj) if traj else float("nan"),
                sum(ratio) / len(ratio) if ratio else float("nan")))
    print("(a Gaussian: within1 0.68, within2 0.95, chi2/dof 1 +- %.2f for %d runs; mean dev 0 +- %.2f)" %
          (math.sqrt(2 / len(points)), len(points), 1 / math.sqrt(len(points))))
    if args.out:
        with open(args.out, "w") as f:
            f.write("point,mass_ratio,estimate,exact,value,error,error_trajectories,deviation\n")
            for r in rows:
                f.write("%s,%g,%s,%.17g,%.17g,%.17g,%s,%.17g\n" % (
                    r["point"], r["mass_ratio"], r["estimate"], r["exact"], r["value"], r["error"],
                    "" if r["error_trajectories"] is None else "%.17g" % r["error_trajectories"], r["deviation"]))


if __name__ == "__main__":
    main()
