#!/usr/bin/env python3
"""scripts/make-packing: a quasi-2D packing of a 1.5 m x 1.5 m rectangle has packing fraction
>= 0.80, diameters in [0.075, 0.125] m, no overlapping pair (periodic in x, as the decks use
it), and is reproducible: the same seed gives the same file, another seed another packing."""
import filecmp
import math
import os
import numpy as np
import lmp

OUT = os.path.join(lmp.ROOT, "out", "test_packing")
os.makedirs(OUT, exist_ok=True)


def make(seed, name):
    path = lmp.make_packing(os.path.join(OUT, name), 1.5, 1.5, seed)
    box = [float(l.split()[1]) for l in open(path).read().splitlines() if l.endswith(("xlo xhi", "ylo yhi"))]
    return path, box, np.array(lmp.data_atoms(path))


p1, box, a = make(7, "a.data")
p2, _, _ = make(7, "b.data")
p3, _, c = make(8, "c.data")
lmp.check(filecmp.cmp(p1, p2, shallow=False), "same seed, same packing")
lmp.check(not np.array_equal(a[:, 2:4], c[:, 2:4][: len(a)] if len(c) >= len(a) else c[:, 2:4]),
          "another seed, another packing")
d = a[:, 5]
lmp.check(d.min() >= 0.075 and d.max() <= 0.125, "diameters in [0.075, 0.125] m")
frac = (math.pi / 4 * d ** 2).sum() / (box[0] * box[1])
lmp.check(frac >= 0.80, "packing fraction %.4f >= 0.80" % frac)
x = a[:, 2:4]
dx = x[:, None, :] - x[None, :, :]
dx[..., 0] -= box[0] * np.round(dx[..., 0] / box[0])
dist = np.sqrt((dx ** 2).sum(-1))
gap = dist - 0.5 * (d[:, None] + d[None, :])
np.fill_diagonal(gap, np.inf)
lmp.check(gap.min() >= -1e-9, "no overlaps (smallest gap %.2e m)" % gap.min())
touching = (gap <= 0.01 * 0.5 * np.minimum(d[:, None], d[None, :])).sum() / len(d)
lmp.check(touching >= 3.0, "%.2f bond partners per sphere within the bond tolerance" % touching)
