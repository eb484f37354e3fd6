#!/usr/bin/env python3
"""Elastic bending of a thin floe under fix wave/ice against Euler-Bernoulli.

input/wave/wave.in on a floe 1 m thick and one wavelength long for k2 = 0.3 1/m (20.9 m, so
k2 h = 0.3 and the beam is thin: the shear correction tanh(b)/b, b = k2 h/2 sqrt(C11/G), is
under 2 %), A2 = 1 mm, omega = 10 1/s, seed spheres. Euler-Bernoulli with the imposed
u_y = A2 cos(k2 x - omega t) gives sigma_xx = E_eff eta A2 k2^2 cos(k2 x - omega t), eta the
depth from the mid-plane. Checked at the frames tau = 0 and 0.5 (the wave has moved a quarter
period on), with scripts/wavecases.py's bending():
  - no bond breaks (elastic regime);
  - the bending moment M(x) = sum(sigma_i V_i eta_i) over 32 slices of the floe follows
    cos(k2 x - omega t): the fit explains at least 90 % of its variance (per particle, the random
    packing's force chains scatter the stress), and its phase is the travelling wave's within
    0.1 rad (1.6 % of a wavelength; the undamped floe keeps a little of the axial motion the
    preparation started);
  - in the interior (|eta| < 0.25 m) the modulus is the calibration's E_eff = 2.99 GPa
    (docs/calibration.md) within 15 %;
  - the flexural rigidity, the amplitude of M(x) over A2 k2^2 against the continuum
    E_eff h^3/12, is between 0.5 and 0.8 of E_eff's: the two particle layers at each free
    surface have fewer bonds and carry less (docs/wave-cases.md), so the surface stress falls
    below E_eff (h/2) A2 k2^2 by about a third at this resolution (10 spheres through h)."""
import math
import os
import sys
import lmp

sys.path.insert(0, os.path.join(lmp.ROOT, "scripts"))
import wavecases   # noqa: E402

A2, OMEGA, DT, E_EFF = 0.001, 10.0, 1.24e-5, 2.99e9
OUT = os.path.join(lmp.ROOT, "out", "test_wave_bending")
os.makedirs(OUT, exist_ok=True)
spec = lmp.make_packing(os.path.join(OUT, "floe.data"), 2 * math.pi / 0.3, 1.0, 3)
run = os.path.join(OUT, "run")
_, text = lmp.run("input/wave/wave.in", {"specimen": spec, "omega": OMEGA, "A2": A2, "ramp": 0.1,
                                         "tau_end": 0.5, "out": run})
lmp.check(lmp.thermo(text)[-1]["nb[2]"] == 0, "elastic: no bond broke")
frames = wavecases.bending(run, spec, A2, OMEGA, DT)
lmp.check(len(frames) == 2, "frames at tau = 0 and 0.5")
for f in frames:
    lmp.check(f["explained"] > 0.9 and abs(f["offset"]) < 0.1,
              "tau = %.1f: M(x) ~ cos(k2 x - omega t) explains %.1f %% of its variance, phase offset %.3f rad"
              % (f["tau"], 100 * f["explained"], f["offset"]))
    lmp.check(0.5 * E_EFF < f["E_bend"] < 0.8 * E_EFF,
              "tau = %.1f: flexural rigidity / (h^3/12) = %.3g GPa = %.2f E_eff (surface layers carry less)"
              % (f["tau"], f["E_bend"] / 1e9, f["E_bend"] / E_EFF))
    lmp.check(abs(f["E_inner"] - E_EFF) < 0.15 * E_EFF, "tau = %.1f: interior modulus %.3g GPa within 15 %% of "
              "E_eff %.3g GPa" % (f["tau"], f["E_inner"] / 1e9, E_EFF / 1e9))
