#!/usr/bin/env python3
"""dump ice/vtk with dump_modify pieces yes (input/wave/wave.in -var pieces yes): each rank writes
its own piece of each part and rank 0 the .pvtp index; the same breaking floe as test
vtk_output (5.2 m, A2 = 5 mm at k2 = 1.2 1/m) on 2 ranks, run gathered and in pieces:
  - run.pvd lists .pvtp indices, each naming one piece a rank, and every piece and index reads
    with VTK's XML readers without an error or a warning; each particle piece holds fewer atoms
    than the floe (the ranks' own);
  - every frame's parts, read through the index, hold what the gathered run's hold: the same
    particles (id, position, radius, fragment), the same bonds (ids, strain), the same breaks
    (ids, step, mode; the place where the pieces' atoms are, the same point up to a periodic
    image of the floe);
  - scripts/run-wave --pieces on 2 ranks (the coarse Case 2-7 floe to tau = 0.5): its frames are
    .pvtp indices and its result.json and fragments.txt are made from them (every atom counted)."""
import json
import math
import os
import subprocess
import sys
import tempfile
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy
import lmp

sys.path.insert(0, os.path.join(lmp.ROOT, "scripts"))
import wavecases   # noqa: E402

OUT = os.path.join(lmp.ROOT, "out", "test_vtk_pieces")
os.makedirs(OUT, exist_ok=True)
messages = tempfile.NamedTemporaryFile(suffix=".log", delete=False).name
window = vtk.vtkFileOutputWindow()
window.SetFileName(messages)
window.SetAppend(1)
window.SetFlush(1)
vtk.vtkOutputWindow.SetInstance(window)

K2 = 1.2
spec = lmp.make_packing(os.path.join(OUT, "floe.data"), 2 * math.pi / K2, 1.0, 4)
runs = {}
for pieces in ("no", "yes"):
    runs[pieces] = os.path.join(OUT, pieces)
    lmp.run("input/wave/wave.in", {"specimen": spec, "omega": 10.0, "A2": 0.005, "ramp": 0.05, "tau_end": 1.0,
                                    "out": runs[pieces], "pieces": pieces}, np=2)
L = lmp.data_box(spec)[0]


def read(path):
    before = os.path.getsize(messages)
    r = wavecases.poly_reader(path)
    r.Update()
    said = open(messages, errors="replace").read()[before:]
    lmp.check(r.GetErrorCode() == 0 and not said, "%s reads without an error or a warning%s"
              % (os.path.relpath(path, OUT), (": " + said[:300]) if said else ""), quiet=True)
    return r.GetOutput()


def cols(poly, data, *names):
    return np.column_stack([vtk_to_numpy(data(poly).GetArray(n)).reshape(poly.GetNumberOfPoints()
                            if data == point else poly.GetNumberOfCells(), -1) for n in names])


point = lambda p: p.GetPointData()
cell = lambda p: p.GetCellData()

gathered, pieced = wavecases.frames(runs["no"]), wavecases.frames(runs["yes"])
lmp.check(len(gathered) == len(pieced) == 3 and all(f.parts[k].endswith(".pvtp") for f in pieced for k in f.parts),
          "run.pvd lists the 3 frames, each part a .pvtp index")
pieces = sorted(n for n in os.listdir(runs["yes"]) if n.endswith(".vtp"))
lmp.check(len(pieces) == 3 * 4 * 2 and all(n.rsplit("_", 1)[1] in ("0.vtp", "1.vtp") for n in pieces),
          "one piece a part, frame and rank (%d files)" % len(pieces))
for n in pieces:
    read(os.path.join(runs["yes"], n))
atoms = read(gathered[-1].parts["particles"]).GetNumberOfPoints()
sizes = [read(os.path.join(runs["yes"], n)).GetNumberOfPoints() for n in pieces if "_particles_" in n]
lmp.check(all(0 < s < atoms for s in sizes), "each particle piece holds a rank's share (%s of %d atoms)"
          % (sorted(set(sizes)), atoms))

for g, p in zip(gathered, pieced):
    a, b = read(g.parts["particles"]), read(p.parts["particles"])
    ka, kb = (np.column_stack([cols(x, point, "id", "radius", "c_frag"), vtk_to_numpy(x.GetPoints().GetData())])
              for x in (a, b))
    ka, kb = ka[np.argsort(ka[:, 0])], kb[np.argsort(kb[:, 0])]
    lmp.check(ka.shape == kb.shape and np.array_equal(ka, kb),
              "tau %.2f: the same %d particles (id, radius, fragment, position)" % (g.time, len(ka)))
    a, b = read(g.parts["bonds"]), read(p.parts["bonds"])
    ka, kb = (cols(x, cell, "id1", "id2", "strain") for x in (a, b))
    ka, kb = ka[np.lexsort(ka[:, 1::-1].T)], kb[np.lexsort(kb[:, 1::-1].T)]
    lmp.check(ka.shape == kb.shape and np.array_equal(ka, kb), "tau %.2f: the same %d bonds" % (g.time, len(ka)))
    a, b = read(g.parts["breaks"]), read(p.parts["breaks"])
    ka, kb = (np.column_stack([cols(x, point, "id1", "id2", "step", "mode"), vtk_to_numpy(x.GetPoints().GetData())])
              for x in (a, b))
    ka, kb = ka[np.lexsort(ka[:, 1::-1].T)], kb[np.lexsort(kb[:, 1::-1].T)]
    dx = (kb[:, 4] - ka[:, 4]) / L if len(ka) == len(kb) else np.ones(1)
    lmp.check(ka.shape == kb.shape and np.array_equal(ka[:, :4], kb[:, :4]) and
              np.allclose(dx, np.round(dx), atol=1e-9) and np.allclose(ka[:, 5:], kb[:, 5:], atol=1e-9),
              "tau %.2f: the same %d breaks, at the same points (up to a periodic image)" % (g.time, len(ka)))

# scripts/run-wave --pieces on 2 ranks (the coarse Case 2-7 floe to tau = 0.5): its frames are the
# pieces' indices, and the run is summarized from them as a gathered run is (result.json, every
# atom in a fragment of fragments.txt)
RW = os.path.join(OUT, "run-wave")
p = subprocess.run(["/usr/bin/python3", os.path.join(lmp.ROOT, "scripts", "run-wave"), "2-7", "--coarse", "--np", "2",
                    "--pieces", "--tau-end", "0.5", "--quiet", "--out", RW, "--exe", lmp.binary()],
                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=lmp.ROOT)
frames = wavecases.frames(RW) if p.returncode == 0 else []
lmp.check(p.returncode == 0 and len(frames) == 2 and all(f.parts[k].endswith(".pvtp") for f in frames for k in f.parts),
          "run-wave --pieces --np 2: its 2 frames are .pvtp indices" + ("" if p.returncode == 0 else ":\n" + p.stdout[-1500:]))
res = json.load(open(os.path.join(RW, "result.json")))
frag = np.loadtxt(os.path.join(RW, "fragments.txt"), ndmin=2)
lmp.check(res["np"] == 2 and int(frag[:, 1].sum()) == res["atoms"] == read(frames[-1].parts["particles"]).GetNumberOfPoints(),
          "run-wave --pieces: result.json on 2 ranks, its fragments.txt holds all %d atoms of the last frame" % res["atoms"])
