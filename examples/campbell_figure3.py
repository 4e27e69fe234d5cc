"""The paper's figure 3, the clamped perpendicular gyroscope's Campbell diagram, for both
Z-beam lengths the paper studies (L = 0.5 m and L = 0.1 m), each with an inset on the avoided
crossing of branches 2 and 3.

    python3 examples/campbell_figure3.py --out figure3.png
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import perpgyro  # noqa: E402
import perpgyro.plot  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", default="figure3.png", help="the figure (PNG, SVG or PDF)")
parser.add_argument("--omax", type=float, default=1600, help="last Omega [rad/s]")
args = parser.parse_args()

fig, axes = plt.subplots(2, 2, figsize=(12, 7.5), height_ratios=[2, 1], constrained_layout=True)
for column, L in enumerate((0.5, 0.1)):
    ax, zoom = axes[0, column], axes[1, column]
    s = perpgyro.sweep(perpgyro.grid(0, args.omax, args.omax / 1600), L=L)
    top = np.nanmax(s.omega[:, :5])
    # omega_6 of the short beam lies far above the others: the axis shows the five below it
    omega_range = (0, 1.1 * top) if s.omega[:, 5].min() > 2 * top else None
    perpgyro.plot.campbell(s, ax, omega_range=omega_range)
    ax.legend(loc="upper left", fontsize="small", ncols=2)
    if omega_range:
        ax.text(0.98, 0.96, f"$\\omega_6$ from {s.omega[0, 5]:.5g} to {s.omega[-1, 5]:.5g} "
                "rad/s: above the axis", transform=ax.transAxes, ha="right", va="top",
                fontsize="small")
    # the avoided crossing: where branches 2 and 3 come closest, resolved on a fine grid
    fine = perpgyro.sweep(perpgyro.grid(0, 200, 0.01), L=L)
    gap = fine.omega[:, 2] - fine.omega[:, 1]
    i = int(np.nanargmin(gap))
    W = fine.Omega[i]
    window = np.abs(fine.Omega - W) < 25
    for k in (1, 2):
        zoom.plot(fine.Omega[window], fine.omega[window, k], lw=1.5, color=f"C{k}",
                  label=f"$\\omega_{k + 1}$")
    zoom.plot([W, W], fine.omega[i, 1:3], color="k", lw=0.8)  # the smallest gap
    zoom.set_title(f"avoided crossing of branches 2 and 3: gap {gap[i]:.3g} rad/s at "
                   f"$\\Omega$ = {W:.4g} rad/s", fontsize="medium")
    zoom.set_xlabel(r"gyricity $\Omega$ [rad/s]")
    zoom.set_ylabel(r"$\omega$ [rad/s]")
    zoom.legend(loc="upper left", fontsize="small")
    zoom.grid(True, lw=0.3, alpha=0.5)
    print(f"L = {L} m: branches 2 and 3 closest at Omega = {W:.6g} rad/s, gap {gap[i]:.6g} rad/s")
fig.savefig(args.out, dpi=110)
print(f"wrote {args.out}")
