#!/usr/bin/env python3
"""Bad input to the scripts of scripts/ stops with a one-line message and never a traceback,
and a result is trusted only if the run that wrote it finished:
  - usage errors: a table of bad arguments and input files (sizes of zero or NaN, dmin > dmax,
    a negative --tol, --maxbond 0, --density -5, an --out that is a file, a missing --exe,
    empty, garbage and truncated tables and VTK frames, ...) for each script: exit 2 and the
    message expected; dmin = dmax makes spheres of one size;
  - a full disk (a 64 KiB tmpfs, filled): make-packing, calibration-report, render-wave and
    plot-wave-table stop with 'cannot write FILE: No space left on device' (exit 1) and leave
    no file; run-wave writes no result; run-table stops likewise if its table is a folder;
  - a killed rerun: run-wave killed mid-run (the whole process group, SIGKILL) leaves no
    result.json beside its outputs, and run-table --collect does not table it (nor a corrupt
    or truncated result.json), naming the cases; a SIGTERM that comes while a script makes a
    child (inside Popen) stops the child too; SIGTERM to run-wave stops its engine too, to
    toughness --jobs 2 its two engines, starting none of its queued tests, to free-wave-check its
    running engines at once (within 3 s; before, they ran to their end), to run-table --jobs 2
    its two cases; Ctrl-C to run-table's process group starts none of its queued cases;
  - two runs into one folder (run-wave's, toughness's --out): the second stops at once, naming it;
  - two processes that need one floe: it is made once, and both use it;
  - a Python without numpy (Debian's with -S): 'Debian's python3-numpy is missing ... run
    scripts/setup', exit 1, no traceback.
Runs on the coarse Case 2-1/2-7 floe (the coarse table's packing) to tau = 0.5, in about 80 s.
ICE_SCRIPTS=DIR runs the checks against the scripts in DIR (e.g. an older checkout's
scripts/); --keep-going reports every failing check instead of stopping at the first."""
import atexit
import glob
import os
import shutil
import signal
import subprocess
import sys
import time
import lmp

SCRIPTS = os.path.abspath(os.environ.get("ICE_SCRIPTS", os.path.join(lmp.ROOT, "scripts")))
SROOT = os.path.dirname(SCRIPTS)                      # the scripts' root: their floes go to out/wave
EXE = lmp.binary()
W = os.path.join(lmp.ROOT, "out", "test_script_errors")
KEEP_GOING = "--keep-going" in sys.argv
FAILED = []
sessions = []                                         # process groups this test started


def check(cond, msg):
    if cond:
        print("ok: " + msg, flush=True)
    elif KEEP_GOING:
        print("FAIL: " + msg, flush=True)
        FAILED.append(msg)
    else:
        cleanup()
        sys.exit("FAIL: " + msg)


def script(name, *args, timeout=60):
    """Run a script with Debian's Python in a process group of its own (killed, children and
    all, after `timeout` s: a script that accepts nonsense may start a long run); returns
    (exit status, stdout + stderr)."""
    p = start(name, *args)
    try:
        out = p.communicate(timeout=timeout)[0]
        return p.returncode, out
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        return "timeout after %d s" % timeout, p.communicate()[0]


def start(name, *args):
    """Start a script in a process group of its own; returns the Popen."""
    p = subprocess.Popen(["/usr/bin/python3", os.path.join(SCRIPTS, name)] + [str(a) for a in args], cwd=W,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace",
                         start_new_session=True)
    sessions.append(p.pid)
    return p


def engines(folder, under=False):
    """pids of the engines (liggghts processes) whose command line names the folder (under: a
    path in it, e.g. the -var out of each of a script's runs there)."""
    found = []
    for d in glob.glob("/proc/[0-9]*/cmdline"):
        try:
            words = open(d, "rb").read().decode(errors="replace").split("\0")
        except OSError:
            continue
        named = any(w.startswith(folder + os.sep) for w in words) if under else folder in words
        if words[0].endswith("liggghts") and named:
            found.append(int(d.split("/")[2]))
    return found


MOUNTED = []


def cleanup():
    """Kill what is left of the processes this test started (an old script's orphaned engine):
    those in its sessions whose command line names the test's folder or the scripts."""
    for d in glob.glob("/proc/[0-9]*/stat"):
        try:
            sid = int(open(d).read().rsplit(")", 1)[1].split()[3])
            cmd = open(d[:-4] + "cmdline", "rb").read().decode(errors="replace")
            if sid in sessions and (W in cmd or SCRIPTS in cmd):
                os.kill(int(d.split("/")[2]), signal.SIGKILL)
        except (OSError, ValueError, IndexError):
            pass
    for m in MOUNTED:   # a process of the last check may still be closing a file there: retry
        for attempt in range(50):
            if subprocess.run(["umount", m], stderr=subprocess.DEVNULL).returncode == 0:
                break
            time.sleep(0.1)
        else:
            subprocess.run(["umount", "-l", m], stderr=subprocess.DEVNULL)   # detached once it is free
    MOUNTED.clear()


def wait_for(cond, seconds):
    t0 = time.time()
    while time.time() - t0 < seconds:
        if cond():
            return True
        time.sleep(0.1)
    return False


def one_line(out, text):
    """The text is in the output, and it holds no traceback."""
    return text in out and "Traceback" not in out


def interrupt(p, running, timeout=20, sig=signal.SIGTERM, group=False):
    """sig to a started script p (group: to its whole process group, as Ctrl-C in a terminal):
    (its output, the seconds until the engines that running() lists were gone (None: not within
    10 s), whether they stayed gone for 3 s after its exit)."""
    t1 = time.time()
    if group:
        os.killpg(p.pid, sig)
    else:
        p.send_signal(sig)
    gone_after = time.time() - t1 if wait_for(lambda: not running(), 10) else None
    try:
        out = p.communicate(timeout=timeout)[0]
    except subprocess.TimeoutExpired:
        out = "(still running after %d s)" % timeout
    return out, gone_after, gone_after is not None and not wait_for(running, 3)


def secs(t):
    return "%.1f" % t if t is not None else "> 10"


# ---- inputs ------------------------------------------------------------------------------------
t_start = time.time()
atexit.register(cleanup)
if os.path.ismount(os.path.join(W, "full")):   # left by a run that was killed
    subprocess.run(["umount", os.path.join(W, "full")])
shutil.rmtree(W, ignore_errors=True)
os.makedirs(W)
F = {k: os.path.join(W, k) for k in ("empty.txt", "garbage.txt", "short.txt", "trunc.txt", "nan.txt", "ss.txt",
                                      "afile", "adir", "nothing", "run_none", "run_garbage", "run_nosxx", "run_badpvd", "run_nopart",
                                      "root_bad")}
open(F["empty.txt"], "w").close()
open(F["garbage.txt"], "w").write("strain stress\nhello world\n")
open(F["short.txt"], "w").write("0 0\n1e-4 3e5\n")
curve = "".join("%g %g %g %d %d\n" % (1e-5 * k, 3e4 * k if k < 20 else 6e5 - 3e4 * (k - 20), 0.01 * max(0, k - 20),
                                      max(0, k - 20), 0) for k in range(40))
open(F["ss.txt"], "w").write("# strain stress alpha tensile shear\n" + curve)
open(F["trunc.txt"], "w").write(curve + "4e-4 1.2e5 0.2")
open(F["nan.txt"], "w").write(curve + "4e-4 nan 0.2 20 0\n")
open(F["afile"], "w").write("a file\n")
for d in ("adir", "run_none", "run_garbage", "run_nosxx", "run_badpvd", "run_nopart", "root_bad/case2-1_coarse"):
    os.makedirs(os.path.join(W, d))
PVD = ('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n<Collection>\n%s</Collection>\n</VTKFile>\n')
PARTS = ("particles", "bonds", "breaks", "cracks")
ENTRY = '  <DataSet timestep="0" part="%d" name="%s" file="run_00000000_%s.vtp"/>\n'
import vtk   # noqa: E402  frames of one point without the sxx_E array
poly, pts = vtk.vtkPolyData(), vtk.vtkPoints()
pts.InsertNextPoint(0, 0, 0)
poly.SetPoints(pts)
for d in ("run_garbage", "run_nosxx"):
    open(os.path.join(F[d], "run.pvd"), "w").write(PVD % "".join(ENTRY % (k, p, p) for k, p in enumerate(PARTS)))
    for part in PARTS:
        w = vtk.vtkXMLPolyDataWriter()
        w.SetFileName(os.path.join(F[d], "run_00000000_%s.vtp" % part))
        w.SetInputData(poly)
        w.Write()
open(os.path.join(F["run_garbage"], "run_00000000_particles.vtp"), "w").write("<VTKFile type=\"PolyData\">\nhello\n")
open(os.path.join(F["run_badpvd"], "run.pvd"), "w").write("<VTKFile type=\"Collection\"><Collection>")
open(os.path.join(F["run_nopart"], "run.pvd"), "w").write(PVD % ENTRY % (0, "particles", "particles"))
open(os.path.join(F["root_bad"], "case2-1_coarse", "result.json"), "w").write('{"case": "2-1", "alpha')
MAT = {k: os.path.join(lmp.ROOT, "input", "materials", f) for k, f in
       (("slab", "seed_ice_D0.1_slab5.in"), ("layer", "seed_ice_D0.1.in"))}
EXEC_NOT = F["ss.txt"]                                 # a file, not executable
# a cut-short floe where run-wave looks for seed 97's coarse Case 2-1 floe (a seed no other test uses)
CUT_FLOE = os.path.join(lmp.ROOT, "out", "wave", "floe_k0.09_coarse_s97.data")
os.makedirs(os.path.dirname(CUT_FLOE), exist_ok=True)
open(CUT_FLOE, "w").write("LIGGGHTS-ICE packing\n\n10 atoms\n1 atom types\n\n0 69.8 xlo xhi\n0 1 ylo yhi\n"
                          "-0.1 0.1 zlo zhi\n\nAtoms\n\n1 1 0.5 0.5 0 0.2 922.5 0\n2 1 0.7 0.5 0 0.2 922.5 0\n")
atexit.register(lambda: os.path.exists(CUT_FLOE) and os.remove(CUT_FLOE))
MP = ["--width", 1, "--height", 1, "-o", os.path.join(W, "p.data")]
RT = ["--coarse", "--cases", "2-1", "--root", os.path.join(W, "rt")]   # short, should nonsense be accepted

# ---- usage errors: (script, arguments, exit status, text) --------------------------------------
CASES = [
    ("make-packing", [], 2, "the following arguments are required: --width, --height, -o/--output"),
    ("make-packing", MP[:1] + [0] + MP[2:], 2, "argument --width: must be a number > 0, got '0'"),
    ("make-packing", MP[:1] + ["nan"] + MP[2:], 2, "argument --width: must be a number > 0, got 'nan'"),
    ("make-packing", MP[:1] + ["wide"] + MP[2:], 2, "argument --width: expected a number > 0, got 'wide'"),
    ("make-packing", MP[:3] + [-1] + MP[4:], 2, "argument --height: must be a number > 0, got '-1'"),
    ("make-packing", MP + ["--dmin", 0.2, "--dmax", 0.1], 2, "--dmin 0.2 is larger than --dmax 0.1"),
    ("make-packing", MP + ["--dmin", 0], 2, "argument --dmin: must be a number > 0, got '0'"),
    ("make-packing", MP + ["--dmax", 2], 2, "--dmax 2 m does not fit in the 1 m x 1 m rectangle"),
    ("make-packing", MP + ["--tol", -0.01], 2, "argument --tol: must be a number in [0, 1], got '-0.01'"),
    ("make-packing", MP + ["--maxbond", 0], 2, "argument --maxbond: must be an integer >= 1, got '0'"),
    ("make-packing", MP + ["--density", -5], 2, "argument --density: must be a number > 0, got '-5'"),
    ("make-packing", MP + ["--layers", 0], 2, "argument --layers: must be an integer >= 1, got '0'"),
    ("make-packing", MP + ["--fill", 1.5], 2, "argument --fill: must be a number in (0.1, 0.95), got '1.5'"),
    ("make-packing", MP + ["--seed", -1], 2, "argument --seed: must be an integer >= 0, got '-1'"),
    ("make-packing", MP[:4] + ["-o", F["adir"]], 2, "argument -o/--output: '%s' is a folder" % F["adir"]),
    ("make-packing", MP[:4] + ["-o", F["afile"] + "/p.data"], 1,
     "cannot write %s/p.data: %s is a file, not a folder" % (F["afile"], F["afile"])),
    ("make-packing", ["--width", 1e6, "--height", 1e3, "-o", os.path.join(W, "p.data")], 2,
     "make-packing makes 2 to 10000000"),
    ("make-packing", ["--width", 0.6, "--height", 0.6, "--dmin", 0.1, "--dmax", 0.1, "-o",
                      os.path.join(W, "mono.data")], 0, "spheres in"),
    ("calibration-report", [], 2, "the following arguments are required: tables"),
    ("calibration-report", [F["nothing"]], 2, "argument tables: no such file '%s'" % F["nothing"]),
    ("calibration-report", [F["adir"]], 2, "argument tables: '%s' is a folder, expected a file" % F["adir"]),
    ("calibration-report", [F["empty.txt"]], 2, "%s: no rows (expected rows 'strain stress" % F["empty.txt"]),
    ("calibration-report", [F["garbage.txt"]], 2, "%s line 1: expected rows 'strain stress" % F["garbage.txt"]),
    ("calibration-report", [F["short.txt"]], 2, "%s line 1: expected rows 'strain stress alpha tensile shear' "
                                                "(5 columns), got 2 columns" % F["short.txt"]),
    ("calibration-report", [F["trunc.txt"]], 2, "%s line 41: expected rows 'strain stress alpha tensile shear' "
                                                "(5 columns), got 3 columns (truncated?)" % F["trunc.txt"]),
    ("calibration-report", [F["nan.txt"]], 2, "%s line 41: not a finite number" % F["nan.txt"]),
    ("calibration-report", [F["ss.txt"], "--plot", F["adir"]], 2, "argument --plot: '%s' is a folder" % F["adir"]),
    ("calibration-report", [F["ss.txt"], "--plot", os.path.join(W, "c.png")], 0, "| tension | 0.600 |"),
    ("render-wave", [F["nothing"]], 2, "argument run: no such folder '%s'" % F["nothing"]),
    ("render-wave", [F["afile"]], 2, "argument run: '%s' is a file, expected a folder" % F["afile"]),
    ("render-wave", [F["run_none"]], 2, "no frames: %s has no run.pvd" % F["run_none"]),
    ("render-wave", [F["run_garbage"]], 2, "%s/run_00000000_particles.vtp: not a VTK poly data file" % F["run_garbage"]),
    ("render-wave", [F["run_nosxx"]], 2, "%s/run_00000000_particles.vtp: no point array 'sxx_E'" % F["run_nosxx"]),
    ("render-wave", [F["run_badpvd"]], 2, "%s/run.pvd: not a VTK collection" % F["run_badpvd"]),
    ("render-wave", [F["run_nopart"]], 2, "%s/run.pvd: the frame at 0 lacks bonds, breaks, cracks" % F["run_nopart"]),
    ("render-wave", [F["run_nosxx"], "--tau", "0.5"], 2, "--tau: no frame at tau = 0.5 (the run has 0)"),
    ("render-wave", [F["run_nosxx"], "--tau", "x"], 2, "--tau: 'x' is not a number"),
    ("render-wave", [F["run_nosxx"], "--limit", 0], 2, "argument --limit: must be a number > 0, got '0'"),
    ("render-wave", [F["run_nosxx"], "--exaggerate", "nan"], 2, "argument --exaggerate: must be a number > 0"),
    ("render-wave", [F["run_nosxx"], "--zoom", "-1"], 2, "argument --zoom: must be a number > 0"),
    ("render-wave", [F["run_nosxx"], "--out", F["adir"]], 2, "argument --out/-o: '%s' is a folder" % F["adir"]),
    ("run-wave", ["9-9", "--exe", EXE], 2, "unknown case '9-9' (cases: 1-1"),
    ("run-wave", ["2-1", "--coarse", "--seed", 97, "--out", os.path.join(W, "cutfloe"), "--exe", EXE], 2,
     "the floe: %s: 2 spheres in its Atoms section, its header says 10: truncated? (remove it, and run-wave makes it "
     "anew)" % CUT_FLOE),
    ("run-wave", ["2-1", "--np", 0, "--exe", EXE], 2, "argument --np: must be an integer >= 1, got '0'"),
    ("run-wave", ["2-1", "--tau-end", "nan", "--exe", EXE], 2, "argument --tau-end: must be a number > 0, got 'nan'"),
    ("run-wave", ["2-1", "--tau-end", 0.1, "--exe", EXE], 2, "argument --tau-end: must be at least 0.25"),
    ("run-wave", ["2-1", "--diameter", 0, "--exe", EXE], 2, "argument --diameter: must be a number in (0, 0.8]"),
    ("run-wave", ["2-1", "--diameter", "nan", "--exe", EXE], 2, "argument --diameter: must be a number in (0, 0.8]"),
    ("run-wave", ["2-1", "--diameter", 5, "--exe", EXE], 2, "argument --diameter: must be a number in (0, 0.8]"),
    ("run-wave", ["2-1", "--dt-factor", -1, "--exe", EXE], 2, "argument --dt-factor: must be a number > 0"),
    ("run-wave", ["2-1", "--layers", 0, "--exe", EXE], 2, "argument --layers: must be an integer >= 1"),
    ("run-wave", ["2-1", "--seed", -3, "--exe", EXE], 2, "argument --seed: must be an integer >= 0"),
    ("run-wave", ["2-1", "--coarse", "--diameter", 0.2, "--exe", EXE], 2, "--coarse and --diameter exclude each other"),
    ("run-wave", ["2-1", "--out", F["afile"], "--exe", EXE], 2,
     "argument --out: '%s' is a file, expected a folder" % F["afile"]),
    ("run-wave", ["2-1", "--exe", F["nothing"]], 2, "argument --exe: '%s' is not an executable file" % F["nothing"]),
    ("run-wave", ["2-1", "--exe", EXEC_NOT], 2, "argument --exe: '%s' is not an executable file" % EXEC_NOT),
    ("run-table", ["--cases", "9-9"], 2, "argument --cases: unknown case(s) '9-9'"),
    ("run-table", ["--cases", ""], 2, "argument --cases: unknown case(s) ''"),
    ("run-table", ["--jobs", 0] + RT, 2, "argument --jobs: must be an integer >= 1, got '0'"),
    ("run-table", ["--tau-end", -1] + RT, 2, "argument --tau-end: must be a number > 0, got '-1'"),
    ("run-table", ["--every", 0] + RT, 2, "argument --every: must be a number > 0, got '0'"),
    ("run-table", ["--seeds", 0] + RT, 2, "argument --seeds: must be an integer >= 1, got '0'"),
    ("run-table", ["--material", F["ss.txt"]] + RT, 2,
     "argument --material: %s: no 'variable stiffness equal X'" % F["ss.txt"]),
    ("bending", ["--diameter", 0], 2, "argument --diameter: must be a number in (0, 0.8]"),
    ("bending", ["--material", F["ss.txt"]], 2, "argument --material: %s: no 'variable stiffness equal X'" % F["ss.txt"]),
    ("calibrate", ["x", "--nu", "0.5"], 2, "argument --nu: must be a number in (0, 0.5), got '0.5'"),
    ("calibrate", ["x", "--tol", "0"], 2, "argument --tol: must be a number in (0, 1], got '0'"),
    ("calibrate", ["x", "--sigma-c", "-1"], 2, "argument --sigma-c: must be a number > 0, got '-1'"),
    ("calibrate", ["x", "--material", F["adir"]], 2, "argument --material: '%s' is a folder" % F["adir"]),
    ("run-wave", ["2-1", "--material", F["ss.txt"]], 2, "argument --material: %s: no 'variable stiffness equal X'" % F["ss.txt"]),
    ("run-wave", ["2-1", "--seeds", "x"], 2, "argument --seeds: expected an integer >= 1, got 'x'"),
    ("plot-wave-table", ["--seeds", 0], 2, "argument --seeds: must be an integer >= 1, got '0'"),
    ("run-table", ["--root", F["afile"]], 2, "argument --root: '%s' is a file, expected a folder" % F["afile"]),
    ("plot-wave-table", ["--root", F["nothing"]], 2, "no finished runs in %s/case*_fine" % F["nothing"]),
    ("plot-wave-table", ["--root", F["afile"]], 2, "argument --root: '%s' is a file" % F["afile"]),
    ("plot-wave-table", ["--coarse", "--root", F["root_bad"], "--out", F["afile"]], 2,
     "argument --out: '%s' is a file" % F["afile"]),
    ("plot-wave-table", ["--coarse", "--root", F["root_bad"]], 2, "case 2-1: %s/case2-1_coarse/result.json is "
                                                                  "unreadable" % F["root_bad"]),
    ("toughness", [F["ss.txt"]], 2, "argument MATERIAL: %s: no '# packing: ... (mean D = X m)' of a quasi-2D layer"
     % F["ss.txt"]),
    ("toughness", [MAT["slab"]], 2, "argument MATERIAL: %s: no '# packing: ... (mean D = X m)' of a quasi-2D layer"
     % MAT["slab"]),
    ("toughness", ["--notch", 2.1], 2, "argument --notch: 2.1 m is longer than 0.8 of the width 2.5 m"),
    ("toughness", ["--notch", 0], 2, "argument --notch: must be a number > 0, got '0'"),
    ("toughness", [MAT["layer"], MAT["layer"]], 2,
     "argument MATERIAL: two files of the same mean diameter"),
    ("recalibrate-strength", ["--target", 0], 2, "argument --target: must be a number > 0, got '0'"),
    ("recalibrate-strength", ["--target", 2.7e6, "--specimen", F["nothing"]], 2,
     "argument --specimen: no such file '%s'" % F["nothing"]),
    ("recalibrate-strength", ["--target", 2.7e6, "--specimen", F["ss.txt"], "--start", -1], 2,
     "argument --start: must be a number > 0"),
    ("recalibrate-strength", ["--target", 2.7e6, "--specimen", F["ss.txt"], "--exe", F["nothing"]], 2,
     "argument --exe: '%s' is not an executable file" % F["nothing"]),
    ("free-wave-check", ["--layers", 3, "--static", "linear"], 2,
     "--static linear: the linear floe is a layer's (--layers 1); a slab takes --static engine or none"),
    ("free-wave-check", ["--static", "dynamic"], 2, "argument --static: invalid choice: 'dynamic'"),
    ("stability", ["--np", 0], 2, "argument --np: must be an integer >= 1, got '0'"),
    ("stability", ["--out", F["afile"]], 2, "argument --out: '%s' is a file, expected a folder" % F["afile"]),
    ("accuracy", ["--only", "speed"], 2, "argument --only: unknown test 'speed' (tests: bending, fracture, tension)"),
    ("accuracy", ["--diameters", "0.2,x"], 2, "argument --diameters: expected a number in (0, 0.8], got 'x'"),
    ("accuracy", ["--dt-factors", "0,1"], 2, "argument --dt-factors: must be a number > 0, got '0'"),
    ("accuracy", ["--out", F["afile"]], 2, "argument --out: '%s' is a file, expected a folder" % F["afile"]),
    ("bench", ["--nx", 0], 2, "argument --nx: must be an integer >= 1, got '0'"),
    ("bench", ["--ranks", 1, 0], 2, "argument --ranks: must be an integer >= 1, got '0'"),
    ("bench", ["--exe", F["nothing"]], 2, "argument --exe: '%s' is not an executable file" % F["nothing"]),
    ("paraview-wave.py", [F["nothing"]], 2, "argument run: no such folder '%s'" % F["nothing"]),
    ("paraview-wave.py", [F["run_nosxx"], "--width", 10], 2, "argument --width: must be an integer >= 100"),
    ("paraview-wave.py", [F["run_none"]], 2, "no frames: %s has no run.pvd" % F["run_none"]),
    ("paraview-wave.py", [F["run_nosxx"]], 2, "needs ParaView's Python: run it with pvpython"),
]
for name, args, status, text in CASES:
    rc, out = script(name, *args, timeout=30)
    lines = [l for l in out.splitlines() if l.strip()]
    # an error is one line, 'SCRIPT: ...' (plot-wave-table also names each case it leaves out)
    one = status == 0 or (bool(lines) and all(l.startswith(name.replace(".py", "") + ": ") for l in lines)
                          and (len(lines) == 1 or name == "plot-wave-table"))
    good = rc == status and one_line(out, text) and one
    check(good, "%s %s: exit %s, '%s'" % (name, " ".join(str(a) for a in args).replace(W + "/", ""), status,
                                          text.replace(W + "/", ""))
          + ("" if good else "\n  got exit %s:\n%s" % (rc, out[-1500:])))
mono = lmp.data_atoms(os.path.join(W, "mono.data")) if os.path.exists(os.path.join(W, "mono.data")) else []
check(mono and all(r[5] == 0.1 for r in mono), "make-packing --dmin 0.1 --dmax 0.1: %d spheres of one size" % len(mono))
t_usage = time.time() - t_start

# ---- two processes that need one floe -----------------------------------------------------------
t0 = time.time()
race = os.path.join(W, "floes", "race.data")
code = ("import sys; sys.path.insert(0, %r); import wavecases as wc; wc.make_packing(%r, 20.0, 1.0, 0.15, 0.25, 5)"
        % (SCRIPTS, race))
makers = [subprocess.Popen(["/usr/bin/python3", "-c", code], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
          for _ in range(2)]
outs = [p.communicate()[0] for p in makers]
made = sum(o.count(" spheres in ") for o in outs)
atoms = lmp.data_atoms(race) if os.path.exists(race) else []
header = int(open(race).read().split(" atoms\n")[0].split()[-1]) if atoms else -1
check(all(p.returncode == 0 for p in makers) and made == 1 and len(atoms) == header,
      "two processes that need one floe: made once (%d), both use the complete file (%d spheres)" % (made, len(atoms))
      + ("" if made == 1 else "\n" + "\n".join(outs)))
t_race = time.time() - t0

# ---- a Python without numpy (here Debian's with its site packages off, -S): what to do, no traceback
for name in ("make-packing", "run-wave", "calibration-report"):
    p = subprocess.run(["/usr/bin/python3", "-S", os.path.join(SCRIPTS, name), "--help"], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, cwd=W)
    check(p.returncode == 1 and one_line(p.stdout, "%s: Debian's python3-numpy is missing for " % name)
          and "run scripts/setup" in p.stdout, "%s without numpy: exit 1, 'Debian's python3-numpy is missing ... run "
          "scripts/setup'" % name + ("" if p.returncode == 1 else "\n  got exit %s:\n%s" % (p.returncode, p.stdout[-800:])))

# ---- finished runs, a killed rerun, two runs into one folder -------------------------------------
t0 = time.time()
R = os.path.join(W, "table")
RUN = {c: os.path.join(R, "case%s_coarse" % c) for c in ("2-1", "2-7", "1-1", "2-2")}
RW = ["--coarse", "--exe", EXE, "--quiet"]   # runs the coarse table takes (its packing of seed 1, as the table's)
for c in ("2-7", "2-1"):
    rc, out = script("run-wave", c, "--tau-end", 0.5, "--out", RUN[c], *RW)
    check(rc == 0 and os.path.exists(os.path.join(RUN[c], "result.json")),
          "run-wave %s (coarse floe, tau 0.5) finishes with a result.json" % c + ("" if rc == 0 else ":\n" + out[-1500:]))
rerun = start("run-wave", "2-1", "--tau-end", 20, "--out", RUN["2-1"], *RW)
alpha = os.path.join(RUN["2-1"], "alpha.txt")
going = wait_for(lambda: engines(RUN["2-1"]) and os.path.exists(alpha) and os.path.getsize(alpha) > 200, 30)
time.sleep(0.5)
check(going and rerun.poll() is None, "a rerun of case 2-1 (to tau 20) is under way, its engine writing")
check(not os.path.exists(os.path.join(RUN["2-1"], "result.json")),
      "while the rerun goes on, the first run's result.json is gone")
t1 = time.time()
rc, out = script("run-wave", "2-1", "--tau-end", 0.5, "--out", RUN["2-1"], *RW, timeout=15)
check(rc == 1 and one_line(out, "run-wave: %s is in use by another run" % RUN["2-1"]) and time.time() - t1 < 10
      and rerun.poll() is None,
      "a second run-wave into the folder stops at once (%.1f s): 'is in use by another run'" % (time.time() - t1)
      + ("" if rc == 1 else "\n  got exit %s:\n%s" % (rc, out[-1500:])))
for pid in engines(RUN["2-1"]):   # the old scripts' second engine, if one started
    if rc != 1:
        os.kill(pid, signal.SIGKILL)
rc, out = script("run-table", "--coarse", "--cases", "2-1,2-7", "--tau-end", 0.5, "--root", R, "--collect")
check(rc == 0 and one_line(out, "case 2-1: a run is still going on in %s" % RUN["2-1"])
      and "\n2-7 " in out and "\n2-1 " not in out,
      "run-table --collect meanwhile tables 2-7 and names 2-1 as running"
      + ("" if rc == 0 else "\n  got exit %s:\n%s" % (rc, out[-1500:])))
os.killpg(rerun.pid, signal.SIGKILL)      # the rerun is killed, engine and all (kill -9 of its group)
rerun.wait()
wait_for(lambda: not engines(RUN["2-1"]), 10)
left = sorted(f for f in ("result.json", "fragments.txt") if os.path.exists(os.path.join(RUN["2-1"], f)))
check(not left and os.path.exists(os.path.join(RUN["2-1"], "log.liggghts")),
      "the killed rerun leaves its outputs but no result.json or fragments.txt" + (": left %s" % left if left else ""))
os.makedirs(RUN["1-1"])
open(os.path.join(RUN["1-1"], "result.json"), "w").write("{not json")
os.makedirs(RUN["2-2"])
text = open(os.path.join(RUN["2-7"], "result.json")).read()
open(os.path.join(RUN["2-2"], "result.json"), "w").write(text[:len(text) // 2])
rc, out = script("run-table", "--coarse", "--cases", "1-1,2-1,2-2,2-7", "--tau-end", 0.5, "--root", R, "--collect")
table = open(os.path.join(R, "table_coarse.txt")).read() if os.path.exists(os.path.join(R, "table_coarse.txt")) else ""
rows = [l.split()[0] for l in table.splitlines() if l.strip() and not l.startswith("#")]
check(rc == 0 and rows == ["2-7"] and one_line(out, "case 2-1: no finished run in %s" % RUN["2-1"])
      and "case 1-1: %s/result.json is unreadable" % RUN["1-1"] in out
      and "case 2-2: %s/result.json is unreadable" % RUN["2-2"] in out,
      "run-table --collect after the kill tables 2-7 only, naming 2-1 (killed), 1-1 (garbage) and 2-2 "
      "(truncated result.json)" + ("" if rc == 0 and rows == ["2-7"] else "\n  got exit %s, rows %s:\n%s"
                                    % (rc, rows, out[-2000:])))
if os.path.isfile(os.path.join(R, "table_coarse.txt")):
    os.remove(os.path.join(R, "table_coarse.txt"))
os.makedirs(os.path.join(R, "table_coarse.txt"), exist_ok=True)
rc, out = script("run-table", "--coarse", "--cases", "2-7", "--tau-end", 0.5, "--root", R, "--collect")
check(rc == 1 and one_line(out, "run-table: cannot write %s/table_coarse.txt: Is a directory" % R),
      "run-table whose table is a folder: 'cannot write .../table_coarse.txt: Is a directory', exit 1"
      + ("" if rc == 1 else "\n  got exit %s:\n%s" % (rc, out[-1500:])))
os.rmdir(os.path.join(R, "table_coarse.txt"))
# an interruption that comes while the main thread makes a child (inside Popen, after the fork):
# the child is registered first and then stopped, not left running behind the script
race = subprocess.run(["/usr/bin/python3", "-c", "import os, signal, subprocess, sys; sys.path.insert(0, %r); import icecli as ic\n"
                       "made = subprocess.Popen\n"
                       "def popen(*a, **k):\n    p = made(*a, **k); print(p.pid, flush=True)\n"
                       "    os.kill(os.getpid(), signal.SIGTERM); return p\n"
                       "subprocess.Popen = popen\nic.main(lambda: ic.call(['sleep', '30']))" % SCRIPTS],
                      stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=60)
child = int(race.stdout.split()[0]) if race.stdout.split() and race.stdout.split()[0].isdigit() else None
running_pid = lambda pid: os.path.exists("/proc/%d" % pid) and open("/proc/%d/stat" % pid).read().split()[2] != "Z"
alive = child is not None and not wait_for(lambda: not running_pid(child), 3)
check(race.returncode == 130 and child is not None and not alive,
      "SIGTERM while a script makes its child (inside Popen): exit 130 and the child stopped (%s)"
      % ("gone" if not alive else "still running: pid %s" % child))
if alive:
    os.kill(child, signal.SIGKILL)
term = start("run-wave", "2-1", "--tau-end", 20, "--out", RUN["2-1"], *RW)
going = wait_for(lambda: engines(RUN["2-1"]) and os.path.exists(alpha) and os.path.getsize(alpha) > 200, 30)
out, _, gone = interrupt(term, lambda: engines(RUN["2-1"]))   # run-wave alone
check(going and term.returncode == 130 and one_line(out, "run-wave: interrupted") and gone
      and not os.path.exists(os.path.join(RUN["2-1"], "result.json")),
      "SIGTERM to run-wave stops its engine too: exit 130, 'interrupted', no result"
      + ("" if term.returncode == 130 and gone else "\n  got exit %s, engine %s:\n%s"
         % (term.returncode, "gone" if gone else "still running", out[-1500:])))
# toughness --jobs 2: its tests run in a pool's threads; SIGTERM stops the two running and starts
# none of those queued
TOUGH = os.path.join(W, "toughness")
term = start("toughness", MAT["layer"], "--seeds", 2, "--jobs", 2, "--out", TOUGH)
mine = lambda: engines(TOUGH, under=True)
going = wait_for(lambda: len(mine()) == 2, 60)
rc, out = script("toughness", MAT["layer"], "--seeds", 2, "--out", TOUGH, timeout=15)
check(rc == 1 and one_line(out, "toughness: %s is in use by another scripts/toughness" % TOUGH) and len(mine()) == 2,
      "a second toughness into the same --out stops at once: 'is in use by another scripts/toughness'"
      + ("" if rc == 1 else "\n  got exit %s:\n%s" % (rc, out[-1500:])))
out, _, gone = interrupt(term, mine)
check(going and term.returncode == 130 and one_line(out, "toughness: interrupted") and gone,
      "SIGTERM to toughness --jobs 2 stops both running engines and starts none of the queued tests"
      + ("" if term.returncode == 130 and gone else "\n  got exit %s, engines %s:\n%s"
         % (term.returncode, mine(), out[-1500:])))
# free-wave-check --jobs 2: its runs go on in pools of threads of its own; SIGTERM stops the
# running engines at once (not when their runs end) and starts none of the runs that follow them
FWC = os.path.join(W, "fwc")
term = start("free-wave-check", "--k", 0.36, "--periods", 40, "--jobs", 2, "--out", FWC)   # runs of 10 s or more
mine = lambda: engines(FWC, under=True)
going = wait_for(lambda: len(mine()) >= 1, 60)
out, after, gone = interrupt(term, mine)
check(going and term.returncode == 130 and one_line(out, "free-wave-check: interrupted") and gone and after < 3,
      "SIGTERM to free-wave-check --jobs 2 stops its running engines at once (gone %s s after it) and starts none "
      "of the rest" % secs(after) + ("" if term.returncode == 130 and gone else
                                                                         "\n  got exit %s, engines %s:\n%s"
                                                                         % (term.returncode, mine(), out[-1500:])))
# run-table --jobs 2: its cases run in a pool's threads; SIGTERM stops the two running (their
# run-wave and engine) and starts none of those queued
RTT = os.path.join(W, "table_term")
term = start("run-table", "--coarse", "--cases", "2-1,2-7,2-6", "--jobs", 2, "--tau-end", 20, "--root", RTT)
rt_runs = {c: os.path.join(RTT, "case%s_coarse" % c) for c in ("2-1", "2-7", "2-6")}
mine = lambda: engines(RTT, under=True)
going = wait_for(lambda: len(mine()) == 2, 60)
out, after, gone = interrupt(term, mine, timeout=30)
results = [c for c, r in rt_runs.items() if os.path.exists(os.path.join(r, "result.json"))]
check(going and term.returncode == 130 and one_line(out, "run-table: stopped case(s) 2-1, 2-7: no result written")
      and one_line(out, "run-table: interrupted") and gone and not results and after < 15,
      "SIGTERM to run-table --jobs 2 stops its two running cases (gone %s s after it, no result.json) and starts "
      "none of the rest" % secs(after) + ("" if term.returncode == 130 and gone else "\n  got exit %s, engines %s:\n%s"
                                          % (term.returncode, mine(), out[-1500:])))
# Ctrl-C: SIGINT to the whole process group, which reaches run-wave and its engine as run-table;
# the case queued behind the running one does not start (a thread of the pool must not take it)
RTI = os.path.join(W, "table_int")
term = start("run-table", "--coarse", "--cases", "2-1,2-7", "--jobs", 1, "--tau-end", 20, "--root", RTI)
mine = lambda: engines(RTI, under=True)
going = wait_for(lambda: len(mine()) == 1, 60)
out, _, gone = interrupt(term, mine, timeout=30, sig=signal.SIGINT, group=True)
queued = os.path.join(RTI, "case2-7_coarse")
check(going and term.returncode == 130 and one_line(out, "run-table: stopped case(s) 2-1: no result written")
      and gone and not os.path.exists(queued),
      "Ctrl-C to run-table's process group: exit 130, case 2-1 stopped, the queued 2-7 never started (no folder)"
      + ("" if term.returncode == 130 else "\n  got exit %s:\n%s" % (term.returncode, out[-1500:])))
t_runs = time.time() - t0

# ---- a full disk ---------------------------------------------------------------------------------
t0 = time.time()
FULL = os.path.join(W, "full")
os.makedirs(FULL)
m = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", FULL], stdout=subprocess.PIPE,
                   stderr=subprocess.STDOUT, text=True)
if m.returncode != 0:
    print("note: the full-disk checks are skipped: cannot mount a tmpfs here (%s)" % m.stdout.strip())
else:
    MOUNTED.append(FULL)
    try:
        with open(os.path.join(FULL, "filler"), "wb") as f:
            while True:
                f.write(b"\0" * 4096)
                f.flush()
    except OSError:
        pass
    for name, args, target in (
            ("make-packing", ["--width", 1, "--height", 1, "-o", "FULL/p.data"], "FULL/p.data"),
            ("calibration-report", [F["ss.txt"], "--plot", "FULL/c.png"], "FULL/c.png"),
            ("render-wave", [RUN["2-7"], "--tau", "last", "--out", "FULL/r.png"], "FULL/r.png"),
            ("plot-wave-table", ["--coarse", "--tau-end", 0.5, "--root", R, "--out", "FULL/plots"], "FULL/plots/fig6.png")):
        args = [a.replace("FULL", FULL) if isinstance(a, str) else a for a in args]
        rc, out = script(name, *args)
        files = sorted(os.listdir(FULL)) + sorted(os.listdir(os.path.join(FULL, "plots"))
                                                  if os.path.isdir(os.path.join(FULL, "plots")) else [])
        expect = "%s: cannot write %s: No space left on device" % (name, target.replace("FULL", FULL))
        check(rc == 1 and one_line(out, expect) and files == ["filler"] + (["plots"] if "plots" in files else []),
              "full disk: %s stops with '%s', exit 1, and leaves no file" % (name, expect.replace(W + "/", ""))
              + ("" if rc == 1 and expect in out else "\n  got exit %s, files %s:\n%s" % (rc, files, out[-1500:])))
    rc, out = script("run-wave", "2-7", "--tau-end", 0.5, "--out", os.path.join(FULL, "run"), *RW)
    check(rc == 1 and one_line(out, "run-wave: case 2-7") and "no result written" in out
          and not os.path.exists(os.path.join(FULL, "run", "result.json")),
          "full disk: run-wave stops (exit 1), no result written" + ("" if rc == 1 else "\n  got exit %s:\n%s"
                                                                     % (rc, out[-1500:])))
t_disk = time.time() - t0
cleanup()
print("times: usage errors %.0f s, floe race %.0f s, runs %.0f s, full disk %.0f s; total %.0f s"
      % (t_usage, t_race, t_runs, t_disk, time.time() - t_start))
if FAILED:
    sys.exit("FAILED %d checks:\n  " % len(FAILED) + "\n  ".join(f.splitlines()[0] for f in FAILED))
