#!/usr/bin/env python3
"""fix check/timestep/ice's bound with the bonded pairs' contacts closed (dt_closed), against the
simulation (tests/decks/noisy_layer.in: a bonded layer with random velocities, contacts without
friction, unbreakable bonds):
  - dt_closed of the packing as made equals, within 2 %, the plain critical step of the same
    packing compressed by 0.5 % so that every bonded pair touches (an independent evaluation:
    the contacts found touching by the pair style, not by the bonds' creation gap);
  - 'closed 0.25 action error' stops a run at the seed's step, naming 0.25 dt_closed as safe;
  - at 0.95 dt_closed, which the plain bound calls stable (dt/dt_crit about 0.55), the energy
    grows by more than 20 % from 1 s to 5 s: the contacts that close and open in parallel with the bonds
    pump it;
  - at 0.25 dt_closed the same run keeps its energy within 0.5 % of what it holds after 1 s
    (the first second moves energy into the stiff modes, whose energy velocity Verlet
    overstates by up to r^2 / (1 - r^2), r = dt/dt_crit; it does not grow after that)."""
import os
import re
import lmp

OUT = os.path.join(lmp.ROOT, "out", "test_closed_contacts")
os.makedirs(OUT, exist_ok=True)
DECK = "tests/decks/noisy_layer.in"
spec = lmp.make_packing(os.path.join(OUT, "layer.data"), 2.0, 0.5, 3)
LINE = re.compile(r"critical dt = (\S+) s .*dt/dt_crit = ([0-9.]+):.*dt_closed = (\S+) s, dt/dt_closed = ([0-9.]+)")


def bounds(text):
    m = LINE.search(text)
    lmp.check(m is not None, "the check reports dt_crit and dt_closed")
    return [float(v) for v in m.groups()]


_, text = lmp.run(DECK, {"specimen": spec})
dt_crit, _, dt_closed, _ = bounds(text)
_, text = lmp.run(DECK, {"specimen": spec, "compress": 0.995})
dt_compressed = bounds(text)[0]
lmp.check(dt_closed < 0.8 * dt_crit and abs(dt_closed / dt_compressed - 1) < 0.02,
          "dt_closed %.5g s (dt_crit %.5g s) = the compressed packing's dt_crit %.5g s within 2 %%"
          % (dt_closed, dt_crit, dt_compressed))

rc, text = lmp.run(DECK, {"specimen": spec, "closed": 0.25, "dtaction": "error"}, check=False)
safe = re.findall(r"contacts closed \(allowed: closed 0.25\); a safe time step is (\S+) s", text)
lmp.check(rc != 0 and safe and abs(float(safe[0]) / (0.25 * dt_closed) - 1) < 1e-4,
          "closed 0.25 action error: stopped, a safe time step %s s = 0.25 dt_closed" % (safe[0] if safe else "?"))


def growth(frac, seconds=5.0):
    """dt/dt_crit, and the energy after `seconds` over that after 1 s."""
    dt = frac * dt_closed
    steps = int(round(seconds / dt))
    _, text = lmp.run(DECK, {"specimen": spec, "dt": dt, "steps": steps, "thevery": int(round(1.0 / dt))})
    e = [r["etot"] for r in lmp.thermo(text)]
    return bounds(text)[1], e[-1] / e[1]


ratio, g = growth(0.95)
lmp.check(ratio < 0.7 and g > 1.2, "at 0.95 dt_closed (%.2f dt_crit, called stable) the energy grows x%.3f from 1 s to 5 s"
          % (ratio, g))
ratio, g = growth(0.25)
lmp.check(abs(g - 1) < 0.005, "at 0.25 dt_closed the energy stays within 0.5 %% from 1 s to 5 s (x%.4f)" % g)
