#!/usr/bin/env python3
"""The example plate (input/examples/plate_tension.in) pulled to fracture, with Weibull bond
strengths, on 1 and 2 ranks:
  - intact + broken = created at every step (intact counted from the atoms' bond lists);
  - bonds do break, in tension mostly;
  - the same bonds break, in the same steps and modes, on 1 and 2 ranks;
  - with the argument 'many': the same on 4 and 8 ranks (oversubscribed on 2 cores), broken
    count and fragments step by step and the break events, against 1 rank.
The plate is read from a data file written here (the deck's own lattice, atom IDs in a fixed
order): create_atoms numbers atoms by rank, and the Weibull strengths follow the IDs."""
import math
import os
import sys
import numpy as np
import lmp

DECK = "input/examples/plate_tension.in"
OUT = os.path.join(lmp.ROOT, "out", "test_fracture" + ("_many" if sys.argv[1:] == ["many"] else ""))
D = 0.1


def write_plate(path):
    """The deck's plate: hexagonal layer of touching 0.1 m spheres, x in [0, 2), y in [0, 1.95]."""
    h = math.sqrt(3) * D
    pts = [((i + b) * D, (j + b) * h) for j in range(12) for i in range(20) for b in (0.0, 0.5)
           if (j + b) * h <= 1.95 + 1e-9]
    pts.sort(key=lambda p: (round(p[1], 6), p[0]))
    with open(path, "w") as f:
        f.write("plate for test_fracture_plate.py\n\n%d atoms\n1 atom types\n0 bonds\n1 bond types\n"
                "16 extra bond per atom\n\n0 2.0 xlo xhi\n-0.3 2.3 ylo yhi\n-0.1 0.1 zlo zhi\n\n"
                "Atoms\n\n" % len(pts))
        for k, (x, y) in enumerate(pts):
            f.write("%d 1 %.12g %.12g 0 %g 922.5 0\n" % (k + 1, x, y, D))


def run(np_):
    out = os.path.join(OUT, "np%d" % np_)
    os.makedirs(out, exist_ok=True)
    _, text = lmp.run(DECK, {"out": out, "every": 1, "dump_every": 100000, "weibull": 6,
                             "source": "data", "specimen": os.path.join(OUT, "plate.data")}, np=np_)
    rows = lmp.thermo(text)
    ev = np.loadtxt(os.path.join(out, "breaks.txt"), ndmin=2)
    return rows, ev


def events_key(ev):
    """step, mode, contact point (rounded), sorted."""
    k = np.column_stack([ev[:, 0], ev[:, 10], np.round(ev[:, 4:7], 6)])
    return k[np.lexsort(k.T[::-1])]


os.makedirs(OUT, exist_ok=True)
write_plate(os.path.join(OUT, "plate.data"))
rows1, ev1 = run(1)
if sys.argv[1:] == ["many"]:
    for n in (4, 8):
        rows, ev = run(n)
        lmp.check([r["nb[2]"] for r in rows1] == [r["nb[2]"] for r in rows] and
                  [(r["frag[1]"], r["frag[2]"]) for r in rows1] == [(r["frag[1]"], r["frag[2]"]) for r in rows],
                  "%d ranks: broken bonds and fragments agree step by step with 1 rank (%d broken, %d fragments)"
                  % (n, rows[-1]["nb[2]"], rows[-1]["frag[1]"]))
        lmp.check(ev.shape == ev1.shape and np.array_equal(events_key(ev1), events_key(ev)),
                  "%d ranks: the same bonds break in the same steps and modes as on 1 rank" % n)
    sys.exit(0)
lmp.check(rows1[0]["nb[3]"] == 1340, "the data-file plate has the lattice plate's 1340 bonds")
lmp.check(len(rows1) >= 3000, "thermo at every one of 3000 steps")
bad = [r["Step"] for r in rows1 if r["nb[1]"] + r["nb[2]"] != r["nb[3]"] or r["nb[7]"] != 0]
lmp.check(not bad, "intact + broken = created at every step (first failure: %s)" % (bad[:1] or "none"))
nbroken = rows1[-1]["nb[2]"]
lmp.check(nbroken > 20 and len(ev1) == nbroken, "%d bonds broke, each logged once as an event" % nbroken)
lmp.check((ev1[:, 10] == 1).sum() > (ev1[:, 10] == 2).sum(), "tensile breaks dominate in tension")
lmp.check(rows1[0]["frag[1]"] == 1 and rows1[0]["frag[2]"] == 460,
          "compute ice/fragments: the bonded plate is one fragment of 460 atoms")
last = rows1[-1]
lmp.check(last["frag[1]"] >= 2 and last["frag[2]"] < 460, "after the crack: %d fragments, the largest %d atoms"
          % (last["frag[1]"], last["frag[2]"]))

rows2, ev2 = run(2)
lmp.check([r["nb[2]"] for r in rows1] == [r["nb[2]"] for r in rows2],
          "broken-bond count agrees step by step on 1 and 2 ranks")
lmp.check([(r["frag[1]"], r["frag[2]"]) for r in rows1] == [(r["frag[1]"], r["frag[2]"]) for r in rows2],
          "fragment count and largest fragment agree step by step on 1 and 2 ranks")
lmp.check(ev1.shape == ev2.shape and np.array_equal(events_key(ev1), events_key(ev2)),
          "the same bonds break in the same steps and modes on 1 and 2 ranks")

# a break in a run's setup is written too: two bonded spheres pulled apart between two runs,
# far beyond the bond's strength, break in the setup of a 'run 0' (no steps, no end of step)
pair = os.path.join(OUT, "setup_break")
os.makedirs(pair, exist_ok=True)
deck = os.path.join(pair, "pair.in")
open(deck, "w").write(lmp.BONDED_PAIR + """fix breaks all ice/breaks file %s/breaks.txt
timestep ${dt}
thermo_style custom step c_nb[1] c_nb[2]
run 1
set atom 2 x 0.06
run 0
""" % pair)
_, text = lmp.run(deck)
setup = np.loadtxt(os.path.join(pair, "breaks.txt"), ndmin=2)
lmp.check(lmp.thermo(text)[-1]["nb[2]"] == 1 and setup.shape[0] == 1 and setup[0, 0] == 1 and setup[0, 10] == 1,
          "a bond that breaks in the setup of a 'run 0' is written once, at its step, as a tensile break")
