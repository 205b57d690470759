#!/usr/bin/env python3
"""The piston's temperature against the gas's just below it, T_P/T_L, as the piston's mass
grows (the research's Fig. 5): equipartition (T_P/T_L = 1) fails in a driven granular gas, the
more so the more inelastic the gas. At alpha = 0.95 (the default scene) T_P/T_L stays within a few
percent of 1 at these masses; at alpha = 0.8 it is two to four times 1, and grows with M/m.

    PYTHONPATH=build/python python3 examples/temperature_ratio.py [--quick] [--out FILE.png]
"""
import matplotlib
import matplotlib.ticker

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import vibropiston as vp  # noqa: E402
from example_args import arguments  # noqa: E402  (beside this script)

args = arguments(__doc__, "temperature_ratio.png", "short runs (seconds, rough error bars)")

lengths = dict(transient=300, duration=3000, trajectories=2) if args.quick else dict(duration=50000)
mass_ratios = (15, 30, 60) if args.quick else (10, 15, 20, 30, 45, 60, 90, 120, 150)
fig, ax = plt.subplots(figsize=(6, 4.2))
for alpha in (0.95, 0.8):
    ratios, errors = [], []
    for mass_ratio in mass_ratios:
        scene = vp.scene(alpha=alpha, mass_ratio=mass_ratio, **lengths)
        gas = vp.run(scene, threads=args.threads, progress=not args.quick)["gas"]
        ratios.append(gas["T_P_over_T_L"]["value"])
        errors.append(gas["T_P_over_T_L"]["error"] or 0.0)
        print("alpha = %g, M/m = %g: T_P/T_L = %.3g +- %.2g" % (alpha, mass_ratio, ratios[-1], errors[-1]))
    ax.errorbar(mass_ratios, ratios, yerr=errors, fmt="o-", capsize=3, label="alpha = %g" % alpha)
ax.axhline(1, color="k", lw=0.8, ls="--", label="equipartition")
ax.set_xscale("log")
ax.set_xticks(mass_ratios)  # (a log axis over less than a decade: label every mass)
ax.xaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
ax.set_xlabel("M/m")
ax.set_ylabel(r"$T_P/T_L$")
ax.legend(frameon=False)
fig.tight_layout()
fig.savefig(args.out, dpi=120)
print("wrote", args.out)
