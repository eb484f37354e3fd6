#!/usr/bin/env python3
"""dump ice/vtk, read back with VTK's XML readers (Python module), on two runs under mpirun -np 2:

plate  input/examples/plate_tension.in: run.pvd lists every frame with its four parts; the last
       frame holds as many bond lines as thermo counts intact bonds, as many break points and
       crack faces as broken bonds; the bonds' cell data obey Eq. 9 (sigma = -F^n/A + |M^s| R/I,
       R = 0.05 m), the line lengths match the strains; each break sits at the contact point of
       its two atoms as the particles part has them now (x_i + d r_i/(r_i + r_j)), its
       x_broken is the place fix ice/breaks logged, its crack face is normal to its axis.
wave   input/wave/wave.in on a 5.2 m floe that breaks (A2 = 5 mm at k2 = 1.2 1/m): every file
       in its folder is one the deck names (no clutter), every VTK file reads with no error or
       warning and has no appended data section (the arrays inline: Debian's ParaView 5.11
       cannot parse an appended one with a current libexpat), the frames' step numbers are
       zero-padded so that names sort in time order, run.pvd gives every part of a frame the
       same time, tau = 2 t / (2 pi / omega) from the frame's step, and every break marker lies
       within 1.5 radii of a particle centre of its frame.
3D     the same deck on a slab three diameters wide (-var dim 3) that breaks: every crack face is
       an octagon of the bond's radius centred on its break, normal to the break's axis."""
import glob
import math
import os
import re
import sys
import tempfile
import xml.etree.ElementTree as ET
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy
import lmp

sys.path.insert(0, os.path.join(lmp.ROOT, "scripts"))
import wavecases   # noqa: E402

OUT = os.path.join(lmp.ROOT, "out", "test_vtk")
os.makedirs(OUT, exist_ok=True)
messages = tempfile.NamedTemporaryFile(suffix=".log", delete=False).name   # VTK's errors and warnings
window = vtk.vtkFileOutputWindow()
window.SetFileName(messages)
window.SetAppend(1)
window.SetFlush(1)
vtk.vtkOutputWindow.SetInstance(window)


def read(path):
    before = os.path.getsize(messages) if os.path.exists(messages) else 0
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    said = open(messages, errors="replace").read()[before:] if os.path.exists(messages) else ""
    lmp.check(r.GetErrorCode() == 0 and not said and r.GetOutput().GetPoints() is not None,
              "%s reads with no error or warning%s" % (os.path.relpath(path, OUT), (": " + said[:300]) if said else ""),
              quiet=True)
    return r.GetOutput()


def arrays(data, *names):
    return [vtk_to_numpy(data.GetArray(n)) for n in names]


# ---- plate --------------------------------------------------------------------------------
plate = os.path.join(OUT, "plate")
_, text = lmp.run("input/examples/plate_tension.in", {"out": plate, "every": 3000, "dump_every": 500}, np=2)
last = lmp.thermo(text)[-1]
series = wavecases.frames(plate)
lmp.check([f.step for f in series] == list(range(0, 3001, 500)), "run.pvd lists the 7 frames, each with its 4 parts")
f = series[-1]
parts, bonds, breaks, cracks = (read(f.parts[p]) for p in wavecases.PARTS)

lmp.check(bonds.GetNumberOfLines() == last["nb[1]"], "%d bond lines = thermo's intact bonds" % bonds.GetNumberOfLines())
lmp.check(breaks.GetNumberOfPoints() == cracks.GetNumberOfCells() == last["nb[2]"] > 0,
          "%d break points and crack faces = thermo's broken bonds" % breaks.GetNumberOfPoints())
cd = bonds.GetCellData()
fn, mb, sigma, strain = arrays(cd, "fn", "mb", "sigma", "strain")
R = 0.05
A, I = math.pi * R * R, math.pi * R ** 4 / 4
lmp.check(np.allclose(-fn / A + mb * R / I, sigma, rtol=1e-9, atol=1e-6 * np.abs(sigma).max()), "cell data satisfy Eq. 9")
p = vtk_to_numpy(bonds.GetPoints().GetData())
lmp.check(np.allclose(np.linalg.norm(p[1::2] - p[0::2], axis=1), 0.1 * (1 + strain), rtol=1e-9),
          "line lengths = r0 (1 + strain)")

ids, radius = arrays(parts.GetPointData(), "id", "radius")
centre = dict(zip(ids.astype(int), vtk_to_numpy(parts.GetPoints().GetData())))
rad = dict(zip(ids.astype(int), radius))
q = vtk_to_numpy(breaks.GetPoints().GetData())
id1, id2, direction, x_broken = arrays(breaks.GetPointData(), "id1", "id2", "direction", "x_broken")
xi = np.array([centre[i] for i in id1])
d = np.array([centre[j] for j in id2]) - xi
lo, hi = (float(v) for v in re.findall(r"orthogonal box = \((\S+) \S+ \S+\) to \((\S+) ", text)[-1])
d[:, 0] -= (hi - lo) * np.round(d[:, 0] / (hi - lo))   # periodic in x: the nearest image
ri, rj = np.array([rad[i] for i in id1]), np.array([rad[j] for j in id2])
lmp.check(np.allclose(q, xi + d * (ri / (ri + rj))[:, None], atol=1e-9) and
          np.allclose(direction, d / np.linalg.norm(d, axis=1)[:, None], atol=1e-9),
          "every break at the contact point of its atoms now, direction their axis now")
logged = {(int(r[2]), int(r[3])): r[4:7] for r in np.loadtxt(os.path.join(plate, "breaks.txt"), ndmin=2)}
lmp.check(np.allclose(x_broken, [logged[(i, j)] for i, j in zip(id1, id2)], atol=1e-6),
          "x_broken = the contact point fix ice/breaks logged")
c = vtk_to_numpy(cracks.GetPoints().GetData())
face = c[1::2] - c[0::2]
lmp.check(np.allclose((face * direction).sum(axis=1), 0, atol=1e-12) and
          np.allclose(np.linalg.norm(face, axis=1), 2 * np.minimum(ri, rj)) and np.allclose(0.5 * (c[1::2] + c[0::2]), q),
          "crack faces: through the break point, normal to the axis, the bond's diameter long")

# ---- wave ---------------------------------------------------------------------------------
K2, OMEGA, DT = 1.2, 10.0, 1.24e-5
wave = os.path.join(OUT, "wave")
spec = lmp.make_packing(os.path.join(OUT, "floe.data"), 2 * math.pi / K2, 1.0, 4)
_, text = lmp.run("input/wave/wave.in", {"specimen": spec, "omega": OMEGA, "A2": 0.005, "ramp": 0.05,
                                          "tau_end": 1.0, "out": wave}, np=2)
rows = lmp.thermo(text)
series = wavecases.frames(wave)
names = sorted(os.listdir(wave))
expected = {"alpha.txt", "breaks.txt", "log.liggghts", "run.pvd"} | {
    os.path.basename(p) for f in series for p in f.parts.values()}
lmp.check(len(series) == 3 and set(names) == expected,
          "the wave run's folder holds what the deck names, nothing else: %s" % ", ".join(sorted(set(names) ^ expected)))
vtkfiles = [n for n in names if n.endswith((".vtp", ".pvd"))]
appended = [n for n in vtkfiles if "<AppendedData" in open(os.path.join(wave, n), errors="replace").read()]
lmp.check(not appended, "no VTK file has an appended data section%s" % (": " + ", ".join(appended) if appended else ""))
for n in vtkfiles:
    if n.endswith(".vtp"):
        read(os.path.join(wave, n))
lmp.check(True, "all %d .vtp files read with no error or warning" % (len(vtkfiles) - 1))
steps = [int(re.match(r"run_(\d+)_", n).group(1)) for n in names if n.endswith("_particles.vtp")]
lmp.check(all(re.match(r"run_\d{8}_", n) for n in vtkfiles if n != "run.pvd") and steps == sorted(steps),
          "step numbers zero-padded to 8 digits: the names sort in time order")
nramp = series[0].step
taus = [(f.step - nramp) * DT * OMEGA / math.pi for f in series]   # tau = 2 t / (2 pi / omega)
entries = ET.parse(os.path.join(wave, "run.pvd")).getroot().findall(".//DataSet")
lmp.check(len(entries) == 4 * len(series) and np.allclose([f.time for f in series], taus, atol=1e-9) and
          np.allclose([f.time for f in series], [0, 0.5, 1.0], atol=1e-3),
          "run.pvd: each frame's four parts at one time, tau = %s from the steps" % ", ".join("%.4f" % t for t in taus))
broke = rows[-1]["nb[2]"]
worst = 0.0
for f in series:
    parts, breaks = read(f.parts["particles"]), read(f.parts["breaks"])
    x = vtk_to_numpy(parts.GetPoints().GetData())
    r = vtk_to_numpy(parts.GetPointData().GetArray("radius"))
    tfield = vtk_to_numpy(parts.GetFieldData().GetArray("TimeValue"))[0]
    lmp.check(abs(tfield - f.time) < 1e-9, "tau %.3f: TimeValue field data = the .pvd's time" % f.time, quiet=True)
    q = vtk_to_numpy(breaks.GetPoints().GetData()) if breaks.GetNumberOfPoints() else np.empty((0, 3))
    box = float(re.findall(r"floe length L = (\S+) m", text)[0])   # periodic in x: the nearest image
    for m in q:
        dx = x - m
        dx[:, 0] -= box * np.round(dx[:, 0] / box)
        worst = max(worst, float((np.linalg.norm(dx, axis=1) / r).min()))
lmp.check(broke > 0 and worst < 1.5, "%d breaks; every marker within %.2f radii (< 1.5) of a particle centre of its frame"
          % (broke, worst))
os.unlink(messages)

# ---- 3D slab: crack faces are octagons ------------------------------------------------------
slab = lmp.make_packing(os.path.join(OUT, "slab.data"), 2 * math.pi / K2, 1.0, 4, layers=3)
wave3 = os.path.join(OUT, "wave3d")
_, text = lmp.run("input/wave/wave.in", {"specimen": slab, "omega": OMEGA, "A2": 0.005, "ramp": 0.05, "dim": 3,
                                          "tau_end": 0.5, "out": wave3}, np=2)
f = wavecases.frames(wave3)[-1]
breaks, cracks = read(f.parts["breaks"]), read(f.parts["cracks"])
q = vtk_to_numpy(breaks.GetPoints().GetData())
direction, = arrays(breaks.GetPointData(), "direction")
faces = wavecases.read_faces(f.parts["cracks"])
spoke = faces - q[:, None, :]
radius = np.linalg.norm(spoke, axis=2)
lmp.check(len(q) > 0 and cracks.GetNumberOfPolys() == len(q) and faces.shape[1] == 8 and
          np.allclose(radius, radius[:, :1]) and np.abs((spoke * direction[:, None, :]).sum(axis=2)).max() < 1e-9 and
          np.allclose(faces.mean(axis=1), q) and (radius[:, 0] > 0.03).all() and (radius[:, 0] < 0.07).all(),
          "3D slab: %d crack faces, octagons of the bond's radius (%.3f-%.3f m) centred on the break, normal to "
          "its axis" % (len(q), radius.min(), radius.max()))
