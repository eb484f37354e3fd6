#!/usr/bin/env python3
"""The notched tension test (input/calibration/uniaxial.in -var notch A, scripts/toughness) on a
2 m x 2 m specimen of the seed's diameters with the seed's ice calibrated at D = 0.1 m:
  - the notch removes exactly the spheres whose centres lie within 0.65 D of the mid-height line
    over the crack's length, centred in x (counted here from the data file);
  - the crack concentrates the stress (elastic, before any break): the bonds within 1.5 D of its
    tips carry over 2.5 times the mean stress far from it, and over twice what the intact
    specimen's bonds there carry; the notched specimen is weaker than the intact one (the
    intact peak at most 10 % above the material's 2.7 MPa, the notched one below 0.9 of it);
  - the stresses come from write_dump of compute ice/bond/local and ice/fragments defined after
    the run (tests/decks/notch_stress.in), which crashed before those computes set the engine's
    invoked_flag (left unset by its Compute) to 0;
  - intact + broken = created at every output;
  - a crack as long as the specimen is wide, or negative, stops the deck with an error that names
    the variable and what is allowed."""
import os
import numpy as np
import lmp

OUT = os.path.join(lmp.ROOT, "out", "test_notch")
DECK = "input/calibration/uniaxial.in"
D, A = 0.1, 0.8
os.makedirs(OUT, exist_ok=True)
spec = lmp.make_packing(os.path.join(OUT, "specimen.data"), 2.0, 2.0, 2)
COMMON = {"mode": "tension", "specimen": spec, "sides": "servo", "strain_end": 0.0012, "every": 50, "D": D,
          "material": "input/materials/seed_ice_D0.1.in", "dt": 7.781e-06}


def run(notch, check=True):
    out = os.path.join(OUT, "notch%g" % notch)
    rc, text = lmp.run(DECK, dict(COMMON, out=out, notch=notch), check=check)
    return out, rc, text


def peak(out):
    return np.loadtxt(os.path.join(out, "stress_strain.txt"), ndmin=2)[:, 1].max()


# the spheres the notch must remove, from the data file's box and atoms
box = {}
for line in open(spec):
    w = line.split()
    if len(w) == 4 and w[3][1:] == "hi":
        box[w[2][0]] = (float(w[0]), float(w[1]))
xc, ym = 0.5 * sum(box["x"]), 0.5 * sum(box["y"])
atoms = np.array(lmp.data_atoms(spec))
inside = (np.abs(atoms[:, 2] - xc) < 0.5 * A) & (np.abs(atoms[:, 3] - ym) < 0.65 * D)

out0, _, text0 = run(0)
out1, _, text1 = run(A)
lmp.check("Deleted" not in text0, "no notch: no sphere removed")
deleted = [int(l.split()[1]) for l in text1.splitlines() if l.startswith("Deleted")]
lmp.check(deleted == [int(inside.sum())] and inside.sum() > 5,
          "notch %g m: %s spheres removed, the %d whose centres lie in the slit" % (A, deleted, inside.sum()))

# the crack concentrates the stress at its tips: elastic (strain 2e-4, no break yet), the bonds
# within 1.5 D of a tip carry on average several times the stress of those far from the crack
# (|y - mid| > 0.6 m); the intact specimen's bonds at the same places do not
def tip_ratio(notch):
    out = os.path.join(OUT, "stress%g" % notch)
    lmp.run("tests/decks/notch_stress.in", dict(COMMON, out=out, notch=notch, strain_end=2e-4))
    b = np.loadtxt(os.path.join(out, "bonds.txt"), skiprows=9, ndmin=2)
    a = np.loadtxt(os.path.join(out, "atoms.txt"), skiprows=9, ndmin=2)
    pos = {int(r[0]): r[1:3] for r in a}
    mid = np.array([0.5 * (pos[int(i)] + pos[int(j)]) for i, j in b[:, :2]])
    d = np.min([np.hypot(mid[:, 0] - xc + s * 0.5 * A, mid[:, 1] - ym) for s in (-1, 1)], axis=0)
    far = np.abs(mid[:, 1] - ym) > 0.6
    return b[d < 1.5 * D, 2].mean() / b[far, 2].mean(), int((d < 1.5 * D).sum())


(r0, n0), (r1, n1) = tip_ratio(0), tip_ratio(A)
lmp.check(r1 > 2.5 and r1 > 2 * r0,
          "the crack's tips: their %d bonds' mean stress %.2f times the far field's (the intact specimen's %d "
          "bonds there: %.2f times)" % (n1, r1, n0, r0))
p0, p1 = peak(out0), peak(out1)
lmp.check(p0 < 2.7e6 * 1.1 and p1 < 0.9 * p0,
          "notched peak %.3f MPa below 0.9 of the intact %.3f MPa" % (p1 / 1e6, p0 / 1e6))
for text, name in ((text0, "intact"), (text1, "notched")):
    rows = lmp.thermo(text)
    lmp.check(rows and all(r["nb[1]"] + r["nb[2]"] == r["nb[3]"] for r in rows),
              "%s: intact + broken = created at every output" % name)

for bad in (-0.1, 2.5):
    _, rc, text = run(bad, check=False)
    lmp.check(rc != 0 and "ERROR: uniaxial.in -var notch %g: the crack length [m] must be >= 0 and below the "
              "specimen width" % bad in text, "notch %g: stops with the deck's error (rc %d)" % (bad, rc))
