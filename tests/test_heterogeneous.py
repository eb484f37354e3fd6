#!/usr/bin/env python3
"""Heterogeneous ice: bond_style ice stiffness_scale / strength_scale (per-atom factors of a fix
property/atom; a bond takes the mean of its two atoms' factors).
  - stiffness: two bonded spheres stretched by 1e-5 m, the atoms' factors 1 and 3 (mean 2): the
    bond's energy is 2 times the unscaled one (E = 1/2 k^n A u^2, linear in k^n), to round-off;
    on 2 ranks (the bond across them, the ghost's factor sent) the same; after write_restart and
    read_restart (no bond_style line) the same;
  - strength: the example plate (input/examples/plate_tension.in, a Weibull-scattered lattice
    plate pulled apart in y) with a band 0.3 m high at y = 1.2-1.5 m whose atoms have strength
    factor 0.6: at least 90 % of the breaks lie within a diameter of the band and their median
    within it, while the uniform plate breaks elsewhere (at most 10 % there);
    intact + broken = created."""
import os
import re
import numpy as np
import lmp

OUT = os.path.join(lmp.ROOT, "out", "test_heterogeneous")
os.makedirs(OUT, exist_ok=True)
PAIR = lmp.EMPTY_SCENE + """create_atoms 1 single -0.05 0 0
create_atoms 1 single 0.05 0 0
set atom * diameter 0.1 density 922.5
include input/common/contact.in
fix stiff all property/atom stiff scalar yes yes no 1.0
run 0                                     # the engine sets a new fix property/atom only after a run
set atom 2 property/atom stiff 3.0
bond_style ice %s
bond_coeff 1 ${kn} ${ks} ${sigma_max} ${tau_max}
create_ice_bonds all 1 0.01
fix nve all nve/sphere
timestep ${dt}
run 0                                     # the bonds take their rest length
set atom 2 x 0.05001
compute pebond all pe bond
thermo_style custom step c_pebond
thermo_modify format float %%.15g
run 0
%s"""


def energy(deck, np_=1):
    path = os.path.join(OUT, "pair_%d.in" % len(deck))
    open(path, "w").write(deck)
    _, text = lmp.run(path, np=np_)
    return [r["pebond"] for r in lmp.thermo(text) if "pebond" in r]


plain = energy(PAIR % ("", ""))[-1]
restart = os.path.join(OUT, "pair.restart")
scaled = energy(PAIR % ("stiffness_scale stiff", "write_restart %s" % restart))[-1]
lmp.check(plain > 0 and abs(scaled / plain - 2) < 1e-12,
          "stiffness factors 1 and 3: the bond energy is %.15g times the unscaled one (2)" % (scaled / plain))
two = energy(PAIR.replace("units si\n", "units si\nprocessors 2 1 1\n") % ("stiffness_scale stiff", ""), np_=2)[-1]
lmp.check(abs(two / scaled - 1) < 1e-12, "2 ranks: the same (%.3e relative)" % abs(two / scaled - 1))
again = """include input/common/seed_ice.in
read_restart %s
newton off on
communicate single vel yes
fix stiff all property/atom stiff scalar yes yes no 1.0
include input/common/contact.in
compute pebond all pe bond
fix nve all nve/sphere
timestep ${dt}
thermo_style custom step c_pebond
thermo_modify format float %%.15g
run 0
""" % restart
back = energy(again)[-1]
lmp.check(abs(back / scaled - 1) < 1e-12, "after read_restart (no bond_style line): the same energy")

# a weak band in the example plate
deck = open(os.path.join(lmp.ROOT, "input", "examples", "plate_tension.in")).read()
old = "bond_style ice quasi2d yes          # one layer in x-y: no twist\n"
assert old in deck
band = deck.replace(old, "fix weak all property/atom weak scalar yes yes no 1.0\n"
                         "region band block INF INF 1.2 1.5 INF INF units box\n"
                         "group band region band\n"
                         "run 0\n"
                         "set group band property/atom weak 0.6\n"
                         "bond_style ice quasi2d yes strength_scale weak\n")
path = os.path.join(OUT, "plate_band.in")
open(path, "w").write(band)


def breaks(deck, name):
    out = os.path.join(OUT, name)
    _, text = lmp.run(deck, {"out": out, "every": 500})
    rows = [r for r in lmp.thermo(text) if "nb[1]" in r]
    lmp.check(rows and all(r["nb[1]"] + r["nb[2]"] == r["nb[3]"] for r in rows), "%s: intact + broken = created" % name)
    return np.loadtxt(os.path.join(out, "breaks.txt"), ndmin=2)


weak = breaks(path, "band")
uniform = breaks("input/examples/plate_tension.in", "uniform")
D = 0.1
near = lambda b: ((b[:, 5] > 1.2 - D) & (b[:, 5] < 1.5 + D)).mean()   # contact points within a diameter of it
lmp.check(len(weak) >= 20 and near(weak) >= 0.9 and 1.2 < np.median(weak[:, 5]) < 1.5,
          "weak band: %.0f %% of the %d breaks within a diameter of the band (>= 90 %%), median y %.2f m (band "
          "1.2-1.5 m)" % (100 * near(weak), len(weak), np.median(weak[:, 5])))
lmp.check(near(uniform) <= 0.1, "the uniform plate breaks elsewhere: %.0f %% there, median y %.2f m"
          % (100 * near(uniform), np.median(uniform[:, 5])))
