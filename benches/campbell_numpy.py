"""The Campbell sweep a user would otherwise write in numpy/scipy, timed.

Builds M and K(Omega) for a Tandem model file exactly as docs/MODEL_FORMAT.md and docs/PHYSICS.md
describe (same lumped sums, same orthogonality assumptions), then computes the coupled
frequencies at 400 rotor speeds over 0-40 rad/s in two ways:

  loop    : scipy.linalg.eigh(K, M) once per rotor speed
  batched : numpy.linalg.eigh on the stacked matrices L^-1 K L^-T (M = L L^T, once)

and prints the median time of each over repeated runs (no mode tracking: less work than
Tandem's `campbell_400`, which also tracks the modes). Run through benches/compare.sh.
"""

import statistics
import sys
import timeit
import tomllib

import numpy as np
import scipy.linalg

B0, B0BAR, A0, C0, B1, A1, C1, WF = range(8)


def rotor_integrals(rotor):
    r = np.array([s["r"] for s in rotor["stations"]])
    m = np.array([s["mass"] for s in rotor["stations"]])
    x = np.array([s["mode"] for s in rotor["stations"]])
    edges = np.concatenate(([0.0], (r[:-1] + r[1:]) / 2, [rotor["radius"]]))
    dm = m * np.diff(edges)
    p, big_r = rotor["blades"], rotor["radius"]
    return {
        "hub": p * rotor["blade_mass"],
        "a0": p / big_r * np.sum(dm * r),
        "c0": p / big_r**2 * np.sum(dm * r * r),
        "a1": p * np.sum(dm * x),
        "c1": p * np.sum(dm * x * x),
        "w1": rotor["bending_frequency"],
        "k": rotor["southwell"],
    }


def matrices(model):
    front = rotor_integrals(model["rotor"]["front"])
    rear = rotor_integrals(model["rotor"]["rear"])
    fus, eng = model["fuselage"], model["engine"]
    s = np.array([st["s_over_l"] for st in fus["stations"]])
    mu = np.array([st["mass"] for st in fus["stations"]])
    y = np.array([st["mode"] for st in fus["stations"]])
    mf = fus.get("mass", mu.sum())
    cg = fus.get("cg_over_l", np.sum(mu * s) / mu.sum())
    k2 = fus.get("gyration_over_l", np.sqrt(np.sum(mu * s * s) / mu.sum())) ** 2
    mf1 = np.sum(mu * y * y)
    e = eng["position_over_l"]
    y0, yl, ye = (np.interp(v, s, y) for v in (0.0, 1.0, e))
    me = eng["mass"]
    upper = {
        (B0, B0): mf + me + front["hub"] + rear["hub"],
        (B0, B0BAR): mf * cg + me * e + rear["hub"],
        (B0BAR, B0BAR): mf * k2 + me * e * e + rear["hub"],
        (B0, A0): front["a0"],
        (B0, C0): rear["a0"],
        (B0BAR, C0): rear["a0"],
        (B0, B1): me * ye + front["hub"] * y0 + rear["hub"] * yl,
        (B0BAR, B1): me * e * ye + rear["hub"] * yl,
        (B0, A1): front["a1"],
        (B0, C1): rear["a1"],
        (B0BAR, C1): rear["a1"],
        (B0, WF): me,
        (B0BAR, WF): me * e,
        (A0, A0): front["c0"],
        (A0, B1): y0 * front["a0"],
        (C0, C0): rear["c0"],
        (C0, B1): yl * rear["a0"],
        (B1, B1): mf1 + me * ye**2 + front["hub"] * y0**2 + rear["hub"] * yl**2,
        (B1, A1): y0 * front["a1"],
        (B1, C1): yl * rear["a1"],
        (B1, WF): me * ye,
        (A1, A1): front["c1"],
        (C1, C1): rear["c1"],
        (WF, WF): me,
    }
    mass = np.zeros((8, 8))
    for (i, j), v in upper.items():
        mass[i, j] = mass[j, i] = v

    def stiffness(omega):
        k = np.zeros(8)
        k[A0] = front["c0"] * omega**2
        k[C0] = rear["c0"] * omega**2
        k[B1] = fus["bending_frequency"] ** 2 * mf1
        k[A1] = front["c1"] * (front["w1"] ** 2 + front["k"] * omega**2)
        k[C1] = rear["c1"] * (rear["w1"] ** 2 + rear["k"] * omega**2)
        k[WF] = me * eng["mount_frequency"] ** 2
        return np.diag(k)

    return mass, stiffness


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "assets/presets/tn3849.toml"
    with open(path, "rb") as f:
        model = tomllib.load(f)
    mass, stiffness = matrices(model)
    speeds = np.linspace(0.0, 40.0, 400)
    l_inv = np.linalg.inv(np.linalg.cholesky(mass))

    def loop():
        return [scipy.linalg.eigh(stiffness(w), mass) for w in speeds]

    def batched():
        standard = l_inv @ np.stack([stiffness(w) for w in speeds]) @ l_inv.T
        values, vectors = np.linalg.eigh(standard)
        return np.sqrt(np.abs(values)), l_inv.T @ vectors

    # Same answer as Tandem: the elastic frequencies at Omega = 30 (docs/PHYSICS.md §14).
    w30 = np.sqrt(np.abs(scipy.linalg.eigh(stiffness(30.0), mass, eigvals_only=True)))[2:]
    print("numpy/scipy frequencies at Omega = 30:", " ".join(f"{w:.3f}" for w in w30))
    for name, fn, number in (("loop (scipy.linalg.eigh)", loop, 5), ("batched (numpy.linalg.eigh)", batched, 50)):
        times = timeit.repeat(fn, number=number, repeat=15)
        median = statistics.median(times) / number
        print(f"campbell 400, {name}: median {median * 1e3:.3f} ms")


if __name__ == "__main__":
    main()
