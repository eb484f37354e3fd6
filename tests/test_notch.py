#!/usr/bin/env python3
"""The notched tension test (input/calibration/uniaxial.in -var notch A, scripts/toughness) on a
2 m x 2 m specimen of the seed's diameters with the seed's ice calibrated at D = 0.1 m:
  - the notch removes exactly the spheres whose centres lie within 0.65 D of the mid-height line
    over the crack's length, centred in x (counted here from the data file);
  - the crack concentrates the stress: most breaks lie within 2 D of its plane, which holds a
    fifth of the specimen (the intact specimen breaks where its weakest bonds are: under a fifth
    there), and the notched specimen is weaker than the intact one (the intact peak within 10 %
    of the material's 2.7 MPa at most, the notched one below 0.9 of it);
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
          "material": "input/materials/seed_ice_D0.1.in", "dt": 8.138e-06}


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

# the crack runs on from its tips: most breaks lie on its plane (the band 2 D either side holds a
# fifth of the specimen), where the intact specimen, with its weakest bonds elsewhere, breaks little
share = [float(np.mean(np.abs(np.loadtxt(os.path.join(o, "breaks.txt"), ndmin=2)[:, 5] - ym) < 2 * D))
         for o in (out0, out1)]
lmp.check(share[1] > 0.5 and share[0] < 0.2,
          "breaks within 2 D of the crack's plane: %.2f of the notched specimen's, %.2f of the intact one's" %
          (share[1], share[0]))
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
