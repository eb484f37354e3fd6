#!/usr/bin/env python3
"""dump ice/bond/vtk on the example plate under mpirun -np 2, read back with VTK's Python
module: the .pvd lists every frame with both parts; the last frame holds as many bond lines as
thermo counts intact bonds (state 0) plus broken ones (state = mode), and as many break points
as broken bonds; the cell data of the intact bonds obey Eq. 9
(sigma = -F^n/A + |M^s| R/I, R = 0.05 m) and the line lengths match the strains."""
import math
import os
import xml.etree.ElementTree as ET
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy
import lmp

out = os.path.join(lmp.ROOT, "out", "test_vtk")
os.makedirs(out, exist_ok=True)
_, text = lmp.run("input/examples/plate_tension.in", {"out": out, "every": 3000, "dump_every": 500}, np=2)
rows = lmp.thermo(text)
last = rows[-1]

frames = ET.parse(os.path.join(out, "bonds.pvd")).getroot().findall(".//DataSet")
steps = sorted({int(f.get("file").split("_")[1]) for f in frames})
lmp.check(steps == list(range(0, 3001, 500)) and len(frames) == 2 * len(steps),
          "bonds.pvd lists %d frames, each with a bonds and a breaks part" % len(steps))
lmp.check(all(os.path.exists(os.path.join(out, f.get("file"))) for f in frames), "every listed file exists")


def read(name):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(os.path.join(out, name))
    r.Update()
    return r.GetOutput()


bonds = read("bonds_3000_bonds.vtp")
breaks = read("bonds_3000_breaks.vtp")
state = vtk_to_numpy(bonds.GetCellData().GetArray("state"))
lmp.check(bonds.GetNumberOfLines() == last["nb[1]"] + last["nb[2]"] and (state == 0).sum() == last["nb[1]"],
          "%d bond lines: the intact bonds of thermo (state 0) and the broken ones" % bonds.GetNumberOfLines())
lmp.check(set(np.unique(state[state > 0])) <= {1, 2} and (state > 0).sum() == last["nb[2]"],
          "broken bonds carry their mode as state (1 tensile, 2 shear)")
lmp.check(breaks.GetNumberOfPoints() == last["nb[2]"] > 0,
          "%d break points = broken bonds in thermo" % breaks.GetNumberOfPoints())

cd = bonds.GetCellData()
col = {name: vtk_to_numpy(cd.GetArray(name))[state == 0] for name in ("fn", "mb", "sigma", "strain")}
R = 0.05
A, I = math.pi * R * R, math.pi * R ** 4 / 4
sigma = -col["fn"] / A + col["mb"] * R / I
lmp.check(np.allclose(sigma, col["sigma"], rtol=1e-9, atol=1e-6 * np.abs(col["sigma"]).max()),
          "cell data satisfy Eq. 9")
p = vtk_to_numpy(bonds.GetPoints().GetData())
length = np.linalg.norm(p[1::2] - p[0::2], axis=1)[state == 0]
lmp.check(np.allclose(length, 0.1 * (1 + col["strain"]), rtol=1e-9), "line lengths = r0 (1 + strain)")
d = vtk_to_numpy(breaks.GetPointData().GetArray("direction"))
lmp.check(np.allclose(np.linalg.norm(d, axis=1), 1.0), "break directions are unit vectors")
