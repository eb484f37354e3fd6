#!/usr/bin/env python3
"""A slender bonded cantilever (tests/decks/cantilever.in: 20 spheres, clamped at one end, tip
load P) against Euler-Bernoulli, delta = P L^3 / (3 EI), with the package's bending stiffness
EI = k_b I a (k_b = k^s for the seed's pairing, k^n for Potyondy's; a the sphere spacing),
within 1 %; and against the exact deflection of the discrete chain (rotation jumps M/(k_b I)
across each bond, plus the shear slip P/(k^s A) of each bond) within 0.2 %."""
import math
import lmp

E, D = 6.0e9, 0.1
KN, KS = E / D, 0.4 * E / D
N, P, GAP = 20, 50.0, 0.004
a = D * (1 + GAP)
R = D / 2
A, I = math.pi * R * R, math.pi * R ** 4 / 4
L = (N - 1) * a


def discrete(kb):
    theta, y = 0.0, 0.0
    for k in range(1, N):
        x_contact = (k - 0.5) * a
        dtheta = P * (L - x_contact) / (kb * I)
        y += 0.5 * a * theta + 0.5 * a * (theta + dtheta) + P / (KS * A)
        theta += dtheta
    return y


for moments, kb in (("seed", KS), ("potyondy", KN)):
    _, out = lmp.run("tests/decks/cantilever.in", {"moments": moments, "out": "out/test_cantilever"})
    rows = lmp.thermo(out)
    tip = rows[-1]["tipy"]
    settled = abs(rows[-1]["tipy"] - rows[-3]["tipy"]) < 1e-6 * tip
    lmp.check(settled and rows[-1]["nb[2]"] == 0, "%s: tip settled, no bond broke" % moments)
    eb = P * L ** 3 / (3 * kb * I * a)
    lmp.check(abs(tip - eb) < 0.01 * eb, "%s: tip deflection %.6g m vs Euler-Bernoulli %.6g m (%.2f %%)"
              % (moments, tip, eb, 100 * (tip - eb) / eb))
    ex = discrete(kb)
    lmp.check(abs(tip - ex) < 0.002 * ex, "%s: vs the discrete chain %.6g m (%.3f %%)"
              % (moments, ex, 100 * (tip - ex) / ex))
