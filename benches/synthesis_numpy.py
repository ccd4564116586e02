"""The N-mode synthesis's sweep over rotor speed in numpy/scipy, timed, on Tandem's matrices.

Reads the JSON of `tandem matrix --bending-modes N --format json` (M, K0 and K2 with
K(Omega) = K0 + Omega^2 K2, 5 + 3N coordinates) from the file given, and computes the coupled
frequencies at 400 rotor speeds over 0-40 rad/s two ways, as benches/campbell_numpy.py does:

  loop    : scipy.linalg.eigh(K, M) once per rotor speed
  batched : numpy.linalg.eigh on the stacked matrices L^-1 K L^-T (M = L L^T, once)

It prints the lowest frequencies at Omega = 30 (the same as `tandem modes --bending-modes N`)
and the median time of each. Run through benches/compare.sh.
"""

import json
import statistics
import sys
import timeit

import numpy as np
import scipy.linalg


def main():
    with open(sys.argv[1]) as f:
        doc = json.load(f)
    mass = np.array(doc["mass"])
    k0 = np.array(doc["stiffness_at_rest"])
    k2 = np.array(doc["stiffness_per_omega_squared"])
    speeds = np.linspace(0.0, 40.0, 400)
    l_inv = np.linalg.inv(np.linalg.cholesky(mass))

    def loop():
        return [scipy.linalg.eigh(k0 + w * w * k2, mass, eigvals_only=True) for w in speeds]

    def batched():
        standard = l_inv @ (k0[None] + (speeds**2)[:, None, None] * k2[None]) @ l_inv.T
        return np.sqrt(np.abs(np.linalg.eigvalsh(standard)))

    w30 = np.sqrt(np.abs(scipy.linalg.eigh(k0 + 900.0 * k2, mass, eigvals_only=True)))[2:8]
    n = doc["bending_modes"]
    print(f"N = {n} ({doc['coordinates']} coordinates), numpy/scipy at Omega = 30:",
          " ".join(f"{w:.3f}" for w in w30))
    for name, fn, number in (("loop (scipy.linalg.eigh)", loop, 5), ("batched (numpy.linalg.eigh)", batched, 50)):
        times = timeit.repeat(fn, number=number, repeat=15)
        median = statistics.median(times) / number
        print(f"N = {n}, 400 rotor speeds, {name}: median {median * 1e3:.3f} ms")


if __name__ == "__main__":
    main()
