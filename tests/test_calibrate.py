#!/usr/bin/env python3
"""scripts/calibrate on a small 1 m x 2 m specimen (seed 3) against the seed's ice (E = 6 GPa,
nu = 0.3, sigma_t = 2.7 MPa, sigma_c = 9.7 MPa), tolerance 5 %:
  - it reaches all four targets within the tolerance (exit 0; the full 2.5 m x 5 m specimen
    cannot reach sigma_c, docs/calibration.md, this one can);
  - the material file round-trips: input/calibration/uniaxial.in with -var material FILE and
    the dt its header gives (the same specimen) yields the modulus and the tensile strength the
    header states (its 4 digits), and the bond coefficients the engine echoes are the file's (k^n = stiffness E / D,
    k^s = shear_ratio k^n, sigma_max = strength E, tau_max = tau_ratio sigma_max), and so are the
    contact law's (K^n = stiffness E D, K^s = shear_ratio K^n);
  - run again, it takes every test from its cache (no engine run) and writes the same file;
  - a 3D slab (--layers 2): one round runs the deck's -var dim 3 and writes a file whose header
    names the slab and -var dim 3; the slab's folder with a layer's recipe stops with a message;
  - an ensemble (--seeds 2, --jobs 2): the header's mean and SD of E and sigma_t are those of the
    two packings tested apart with the file it wrote."""
import importlib.machinery
import os
import re
import shutil
import subprocess
import time
import numpy as np
import lmp

report = importlib.machinery.SourceFileLoader(
    "calibration_report", os.path.join(lmp.ROOT, "scripts", "calibration-report")).load_module()
OUT = os.path.join(lmp.ROOT, "out", "test_calibrate")
shutil.rmtree(OUT, ignore_errors=True)
MAT = os.path.join(OUT, "small.in")
CMD = ["/usr/bin/python3", os.path.join(lmp.ROOT, "scripts", "calibrate"), "small", "--width", "1", "--height", "2",
       "--seed", "3", "--tol", "0.05", "--out", OUT, "--material", MAT]

t0 = time.time()
p = subprocess.run(CMD, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=lmp.ROOT)
first = time.time() - t0
text = open(MAT).read() if os.path.exists(MAT) else ""
got = re.search(r"achieved: E = (\S+) Pa, nu = (\S+), sigma_t = (\S+) Pa, sigma_c = (\S+) Pa", text)
lmp.check(p.returncode == 0 and "every target within 0.05" in p.stdout and got is not None,
          "calibrate meets the targets (exit 0) and writes the file:\n" + p.stdout[-1200:])
E, nu, st, sc = (float(v) for v in got.groups())
lmp.check(abs(E / 6e9 - 1) <= 0.05 and abs(nu / 0.3 - 1) <= 0.05 and abs(st / 2.7e6 - 1) <= 0.05
          and abs(sc / 9.7e6 - 1) <= 0.05,
          "E %.4g GPa, nu %.3f, sigma_t %.3f MPa, sigma_c %.2f MPa within 5 %% of the targets"
          % (E / 1e9, nu, st / 1e6, sc / 1e6))

val = {k: float(re.search(r"^variable %s\s+equal (\S+)" % k, text, re.M).group(1)) for k in ("stiffness", "shear_ratio")}
val["strength"] = float(re.search(r"^variable sigma_max\s+equal (\S+)\*", text, re.M).group(1))
val["tau_ratio"] = float(re.search(r"^variable tau_max\s+equal (\S+)\*", text, re.M).group(1))
run = os.path.join(OUT, "roundtrip")
dt = float(re.search(r"^# use: .* -var dt (\S+)", text, re.M).group(1))   # the header's advice
_, log = lmp.run("input/calibration/uniaxial.in", {"mode": "tension", "sides": "servo", "material": MAT, "specimen":
                                                   os.path.join(OUT, "specimen.data"), "out": run, "strain_end": 3 * 2.7e6 / 6e9,
                                                   "dt": dt})
r = report.analyse(os.path.join(run, "stress_strain.txt"))
run_log = open(os.path.join(run, "log.liggghts")).read()
coeff = [float(v) for v in re.findall(r"^bond_coeff 1 ([-+.e\d]+) ([-+.e\d]+) ([-+.e\d]+) ([-+.e\d]+)$",
                                      run_log, re.M)[-1]]   # substituted
contact = [float(re.findall(r"^fix ice_%s all property/global %s peratomtypepair 1 ([-+.e\d]+)$" % (k, k), run_log,
                            re.M)[-1]) for k in ("kn", "kt")]
kn = val["stiffness"] * 6e9 / 0.1
want = [kn, val["shear_ratio"] * kn, val["strength"] * 6e9, val["tau_ratio"] * val["strength"] * 6e9]
lmp.check(np.allclose(coeff, want, rtol=1e-6), "the engine's bond_coeff %s = the file's parameters" % coeff)
Kn = val["stiffness"] * 6e9 * 0.1
lmp.check(np.allclose(contact, [Kn, val["shear_ratio"] * Kn], rtol=1e-6),
          "the engine's contact stiffnesses K^n, K^s = %s N/m = the file's parameters" % contact)
lmp.check(abs(r["E_eff"] / E - 1) < 1e-3 and abs(r["peak"] / st - 1) < 1e-3,
          "the file round-trips: E %.4g GPa, sigma_t %.4g MPa as its header says" % (r["E_eff"] / 1e9, r["peak"] / 1e6))

before = open(MAT).read()
t0 = time.time()
p2 = subprocess.run(CMD, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=lmp.ROOT)
again = time.time() - t0
strip = lambda s: re.sub(r"commit \w+", "", s)
lmp.check(p2.returncode == 0 and strip(open(MAT).read()) == strip(before) and again < 0.3 * first,
          "run again: every test from the cache (%.1f s against %.1f s), the same file" % (again, first))

# a 3D slab (--layers 2, 0.8 m x 1.6 m): one round at the seed's parameters, tested with the
# deck's -var dim 3 (no target within 5 % yet: exit 1, the file written all the same), its
# header naming the slab and the -var dim 3 it needs; the same folder with another recipe stops
SLAB = os.path.join(lmp.ROOT, "out", "test_calibrate_slab")
shutil.rmtree(SLAB, ignore_errors=True)
SLAB_MAT = os.path.join(SLAB, "slab.in")
slab_cmd = ["/usr/bin/python3", os.path.join(lmp.ROOT, "scripts", "calibrate"), "slab", "--width", "0.8", "--height",
            "1.6", "--layers", "2", "--seed", "3", "--tol", "0.05", "--rounds", "1", "--out", SLAB, "--material", SLAB_MAT]
p3 = subprocess.run(slab_cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=lmp.ROOT)
slab_text = open(SLAB_MAT).read() if os.path.exists(SLAB_MAT) else ""
got = re.search(r"achieved: E = (\S+) Pa, nu = (\S+),", slab_text)
lmp.check(p3.returncode == 1 and "targets not met" in p3.stdout and got is not None
          and "x 2 mean diameters in z (a 3D slab" in slab_text and re.search(r"^# use: .* -var dim 3 ", slab_text, re.M),
          "3D slab: one round, the file written with the slab's recipe and -var dim 3:\n" + p3.stdout[-800:])
E3, nu3 = (float(v) for v in got.groups())
lmp.check(1e9 < E3 < 6e9 and 0.05 < nu3 < 0.3, "3D slab at the seed's parameters: E %.3g GPa, nu %.3f (softer than "
          "the target, as the layer)" % (E3 / 1e9, nu3))
p4 = subprocess.run(slab_cmd[:slab_cmd.index("--layers")] + slab_cmd[slab_cmd.index("--seed"):], stdout=subprocess.PIPE,
                    stderr=subprocess.STDOUT, text=True, cwd=lmp.ROOT)
lmp.check(p4.returncode != 0 and "holds a specimen of another recipe" in p4.stdout,
          "the slab's folder with a layer's recipe stops: " + p4.stdout.strip()[-200:])

# an ensemble (--seeds 2: the packings of seeds 3 and 4, one round at the seed's parameters, tests
# side by side): the header states the two packings' mean and sample SD, which the same file
# gives again when each packing is tested by itself
ENS = os.path.join(lmp.ROOT, "out", "test_calibrate_seeds")
shutil.rmtree(ENS, ignore_errors=True)
ENS_MAT = os.path.join(ENS, "ens.in")
p5 = subprocess.run(CMD[:2] + ["ens", "--width", "1", "--height", "2", "--seed", "3", "--seeds", "2", "--jobs", "2",
                               "--rounds", "1", "--out", ENS, "--material", ENS_MAT],
                    stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=lmp.ROOT)
ens_text = open(ENS_MAT).read() if os.path.exists(ENS_MAT) else ""
got = re.search(r"achieved \(the mean \+- sample SD over the 2 packings\): E = (\S+) \+- (\S+) Pa, nu = \S+ \+- \S+, "
                r"sigma_t = (\S+) \+- (\S+) Pa", ens_text)
lmp.check(p5.returncode == 1 and got is not None and "seeds 3-4 (scripts/make-packing)" in ens_text,
          "--seeds 2: one round, the header with the mean +- SD over seeds 3-4:\n" + p5.stdout[-600:])
each = []
for spec in ("specimen.data", "specimen_s4.data"):
    run = os.path.join(ENS, "check_" + spec.split(".")[0])
    lmp.run("input/calibration/uniaxial.in", {"mode": "tension", "sides": "servo", "material": ENS_MAT, "specimen":
                                              os.path.join(ENS, spec), "out": run, "strain_end": 3 * 2.7e6 / 6e9,
                                              "dt": float(re.search(r"^# use: .* -var dt (\S+)", ens_text, re.M).group(1))})
    r = report.analyse(os.path.join(run, "stress_strain.txt"))
    each.append((r["E_eff"], r["peak"]))
e_, s_ = np.array(each).T
want = [e_.mean(), e_.std(ddof=1), s_.mean(), s_.std(ddof=1)]
lmp.check(e_[0] != e_[1] and np.allclose([float(v) for v in got.groups()], want, rtol=[1e-3, 1e-2, 1e-3, 1e-2], atol=0),
          "the header's E %s +- %s Pa, sigma_t %s +- %s Pa: the two packings' mean and SD, tested apart" % got.groups())
