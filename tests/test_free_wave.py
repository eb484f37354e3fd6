#!/usr/bin/env python3
"""The free floe on water (fix ice/water; input/wave/wave.in -var forcing free).

still:  a flat floe at rest on still water stays at rest: every |v_y| below 1e-9 m/s over 10 s
        (tests/decks/still_water.in; a wrong reference or a mean force would move it).
ranks:  an elastic free wave (1 mm, k2 = 0.6 1/m, no friction) on 1 and 2 ranks: the wave's
        amplitude on cos and sin (wave.txt) and the energy of ice and water agree to round-off
        (1e-9 of the amplitude and of the energy) to tau = 0.5, 1100 steps (the columns are
        reduced over the ranks; every rank solves the same system). Later the two runs part: the
        contacts that open and close amplify the round-off (about 20x per 0.35 tau, the same on
        the dry floe, rho_w = 1e-6), to 0.5 % of the amplitude by tau = 4.
energy: the same wave over 10 periods with the water (rho_w = 1025) and without (rho_w = 1e-6):
        the water's energy exchanges with the ice's (it holds more than a third of it at times),
        and the total ice + water drifts no more than the dry floe's own (the contacts' and the
        time step's, below 0.5 % over 10 periods): the water adds no drift of its own (its own
        conservation, 1e-5 over 20 periods, is in tests/unit/test_ice_water_columns.cpp)."""
import math
import os
import sys
import numpy as np
import lmp

OUT = os.path.join(lmp.ROOT, "out", "test_free_wave")
os.makedirs(OUT, exist_ok=True)
mode = sys.argv[1]

if mode == "still":
    spec = lmp.make_packing(os.path.join(OUT, "still.data"), 2.5, 1.0, 4)
    _, text = lmp.run("tests/decks/still_water.in", {"specimen": spec, "steps": int(round(10.0 / 1.24e-5))})
    rows = lmp.thermo(text)
    worst = max(r["vmax"] for r in rows)
    lmp.check(len(rows) > 50 and worst < 1e-9, "still water: largest |v_y| over 10 s is %.3g m/s (< 1e-9)" % worst)
    sys.exit(0)

spec = lmp.make_packing(os.path.join(OUT, "floe.data"), 2 * math.pi / 0.6, 1.0, 2)


def wave(name, np_=1, tau_end=4, **extra):
    run = os.path.join(OUT, name)
    v = {"specimen": spec, "out": run, "A2": 0.001, "omega": 90, "ramp": 0.05, "tau_end": tau_end, "frames": 1,
         "forcing": "free", "friction": 0}
    v.update(extra)
    _, text = lmp.run("input/wave/wave.in", v, np=np_)
    lmp.check("broken 0 " in text, "%s: elastic, no bond broke" % name)
    return np.loadtxt(os.path.join(run, "wave.txt"))


if mode == "ranks":
    one, two = wave("np1", tau_end=1), wave("np2", np_=2, tau_end=1)
    lmp.check(one.shape == two.shape and len(one) > 20, "the same rows of wave.txt (%d)" % len(one))
    early = one[:, 0] <= 0.5
    da = np.abs(one[early, 1:3] - two[early, 1:3]).max() / 0.001
    de = np.abs(one[early, 3] - two[early, 3]).max() / one[0, 3]
    lmp.check(da < 1e-9 and de < 1e-9, "1 vs 2 ranks to tau = 0.5: amplitudes agree to %.2g A2, energies to %.2g" % (da, de))
elif mode == "energy":
    wet, dry = wave("wet", tau_end=20), wave("dry", tau_end=20, rho_w=1e-6)
    drift_wet = np.abs(wet[:, 3] - wet[0, 3]).max() / wet[0, 3]
    drift_dry = np.abs(dry[:, 3] - dry[0, 3]).max() / dry[0, 3]
    log = open(os.path.join(OUT, "wet", "log.liggghts")).read()
    share = max(r["water"] / (r["Emech"] + r["water"]) for r in lmp.thermo(log) if "water" in r)
    lmp.check(share > 0.3, "the water holds up to %.2f of the wave's energy" % share)
    lmp.check(drift_dry < 5e-3 and drift_wet < drift_dry + 1e-4,
              "ice + water drift %.3g of their energy over 10 periods, the dry floe %.3g" % (drift_wet, drift_dry))
else:
    sys.exit("usage: test_free_wave.py still|ranks|energy")
