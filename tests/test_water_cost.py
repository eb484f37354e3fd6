#!/usr/bin/env python3
"""scripts/water-cost (the floating floe's cost against the imposed deck's) reads what the
engine wrote: one pair on the coarse Case 2-7 floe, serial, to tau = 0.25 (about 20 s). Each
run's travelling-wave breakdown (Pair + Bond + Neigh + Comm + Output + Other) adds up to its Loop
time, as the engine's own percentages say; the neighbor builds and Loop times are the log's; the
pair's ratio is the free run's travelling wave over the imposed one's, plain and per second of
each run's bond time; the free run is the floating deck (its log names fix ice/water, the
imposed one's fix wave/ice). A log cut after the preparation stops the script's reader with a
message naming the file, and --pairs 0 with a usage error."""
import json
import os
import re
import shutil
import subprocess
import sys

import lmp

SCRIPT = os.path.join(lmp.ROOT, "scripts", "water-cost")
W = os.path.join(lmp.ROOT, "out", "test_water_cost")
shutil.rmtree(W, ignore_errors=True)
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
out = subprocess.run([sys.executable, SCRIPT, "2-7", "--coarse", "--np", "1", "--pairs", "1", "--tau-end", "0.25",
                      "--out", W], capture_output=True, text=True, cwd=lmp.ROOT, env=env)
lmp.check(out.returncode == 0, "water-cost ran: %s" % (out.stdout + out.stderr).strip()[-400:], quiet=True)
result = json.load(open(os.path.join(W, "water-cost.json")))
pair = result["pairs"][0]
for forcing, fix in (("imposed", "wave/ice"), ("free", "ice/water")):
    t = pair[forcing]
    log = open(os.path.join(t["dir"], "log.liggghts")).read()
    lmp.check(re.search(r"^fix \S+ \S+ %s " % re.escape(fix), log, re.M) is not None,
              "%s run: its log has fix %s" % (forcing, fix))
    loops = [float(x) for x in re.findall(r"^Loop time of (\S+)", log, re.M)]
    builds = [int(x) for x in re.findall(r"^Neighbor list builds = (\d+)", log, re.M)]
    lmp.check([t["prep_s"], t["travel_s"]] == loops and [t["builds_prep"], t["builds_travel"]] == builds,
              "%s run: Loop times %s s and builds %s are the log's" % (forcing, loops, builds))
    parts = sum(t["travel_parts_s"].values())
    lmp.check(abs(parts / t["travel_s"] - 1) < 0.01,
              "%s run: the breakdown adds up to %.3f s, the Loop time %.3f s (1 %%)" % (forcing, parts, t["travel_s"]))
ratio = pair["free"]["travel_s"] / pair["imposed"]["travel_s"]
lmp.check(result["ratio_travel"]["values"] == [ratio] and result["ratio_travel"]["sd"] is None,
          "the pair's ratio %.3f is free / imposed, with no spread from one pair" % ratio)
per_bond = ((pair["free"]["travel_s"] / pair["free"]["travel_parts_s"]["Bond"]) /
            (pair["imposed"]["travel_s"] / pair["imposed"]["travel_parts_s"]["Bond"]))
lmp.check(result["ratio_travel_per_bond_time"]["values"] == [per_bond],
          "per bond time: %.3f, each run's travelling wave over its Bond time, free / imposed" % per_bond)
cut = os.path.join(W, "cut")
os.makedirs(cut)
text = open(os.path.join(pair["free"]["dir"], "log.liggghts")).read()
open(os.path.join(cut, "log.liggghts"), "w").write(text[:text.rindex("Loop time of")])
reader = subprocess.run([sys.executable, "-c", "import importlib.machinery as m, os, sys; "
                         "sys.path.insert(0, os.path.dirname(sys.argv[1])); "
                         "w = m.SourceFileLoader('w', sys.argv[1]).load_module(); w.timings(sys.argv[2])",
                         SCRIPT, os.path.join(cut, "log.liggghts")], capture_output=True, text=True, cwd=lmp.ROOT)
lmp.check(reader.returncode == 1 and "expected the deck's two runs" in reader.stderr and "cut" in reader.stderr,
          "a log cut after the preparation: %s" % reader.stderr.strip())
bad = subprocess.run([sys.executable, SCRIPT, "--pairs", "0"], capture_output=True, text=True, cwd=lmp.ROOT)
lmp.check(bad.returncode == 2 and "--pairs: must be an integer >= 1" in bad.stderr,
          "--pairs 0: %s" % bad.stderr.strip())
shutil.rmtree(W, ignore_errors=True)
