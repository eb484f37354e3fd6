#!/usr/bin/env python3
"""fix ice/servo in the calibration deck (input/calibration/uniaxial.in -var sides servo), on a
2.5 m x 5 m specimen of scripts/make-packing, in tension up to a strain of 4e-4 (elastic), against
the same deck with a fixed periodic width (the deck's default) and with free sides:
  - the servo holds sigma_xx near 0 while the specimen is loaded (strain > 1e-4): sigma_xx is
    the lag of a proportional servo, K tau nu times the axial strain rate (the rate of the width
    times K tau), to 10 % at every output, which is under 2 % of the axial stress at the end;
  - the specimen narrows under tension: nu = -lateral/axial strain in (0.15, 0.4);
  - uniaxial stress both ways: the servo's modulus equals the free-sided one (no lateral
    stress either way) within 4 %, and the fixed width is stiffer than both by at least 4 %;
  - on 2 ranks the servo gives the same curve and width (1e-6);
  - a 3D slab (1.25 m x 2.5 m x 3 mean diameters, -var dim 3): the x and the z servo each hold
    their stress at their own lag (K tau nu_d rate, nu_d from that direction's lateral strain) to
    15 % while loaded, the slab narrows alike in x and z (the two nu within 15 %: a random
    packing is isotropic but for its sample), and the fixed periodic sides (plane strain in x and
    z) are stiffer by at least 4 %."""
import os
import numpy as np
import lmp

OUT = os.path.join(lmp.ROOT, "out", "test_servo")
os.makedirs(OUT, exist_ok=True)
spec = lmp.make_packing(os.path.join(OUT, "specimen.data"), 2.5, 5.0, 1)
RATE, TAU, E = 0.0025, 0.005, 6e9


def run(sides, np_=1, specimen=spec, dim=2):
    out = os.path.join(OUT, "%s_np%d_dim%d" % (sides, np_, dim))
    lmp.run("input/calibration/uniaxial.in", {"mode": "tension", "specimen": specimen, "out": out, "strain_end": 4e-4,
                                              "every": 50, "sides": sides, "servo_tau": TAU, "dim": dim}, np=np_)
    t = np.loadtxt(os.path.join(out, "stress_strain.txt"), ndmin=2)
    lat = np.loadtxt(os.path.join(out, "lateral.txt"), ndmin=2) if sides == "servo" else None
    return t, lat


def modulus(t):
    m = (t[:, 0] > 1e-4) & (t[:, 0] < 4e-4)
    return np.polyfit(t[m, 0], t[m, 1], 1)[0]


servo, lat = run("servo")
fixed, _ = run("periodic")
free, _ = run("free")
loaded = lat[:, 0] > 1e-4
nu = -np.polyfit(lat[loaded, 0], lat[loaded, 2], 1)[0]
lmp.check(0.15 < nu < 0.4, "the specimen narrows under tension: nu = %.3f" % nu)
lag = E * TAU * nu * RATE
off = np.abs(lat[loaded, 1] / lag - 1).max()
lmp.check(off < 0.1 and lag < 0.02 * servo[-1, 1],
          "servo: sigma_xx = its lag K tau nu rate = %.0f Pa within %.1f %% (< 10 %%) at every output while loaded; "
          "%.2f %% of the axial stress at the end" % (lag, 100 * off, 100 * lag / servo[-1, 1]))
Es, Ef, Ec = modulus(servo), modulus(free), modulus(fixed)
lmp.check(abs(Es / Ef - 1) < 0.04 and Ec > 1.04 * max(Es, Ef),
          "uniaxial stress: servo %.3f GPa = free sides %.3f GPa (4 %%); fixed width stiffer: %.3f GPa"
          % (Es / 1e9, Ef / 1e9, Ec / 1e9))
servo2, lat2 = run("servo", 2)
lmp.check(servo2.shape == servo.shape and np.allclose(servo2[:, 1], servo[:, 1], rtol=1e-6, atol=1e-6 * np.abs(servo[:, 1]).max())
          and np.allclose(lat2[:, 2], lat[:, 2], rtol=1e-6, atol=1e-9),
          "2 ranks: the same stress-strain curve and lateral strain")

slab = lmp.make_packing(os.path.join(OUT, "slab.data"), 1.25, 2.5, 1, layers=3)
servo3, lat3 = run("servo", specimen=slab, dim=3)
fixed3, _ = run("periodic", specimen=slab, dim=3)
loaded = lat3[:, 0] > 1e-4
nus, offs = [], []
for stress, strain in ((1, 2), (3, 4)):   # lateral.txt: strain, sigma_xx, lateral x, sigma_zz, lateral z
    nu_d = -np.polyfit(lat3[loaded, 0], lat3[loaded, strain], 1)[0]
    nus.append(nu_d)
    offs.append(np.abs(lat3[loaded, stress] / (E * TAU * nu_d * RATE) - 1).max())
lmp.check(min(nus) > 0.05 and abs(nus[0] / nus[1] - 1) < 0.15 and max(offs) < 0.15,
          "3D slab: nu %.3f in x, %.3f in z; each servo at its lag within %.1f %% and %.1f %% (< 15 %%)"
          % (nus[0], nus[1], 100 * offs[0], 100 * offs[1]))
Es3, Ec3 = modulus(servo3), modulus(fixed3)
lmp.check(Ec3 > 1.04 * Es3, "3D slab: free of lateral stress %.3f GPa, fixed periodic sides stiffer: %.3f GPa"
          % (Es3 / 1e9, Ec3 / 1e9))
