#!/usr/bin/env python3
"""The ice-wave tool against the seed's Table 1 (h = 1 m, H = 100 m): for Case 1-1 (6.28 s,
A1 = 3 m) and Case 2-1 (3.14 s, A1 = 6 m) the --json output gives k2 within 5 % of the seed's
0.06 and 0.09 1/m and A2 within 5 % of its 1.00 and 0.48 m, the energy balance to 1e-4 and the
dispersion residuals below 1e-10; a missing or bad option stops with exit 2 and a message."""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lmp  # noqa: E402

exe = os.environ["ICE_WAVE"]
for period, a1, k2_seed, a2_seed in ((6.28, 3.0, 0.06, 1.00), (3.14, 6.0, 0.09, 0.48)):
    out = subprocess.run([exe, "--period", str(period), "--thickness", "1", "--depth", "100", "--amplitude",
                          str(a1), "--json"], stdout=subprocess.PIPE, text=True, check=True).stdout
    r = json.loads(out)
    lmp.check(abs(r["k2"] - k2_seed) < 0.05 * k2_seed, "period %g s: k2 = %.4f 1/m (seed about %g)" % (period, r["k2"], k2_seed))
    lmp.check(abs(r["A2"] - a2_seed) < 0.05 * a2_seed, "period %g s: A2 = %.4f m for A1 = %g m (seed %g)"
              % (period, r["A2"], a1, a2_seed))
    lmp.check(abs(r["energy_residual"]) < 1e-4 and abs(r["R_abs"] ** 2 + r["flux_ratio"] * r["T_abs"] ** 2 - 1) < 1e-4,
              "period %g s: |R|^2 + (flux ratio)|T|^2 = 1 to %.1e" % (period, abs(r["energy_residual"])))
    lmp.check(abs(r["k1_residual"]) < 1e-10 and abs(r["k2_residual"]) < 1e-10, "period %g s: residuals below 1e-10" % period)
    lmp.check(r["k1"] > r["k2"], "period %g s: the wave is longer under the ice" % period)
for args, text in ((["--period", "3"], "--thickness is required"),
                   (["--period", "-3", "--thickness", "1", "--depth", "100"], "'--period' needs a positive number"),
                   (["--period", "3", "--thickness", "1", "--depth", "100", "--colour", "1"], "unknown option '--colour'")):
    p = subprocess.run([exe] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    lmp.check(p.returncode == 2 and text in p.stderr, "%s: stops with \"%s\"" % (" ".join(args), text))
