#!/usr/bin/env python3
"""Elastic bending of a thin floe under fix wave/ice against Euler-Bernoulli.

input/wave/wave.in on a floe 1 m thick and one wavelength long for k2 = 0.3 1/m (20.9 m, so
k2 h = 0.3 and the beam is thin: the shear correction tanh(b)/b, b = k2 h/2 sqrt(C11/G), is
under 2 %), A2 = 1 mm, omega = 10 1/s, seed spheres. Euler-Bernoulli with the imposed
u_y = A2 cos(k2 x - omega t) gives sigma_xx = E_eff eta A2 k2^2 cos(k2 x - omega t), eta the
depth from the mid-plane. Checked at the frames tau = 0 and 0.5 (the wave has moved a quarter
period on):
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
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy
import lmp

A2, K2, OMEGA, DT, E, PHI, E_EFF = 0.001, 0.3, 10.0, 1.24e-5, 6e9, 0.82, 2.99e9
L = 2 * math.pi / K2
OUT = os.path.join(lmp.ROOT, "out", "test_wave_bending")
os.makedirs(OUT, exist_ok=True)
spec = lmp.make_packing(os.path.join(OUT, "floe.data"), L, 1.0, 3)
L = lmp.data_length(spec)   # the deck's k2: one wavelength over the floe
K2 = 2 * math.pi / L
atoms = np.array(lmp.data_atoms(spec))
eta0 = dict(zip(atoms[:, 0].astype(int), atoms[:, 3] - atoms[:, 3].mean()))
run = os.path.join(OUT, "run")
_, text = lmp.run("input/wave/wave.in", {"specimen": spec, "omega": OMEGA, "A2": A2, "ramp": 0.1,
                                         "tau_end": 0.5, "out": run})
rows = lmp.thermo(text)
lmp.check(rows[-1]["nb[2]"] == 0, "elastic: no bond broke")
steps = sorted(int(f[10:-4]) for f in os.listdir(run) if f.startswith("particles_") and f[10:-4].isdigit())
lmp.check(len(steps) == 2, "frames at tau = 0 and 0.5")
for step in steps:
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(run, "particles_%d.vtp" % step))
    r.Update()
    p = r.GetOutput()
    x = vtk_to_numpy(p.GetPoints().GetData())[:, 0]
    pd = p.GetPointData()
    ids = vtk_to_numpy(pd.GetArray("id")).astype(int)
    s = vtk_to_numpy(pd.GetArray("sxx_E")) * E
    rad = vtk_to_numpy(pd.GetArray("radius"))
    eta = np.array([eta0[i] for i in ids])
    t = (step - steps[0]) * DT
    tau = 2 * t * OMEGA / (2 * math.pi)
    volume = np.pi * rad ** 2 / PHI   # per unit layer thickness D, as the deck's sigma_xx uses
    # bending moment per unit length in 32 slices; least squares M = a cos + b sin of the phase
    edges = np.linspace(0.0, L, 33)
    where = np.digitize(x % L, edges) - 1
    moment = np.bincount(where, weights=s * volume * eta, minlength=32)[:32] / (L / 32)
    phase = K2 * 0.5 * (edges[1:] + edges[:-1]) - OMEGA * t
    basis = np.stack([np.cos(phase), np.sin(phase)], axis=1)
    (a, b), *_ = np.linalg.lstsq(basis, moment, rcond=None)
    explained = 1.0 - ((moment - basis @ [a, b]) ** 2).sum() / ((moment - moment.mean()) ** 2).sum()
    offset = math.atan2(b, a)
    lmp.check(explained > 0.9 and abs(offset) < 0.1,
              "tau = %.1f: M(x) ~ cos(k2 x - omega t) explains %.1f %% of its variance, phase offset %.3f rad"
              % (tau, 100 * explained, offset))
    e_bend = math.hypot(a, b) / (A2 * K2 ** 2 * 1.0 ** 3 / 12.0)
    lmp.check(0.5 * E_EFF < e_bend < 0.8 * E_EFF,
              "tau = %.1f: flexural rigidity / (h^3/12) = %.3g GPa = %.2f E_eff (surface layers carry less)"
              % (tau, e_bend / 1e9, e_bend / E_EFF))
    inner = np.abs(eta) < 0.25
    c = eta[inner] * A2 * K2 ** 2 * np.cos(K2 * x[inner] - OMEGA * t)
    e_inner = (s[inner] * c).sum() / (c * c).sum()
    lmp.check(abs(e_inner - E_EFF) < 0.15 * E_EFF,
              "tau = %.1f: interior modulus %.3g GPa within 15 %% of E_eff %.3g GPa" % (tau, e_inner / 1e9, E_EFF / 1e9))
