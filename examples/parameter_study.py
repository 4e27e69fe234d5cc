"""A parameter study: the branches at rest and at the top of the sweep as the Z-beam's length
L goes from 0.1 to 1 m (perpgyro.map: one sweep per value), printed as a table.

    python3 examples/parameter_study.py --values 10 --out study.png
"""

import argparse

import numpy as np

import perpgyro

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--values", type=int, default=10, help="values of L")
parser.add_argument("--base", default="clamped", help="the X-beam's base")
parser.add_argument("--out", help="also plot omega_k(L) at Omega = 0 to this file")
args = parser.parse_args()

L = np.linspace(0.1, 1.0, args.values)
m = perpgyro.map("L", L, perpgyro.grid(0, 1600, 10), base=args.base)
print("L [m]  " + "  ".join(f"omega_{k}(0)" for k in range(1, 7)) + "  omega_6(1600)/1600")
for i, value in enumerate(L):
    row = m.omega[i]
    print(f"{value:5.3f}  " + "  ".join(f"{x:11.4f}" for x in row[0]) + f"  {row[-1, 5] / 1600:.6f}")
# the nutation branch's slope tends to I1/I0 = 0.5 whatever L; the rest falls as L grows
assert all(e is None for e in m.errors)

if args.out:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4), constrained_layout=True)
    for k in range(6):
        ax.semilogy(L, m.omega[:, 0, k], marker="o", ms=3, label=f"$\\omega_{k + 1}$")
    ax.set_xlabel("Z-beam length L [m]")
    ax.set_ylabel(r"$\omega$ at $\Omega = 0$ [rad/s]")
    ax.legend(fontsize="small")
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")
