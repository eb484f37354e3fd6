#!/usr/bin/env python3
"""The free floe's static bending (input/wave/free_bending.in through scripts/free-wave-check's
static_bending) on the 10.5 m floe of k = 0.6 1/m (the seed's spheres, seed 1, the seed's
parameters, no friction):
  - the floe has spheres without a bond (2 of 1,071): they are not the bonded piece the loads act
    on, so the answer settles (its responses change by under 1e-5 over the run's last quarter;
    loading every sphere, the deck of cd74053 crept by the loose spheres' drift);
  - the compliance is symmetric (Maxwell-Betti: the response on sin k x to the cos load equals
    the response on cos k x to the sin load) within 1e-3 of sqrt(C_cc C_ss), and the two
    eigen-rigidities are positive;
  - the imposed bending test of fix wave/ice (scripts/bending's deck, every sphere's v_y held on
    the plate's travelling shape) constrains the floe and so bounds its rigidity from above (the
    principle of minimum potential energy): E_imposed >= the mean of the two static rigidities,
    and the static rigidities lie within a factor 3 below it (a floe that is not a plate at all,
    or a load that misses the piece, would fall out of it);
  - a smaller load (1 Pa instead of 10) gives the same compliance within 1e-3 (linear);
  - the floe's linear stiffness (scripts/floe_linear.py: the bond law assembled from the data
    file, a direct sparse solve) gives the engine's compliance within 1e-3 (2e-4 measured), its
    bonds close around the period, and its lowest vacuum mode rings as the softer static shape
    within 5 % (3 % measured: the mode is not exactly a sinusoid);
  - the same floe cut across (the spheres right of L/2 moved 5 cm on, the box 5 cm longer: no
    bond crosses x = L/2): its bonds no longer wrap (floe_linear.closes and the Floe's own test),
    its rigid rotation strains no bond where the whole floe's does, its first mode is that tilt,
    a sawtooth in x (6/pi^2 of it on cos and sin k x), and its next one rings as the first
    bending mode of a free-free Euler-Bernoulli beam, (4.730 / 2 pi)^2 of the whole floe's at k
    (the mean of its two shapes), within 5 %; a static load with a moment has no answer (None)."""
import importlib.machinery
import math
import os
import shutil
import sys
import numpy as np
import lmp

sys.path.insert(0, os.path.join(lmp.ROOT, "scripts"))
os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
fwc = importlib.machinery.SourceFileLoader("free_wave_check",
                                           os.path.join(lmp.ROOT, "scripts", "free-wave-check")).load_module()
wc = fwc.wc
wc.EXE = lmp.binary()
OUT = os.path.join(lmp.ROOT, "out", "test_free_bending")
shutil.rmtree(OUT, ignore_errors=True)
os.makedirs(OUT)
K = 0.6
floe = lmp.make_packing(os.path.join(OUT, "floe.data"), 2 * math.pi / K, 1.0, 1)
D, dt = 0.1, 1.24e-5
length, atoms = wc.data_spheres(floe)
k = 2 * math.pi / length   # the floe's own wavenumber (its box is a little longer than asked), as free-wave-check's
m = (atoms[:, 4] * math.pi / 6 * atoms[:, 3] ** 3).sum() / (length * D)
omega = math.sqrt(1.5e9 / 12 * k ** 4 / m)    # a rigidity near the floe's: sets the damping and the run's length

st = fwc.static_bending(floe, os.path.join(OUT, "static"), D, dt, None, k, omega)
lmp.check(st["piece"] < st["spheres"] and st["settled"] < 1e-5,
          "the bonded piece (%d of %d spheres) is loaded and settles: its responses move by %.1e over the last "
          "quarter" % (st["piece"], st["spheres"], st["settled"]))
E = sorted(s["E_static"] for s in st["shapes"])
lmp.check(st["asymmetry"] < 1e-3 and E[0] > 0,
          "Maxwell-Betti: compliance asymmetry %.1e; static rigidities %.3f and %.3f GPa" % (st["asymmetry"],
                                                                                           E[0] / 1e9, E[1] / 1e9))
omega_b = 10.0 * K / 0.3
run = fwc.engine(floe, os.path.join(OUT, "imposed"), D, dt, None, fwc.AMPLITUDE, {"omega": repr(omega_b), "ramp": "0.1",
                                                                                  "tau_end": "0.5"})
E_imposed = float(np.mean([f["E_bend"] for f in wc.bending(run, floe, fwc.AMPLITUDE, omega_b, dt, E=fwc.E_PLATE)]))
lmp.check(E_imposed >= 0.5 * (E[0] + E[1]) and E[0] > E_imposed / 3,
          "the imposed test's %.3f GPa bounds the static rigidities' mean %.3f GPa from above, within 3x"
          % (E_imposed / 1e9, 0.5 * (E[0] + E[1]) / 1e9))
small = fwc.static_bending(floe, os.path.join(OUT, "static_1Pa"), D, dt, None, k, omega, p=1.0)
rel = np.abs(np.array(small["compliance"]) - np.array(st["compliance"])).max() / np.abs(st["compliance"]).max()
lmp.check(rel < 1e-3, "1 Pa against 10 Pa: the same compliance within %.1e (linear)" % rel)

# the same loads on the floe's linear stiffness (scripts/floe_linear.py: the bond law assembled from
# the data file, a direct solve), an independent way to the same compliance
fl = fwc.fl
lin, _ = fwc.linear_floe(floe, k, D, None, D)
rel = np.abs(np.array(lin["compliance"]) - np.array(st["compliance"])).max() / np.abs(st["compliance"]).max()
lmp.check(lin["piece"] == st["piece"] and lin["wraps"] and rel < 1e-3 and lin["asymmetry"] < 1e-9,
          "the linear floe (%d spheres in its piece, its bonds closing around x) answers the loads as the engine's "
          "damped run within %.1e; its compliance symmetric to %.1e (the solve is exact: Maxwell-Betti)"
          % (lin["piece"], rel, lin["asymmetry"]))
whole = lin["modes"][:2]
mode = whole[0]
lmp.check(abs(mode["E"] / min(E) - 1) < 0.05 and mode["share"] > 0.95,
          "its lowest vacuum mode: %.2f rad/s, %.3f GPa (the softer static shape %.3f GPa), %.3f of it on cos and "
          "sin k x" % (mode["omega"], mode["E"] / 1e9, min(E) / 1e9, mode["share"]))

# the floe cut across: its spheres right of L/2 moved 5 cm on in a box 5 cm longer, so that no bond
# crosses x = L/2 (create_ice_bonds' 1 % of a radius) while the periodic boundary stays as it was
lines = open(floe).read().splitlines()
start = lines.index("Atoms") + 2
for n, l in enumerate(lines):
    w = l.split()
    if l.endswith("xlo xhi"):
        lines[n] = "%s %r xlo xhi" % (w[0], float(w[1]) + 0.05)
    elif n >= start and len(w) >= 7 and float(w[2]) > length / 2:
        w[2] = repr(float(w[2]) + 0.05)
        lines[n] = " ".join(w)
cut = os.path.join(OUT, "floe_cut.data")
open(cut, "w").write("\n".join(lines) + "\n")
closes_cut = fl.closes(cut)
f = fl.Floe(cut, *fl.bond_constants(None, D), width=D)
ring = fl.Floe(floe, *fl.bond_constants(None, D), width=D)
strain = lambda g, u: float(u @ (g.K @ u)) / (g.K.diagonal().max() * float(u @ u))
turn = np.zeros(3 * ring.n)   # the whole floe turned rigidly by the same rule (its x from the data file)
turn[0::3], turn[1::3], turn[2::3] = -(ring.y - ring.y.mean()), ring.x - ring.x.mean(), 1.0
lmp.check(not f.wraps() and closes_cut is False and strain(f, f.rotation) < 1e-12 and strain(ring, turn) > 1e-6,
          "cut across, the floe's bonds no longer wrap, and its rigid rotation strains no bond (%.1e of the stiffest "
          "unknown's stiffness; the whole floe turned: %.1e)" % (strain(f, f.rotation), strain(ring, turn)))
tilt, bend = f.vacuum_modes(2)
free_free = (4.7300 / (2 * math.pi)) ** 2 * 0.5 * (whole[0]["omega"] + whole[1]["omega"])
lmp.check(f.static_compliance() is None and tilt["omega"] == 0 and abs(tilt["share"] - 6 / math.pi ** 2) < 0.05
          and abs(bend["omega"] / free_free - 1) < 0.05,
          "its modes: the tilt, a sawtooth in x (%.3f of it on cos and sin k x; 6/pi^2 = 0.608), then a free-free "
          "beam's first bending mode at %.1f rad/s against Euler-Bernoulli's (4.730 / kL)^2 = 0.5667 of the whole "
          "floe's two at k (%.1f rad/s); no static answer (no equilibrium under a load with a moment)"
          % (tilt["share"], bend["omega"], free_free))
