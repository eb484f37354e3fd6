#!/usr/bin/env python3
"""fix check/timestep/ice against the simulation itself (tests/decks/elastic_plate.in):
the predicted critical time step separates stable from unstable runs. At 0.97 dt_crit the total
energy stays within 2 % over 20,000 steps; at 1.05 dt_crit it grows more than tenfold. With
'action error' a time step above the limit stops the run with a message naming a safe step.
The seed's 1.24e-5 s is reported stable for the seed's parameters; 2 ranks give the same
dt_crit."""
import re
import lmp

DECK = "tests/decks/elastic_plate.in"
PAT = re.compile(r"critical dt = ([0-9.eE+-]+) s.*dt/dt_crit = ([0-9.]+)")


def run(np=1, **v):
    v.setdefault("out", "out/test_timestep")
    rc, text = lmp.run(DECK, v, np=np, check=False)
    return rc, text


rc, text = run(steps=10)
m = PAT.search(text)
lmp.check(rc == 0 and m is not None, "the check reports a critical time step at setup")
dt_crit = float(m.group(1))
lmp.check(float(m.group(2)) < 1.0 and "stable" in text.split("critical dt")[1].splitlines()[0],
          "seed dt = 1.24e-5 s is %.2f of dt_crit = %.3g s: reported stable" % (float(m.group(2)), dt_crit))

rc, text = run(np=2, steps=10)
dt2 = float(PAT.search(text).group(1))
lmp.check(abs(dt2 - dt_crit) < 1e-4 * dt_crit, "the same dt_crit on 2 ranks (%.6g vs %.6g s)" % (dt2, dt_crit))


def energy_growth(dt):
    rc, text = run(steps=20000, dt=dt, thevery=1000)
    e = [r["etot"] for r in lmp.thermo(text)]
    return max(e) / e[0]


g = energy_growth(0.97 * dt_crit)
lmp.check(g < 1.02, "at 0.97 dt_crit the energy stays bounded (max/initial %.4f)" % g)
g = energy_growth(1.05 * dt_crit)
lmp.check(g > 10, "at 1.05 dt_crit the run is unstable (energy x%.3g)" % g)

rc, text = run(steps=10, dt=1.05 * dt_crit, dtaction="error")
lmp.check(rc != 0 and "a safe time step is" in text, "action error stops the run and names a safe time step")
