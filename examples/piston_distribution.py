#!/usr/bin/env python3
"""The piston's height distribution P(ell), ell = (Z - L)/sigma_Z, for three piston masses
against the unit Gaussian (the research's Fig. 2): heavier pistons come closer to it.

    PYTHONPATH=build/python python3 examples/piston_distribution.py [--quick] [--out FILE.png]
"""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import vibropiston as vp  # noqa: E402
from example_args import arguments  # noqa: E402  (beside this script)

args = arguments(__doc__, "piston_distribution.png", "short runs (seconds, rough histograms)")

lengths = dict(transient=300, duration=3000, trajectories=2) if args.quick else dict(duration=50000)
fig, ax = plt.subplots(figsize=(6, 4.2))
for mass_ratio in (30, 75, 150):
    result = vp.run(vp.scene(mass_ratio=mass_ratio, **lengths), threads=args.threads, progress=not args.quick)
    h = result.hist_ell
    ax.errorbar(h["ell"], h["p"], yerr=h["p_error"], fmt="o", ms=3, capsize=2, label="M/m = %g" % mass_ratio)
    print("M/m = %g: <ell^3> = %.3f +- %.3f" % (mass_ratio, result["piston"]["ell3"]["value"],
                                                result["piston"]["ell3"]["error"] or float("nan")))
ax.plot(h["ell"], h["gaussian"], "k-", lw=1, label="unit Gaussian")
ax.set_xlabel(r"$\ell = (Z - L)/\sigma_Z$")
ax.set_ylabel(r"$P(\ell)$")
ax.set_yscale("log")
ax.set_ylim(1e-4, 1)
ax.legend(frameon=False)
fig.tight_layout()
fig.savefig(args.out, dpi=120)
print("wrote", args.out)
