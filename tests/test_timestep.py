#!/usr/bin/env python3
"""fix check/timestep/ice against the simulation itself (tests/decks/elastic_plate.in):
the predicted critical time step separates stable from unstable runs. At 0.97 dt_crit the total
energy stays within 2 % over 20,000 steps; at 1.05 dt_crit it grows more than tenfold. With
'action error' a time step above the limit stops the run with a message naming a safe step.
The seed's 1.24e-5 s is reported stable for the seed's parameters; 2 ranks give the same
dt_crit. An unbonded sphere (a rattler, 0.03 m) half the neighbor skin from the plate sets the
limit by the two-body oscillation of the stiffest contact spring it can close, 2/sqrt(k (1/m1 +
1/m2)) with k = max(K^n, 3.5 K^s) (the shear spring also turns both spheres, r^2/I = 2.5/m), on 1
and 2 ranks; thrown at the plate, it bounces off with the energy kept at 0.95 of that step and
gains energy at 1.1 of it."""
import math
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


def energy_growth(dt, **v):
    rc, text = run(steps=20000, dt=dt, thevery=1000, **v)
    e = [r["etot"] for r in lmp.thermo(text)]
    return max(e) / e[0]


g = energy_growth(0.97 * dt_crit)
lmp.check(g < 1.02, "at 0.97 dt_crit the energy stays bounded (max/initial %.4f)" % g)
g = energy_growth(1.05 * dt_crit)
lmp.check(g > 10, "at 1.05 dt_crit the run is unstable (energy x%.3g)" % g)

rc, text = run(steps=10, dt=1.05 * dt_crit, dtaction="error")
lmp.check(rc != 0 and "a safe time step is" in text, "action error stops the run and names a safe time step")

# a rattler: the analytic two-body bound, from the seed's material (input/common/seed_ice.in)
E, D, rho, d_r = 6.0e9, 0.1, 922.5, 0.03
k = max(E * D, 3.5 * E * D / 2.5)
mass = lambda d: rho * math.pi / 6.0 * d ** 3
dt_r = 2.0 / math.sqrt(k * (1.0 / mass(d_r) + 1.0 / mass(D)))
for np_ in (1, 2):
    rc, text = run(np=np_, steps=10, rattler=d_r)
    m = PAT.search(text)
    lmp.check(rc == 0 and m and abs(float(m.group(1)) / dt_r - 1) < 1e-6 and "unbonded sphere" in text,
              "rattler on %d rank(s): dt_crit %s s = 2/sqrt(k (1/m1 + 1/m2)) = %.6g s, named as the cause"
              % (np_, m.group(1) if m else "?", dt_r))
g = energy_growth(0.95 * dt_r, rattler=d_r)
lmp.check(g < 1.05, "the rattler's bounce at 0.95 of its bound keeps the energy (max/initial %.4f)" % g)
g = energy_growth(1.1 * dt_r, rattler=d_r)
lmp.check(g > 1.5, "at 1.1 of its bound the bounce gains energy (x%.3g)" % g)

# how accurate, not only whether bounded: the stiffest mode's energy under velocity Verlet lies
# between H and H / (1 - (w dt / 2)^2), so the reported error bound is r^2 / (1 - r^2) for
# r = dt/dt_crit, and the plate's measured energy error stays within it
BOUND = re.compile(r"dt/dt_crit = ([0-9.]+).*energy is off by up to ([0-9.eE+-]+)")
for frac in (0.3, 0.97):
    rc, text = run(steps=20000, dt=frac * dt_crit, thevery=100)
    m = BOUND.search(text)
    r = float(m.group(1)) if m else float("nan")
    e = [row["etot"] for row in lmp.thermo(text)]
    err = (max(e) - min(e)) / e[0]
    lmp.check(m and abs(float(m.group(2)) - r * r / (1 - r * r)) < 0.01 * float(m.group(2)) and err <= float(m.group(2)),
              "at %.2f dt_crit the check reports an energy error bound of %s, the plate's energy varies by %.2g"
              % (frac, m.group(2) if m else "?", err))

# nothing bonded, touching or within reach: no critical step, and not called stable
FREE = lmp.EMPTY_SCENE + """create_atoms 1 single -0.3 0 0
create_atoms 1 single 0.3 0 0
set atom * diameter 0.1 density 922.5
include input/common/contact.in
bond_style ice
bond_coeff 1 ${kn} ${ks} ${sigma_max} ${tau_max}
fix c all check/timestep/ice
fix nve all nve/sphere
timestep ${dt}
run 1
"""
with open("out/test_timestep_free.in", "w") as f:
    f.write(FREE)
rc, text = lmp.run("out/test_timestep_free.in", check=False)
line = next((l for l in text.splitlines() if l.startswith("check/timestep/ice:")), "")
lmp.check(rc == 0 and "nothing limits it yet" in line and "stable" not in line,
          "two spheres apart, no bond: the check says nothing limits the step (not 'critical dt = 0 ... stable')")
