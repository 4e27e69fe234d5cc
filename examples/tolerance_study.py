"""A Monte-Carlo tolerance study: the X-beam's radius a_x and the Z-beam's length L each within
1 % of nominal (uniform), every set swept over Omega on a Dask cluster (perpgyro.study), and the
spread of each branch reported. Without --scheduler, a local cluster of --workers processes.

    python3 examples/tolerance_study.py --sets 10000 --workers 2
    python3 examples/tolerance_study.py --sets 1000000 --scheduler tcp://host:8786
"""

import argparse
import time

import numpy as np

import perpgyro

def main():
    from distributed import Client, LocalCluster

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sets", type=int, default=2000, help="parameter sets")
    parser.add_argument("--workers", type=int, default=2, help="local worker processes")
    parser.add_argument("--scheduler", help="address of a running Dask scheduler instead")
    parser.add_argument("--chunk", type=int, default=500, help="sets per task")
    parser.add_argument("--seed", type=int, default=2024)
    parser.add_argument("--out", help="also plot each branch's band to this file")
    args = parser.parse_args()


    rng = np.random.default_rng(args.seed)
    sets = {"ax": 0.02 * rng.uniform(0.99, 1.01, args.sets),
            "L": 0.5 * rng.uniform(0.99, 1.01, args.sets)}
    Omega = perpgyro.grid(0, 1600, 16)

    cluster = None if args.scheduler else LocalCluster(n_workers=args.workers, threads_per_worker=1,
                                                       processes=True, dashboard_address=None)
    with Client(args.scheduler or cluster) as client:
        t = time.perf_counter()
        st = perpgyro.study(sets, Omega, client=client, chunk=args.chunk)
        elapsed = time.perf_counter() - t
    if cluster:
        cluster.close()

    nominal = perpgyro.sweep(Omega)
    assert all(e is None for e in st.errors) and not np.isnan(st.omega).any()
    print(f"{len(st)} sets x {len(Omega)} Omega in {elapsed:.2f} s")
    print("branch  nominal omega(0)  spread at 0 (max-min)  rel. std at 0  rel. std at 1600")
    for k in range(6):
        at0, top = st.omega[:, 0, k], st.omega[:, -1, k]
        print(f"{k + 1:6d}  {nominal.omega[0, k]:16.6f}  {np.ptp(at0):21.6f}  "
              f"{np.std(at0) / nominal.omega[0, k]:13.3e}  {np.std(top) / nominal.omega[-1, k]:16.3e}")

    if args.out:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, (ax, rel) = plt.subplots(2, 1, figsize=(7, 7), height_ratios=[3, 2], sharex=True,
                                      constrained_layout=True)
        for k in range(6):
            lo, hi = np.percentile(st.omega[:, :, k], [0.5, 99.5], axis=0)
            ax.fill_between(Omega, lo, hi, color=f"C{k}", alpha=0.35, lw=0)
            ax.plot(Omega, nominal.omega[:, k], color=f"C{k}", lw=0.8)
            rel.plot(Omega, 100 * (hi - lo) / (2 * nominal.omega[:, k]), color=f"C{k}",
                     label=f"$\\omega_{k + 1}$")
        ax.set_ylabel(r"$\omega$ [rad/s]")
        ax.set_title(r"99 % bands of the branches, $a_x$ and $L$ each within 1 % "
                     f"({len(st)} sets)")
        rel.set_xlabel(r"gyricity $\Omega$ [rad/s]")
        rel.set_ylabel("band half-width [% of nominal]")
        rel.legend(fontsize="small", ncols=3)
        for a in (ax, rel):
            a.grid(True, lw=0.3, alpha=0.5)
        fig.savefig(args.out, dpi=110)
        print(f"wrote {args.out}")


# the guard: a local cluster starts its worker processes by re-importing this script
if __name__ == "__main__":
    main()
