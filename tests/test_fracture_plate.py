#!/usr/bin/env python3
"""The example plate (input/examples/plate_tension.in) pulled to fracture, with Weibull bond
strengths, on 1 and 2 ranks:
  - intact + broken = created at every step (intact counted from the atoms' bond lists);
  - bonds do break, in tension mostly;
  - the same bonds break, in the same steps and modes, on 1 and 2 ranks.
Atom IDs depend on the rank count (create_atoms), so breaks are matched by position."""
import os
import numpy as np
import lmp

DECK = "input/examples/plate_tension.in"


def run(np_):
    out = os.path.join(lmp.ROOT, "out", "test_fracture", "np%d" % np_)
    os.makedirs(out, exist_ok=True)
    _, text = lmp.run(DECK, {"out": out, "every": 1, "dump_every": 100000, "weibull": 6}, np=np_)
    rows = lmp.thermo(text)
    ev = np.loadtxt(os.path.join(out, "breaks.txt"), ndmin=2)
    return rows, ev


def events_key(ev):
    """step, mode, contact point (rounded), sorted."""
    k = np.column_stack([ev[:, 0], ev[:, 10], np.round(ev[:, 4:7], 6)])
    return k[np.lexsort(k.T[::-1])]


rows1, ev1 = run(1)
lmp.check(len(rows1) >= 3000, "thermo at every one of 3000 steps")
bad = [r["Step"] for r in rows1 if r["nb[1]"] + r["nb[2]"] != r["nb[3]"] or r["nb[7]"] != 0]
lmp.check(not bad, "intact + broken = created at every step (first failure: %s)" % (bad[:1] or "none"))
nbroken = rows1[-1]["nb[2]"]
lmp.check(nbroken > 20 and len(ev1) == nbroken, "%d bonds broke, each logged once as an event" % nbroken)
lmp.check((ev1[:, 10] == 1).sum() > (ev1[:, 10] == 2).sum(), "tensile breaks dominate in tension")

rows2, ev2 = run(2)
lmp.check([r["nb[2]"] for r in rows1] == [r["nb[2]"] for r in rows2],
          "broken-bond count agrees step by step on 1 and 2 ranks")
lmp.check(ev1.shape == ev2.shape and np.array_equal(events_key(ev1), events_key(ev2)),
          "the same bonds break in the same steps and modes on 1 and 2 ranks")
