#!/usr/bin/env python3
"""The coarse wave/ice table, shortened: scripts/run-table --coarse --cases 2-1,2-7
--tau-end 0.5 --jobs 2 into out/test_wave_table, then scripts/plot-wave-table.
  - both cases finish with a result.json and the table lists them;
  - nothing is lost: broken = tensile + shear breaks, no bond lost, and the fragments of the
    last frame hold every particle once;
  - the larger incident wave breaks more (seed Fig. 8a: Case 2-1, A1 = 6 m, against Case 2-7,
    A1 = 1.5 m), and the seed's fragment length l = 10 L/N_broken follows from the counts;
  - run again, the table runs nothing (resumable) and writes the same table;
  - the plots of Figs. 6, 7, 8a and 8b are written."""
import json
import math
import os
import shutil
import subprocess
import numpy as np
import lmp

ROOT = os.path.join(lmp.ROOT, "out", "test_wave_table")
shutil.rmtree(ROOT, ignore_errors=True)
CMD = ["/usr/bin/python3", os.path.join(lmp.ROOT, "scripts", "run-table"), "--coarse", "--cases", "2-1,2-7",
       "--tau-end", "0.5", "--jobs", "2", "--root", ROOT]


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
lmp.check("0 of 2 cases to run" in again and second == first, "run again: nothing to run, the same table")
p = subprocess.run(["/usr/bin/python3", os.path.join(lmp.ROOT, "scripts", "plot-wave-table"), "--coarse", "--root", ROOT],
                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
figs = [f for f in ("fig6.png", "fig7.png", "fig8a.png", "fig8b.png")
        if os.path.getsize(os.path.join(ROOT, "plots_coarse", f)) > 10000] if p.returncode == 0 else []
lmp.check(len(figs) == 4 and "| 2-1 |" in p.stdout, "plot-wave-table: Figs. 6, 7, 8a, 8b and the Markdown table")
