#!/usr/bin/env python3
"""An undamped bonded plate (tests/decks/elastic_plate.in): conservation, rank independence and
restarts.

  energy   total energy (kinetic + rotational + bond) over 1e5 steps: fluctuation below 1 %,
           drift (last tenth against first tenth) below 0.1 % of E0
  ranks    the same run on 1, 2, 4 and 8 ranks (8 oversubscribed) ends in the same state (positions to 1e-12,
           velocities and spins to 1e-6 relative)
  restart  write_restart at mid-run (between two runs, and by 'restart N' during one),
           read_restart, continue: the same state as the uninterrupted run, to the same
           tolerances; so do the run split in two and the run writing restart files
  quasi2d  bond_style ice quasi2d yes (twist left out) gives the full 3D bond's result for
           this planar scene, where the twist is zero
usage: test_elastic_plate.py energy|ranks|restart|quasi2d"""
import os
import sys
import numpy as np
import lmp

DECK = "tests/decks/elastic_plate.in"
OUT = os.path.join(lmp.ROOT, "out", "test_elastic")


def final_state(name, **variables):
    out = os.path.join(OUT, name)
    os.makedirs(out, exist_ok=True)
    variables.setdefault("steps", 2000)
    np_ = variables.pop("np", 1)
    _, text = lmp.run(DECK, dict(variables, out=out), np=np_)
    with open(os.path.join(out, "final.txt")) as f:
        lines = f.read().split("ITEM: ATOMS")[1].splitlines()[1:]
    return np.array([[float(w) for w in line.split()] for line in lines if line.strip()]), text


def by_site(s):
    """Rows ordered by lattice site: atom IDs depend on the rank count (create_atoms), sites
    do not (displacements stay far below the spacing)."""
    key = np.lexsort((np.round(s[:, 1], 2), np.round(s[:, 2], 2)))
    return s[key]


def same_state(a, b, what):
    a, b = by_site(a), by_site(b)
    lmp.check(a.shape == b.shape and np.abs(a[:, 1:3] - b[:, 1:3]).max() < 1e-3, what + ": same atoms")
    scale = np.abs(a[:, 1:]).max(axis=0)
    scale[scale == 0] = 1.0   # columns that stay zero (z, vz, in-plane spins) must stay zero
    err = np.abs(a[:, 1:] - b[:, 1:]).max(axis=0) / scale
    lmp.check(err[:3].max() < 1e-12, "%s: positions agree (max diff %.2e of the plate size)" % (what, err[:3].max()))
    # Velocities and spins are compared to 1e-6 of their largest value: a difference in the
    # last bit (another summation order after re-neighboring or a restart) grows to about
    # 1e-8 of it within 1000 steps in this plate (measured; see docs/testing.md).
    lmp.check(err[3:].max() < 1e-6, "%s: velocities and spins agree (max rel. diff %.2e < 1e-6)" % (what, err[3:].max()))


def energy():
    _, text = final_state("energy", steps=100000)
    rows = lmp.thermo(text)
    e = np.array([r["etot"] for r in rows if r["Step"] <= 100000])
    e0 = e[0]
    dev = np.abs(e - e0).max() / e0
    tenth = len(e) // 10
    drift = abs(e[-tenth:].mean() - e[:tenth].mean()) / e0
    lmp.check(len(e) > 900 and rows[-1]["nb[2]"] == 0, "1e5 steps, elastic (no bond broke)")
    lmp.check(dev < 1e-2, "energy fluctuation %.2e < 1e-2 of E0" % dev)
    lmp.check(drift < 1e-3, "energy drift %.2e < 1e-3 of E0" % drift)


def ranks():
    ref, _ = final_state("np1")
    for n in (2, 4, 8):
        s, _ = final_state("np%d" % n, np=n)
        same_state(ref, s, "%d ranks vs 1" % n)


def restart():
    ref, _ = final_state("whole")
    split, _ = final_state("split", restart_at=1000)
    same_state(ref, split, "run 1000 + write_restart + run 1000 vs run 2000")
    resumed, text = final_state("resumed", resume=1,
                                restart_file=os.path.join(OUT, "split", "mid.restart"))
    same_state(ref, resumed, "read_restart at step 1000 and run to 2000 vs run 2000")
    rows = lmp.thermo(text)
    lmp.check(rows[0]["Step"] == 1000 and rows[0]["nb[1]"] == 385,
              "the restarted run starts at step 1000 with all 385 bonds")
    # restart files written during a run (the bond history is stored from its bond-ordered
    # copy first): the run is unchanged, and one continues it exactly
    periodic, _ = final_state("periodic", restart_every=1000)
    same_state(ref, periodic, "run 2000 writing restart files every 1000 steps vs run 2000")
    resumed, _ = final_state("resumed_periodic", resume=1,
                             restart_file=os.path.join(OUT, "periodic", "every.1000.restart"))
    same_state(ref, resumed, "read the restart file written at step 1000 during the run, run to 2000 vs run 2000")


def quasi2d():
    full, _ = final_state("full3d")
    q2d, _ = final_state("quasi2d", quasi2d="yes")
    same_state(full, q2d, "quasi2d yes vs no on a planar plate")


{"energy": energy, "ranks": ranks, "restart": restart, "quasi2d": quasi2d}[sys.argv[1] if len(sys.argv) > 1 else "energy"]()
