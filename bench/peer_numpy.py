#!/usr/bin/env python3
"""The route a Python user would write: numpy.linalg.eigvalsh on the stacked 12x12 Hermitian
linearisations of P(w) = K - w^2 M + i w Omega G, all Omega points at once.

Reads K (6 rows), the mass diagonal and I1 from stdin (as printed by bench's tip_stiffness),
times the batched solve over Omega = 0, 1, ..., N-1 and prints microseconds per Omega point.
"""
import sys
import time

import numpy as np


def linearisations(K, mass, I1, omegas):
    s = 1.0 / np.sqrt(mass)
    Kt = s[:, None] * K * s[None, :]
    w, V = np.linalg.eigh((Kt + Kt.T) / 2)
    S = (V * np.sqrt(w)) @ V.T                  # symmetric square root of M^-1/2 K M^-1/2
    G = np.zeros((6, 6))
    G[3, 4], G[4, 3] = I1, -I1
    Gt = s[:, None] * G * s[None, :]
    H = np.zeros((len(omegas), 12, 12), dtype=complex)
    H[:, :6, 6:] = S
    H[:, 6:, :6] = S
    H[:, 6:, 6:] = 1j * omegas[:, None, None] * Gt
    return H


def main():
    rows = [list(map(float, line.split())) for line in sys.stdin if line.strip()]
    K, mass, I1 = np.array(rows[:6]), np.array(rows[6]), rows[7][0]
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 100001
    omegas = np.arange(n, dtype=float)
    best = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        H = linearisations(K, mass, I1, omegas)
        ev = np.linalg.eigvalsh(H)[:, 6:]        # the six positive eigenfrequencies per point
        best = min(best, time.perf_counter() - t0)
    print(f"numpy {np.__version__}: {best / n * 1e6:.3f} us per Omega point "
          f"({n} points, best of 3); omega_1..6 at Omega = 400: {ev[400]}")


if __name__ == "__main__":
    main()
