#!/usr/bin/env python3
"""fix wave/ice on a small elastic floe (input/wave/wave.in; 5.24 m = one wavelength for
k2 = 1.2 1/m, 1 m thick, A2 = 1 mm, omega = 10 1/s): at the VTK frames tau = 0, 0.5 and 1 every
particle's vertical displacement from the packing equals the imposed A2 cos(k2 x - omega t)
within 1 % of A2 (after the preparation to A2 cos(k2 x)), and no bond breaks; the run on
2 ranks gives the same displacements, and so does the deck with fix wave/ice placed after the
integrator. The same holds for a 3D slab three diameters wide (-var dim 3, periodic in z), where
no particle leaves the slab, and for the floe tiled twice along x with two wavelengths over it
(-var waves 2: the same wave, each copy moving as the one floe does); -var waves 1.5 stops with
a message."""
import math
import os
import sys
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy
import lmp

sys.path.insert(0, os.path.join(lmp.ROOT, "scripts"))
import wavecases   # noqa: E402

A2, K2, OMEGA, DT = 0.001, 1.2, 10.0, 1.24e-5
OUT = os.path.join(lmp.ROOT, "out", "test_wave_field")
os.makedirs(OUT, exist_ok=True)
spec = lmp.make_packing(os.path.join(OUT, "floe.data"), 2 * math.pi / K2, 1.0, 4)
K2 = 2 * math.pi / wavecases.data_spheres(spec)[0]   # the deck's: one wavelength over the floe
atoms = np.array(lmp.data_atoms(spec))
y0 = dict(zip(atoms[:, 0].astype(int), atoms[:, 3]))


def frames(np_, deck="input/wave/wave.in", name="", specimen=spec, dim=2, waves=1):
    out = os.path.join(OUT, "np%d%s" % (np_, name))
    _, text = lmp.run(deck, {"specimen": specimen, "omega": OMEGA, "A2": A2, "dim": dim,
                             "ramp": 0.05, "tau_end": 1.0, "out": out, "waves": waves}, np=np_)
    res = []
    for f in wavecases.frames(out):
        r = vtk.vtkXMLPolyDataReader()
        r.SetFileName(f.parts["particles"])
        r.Update()
        p = vtk_to_numpy(r.GetOutput().GetPoints().GetData())
        ids = vtk_to_numpy(r.GetOutput().GetPointData().GetArray("id")).astype(int)
        res.append((f.step, ids, p))
    return res, lmp.thermo(text)


def follows_the_wave(f, rows, y0, k2, what):
    nramp = f[0][0]
    lmp.check(len(f) == 3 and rows[-1]["nb[2]"] == 0, "%s: three frames (tau = 0, 0.5, 1), elastic: no bond broke" % what)
    for step, ids, p in f:
        t = (step - nramp) * DT
        uy = p[:, 1] - np.array([y0[i] for i in ids])
        err = np.abs(uy - A2 * np.cos(k2 * p[:, 0] - OMEGA * t)).max() / A2
        lmp.check(err < 0.01, "%s, tau = %.2f: y displacement = A2 cos(k2 x - omega t) within %.2e A2"
                  % (what, 2 * t * OMEGA / (2 * math.pi), err))


f1, rows = frames(1)
follows_the_wave(f1, rows, y0, K2, "layer")
f2, _ = frames(2)
same = all(np.allclose(a[2][np.argsort(a[1])], b[2][np.argsort(b[1])], atol=1e-9) for a, b in zip(f1, f2))
lmp.check(len(f2) == len(f1) and same, "the same displacements on 2 ranks")

# the same deck with the wave fix defined after the integrator (fix ice/2d integrate yes)
lines = open(os.path.join(lmp.ROOT, "input", "wave", "wave.in")).read().splitlines()
wave = next(i for i, l in enumerate(lines) if l.startswith("fix wave "))
nve = next(i for i, l in enumerate(lines) if l.startswith("fix nve ") or "\"fix nve " in l)   # the integrator
lines.insert(nve, lines.pop(wave))
after = os.path.join(OUT, "wave_after_nve.in")
open(after, "w").write("\n".join(lines) + "\n")
f3, _ = frames(1, after, "_after")
same = all(np.allclose(a[2][np.argsort(a[1])], b[2][np.argsort(b[1])], atol=1e-12) for a, b in zip(f1, f3))
lmp.check(len(f3) == len(f1) and same, "the same displacements with fix wave/ice after the integrator")

# a 3D slab, three mean diameters wide in z (periodic)
slab = lmp.make_packing(os.path.join(OUT, "slab.data"), 2 * math.pi / 1.2, 1.0, 4, layers=3)
atoms3 = np.array(lmp.data_atoms(slab))
f4, rows4 = frames(1, name="_3d", specimen=slab, dim=3)
follows_the_wave(f4, rows4, dict(zip(atoms3[:, 0].astype(int), atoms3[:, 3])),
                 2 * math.pi / wavecases.data_spheres(slab)[0], "3D slab")
lmp.check(all(len(ids) == len(atoms3) for _, ids, _ in f4), "3D slab: all %d spheres in every frame" % len(atoms3))

# two wavelengths: the floe tiled twice along x (wavecases.tiled: copy 2's IDs + n, x + L) with
# -var waves 2 has the one floe's k2, and each copy moves as the one floe does (to round-off)
n, L = len(atoms), wavecases.data_spheres(spec)[0]
f5, rows5 = frames(1, name="_x2", specimen=wavecases.tiled(spec, 2, OUT), waves=2)
y0x2 = {**y0, **{i + n: y for i, y in y0.items()}}
follows_the_wave(f5, rows5, y0x2, K2, "two wavelengths (the floe tiled twice, -var waves 2)")
lmp.check(len(f5) == len(f1) and all(len(ids5) == 2 * len(ids1) for (_, ids1, _), (_, ids5, _) in zip(f1, f5)),
          "two wavelengths: both copies' spheres in every frame")
worst = 0.0
for (_, ids1, p1), (_, ids5, p5) in zip(f1, f5):
    one = p1[np.argsort(ids1)]
    both = p5[np.argsort(ids5)]
    second = both[n:] - np.array([L, 0.0, 0.0])
    for copy in (both[:n], second):
        d = copy - one
        d[:, 0] -= L * np.round(d[:, 0] / L)   # x across the period
        worst = max(worst, np.abs(d).max())
lmp.check(worst < 1e-9, "two wavelengths: each copy's spheres where the one floe's are "
          "(largest difference %.1e m)" % worst)
rc, text = lmp.run("input/wave/wave.in", {"specimen": spec, "waves": 1.5, "out": os.path.join(OUT, "waves_bad")},
                   check=False)
lmp.check(rc != 0 and "ERROR: wave.in -var waves 1.5: the wavelengths over the periodic floe must be a whole number >= 1"
          in text and "Loop time" not in text,
          "-var waves 1.5 stops before any run (exit %d), naming the variable and what is allowed" % rc)
