"""Helpers for the deck tests: run the package's liggghts on a deck and read its thermo table.

Tests run from the repository root (decks include input/common/*) and find the binary in the
environment variable LIGGGHTS (set by ctest)."""
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe"]


# The start of a small test scene: the seed's material, bonded granular atoms in an empty box
# (input/common/empty_box.data, room for 16 bonds per atom), for decks written by the tests.
EMPTY_SCENE = """include input/common/seed_ice.in
atom_style hybrid granular molecular
atom_modify map array
boundary f f f
newton off on
communicate single vel yes
units si
read_data input/common/empty_box.data
"""


# two bonded spheres of the seed's ice on the seed's contact law, touching along x
BONDED_PAIR = EMPTY_SCENE + """create_atoms 1 single -0.05 0 0
create_atoms 1 single 0.05 0 0
set atom * diameter 0.1 density 922.5
include input/common/contact.in
bond_style ice
bond_coeff 1 ${kn} ${ks} ${sigma_max} ${tau_max}
create_ice_bonds all 1 0.01
compute nb all ice/bonds
fix nve all nve/sphere
"""


def mpi_start_failed(text):
    """True if Open MPI failed before the engine started (e.g. a singleton's session directory
    under load): such a run says nothing about the deck and is run again."""
    return "ORTE_ERROR_LOG" in text and "LIGGGHTS (Version" not in text


def binary():
    exe = os.environ.get("LIGGGHTS")
    if not exe or not os.access(exe, os.X_OK):
        sys.exit("set LIGGGHTS to the package's liggghts executable (ctest does)")
    return exe


def run(deck, variables=None, np=1, logfile=None, check=True, timeout=600):
    """Run a deck; returns (returncode, stdout text). Variables become -var NAME VALUE."""
    cmd = ([] if np == 1 else MPIRUN + ["-np", str(np)]) + ["stdbuf", "-oL", binary(), "-in", deck]
    cmd += ["-log", logfile or "none"]
    for k, v in (variables or {}).items():
        cmd += ["-var", k, str(v)]
    # errors="replace": after an ERROR the engine now and then appends a remark of its own whose
    # bytes are not valid text
    p = subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True, errors="replace", timeout=timeout)
    if check and p.returncode != 0:
        sys.exit("deck %s failed (rc %d):\n%s" % (deck, p.returncode, p.stdout[-4000:]))
    return p.returncode, p.stdout


def make_packing(path, width, height, seed, layers=1):
    """A packing from scripts/make-packing (the seed's diameters) at path: a quasi-2D layer, or
    a 3D slab of `layers` mean diameters in z."""
    subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "make-packing"), "--width", repr(width),
                    "--height", repr(height), "--layers", str(layers), "--seed", str(seed), "-o", path],
                   check=True, stdout=subprocess.PIPE)
    return path


def dump_atoms(path):
    """The atoms' lines of a write_dump file, as written (with %.17g: every bit)."""
    lines = open(path).read().splitlines()
    return lines[lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS"))) + 1:]


def data_box(path):
    """The box lengths (x, y, z) of a data file's header."""
    lengths = {}
    for line in open(path):
        w = line.split()
        if len(w) == 4 and w[2][1:] == "lo" and w[3][1:] == "hi":
            lengths[w[2][0]] = float(w[1]) - float(w[0])
    return lengths["x"], lengths["y"], lengths["z"]


def data_atoms(path):
    """The Atoms section of a data file as rows of numbers (id type x y z diameter density mol)."""
    lines = open(path).read().split("Atoms")[1].splitlines()
    return [[float(w) for w in line.split()] for line in lines if line.strip()]


def thermo(text):
    """All thermo tables of a run's output, concatenated: a list of dicts keyed by column."""
    rows, cols = [], None
    for line in text.splitlines():
        words = line.split()
        if words[:1] == ["Step"]:
            cols = words
            continue
        if cols and len(words) == len(cols):
            try:
                rows.append(dict(zip(cols, map(float, words))))
                continue
            except ValueError:
                pass
        if cols and not line.strip().startswith(tuple("0123456789-")):
            cols = None
    return rows


def check(cond, msg, quiet=False):
    """Assert with a message; the test exits non-zero on the first failure (quiet: no line when
    it holds, for checks repeated per file)."""
    if not cond:
        sys.exit("FAIL: " + msg)
    if not quiet:
        print("ok: " + msg)
