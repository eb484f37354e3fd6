#!/usr/bin/env python3
"""The coarse wave/ice table, shortened: scripts/run-table --coarse --cases 2-1,2-7
--tau-end 0.5 --jobs 2 into out/test_wave_table, then scripts/plot-wave-table.
  - both cases finish with a result.json and the table lists them;
  - nothing is lost: broken = tensile + shear breaks, no bond lost, and the fragments of the
    last frame hold every particle once;
  - the larger incident wave breaks more (seed Fig. 8a: Case 2-1, A1 = 6 m, against Case 2-7,
    A1 = 1.5 m), and the seed's fragment length l = 10 L/N_broken follows from the counts;
  - run again, the table runs nothing (resumable) and writes the same table;
  - the plots of Figs. 6, 7, 8a and 8b are written;
  - --seeds 2 runs only Case 2-1's second packing (the first is there) and tables the mean, the
    sample SD and the 90 % interval of the mean of the two runs' own result.json values; the
    statistics of 1, 2, 3, 4, 5 are mean 3, SD sqrt(2.5) and 3 +- t(0.95, 4) sqrt(2.5)/sqrt(5)
    with t(0.95, 4) = 2.131847 (a t table); a run without breaks leaves l out, counted; one value
    has a mean and no SD or interval; plot-wave-table --seeds 2 draws error bars, and leaves out
    (naming it) a run whose result is of another packing than its folder's, of another version
    of its material file (its content's digest), or of no recorded version."""
import json
import math
import os
import shutil
import subprocess
import numpy as np
import sys
import lmp

sys.path.insert(0, os.path.join(lmp.ROOT, "scripts"))
import wavecases   # noqa: E402

ROOT = os.path.join(lmp.ROOT, "out", "test_wave_table")
shutil.rmtree(ROOT, ignore_errors=True)
CMD = ["/usr/bin/python3", os.path.join(lmp.ROOT, "scripts", "run-table"), "--coarse", "--cases", "2-1,2-7",
       "--tau-end", "0.5", "--jobs", "2", "--root", ROOT]


def plot(*extra):
    """scripts/plot-wave-table on the test's runs (their tau_end 0.5)."""
    return subprocess.run(["/usr/bin/python3", os.path.join(lmp.ROOT, "scripts", "plot-wave-table"), "--coarse",
                           "--tau-end", "0.5", "--root", ROOT] + list(extra), stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True)


def table():
    p = subprocess.run(CMD, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=lmp.ROOT)
    if p.returncode != 0:
        lmp.check(False, "run-table ran:\n" + p.stdout[-3000:])
    return p.stdout, open(os.path.join(ROOT, "table_coarse.txt")).read()


text, first = table()
res = {c: json.load(open(os.path.join(ROOT, "case%s_coarse" % c, "result.json"))) for c in ("2-1", "2-7")}
rows = [l.split()[0] for l in first.splitlines() if not l.startswith("#")]
lmp.check(rows == ["2-1", "2-7"], "the table lists both cases")
for c, r in res.items():
    frag = np.loadtxt(os.path.join(ROOT, "case%s_coarse" % c, "fragments.txt"), ndmin=2)
    lmp.check(r["bonds_broken"] == r["tensile"] + r["shear"] and r["lost"] == 0 and frag[:, 1].sum() == r["atoms"]
              and len(frag) == r["fragments"],
              "case %s: %d broken = %d tensile + %d shear, none lost; %d fragments hold all %d particles"
              % (c, r["bonds_broken"], r["tensile"], r["shear"], r["fragments"], r["atoms"]))
a, b = res["2-1"], res["2-7"]
lmp.check(a["alpha_max"] > 2 * b["alpha_max"] and a["alpha_max"] > 0.01,
          "A1 = 6 m breaks more than A1 = 1.5 m: alpha_max %.4f against %.4f" % (a["alpha_max"], b["alpha_max"]))
L = a["L"]
lmp.check(abs(L * a["k2"] - 2 * math.pi) < 1e-9 and abs(a["k2"] / a["k2_table"] - 1) < 0.005,
          "case 2-1: the floe is one wavelength, k2 = %.5f 1/m (Table 1: %g)" % (a["k2"], a["k2_table"]))
lmp.check(abs(a["l_seed"] - 10 * L / a["bonds_broken"]) < 1e-6 * a["l_seed"],
          "case 2-1: l = 10 L/N_broken = %.3f m" % a["l_seed"])
again, second = table()
lmp.check("0 of 2 runs to run" in again and second == first, "run again: nothing to run, the same table")
p = plot()
figs = [f for f in ("fig6.png", "fig7.png", "fig8a.png", "fig8b.png")
        if os.path.getsize(os.path.join(ROOT, "plots_coarse", f)) > 10000] if p.returncode == 0 else []
lmp.check(len(figs) == 4 and "| 2-1 |" in p.stdout, "plot-wave-table: Figs. 6, 7, 8a, 8b and the Markdown table")

# statistics of known values, then a table on two packings
e = wavecases.ensemble([{"alpha_max": v, "l_seed": None if v == 1 else 10.0 / v} for v in (1, 2, 3, 4, 5)],
                       keys=("alpha_max", "l_seed"))
half = 2.131847 * math.sqrt(2.5) / math.sqrt(5)
lmp.check(abs(e["alpha_max"]["mean"] - 3) < 1e-12 and abs(e["alpha_max"]["sd"] - math.sqrt(2.5)) < 1e-12 and
          np.allclose(e["alpha_max"]["ci90"], [3 - half, 3 + half], rtol=1e-6) and e["l_seed"]["none"] == 1 and
          len(e["l_seed"]["values"]) == 4,
          "statistics of 1..5: mean 3, SD %.4f, 90 %% interval %.4f-%.4f; a run without breaks left out of l"
          % (e["alpha_max"]["sd"], *e["alpha_max"]["ci90"]))
p = subprocess.run(CMD[:4] + ["2-1"] + CMD[5:] + ["--seeds", "2"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                   text=True, cwd=lmp.ROOT)
lmp.check(p.returncode == 0 and "1 of 2 runs to run" in p.stdout, "--seeds 2: only the second packing runs"
          + ("" if p.returncode == 0 else ":\n" + p.stdout[-2000:]))
two = [json.load(open(os.path.join(ROOT, d, "result.json"))) for d in ("case2-1_coarse", "case2-1_coarse_s2")]
row = [l.split() for l in open(os.path.join(ROOT, "table_coarse_seeds1-2.txt")) if l.startswith("2-1 ")][0]
v = [r["alpha_max"] for r in two]
lmp.check(two[1]["seed"] == 2 and v[0] != v[1] and row[4] == "2" and row[5] == "2" and
          abs(float(row[6]) - np.mean(v)) < 1e-4 * np.mean(v) and
          abs(float(row[7]) - abs(v[0] - v[1]) / math.sqrt(2)) < 1e-4 * np.mean(v),
          "table over 2 packings (l over both): alpha_max %s +- %s = mean and SD of the runs' %.4f, %.4f"
          % (row[6], row[7], v[0], v[1]))
p = plot("--seeds", "2", "--out", os.path.join(ROOT, "plots_seeds"))
lmp.check(p.returncode == 0 and "| 2-1 | 3.14 | 6 | 0.48 | 2 |" in p.stdout and "case 2-7 seed 2" in p.stdout,
          "plot-wave-table --seeds 2: the table with 2 packings of 2-1, 2-7's missing second packing named"
          + ("" if p.returncode == 0 else ":\n" + p.stdout[-1500:]))

one = wavecases.ensemble([{"alpha_max": 0.1}], keys=("alpha_max",))["alpha_max"]
lmp.check(one["mean"] == 0.1 and one["sd"] is None and one["ci90"] is None,
          "one packing: its mean, and neither an SD nor an interval")
second = os.path.join(ROOT, "case2-1_coarse_s2", "result.json")
r = json.load(open(second))
r["seed"] = 3   # as if run-wave --seed 3 had been run into the folder of seed 2
with open(second, "w") as f:
    json.dump(r, f)
p = plot("--seeds", "2", "--out", os.path.join(ROOT, "plots_seeds"))
lmp.check(p.returncode == 0 and "its seed is 3, not 2" in p.stdout and "| 2-1 | 3.14 | 6 | 0.48 | 1 |" in p.stdout,
          "a result of packing 3 in the folder of packing 2 is named and left out"
          + ("" if p.returncode == 0 else ":\n" + p.stdout[-1500:]))
r["seed"] = 2
for digest, said in (("0" * 16, "it was made with another version of input/common/seed_ice.in"),
                     (None, "it does not record which version of its material file made it")):
    if digest:
        r["material_digest"] = digest   # as if the material file had changed (calibrated anew) since the run
    else:
        del r["material_digest"]        # as a result written before results recorded it
    with open(second, "w") as f:
        json.dump(r, f)
    p = plot("--seeds", "2", "--out", os.path.join(ROOT, "plots_seeds"))
    lmp.check(p.returncode == 0 and said in p.stdout and "| 2-1 | 3.14 | 6 | 0.48 | 1 |" in p.stdout,
              "a result of %s is named and left out" % ("another version of the material file" if digest else
                                                         "no recorded material version")
              + ("" if p.returncode == 0 else ":\n" + p.stdout[-1500:]))
