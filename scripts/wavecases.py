"""The seed's Table 1 wave/ice cases for the scripts run-wave, run-table and plot-wave-table:
the table (input/wave/cases.txt), the floe of each case, and the summary of a finished run
(result.json: alpha, the seed's fragment length, the real fragments, run time).

A run's result.json is written last, atomically, and only by a run that finished (run-wave
removes the previous run's outputs first, and holds the folder's lock, .run.lock, while it
runs); read_result() trusts it only if it is complete and newer than the run's log. Floes are
made under a lock of their own, so two runs that need the same floe make it once.

A module, not a command: `import wavecases` from a script in scripts/."""
import argparse
import hashlib
import json
import math
import os
import re
import subprocess

import icecli as ic

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXE = os.path.join(ROOT, "build", "bin", "liggghts")
SIZES = {"fine": (0.075, 0.125), "coarse": (0.15, 0.25)}   # sphere diameters [m]


# the keys every result.json holds (summarize()); a result without them is not trusted
RESULT_KEYS = ("case", "size", "D", "dt", "transmission", "np", "tau_end", "period", "A1", "k2_table", "k2", "A2",
               "omega", "L", "atoms", "bonds_created", "bonds_broken", "tensile", "shear", "lost", "alpha",
               "alpha_max", "tau_95", "l_seed", "fragments", "fragments_initial", "fragments_multi",
               "fragment_length_per_atom", "fragment_length_median_multi", "largest_fragment_atoms",
               "largest_fragment_length", "loop_s", "wall_s")
# what a run writes into its folder (removed before a run starts, so that none is left from an earlier one)
# (with the VTK files of earlier versions: particles_*.vtp, bonds.pvd)
RUN_OUTPUTS = re.compile(r"^(result\.json|fragments\.txt|alpha\.txt|breaks\.txt|log\.liggghts|screen\.txt|run\.pvd|"
                         r"run_\d+_(particles|bonds|breaks|cracks)(_\d+\.vtp|\.vtp|\.pvtp)|frames\.png|figure_.*\.png|paraview_.*\.png|"
                         r"bonds\.pvd|particles_\d+\.vtp|particles_boundingBox_\d+\.vtr|bonds_\d+_(bonds|breaks)\.vtp)$")
PARTS = ("particles", "bonds", "breaks", "cracks")   # the parts of a frame of dump ice/vtk


class Unfinished(Exception):
    """A run folder whose outputs are not those of a finished run; the text says why."""


def cases():
    """Table 1 as {case: {period, omega, A1, k2, A2}}, in the table's order."""
    path = os.path.join(ROOT, "input", "wave", "cases.txt")
    table = {}
    try:
        lines = open(path).read().splitlines()
    except OSError as e:
        ic.fail("cannot read %s: %s" % (path, e.strerror or e))
    for k, line in enumerate(lines, 1):
        w = line.split()
        if w and not w[0].startswith("#"):
            try:
                v = [float(x) for x in w[1:6]]
                if len(v) < 5 or not all(math.isfinite(x) and x > 0 for x in v):
                    raise ValueError
            except ValueError:
                ic.fail("%s line %d: expected 'case period omega A1 k2 A2' (numbers > 0)" % (path, k))
            table[w[0]] = dict(zip(("period", "omega", "A1", "k2", "A2"), v))
    if not table:
        ic.fail("%s: no cases" % path)
    return table


def tau_end(text):
    """The argparse type of --tau-end: a number >= 0.25 (the deck runs the travelling wave in
    whole VTK frames of 0.5 tau, rounded)."""
    v = ic.number(float, 0, lo_open=True)(text)
    if v < 0.25:   # the deck's round(2 tau_end) frames: none below 0.25
        raise argparse.ArgumentTypeError("must be at least 0.25 (the deck runs whole VTK frames of 0.5 tau), "
                                         "got '%s'" % text)
    return v


def computed_transmission(c, exe=EXE):
    """The case with omega, k2 and A2 from the package's Fox & Squire solver (h = 1 m, H = 100 m)."""
    tool = os.path.join(os.path.dirname(exe), "ice-wave")
    if not os.access(tool, os.X_OK):
        ic.fail("--transmission computed needs the tool %s (built with the engine)" % tool)
    p = subprocess.run([tool, "--period", repr(c["period"]), "--thickness", "1", "--depth", "100",
                        "--amplitude", repr(c["A1"]), "--json"], stdout=subprocess.PIPE, text=True)
    try:
        r = json.loads(p.stdout) if p.returncode == 0 else None
        return dict(c, omega=float(r["omega"]), k2=float(r["k2"]), A2=float(r["A2"]))
    except (ValueError, TypeError, KeyError):
        ic.fail("%s failed for period %g s, A1 = %g m (exit %d)" % (tool, c["period"], c["A1"], p.returncode))


def diameters(size):
    """Sphere diameters of a size: 'fine' (the seed's), 'coarse', or 'dD' (uniform in
    [0.75 D, 1.25 D], as the seed's range about its mean)."""
    return SIZES[size] if size in SIZES else (0.75 * float(size[1:]), 1.25 * float(size[1:]))


def mean_diameter(size):
    return 0.5 * sum(diameters(size))


def make_packing(path, width, height, dmin, dmax, seed, quiet=False, layers=1):
    """A packing from scripts/make-packing at path (quasi-2D, or a 3D slab of `layers` mean
    diameters in z), made only if it is not there yet. Made under a lock (.NAME.lock beside it):
    a second process that needs the same packing meanwhile waits and then uses it;
    make-packing writes it atomically, so nobody reads half a file."""
    if os.path.isfile(path):
        return path
    folder, name = os.path.split(os.path.abspath(path))
    with ic.Lock(os.path.join(folder, ".%s.lock" % name), wait=True,
                 waiting="waiting for another process that makes %s" % path):
        if not os.path.isfile(path):
            rc = ic.call(["/usr/bin/python3", os.path.join(ROOT, "scripts", "make-packing"), "--width", repr(width),
                          "--height", repr(height), "--layers", str(layers), "--dmin", repr(dmin), "--dmax",
                          repr(dmax), "--seed", str(seed), "-o", path], stdout=subprocess.DEVNULL if quiet else None)
            if rc != 0:
                ic.fail("could not make the packing %s (scripts/make-packing exit %d)" % (path, rc))
    return path


def tiled(floe, times, folder):
    """The packing `floe` (a data file of scripts/make-packing, periodic in x) repeated `times`
    times along x (atom IDs and x shifted by the packing's count and period per copy), written
    to folder (again when the packing is newer): a periodic floe `times` as long, which carries
    the packing's wave with wave.in's -var waves `times`."""
    if times == 1:
        return floe
    path = os.path.join(folder, "%s_x%d.data" % (os.path.basename(floe)[:-5], times))
    if os.path.isfile(path) and os.path.getmtime(path) >= os.path.getmtime(floe):
        return path
    parts = open(floe).read().split("\nAtoms\n\n")
    rows = [l.split() for l in parts[-1].strip().splitlines()]
    n = len(rows)
    head = parts[0]
    box = re.compile(r"^\S+ \S+ xlo xhi$", re.M)
    if len(parts) != 2 or not box.search(head) or not re.search(r"^%d atoms$" % n, head, re.M) or any(len(w) != 8 for w in rows):
        raise ic.BadFile("%s: not a packing of scripts/make-packing (a header with its atoms and x bounds, then "
                         "as many Atoms rows of 8 columns)" % floe)
    lo, hi = box_bounds(floe)[0]
    title, rest = head.split("\n", 1)
    rest = re.sub(r"^%d atoms$" % n, "%d atoms" % (n * times), rest, flags=re.M)
    rest = box.sub("%r %r xlo xhi" % (lo, lo + times * (hi - lo)), rest)
    lines = ["%d %s %r %s" % (int(w[0]) + m * n, w[1], float(w[2]) + m * (hi - lo), " ".join(w[3:]))
             for m in range(times) for w in rows]
    ic.write_text(path, "%s, tiled %d times along x\n%s\nAtoms\n\n%s\n"
                  % (title, times, rest, "\n".join(lines)))
    return path


def layered(size, layers):
    """The name of a size with its layers: 'fine', or 'fine_l8' for a 3D slab 8 diameters wide."""
    return size if layers == 1 else "%s_l%d" % (size, layers)


def floe(c, size, seed, quiet=False, layers=1):
    """The floe of a case (h = 1 m, L = 2 pi/k2, periodic in x; layers > 1: a 3D slab, periodic
    in z too), made by scripts/make-packing the first time; floes are shared by the cases of
    equal k2."""
    d = diameters(size)
    path = os.path.join(ROOT, "out", "wave", "floe_k%g_%s_s%d.data" % (c["k2"], layered(size, layers), seed))
    return make_packing(path, 2 * math.pi / c["k2"], 1.0, d[0], d[1], seed, quiet, layers)


def launcher(np_):
    """The command prefix and environment that run the engine on np_ ranks (as root too)."""
    prefix = [] if np_ == 1 else ["mpirun", "--oversubscribe", "-np", str(np_)]
    return prefix, dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def run_dir(case, size, transmission="seed", root=None, dt_factor=1.0, seed=1, forcing="imposed"):
    """Where a case's run goes: ROOT/out/wave (or root)/case<case>_<size>[_computed][_free][_dt<f>][_s<seed>]
    (no _s for the packing of seed 1; _free: the floating floe, wave.in -var forcing free)."""
    return os.path.join(root or os.path.join(ROOT, "out", "wave"), "case%s_%s%s%s%s%s" % (
        case, size, "_computed" if transmission == "computed" else "", "_free" if forcing == "free" else "",
        "_dt%g" % dt_factor if dt_factor != 1 else "", "_s%d" % seed if seed != 1 else ""))


# the results whose spread over packings run-wave --seeds and run-table --seeds report
ENSEMBLE_KEYS = ("alpha_max", "l_seed", "fragments", "fragments_multi", "fragment_length_median_multi",
                 "largest_fragment_length", "tau_95")


def ensemble(results, keys=ENSEMBLE_KEYS):
    """The spread of results (result.json dicts of one case on several packings): per key the
    values, their mean, sample standard deviation (n - 1) and the 90 % confidence interval of the
    mean (Student's t, n - 1 degrees of freedom); with one value the SD and the interval are None
    (one run has no spread to tell). A value None (l_seed of a run in which no bond broke, tau_95
    of one without damage, the median fragment where no fragment holds 2 particles) is left out
    and counted in 'none'."""
    from scipy import stats
    out = {"n": len(results), "seeds": [r.get("seed", 1) for r in results]}
    for k in keys:
        v = np.array([r[k] for r in results if r.get(k) is not None], dtype=float)
        e = {"values": v.tolist(), "none": len(results) - len(v), "mean": None, "sd": None, "ci90": None}
        if len(v):
            e["mean"] = float(v.mean())
        if len(v) > 1:
            sd = float(v.std(ddof=1))
            half = float(stats.t.ppf(0.95, len(v) - 1) * sd / math.sqrt(len(v)))
            e.update(sd=sd, ci90=[e["mean"] - half, e["mean"] + half])
        out[k] = e
    return out


def water_carries(log):
    """The spheres the water carries in a free-floe run of input/wave/wave.in (its bonded ones; the
    packing's rattlers ride dry), from the deck's log text: (count, mass [kg]), or None for a log
    without the line (another deck, or a run before the rattlers were left dry)."""
    found = re.search(r"^wave: the water carries (\d+) of \d+ spheres, (\S+) kg", log, re.M)
    return (int(found.group(1)), float(found.group(2))) if found else None


def result_mismatch(r, expect):
    """Why a result (result.json) is not of the runs expected (a dict of the result's keys: material,
    material_digest, tau_end, transmission, forcing, seed, layers, size), or None if it is: a table
    or a plot takes only runs of its own parameters (a folder may hold a run made by hand with
    others), and of the material file as it is now (a file calibrated anew keeps its name)."""
    defaults = {"material": "input/common/seed_ice.in", "forcing": "imposed", "seed": 1, "layers": 1}
    if r.get("forcing") == "free" and "water_carries" not in r:
        return ("its water carried every sphere, the packing's rattlers too (a run before the deck left them dry, "
                "docs/styles/fix_ice_water.md)")
    for key, want in expect.items():
        have = r.get(key, defaults.get(key))
        if key == "material_digest" and have != want:
            return ("it was made with another version of %s" % r.get("material", defaults["material"]) if have else
                    "it does not record which version of its material file made it (written before results did)")
        if have != want:
            return "its %s is %s, not %s" % (key.replace("_", "-"), have, want)
    return None


def material_root(material):
    """The folder of the runs with a material file (scripts/calibrate), beside the seed's:
    out/wave/material_<file name>; out/wave for the seed's own (None)."""
    if not material or os.path.abspath(material) == os.path.join(ROOT, "input", "common", "seed_ice.in"):
        return os.path.join(ROOT, "out", "wave")
    return os.path.join(ROOT, "out", "wave", "material_" + os.path.splitext(os.path.basename(material))[0])


def file_digest(*paths):
    """The first 16 hex digits of the SHA-256 of the files' contents, one after the other."""
    h = hashlib.sha256()
    for path in paths:
        with open(path, "rb") as f:
            h.update(f.read())
    return h.hexdigest()[:16]


def material_digest(material):
    """The material as the results record it: the digest of its file and of
    input/common/seed_ice.in, which every material file includes (that alone for the seed's own,
    None): a change of either makes other results."""
    seed = os.path.join(ROOT, "input", "common", "seed_ice.in")
    if not material or os.path.abspath(material) == seed:
        return file_digest(seed)
    return file_digest(material, seed)


def material_name(material):
    """A material file as the results record it: relative to the project, or the seed's."""
    return os.path.relpath(os.path.abspath(material), ROOT) if material else "input/common/seed_ice.in"


def ensemble_path(case, size, transmission, root, seeds, forcing="imposed"):
    """Where run-wave --seeds and run-table --seeds put a case's ensemble (JSON)."""
    return run_dir(case, size, transmission, root, forcing=forcing) + "_seeds%d-%d.json" % (seeds[0], seeds[-1])


def spread(e, key, fmt="%.4f"):
    """'mean +- sd (n)' of one key of an ensemble ('mean (1)' for one value), '-' when no run has
    a value."""
    x = e[key]
    if x["mean"] is None:
        return "-"
    text = fmt % x["mean"] + ("" if x["sd"] is None else " +- " + fmt % x["sd"])
    return "%s (%d)" % (text, len(x["values"]))


class Frame:
    """One frame of a run's run.pvd (dump ice/vtk): its time value (tau in the wave deck), step
    and the path of each part (PARTS)."""

    def __init__(self, time, step, parts):
        self.time, self.step, self.parts = time, step, parts


def poly_reader(path):
    """VTK's reader for a part of dump ice/vtk, on path: a .vtp, or the .pvtp index of its pieces."""
    import vtk
    r = vtk.vtkXMLPPolyDataReader() if path.endswith(".pvtp") else vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    return r


def frames(run):
    """The frames that RUN/run.pvd lists, in time order ([] when it has none); raises ic.BadFile
    if run.pvd is not a VTK collection or misses a part of a frame."""
    import xml.etree.ElementTree as ET
    pvd = os.path.join(run, "run.pvd")
    if not os.path.isfile(pvd):
        return []
    try:
        sets = ET.parse(pvd).getroot().findall("./Collection/DataSet")
    except ET.ParseError as e:
        raise ic.BadFile("%s: not a VTK collection (%s)" % (pvd, e))
    by_time = {}
    for d in sets:
        m = re.match(r"^run_(\d+)_([a-z]+)\.p?vtp$", d.get("file", ""))   # .pvtp: dump_modify pieces yes
        try:
            t = float(d.get("timestep"))
        except (TypeError, ValueError):
            m = None
        if not m or m.group(2) not in PARTS:
            raise ic.BadFile("%s: an entry that dump ice/vtk does not write: %s" % (pvd, ET.tostring(d).decode().strip()))
        step, parts = by_time.setdefault(t, (int(m.group(1)), {}))
        parts[m.group(2)] = os.path.join(run, d.get("file"))
    out = []
    for t in sorted(by_time):
        step, parts = by_time[t]
        if set(parts) != set(PARTS):
            raise ic.BadFile("%s: the frame at %g lacks %s" % (pvd, t, ", ".join(sorted(set(PARTS) - set(parts)))))
        out.append(Frame(t, step, parts))
    return out


GRAVITY, RHO_WATER = 9.81, 1025.0   # as fix ice/water's defaults and input/common/seed_ice.in


def ice_omega(k, B, m, H, rho_w=RHO_WATER):
    """The frequency of a flexural-gravity wave of wavenumber k (a number or a numpy array)
    under a plate of rigidity B [N m] and mass per area m [kg/m^2] on water of depth H and
    density rho_w: omega^2 (rho_w + m k tanh kH) = k tanh kH (B k^4 + rho_w g) (fix ice/water's water)."""
    t = np.tanh(k * H)
    return np.sqrt(k * t * (B * k ** 4 + rho_w * GRAVITY) / (rho_w + m * k * t))


def seed_dt(D, stiffness=1.0):
    """The seed's time step, 1.24e-5 s at D = 0.1 m (Sec. III), scaled with the mean diameter D
    and by 1/sqrt(stiffness) for a material file's stiffness factor, so that dt/dt_crit stays
    the seed's."""
    return 1.24e-5 * D / 0.1 / math.sqrt(stiffness)


def uniaxial_test(report, mode, material, specimen, out, D, dt, strain_end, np_=1, **variables):
    """The seed's uniaxial test (input/calibration/uniaxial.in, -var sides servo: periodic sides at
    zero lateral stress) of a material file on a specimen into out, with any further -var of the
    deck (dim, notch); the summary of its stress_strain.txt (report: calibration_report()).
    Raises RuntimeError, with the output's tail, if the engine fails."""
    cmd, env = launcher(np_)
    cmd += [EXE, "-in", "input/calibration/uniaxial.in", "-log", "none", "-var", "mode", mode, "-var", "sides",
            "servo", "-var", "material", material, "-var", "specimen", specimen, "-var", "out", out,
            "-var", "strain_end", repr(strain_end), "-var", "D", repr(D), "-var", "dt", repr(dt)]
    for key, value in variables.items():
        cmd += ["-var", key, str(value)]
    p = ic.run_child(cmd, cwd=ROOT, env=env)
    if p.returncode != 0:
        raise RuntimeError("the %s test in %s failed (rc %d); see %s/log.liggghts:\n%s"
                           % (mode, out, p.returncode, out, p.stdout[-1500:]))
    return report.analyse(os.path.join(out, "stress_strain.txt"))


def calibration_report():
    """scripts/calibration-report as a module (its analyse() of a stress_strain.txt)."""
    import importlib.machinery
    return importlib.machinery.SourceFileLoader("calibration_report",
                                                os.path.join(ROOT, "scripts", "calibration-report")).load_module()


def material_stiffness(path):
    """The stiffness factor of a material file of scripts/calibrate ('variable stiffness equal X';
    1 for the seed's, path None); raises ic.BadFile if the file has none."""
    if path is None:
        return 1.0
    m = re.search(r"^variable\s+stiffness\s+equal\s+(\S+)", open(path).read(), re.M)
    try:
        v = float(m.group(1)) if m else float("nan")
    except ValueError:
        v = float("nan")
    if not v > 0:
        raise ic.BadFile("%s: no 'variable stiffness equal X' (X > 0): not a material file of scripts/calibrate" % path)
    return v


def pick_times(times, spec):
    """The times named by a --tau argument: 'all', 'last' or a comma-separated list of tau
    values, each matched to a frame within 1e-3; raises ValueError saying what is wrong."""
    if spec == "all":
        return list(times)
    if spec == "last":
        return list(times[-1:])
    out = []
    for word in spec.split(","):
        try:
            t = float(word)
        except ValueError:
            raise ValueError("'%s' is not a number (give all, last or a list such as 0.5,1,1.5)" % word)
        near = min(times, key=lambda v: abs(v - t))
        if abs(near - t) > 1e-3:
            raise ValueError("no frame at tau = %g (the run has %s)" % (t, ", ".join("%g" % round(v, 4) for v in times)))
        out.append(near)
    return out


def case_title(run):
    """A figure's title from RUN/result.json: the case, the incident and transmitted waves, the
    spheres; the folder's name when it has no complete result."""
    try:
        r = json.load(open(os.path.join(run, "result.json")))
        return ("Case %s: incident wave period %.3g s, A1 = %.3g m; transmitted A2 = %.3g m, k2 = %.3g 1/m; "
                "floe %.1f m x 1 m, %d spheres (D = %.3g m)" % (r["case"], r["period"], r["A1"], r["A2"], r["k2"],
                                                               r["L"], r["atoms"], r["D"]))
    except (OSError, ValueError, KeyError, TypeError):
        return os.path.basename(os.path.normpath(run))


def read_vtp(path, arrays=()):
    """A VTK poly data file's points (N x 3) and the named point arrays, as numpy arrays; raises
    ic.BadFile if it is missing, not VTK XML poly data, or lacks an array."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    vtk.vtkObject.GlobalWarningDisplayOff()   # VTK's own multi-line complaints; BadFile says it
    if not os.path.isfile(path):
        raise ic.BadFile("no such file %s" % path)
    r = poly_reader(path)
    r.Update()
    p = r.GetOutput()
    if r.GetErrorCode() or p is None or p.GetPoints() is None:
        raise ic.BadFile("%s: not a VTK poly data file (empty or truncated?)" % path)
    out = []
    for name in arrays:
        a = p.GetPointData().GetArray(name)
        if a is None or a.GetNumberOfTuples() != p.GetNumberOfPoints():
            raise ic.BadFile("%s: no point array '%s'" % (path, name))
        out.append(vtk_to_numpy(a))
    return vtk_to_numpy(p.GetPoints().GetData()), out


def read_faces(path):
    """The cells of a VTK poly data file of equal-sized cells (the crack faces of dump ice/vtk:
    lines in a layer, octagons in 3D) as an array (cells, corners, 3); raises ic.BadFile as
    read_vtp does."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    pts, _ = read_vtp(path)
    r = poly_reader(path)
    r.Update()
    p = r.GetOutput()
    cells = p.GetLines() if p.GetNumberOfLines() else p.GetPolys()
    if p.GetNumberOfCells() == 0:
        return np.empty((0, 2, 3))
    offsets, conn = vtk_to_numpy(cells.GetOffsetsArray()), vtk_to_numpy(cells.GetConnectivityArray())
    size = set(np.diff(offsets))
    if len(size) != 1:
        raise ic.BadFile("%s: cells of different sizes (not the crack faces of dump ice/vtk)" % path)
    return pts[conn].reshape(len(offsets) - 1, size.pop(), 3)


def section_bonds(bonds, length):
    """The bonds that cross each section x = const of a floe periodic in x: bonds (N x 2 x 3, each
    a line between its atoms' centres, the closest images, as dump ice/vtk's bonds part draws it)
    and the period; returns (starts, ends, counts) of the intervals of x in [0, length) over which
    the count is constant (a section's bending rigidity needs bonds across it: a section that few
    cross is where a floe kinks)."""
    lo, hi = bonds[:, :, 0].min(axis=1), bonds[:, :, 0].max(axis=1)
    shift = np.floor(lo / length) * length
    lo, hi = lo - shift, hi - shift   # lo in [0, length), hi < lo + length
    wraps = hi > length   # crosses the seam: covers [lo, length) and [0, hi - length)
    at = np.concatenate([lo, hi[~wraps], hi[wraps] - length, [0.0, length]])
    step = np.concatenate([np.ones(len(lo)), -np.ones((~wraps).sum()), -np.ones(wraps.sum()), [0.0, 0.0]])
    order = np.argsort(at, kind="stable")
    at, counts = at[order], wraps.sum() + np.cumsum(step[order])
    keep = np.diff(at) > 0
    return at[:-1][keep], at[1:][keep], counts[:-1][keep].astype(int)


def midline_bins(centres, length):
    """The bins of about 1 m (at least 8) along the periodic length that the floe's mid-line is
    taken over: their number and each centre's bin."""
    nb = max(8, int(length))
    return nb, np.minimum((centres[:, 0] % length / length * nb).astype(int), nb - 1)


def exaggerate(points, centres, factor, length):
    """points with their y moved by (factor - 1) w(x): w the floe's mid-line deflection at x,
    the mean y of the particle centres in 1 m bins along the periodic length, interpolated, less
    the mean of all (scripts/render-wave and paraview-wave.py: a deflection drawn `factor`
    times, spheres kept round)."""
    nb, k = midline_bins(centres, length)
    mids = (np.arange(nb) + 0.5) * length / nb
    w = np.bincount(k, weights=centres[:, 1], minlength=nb) / np.maximum(np.bincount(k, minlength=nb), 1)
    out = np.array(points, dtype=float, copy=True)
    out[..., 1] += (factor - 1) * (np.interp(out[..., 0] % length, mids, w, period=length) - centres[:, 1].mean())
    return out


def farthest_from_midline(pts, length):
    """The largest vertical distance [m] of a sphere's centre (pts, N x 3) from the floe's mid-line:
    the median y of the centres in 1 m bins along the periodic length (a piece that left the floe
    for good shows as metres; an intact floe as its half thickness and its tilt)."""
    nb, k = midline_bins(pts, length)
    mid = np.full(nb, np.nan)
    for b in np.unique(k):
        mid[b] = np.median(pts[k == b, 1])
    return float(np.abs(pts[:, 1] - mid[k]).max())


def fragment_table(pts, lab, rad, length):
    """Fragments of a frame from its centres (N x 3), the c_frag labels of compute ice/fragments
    and the radii (read_vtp of its particles part): rows (label, atoms, length), largest first.
    Length: the x-extent of the fragment's centres on the periodic floe (the circle of
    circumference `length` less its largest empty gap) plus its mean diameter."""
    x = pts[:, 0] % length
    lab = lab.astype(int)
    rows = []
    for f in np.unique(lab):
        xs = np.sort(x[lab == f])
        gaps = np.diff(np.append(xs, xs[0] + length))
        rows.append((int(f), len(xs), length - gaps.max() + 2.0 * rad[lab == f].mean()))
    return sorted(rows, key=lambda row: (-row[1], row[0]))


def summarize(run, case, c, size, np_, tau_end, transmission, wall, dt):
    """Collect a finished run: writes run/fragments.txt (atomically) and returns the summary
    for run/result.json (write_result(), last). Raises Unfinished if the outputs are not those
    of a finished run (no final 'wave:' line, a missing or truncated file)."""
    try:
        return _summarize(run, case, c, size, np_, tau_end, transmission, wall, dt)
    except (OSError, ValueError, IndexError, ic.BadFile) as e:
        raise Unfinished("%s: %s" % (run, e.strerror if isinstance(e, OSError) and e.strerror else e))


def _summarize(run, case, c, size, np_, tau_end, transmission, wall, dt):
    log = open(os.path.join(run, "log.liggghts"), errors="replace").read()
    final = re.findall(r"^wave: alpha = (\S+) at tau = (\S+), fragment length l = (\S+) m; bonds created (\S+), "
                       r"broken (\S+) \(tensile (\S+), shear (\S+)\), lost (\S+);", log, re.M)
    if not final:
        raise Unfinished("%s/log.liggghts has no final 'wave:' line: the run did not finish" % run)
    alpha, tau, l_seed, created, broken, tensile, shear, lost = (float(v) for v in final[-1])
    loops = [(float(t), int(n)) for t, n in re.findall(r"^Loop time of (\S+) on \d+ procs for \d+ steps with (\d+) atoms",
                                                    log, re.M)]
    ratio = [float(v) for v in re.findall(r"dt/dt_crit = (\S+):", log)]
    closed = [float(v) for v in re.findall(r"dt/dt_closed = (\S+) ", log)]
    energy = re.findall(r"^wave: energy balance: kinetic \+ rotational \+ bonds \+ contacts = (\S+) J .*work of the "
                        r"imposed motion (\S+) J, released by broken bonds (\S+) J, dissipated by the contacts (\S+) J; "
                        r"residual (\S+) J", log, re.M)
    a = ic.read_table(os.path.join(run, "alpha.txt"), 6, "rows 'tau alpha tensile shear fragments largest'")
    initial = int(a[0, 4])                      # pieces before any break: spheres left without bonds
    a = a[a[:, 0] >= 0.0]                       # the travelling wave (tau >= 0)
    amax = max(float(a[:, 1].max()) if len(a) else 0.0, alpha)   # alpha.txt holds every 100th step
    plateau = float(a[np.argmax(a[:, 1] >= 0.95 * amax), 0]) if amax > 0 and len(a) else None   # no damage
    L, k2 = (float(v) for v in re.findall(r"^wave: floe length L = (\S+) m, k2 = 2 pi(?: waves)?/L = (\S+) 1/m", log, re.M)[-1])
    try:
        last = frames(run)[-1:]
    except ic.BadFile as e:
        raise Unfinished(str(e))
    if not last:
        raise Unfinished("%s: no frames in run.pvd" % run)
    pts, (lab, rad) = read_vtp(last[0].parts["particles"], ("c_frag", "radius"))   # read once, for both
    frag = fragment_table(pts, lab, rad, L)
    ic.write_text(os.path.join(run, "fragments.txt"),
                  "# fragments at tau = %.3f (compute ice/fragments): label atoms length[m]\n" % tau
                  + "".join("%d %d %.4f\n" % row for row in frag))
    # crack orientation: a vertical crack cuts bonds whose axis is near horizontal (|n_x| > |n_y|;
    # half of them for randomly oriented breaks)
    rows = [l for l in open(os.path.join(run, "breaks.txt")) if l.strip() and not l.startswith("#")]
    b = np.loadtxt(rows, ndmin=2) if rows else np.empty((0, 13))
    horizontal = float((np.abs(b[:, 7]) > np.abs(b[:, 8])).mean()) if len(b) else None
    lengths = np.array([row[2] for row in frag])
    atoms = np.array([row[1] for row in frag])
    res = {"case": case, "size": size, "D": mean_diameter(size), "dt": dt, "transmission": transmission, "np": np_,
           "tau_end": tau_end, "period": c["period"], "A1": c["A1"], "k2_table": c["k2"], "k2": k2, "A2": c["A2"],
           "omega": c["omega"], "L": L, "atoms": loops[-1][1], "bonds_created": created, "bonds_broken": broken,
           "tensile": tensile, "shear": shear, "lost": lost, "alpha": alpha, "alpha_max": amax,
           "tau_95": plateau, "l_seed": l_seed if broken > 0 else None, "fragments": len(frag),
           "fragments_initial": initial, "breaks_horizontal_axis": horizontal,
           "fragments_multi": int((atoms > 1).sum()),
           # the mean length of the fragment a particle is in, and the median over fragments of 2+ particles
           "fragment_length_per_atom": float((lengths * atoms).sum() / atoms.sum()),
           "fragment_length_median_multi": float(np.median(lengths[atoms > 1])) if (atoms > 1).any() else None,
           "largest_fragment_atoms": int(atoms.max()), "largest_fragment_length": float(lengths.max()),
           "farthest_from_midline_m": farthest_from_midline(pts, L),
           "dt_over_dt_crit": max(ratio) if ratio else None,
           "dt_over_dt_closed": max(closed) if closed else None, "loop_s": sum(t for t, _ in loops), "wall_s": wall}
    wave = os.path.join(run, "wave.txt")
    if os.path.exists(wave):   # the free floe: the energy of ice and water from tau = 0 to the end
        w = ic.read_table(wave, 4, "rows 'tau a_cos a_sin wave_energy'")
        res.update({"forcing": "free", "wave_energy_start_J": float(w[0, 3]), "wave_energy_end_J": float(w[-1, 3]),
                    "wave_energy_kept": float(w[-1, 3] / w[0, 3]) if w[0, 3] else None})
        carried = water_carries(log)
        if carried:   # the bonded spheres (the rattlers ride dry); a run without this line carried them all
            res["water_carries"] = carried[0]
    else:
        res["forcing"] = "imposed"
    if energy:   # the deck's energy balance: E, the work W of the imposed motion, released by breaks,
        # dissipated by the contacts, residual
        e, w, b, d, r = (float(v) for v in energy[-1])
        res.update({"energy_J": e, "work_J": w, "released_J": b, "dissipated_J": d, "residual_J": r,
                    "energy_residual_of_work": r / w if w else None})
    return res


def write_result(run, res):
    """run/result.json, atomically (the last thing a finished run writes)."""
    ic.write_text(os.path.join(run, "result.json"), json.dumps(res, indent=1))


def read_result(run, fresh=True):
    """The summary of a finished run (run/result.json), or None if there is none. Raises
    Unfinished if it is unreadable, lacks a key, or (fresh) is older than the run's
    log.liggghts (a later run into the folder did not finish)."""
    path = os.path.join(run, "result.json")
    if not os.path.exists(path):
        return None
    try:
        with open(path) as f:
            res = json.load(f)
    except (OSError, ValueError) as e:
        raise Unfinished("%s is unreadable (%s)" % (path, e.strerror if isinstance(e, OSError) else e))
    missing = [k for k in RESULT_KEYS if k not in res] if isinstance(res, dict) else ["all"]
    if missing:
        raise Unfinished("%s lacks %s" % (path, ", ".join(missing[:3]) + (" ..." if len(missing) > 3 else "")))
    log = os.path.join(run, "log.liggghts")
    if fresh and os.path.exists(log) and os.path.getmtime(log) > os.path.getmtime(path):
        raise Unfinished("%s is older than the log.liggghts beside it: a later run did not finish" % path)
    return res


def lock_run(run, by="run"):
    """Take the lock of a run folder (run/.run.lock), or stop (exit 1) if another `by` (a run, or a
    script that runs many in the folder) holds it."""
    try:
        return ic.Lock(os.path.join(run, ".run.lock"))
    except ic.Busy as e:
        ic.fail("%s is in use by another %s (started by pid %s): wait for it to end, or give another --out"
                % (run, by, e))


def running(run):
    """The pid (text) of the run that holds the folder's lock, or None."""
    return ic.locked(os.path.join(run, ".run.lock"))


def clear_run(run):
    """Remove what an earlier run wrote into the folder (RUN_OUTPUTS), result.json first."""
    ic.remove(os.path.join(run, "result.json"))
    for name in sorted(os.listdir(run)):
        if RUN_OUTPUTS.match(name):
            ic.remove(os.path.join(run, name))


def box_bounds(path):
    """A data file's box: (lo, hi) in x, y and z."""
    lines = open(path).read().splitlines()
    return [next((float(l.split()[0]), float(l.split()[1])) for l in lines if l.endswith("%slo %shi" % (d, d)))
            for d in "xyz"]


def box_lengths(path):
    """A data file's box lengths in x, y and z."""
    return [hi - lo for lo, hi in box_bounds(path)]


def data_spheres(path):
    """A data file's box length in x and its spheres as rows (id, x, y, diameter, density)."""
    text = open(path).read()
    length = box_lengths(path)[0]
    rows = [l.split() for l in text.split("Atoms")[1].split("\n\n")[1].splitlines()]
    return length, np.array([[float(w[0]), float(w[2]), float(w[3]), float(w[5]), float(w[6])] for w in rows if len(w) >= 7])


def bending(run, data, A2, omega, dt, E=6e9, slices=32, layers=1):
    """Elastic bending of a floe under fix wave/ice, frame by frame, against Euler-Bernoulli
    (sigma_xx = E_eff eta A2 k2^2 cos(k2 x - omega t), eta the depth below the mid-plane):
    the bending moment per unit width M(x) = sum(sigma_i V_i eta_i) per slice (a layer: V_i =
    pi r^2 / 0.82 per unit layer thickness; a 3D slab (layers > 1) as deep in z as data's box:
    V_i = 4/3 pi r^3 / 0.62 / depth; both as wave.in's sigma_xx (v_pvol) uses them) fitted by a
    cos + b sin of the travelling phase. Returns per frame: tau, the variance the fit explains, its phase
    offset [rad], the flexural modulus |M| / (A2 k2^2 h^3/12) with h = 1 m, and the modulus of
    the interior particles (|eta| < 0.25 m) from their own stresses."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    length, atoms = data_spheres(data)
    depth = box_lengths(data)[2]
    k2 = 2 * math.pi / length
    eta0 = dict(zip(atoms[:, 0].astype(int), atoms[:, 2] - atoms[:, 2].mean()))
    series = frames(run)
    out = []
    for f in series:
        r = poly_reader(f.parts["particles"])
        r.Update()
        p = r.GetOutput()
        x = vtk_to_numpy(p.GetPoints().GetData())[:, 0]
        pd = p.GetPointData()
        eta = np.array([eta0[i] for i in vtk_to_numpy(pd.GetArray("id")).astype(int)])
        s = vtk_to_numpy(pd.GetArray("sxx_E")) * E
        radius = vtk_to_numpy(pd.GetArray("radius"))
        volume = np.pi * radius ** 2 / 0.82 if layers == 1 else 4.0 / 3.0 * np.pi * radius ** 3 / 0.62 / depth
        t = (f.step - series[0].step) * dt
        edges = np.linspace(0.0, length, slices + 1)
        where = np.minimum(np.digitize(x % length, edges) - 1, slices - 1)
        moment = np.bincount(where, weights=s * volume * eta, minlength=slices) / (length / slices)
        phase = k2 * 0.5 * (edges[1:] + edges[:-1]) - omega * t
        basis = np.stack([np.cos(phase), np.sin(phase)], axis=1)
        (a, b), *_ = np.linalg.lstsq(basis, moment, rcond=None)
        explained = 1.0 - ((moment - basis @ [a, b]) ** 2).sum() / ((moment - moment.mean()) ** 2).sum()
        inner = np.abs(eta) < 0.25
        c = eta[inner] * A2 * k2 ** 2 * np.cos(k2 * x[inner] - omega * t)
        out.append({"tau": 2 * t * omega / (2 * math.pi), "explained": explained, "offset": math.atan2(b, a),
                    "E_bend": math.hypot(a, b) / (A2 * k2 ** 2 / 12.0), "E_inner": (s[inner] * c).sum() / (c * c).sum()})
    return out

