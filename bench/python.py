"""The Python package's figures (issue targets: a call adds <= 10 % to the C++ sweep at 10^5
points; a local study of 10^4 sets x 100 Omega in <= 1 s on 2 cores; one of 10^6 sets x 64
Omega in <= 30 s), in one run.
Usage: PYTHONPATH=BUILD/python python3 bench/python.py BUILD [RUNS]"""

import statistics
import subprocess
import sys
import time

import numpy as np

import perpgyro

def main():
    build = sys.argv[1]
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 7


    def median_time(f):
        times = []
        for _ in range(runs):
            t = time.perf_counter()
            f()
            times.append(time.perf_counter() - t)
        return statistics.median(times)


    n = 100000
    grid = perpgyro.grid(0, 1600, 1600 / (n - 1))
    assert len(grid) == n
    print(f"sweep of {n} points, median of {runs}; study of 10^4 sets x 100 Omega")
    for threads in (1, 2):
        cpp = float(subprocess.run([f"{build}/bench/sweep_baseline", str(n), str(threads), str(runs)],
                                   check=True, capture_output=True, text=True).stdout)
        py = median_time(lambda: perpgyro.sweep(grid, threads=threads))
        print(f"  threads {threads}: C++ {cpp * 1e3:.1f} ms, Python {py * 1e3:.1f} ms, "
              f"Python / C++ {py / cpp:.3f}")

    rng = np.random.default_rng(1)
    sets = {"ax": 0.02 * rng.uniform(0.99, 1.01, 10000), "L": 0.5 * rng.uniform(0.99, 1.01, 10000)}
    omega = perpgyro.grid(0, 1584, 16)
    assert len(omega) == 100
    for threads in (1, 2):
        t = median_time(lambda: perpgyro.study(sets, omega, threads=threads))
        print(f"  study, local, threads {threads}: {t:.3f} s ({t / 1e6 * 1e9:.0f} ns per set-point)")
    # the scale: 10^6 sets x 64 Omega on 2 threads, timed once (about 4 GB of results)
    big = {"ax": 0.02 * rng.uniform(0.99, 1.01, 1000000),
           "L": 0.5 * rng.uniform(0.99, 1.01, 1000000)}
    omega64 = perpgyro.grid(0, 1575, 25)
    assert len(omega64) == 64
    t = time.perf_counter()
    result = perpgyro.study(big, omega64, threads=2)
    t = time.perf_counter() - t
    del result
    print(f"  study of 10^6 sets x 64 Omega, local, threads 2, once: {t:.1f} s")
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        return
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        perpgyro.study({"L": [0.5, 0.4]}, omega, client=client)  # workers warm, package imported
        t = median_time(lambda: perpgyro.study(sets, omega, client=client, chunk=1000))
        print(f"  study, Dask LocalCluster of 2 processes, chunks of 1000: {t:.3f} s")


# the guard: the local cluster starts its workers by re-importing this script
if __name__ == "__main__":
    main()
