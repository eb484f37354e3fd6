#!/usr/bin/env python3
"""Two bonded spheres, each bond mode alone, against closed form (seed Eqs. 4-10).

Tension, shear, bending and twisting at a constant rate: the bond's force or moment on atom 2
must grow as k A du (or k I dtheta, k J dtheta) step by step, and the bond must break in the
step where Eq. 9 (sigma_b) or Eq. 10 (tau_b) first passes the strength.
usage: test_two_particle.py [MODE] [--np N]   (MODE: tension shear bend twist radii; default all)"""
import argparse
import math
import lmp

E, D, DT = 6.0e9, 0.1, 1.24e-5
KN, KS = E / D, 0.4 * E / D
SMAX = TMAX = 0.001 * E
DECK = "tests/decks/two_particle.in"


def section(r):
    return math.pi * r * r, math.pi * r ** 4 / 4, math.pi * r ** 4 / 2


def first_break(rows):
    return next(int(r["Step"]) for r in rows if r["nb[2]"] > 0)


def expect_break(rows, n_pred, col, what):
    n = first_break(rows)
    lmp.check(n == n_pred, "%s: bond breaks at step %d, predicted %d" % (what, n, n_pred))
    r = rows[n]
    lmp.check(r[col] == 1 and r["nb[1]"] == 0, "%s: recorded as one %s break, no bond left"
              % (what, "tensile" if col == "nb[5]" else "shear"))
    lmp.check(all(rows[k]["fx2"] == 0 and rows[k]["tqz2"] == 0 and rows[k]["tqx2"] == 0
                  for k in range(n, len(rows))), "%s: no bond force or moment from the break on" % what)
    lmp.check(rows[n - 1]["frag[1]"] == 1 and rows[n]["frag[1]"] == 2,
              "%s: compute ice/fragments counts 1 fragment before the break, 2 after" % what)


def close(a, b, rtol):
    return abs(a - b) <= rtol * abs(b)


def tension(np, r1=0.05, r2=0.05, what="tension"):
    rate = 0.1
    A = section(min(r1, r2))[0]
    _, out = lmp.run(DECK, {"vx": rate / 2, "steps": 120, "r1": r1, "r2": r2}, np=np)
    rows = lmp.thermo(out)
    k = 40
    lmp.check(close(rows[k]["fx2"], -KN * A * rate * k * DT, 1e-9),
              "%s: F^n on atom 2 at step %d = -k^n A u^n (Eq. 4), A = pi min(R)^2" % (what, k))
    lmp.check(close(rows[k]["sb[1]"], -rows[k]["d"] * rows[k]["fx2"], 1e-9),
              "%s: the bond's virial in compute stress/atom, sum s_xx = d F^n" % what)
    lmp.check(close(rows[k]["bls[1]"], rows[k]["fx2"], 1e-9) and
              close(rows[k]["bls[2]"], -rows[k]["fx2"] / A, 1e-9),
              "%s: compute ice/bond/local gives F^n (compression positive) and sigma = -F^n/A" % what)
    expect_break(rows, math.floor(SMAX / (KN * rate * DT)) + 1, "nb[5]", what)
    return rows


def shear(np):
    rate = 0.1
    A = section(0.05)[0]
    _, out = lmp.run(DECK, {"vy": rate / 2, "steps": 230}, np=np)
    rows = lmp.thermo(out)
    k = 50
    fs = KS * A * rate * k * DT
    lmp.check(close(rows[k]["fy2"], -fs, 1e-4), "shear: F^s on atom 2 = -k^s A u^s (Eqs. 5-6)")
    lmp.check(close(rows[k]["tqz2"], 0.05 * fs, 1e-4) and close(rows[k]["tqz1"], 0.05 * fs, 1e-4),
              "shear: the shear force acts at the contact point (torque R F^s on both)")
    lmp.check(close(rows[k]["sb[2]"], -0.5 * 0.1 * rows[k]["fy2"], 1e-3),
              "shear: the non-central virial, sum s_xy = -(d/2) F^s_y (symmetrised)")
    expect_break(rows, math.floor(TMAX / (KS * rate * DT)) + 1, "nb[6]", "shear")


def bend(np, moments="seed"):
    rate = 1.0
    R = 0.05
    _, I, _ = section(R)
    kb = KS if moments == "seed" else KN
    n_pred = math.floor(SMAX / (kb * R * rate * DT)) + 1
    _, out = lmp.run(DECK, {"wz": rate / 2, "steps": n_pred + 20, "moments": moments}, np=np)
    rows = lmp.thermo(out)
    k = 30
    m = kb * I * rate * k * DT
    lmp.check(close(rows[k]["tqz2"], -m, 1e-9) and close(rows[k]["tqz1"], m, 1e-9),
              "bend (%s): M^s = -%s I theta^s (Eq. 7), opposite on the two" % (moments, "k^s" if moments == "seed" else "k^n"))
    expect_break(rows, n_pred, "nb[5]", "bend (%s), Eq. 9" % moments)


def twist(np, moments="seed"):
    rate = 1.0
    R = 0.05
    _, _, J = section(R)
    kt = KN if moments == "seed" else KS
    n_pred = math.floor(TMAX / (kt * R * rate * DT)) + 1
    _, out = lmp.run(DECK, {"wx": rate / 2, "steps": n_pred + 20, "moments": moments}, np=np)
    rows = lmp.thermo(out)
    k = 30
    lmp.check(close(rows[k]["tqx2"], -kt * J * rate * k * DT, 1e-9),
              "twist (%s): M^n = -%s J theta^n (Eq. 8)" % (moments, "k^n" if moments == "seed" else "k^s"))
    expect_break(rows, n_pred, "nb[6]", "twist (%s), Eq. 10" % moments)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mode", nargs="?", default="all")
    ap.add_argument("--np", type=int, default=1)
    a = ap.parse_args()
    modes = {
        "tension": lambda: tension(a.np),
        "radii": lambda: tension(a.np, 0.04, 0.06, "tension, radii 0.04/0.06"),
        "shear": lambda: shear(a.np),
        "bend": lambda: (bend(a.np, "seed"), bend(a.np, "potyondy")),
        "twist": lambda: (twist(a.np, "seed"), twist(a.np, "potyondy")),
    }
    for name, fn in modes.items():
        if a.mode in ("all", name):
            fn()


if __name__ == "__main__":
    main()
