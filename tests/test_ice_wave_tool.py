#!/usr/bin/env python3
"""The ice-wave tool: --json output with k1, k2 for the seed's two periods (h = 1 m, H = 100 m),
k2 within 5 % of the seed's 0.06 and 0.09 1/m; residuals below 1e-10; a missing or bad option
stops with exit 2 and a message naming it."""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lmp  # noqa: E402

exe = os.environ["ICE_WAVE"]
for period, k2_seed in ((6.28, 0.06), (3.14, 0.09)):
    out = subprocess.run([exe, "--period", str(period), "--thickness", "1", "--depth", "100", "--json"],
                         stdout=subprocess.PIPE, text=True, check=True).stdout
    r = json.loads(out)
    lmp.check(abs(r["k2"] - k2_seed) < 0.05 * k2_seed, "period %g s: k2 = %.4f 1/m (seed about %g)" % (period, r["k2"], k2_seed))
    lmp.check(abs(r["k1_residual"]) < 1e-10 and abs(r["k2_residual"]) < 1e-10, "period %g s: residuals below 1e-10" % period)
    lmp.check(r["k1"] > r["k2"], "period %g s: the wave is longer under the ice" % period)
for args, text in ((["--period", "3"], "--thickness is required"),
                   (["--period", "-3", "--thickness", "1", "--depth", "100"], "'--period' needs a positive number"),
                   (["--period", "3", "--thickness", "1", "--depth", "100", "--colour", "1"], "unknown option '--colour'")):
    p = subprocess.run([exe] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    lmp.check(p.returncode == 2 and text in p.stderr, "%s: stops with \"%s\"" % (" ".join(args), text))
