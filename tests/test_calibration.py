#!/usr/bin/env python3
"""Calibration deck (input/calibration/uniaxial.in) on a small 1 m x 2 m specimen made by
scripts/make-packing:
  tension, 1 and 2 ranks: the elastic slope is within 10 % of the full-size specimen's
  (2.99 GPa, docs/calibration.md), a peak appears (over the last quarter of the run the
  stress averages under a quarter of it), intact + broken = created at every output, and the same curve up to the peak
  and the same breaks, up to the failure, come out on 1 and 2 ranks;
  compression: the elastic slope is within 15 % of the full-size one (3.57 GPa; the contacts
  that close in compression weigh more in the small specimen's boundary layers) and bonds
  break in both modes."""
import importlib.machinery
import os
import numpy as np
import lmp

report = importlib.machinery.SourceFileLoader(
    "calibration_report", os.path.join(lmp.ROOT, "scripts", "calibration-report")).load_module()

OUT = os.path.join(lmp.ROOT, "out", "test_calibration")
DECK = "input/calibration/uniaxial.in"
E_FULL = {"tension": 2.99e9, "compression": 3.57e9}
os.makedirs(OUT, exist_ok=True)
spec = lmp.make_packing(os.path.join(OUT, "specimen.data"), 1.0, 2.0, 3)


def run(mode, np_, strain_end):
    out = os.path.join(OUT, "%s_np%d" % (mode, np_))
    _, text = lmp.run(DECK, {"mode": mode, "specimen": spec, "out": out, "strain_end": strain_end,
                             "every": 50}, np=np_)
    return out, lmp.thermo(text), np.loadtxt(os.path.join(out, "stress_strain.txt"), ndmin=2)


def slope(out):
    """E_eff, peak and its index, as scripts/calibration-report computes them."""
    r = report.analyse(os.path.join(out, "stress_strain.txt"))
    return r["E_eff"], r["peak"], r["peak_index"]


out1, rows1, t1 = run("tension", 1, 0.001)
e, peak, k = slope(out1)
lmp.check(abs(e - E_FULL["tension"]) < 0.1 * E_FULL["tension"],
          "tension: E_eff %.3g GPa within 10 %% of the full-size 2.99 GPa" % (e / 1e9))
tail = np.abs(t1[-len(t1) // 4:, 1]).mean()
lmp.check(k < 0.75 * len(t1) and tail < 0.25 * peak,
          "tension: a peak (%.3g MPa), after which the stress falls (mean |stress| of the last quarter "
          "%.2g of it)" % (peak / 1e6, tail / peak))
lmp.check(all(r["nb[1]"] + r["nb[2]"] == r["nb[3]"] and r["nb[7]"] == 0 for r in rows1) and rows1[-1]["nb[2]"] > 0,
          "tension: intact + broken = created at every output, %d broken" % rows1[-1]["nb[2]"])
out2, rows2, t2 = run("tension", 2, 0.001)
# Up to the peak the curves agree to round-off; after it the loose fragments rattle and the
# last-bit differences of the force sums grow (the breaks themselves stay the same, below).
lmp.check(t1.shape == t2.shape and np.abs(t1[:k + 1, 1] - t2[:k + 1, 1]).max() < 1e-6 * peak,
          "tension: the same stress-strain curve up to the peak on 1 and 2 ranks")
# the breaks that cut the specimen, up to the output where the stress has fallen below a quarter
# of the peak, are the same; later ones, between rattling fragments, need not be
fail = k + int(np.argmax(np.abs(t1[k:, 1]) < 0.25 * peak))
fail_step = 50 * fail
b1, b2 = (np.loadtxt(os.path.join(o, "breaks.txt"), ndmin=2) for o in (out1, out2))
c1, c2 = (b[b[:, 0] <= fail_step][:, [0, 2, 3, 10]] for b in (b1, b2))
lmp.check(len(c1) > 5 and np.array_equal(c1, c2),
          "tension: the %d bonds that cut the specimen break in the same steps on 1 and 2 ranks" % len(c1))

outc, rowsc, tc = run("compression", 1, 0.003)
e, _, _ = slope(outc)
lmp.check(abs(e - E_FULL["compression"]) < 0.15 * E_FULL["compression"],
          "compression: E_eff %.3g GPa within 15 %% of the full-size 3.57 GPa" % (e / 1e9))
lmp.check(tc[-1, 3] > 0 and tc[-1, 4] > 0, "compression: tensile (%d) and shear (%d) breaks"
          % (tc[-1, 3], tc[-1, 4]))
