#!/usr/bin/env python3
"""The ice-wave tool against the seed's Table 1 (h = 1 m, H = 100 m): for Case 1-1 (6.28 s,
A1 = 3 m) and Case 2-1 (3.14 s, A1 = 6 m) the --json output gives k2 within 5 % of the seed's
0.06 and 0.09 1/m and A2 within 5 % of its 1.00 and 0.48 m, the energy balance to 1e-4 and the
dispersion residuals below 1e-10. At the extremes (periods to 1e9 s, depth 1e8 m, 1 nm of ice,
E = 1e-30 Pa, the corners of the tested ranges) the output is valid JSON (no NaN or Infinity)
with the limits' closed forms, or a one-line refusal with exit 1 and nothing on stdout; inputs
outside the model or the ranges stop with exit 2 and a message naming the argument."""
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lmp  # noqa: E402

exe = os.environ["ICE_WAVE"]
SEA = ["--thickness", "1", "--depth", "100"]


def strict(text):
    """JSON as RFC 8259 has it, or None: NaN, Infinity and -Infinity (which json.loads takes) refused."""
    def refuse(name):
        raise ValueError("not JSON: " + name)
    try:
        return json.loads(text, parse_constant=refuse)
    except ValueError:
        return None


def run(args):
    return subprocess.run([exe] + [str(a) for a in args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def solve(args):
    """The --json result of a run that must succeed with valid JSON."""
    p = run(args + ["--json"])
    r = strict(p.stdout) if p.returncode == 0 else None
    lmp.check(r is not None, "%s: exit 0 and valid JSON (exit %d%s)"
              % (" ".join(map(str, args)), p.returncode, ", " + p.stderr.strip() if p.stderr else ""))
    return r


def sound(r, what, energy=1e-3):
    lmp.check(abs(r["energy_residual"]) < energy and r["solve_residual"] < 1e-12 and r["root_error"] < 1e-12
              and r["T_abs"] > 0 and r["R_abs"] <= 1,
              "%s: energy to %.1e, system %.1e, roots %.1e, T != 0" % (what, r["energy_residual"], r["solve_residual"],
                                                                     r["root_error"]))


# the seed's Table 1
for period, a1, k2_seed, a2_seed in ((6.28, 3.0, 0.06, 1.00), (3.14, 6.0, 0.09, 0.48)):
    r = solve(["--period", period] + SEA + ["--amplitude", a1])
    lmp.check(abs(r["k2"] - k2_seed) < 0.05 * k2_seed, "period %g s: k2 = %.4f 1/m (seed about %g)" % (period, r["k2"], k2_seed))
    lmp.check(abs(r["A2"] - a2_seed) < 0.05 * a2_seed, "period %g s: A2 = %.4f m for A1 = %g m (seed %g)"
              % (period, r["A2"], a1, a2_seed))
    lmp.check(abs(r["energy_residual"]) < 1e-4 and abs(r["R_abs"] ** 2 + r["flux_ratio"] * r["T_abs"] ** 2 - 1) < 1e-4,
              "period %g s: |R|^2 + (flux ratio)|T|^2 = 1 to %.1e" % (period, abs(r["energy_residual"])))
    lmp.check(abs(r["k1_residual"]) < 1e-10 and abs(r["k2_residual"]) < 1e-10, "period %g s: residuals below 1e-10" % period)
    lmp.check(r["k1"] > r["k2"], "period %g s: the wave is longer under the ice" % period)

# long waves: shallow-water speed sqrt(g H) in both, R = (k1 - k2)/(k1 + k2), T -> 1 (transparent ice)
for period in (1e4, 1e6, 1e9):
    r = solve(["--period", period] + SEA)
    c = math.sqrt(9.81 * 100.0)
    lmp.check(abs(r["omega"] / r["k1"] - c) < 1e-5 * c and abs(r["omega"] / r["k2"] - c) < 1e-5 * c,
              "period %g s: omega/k1, omega/k2 = %.8g, %.8g m/s = sqrt(g H)" % (period, r["omega"] / r["k1"], r["omega"] / r["k2"]))
    lmp.check(abs(r["T_abs"] - 1) < 1e-7 and abs(r["R_abs"] - abs(r["k1"] - r["k2"]) / (r["k1"] + r["k2"])) < 1e-12,
              "period %g s: |T| = 1 %+.1e, |R| = %.2e = (k2 - k1)/(k1 + k2)" % (period, r["T_abs"] - 1, r["R_abs"]))
    sound(r, "period %g s" % period, 1e-14)

# deep water: omega^2 = g k in the open, and R, T those of 400 m of water (bottom effect 3e-11)
deep, finite = solve(["--period", 6.28, "--thickness", 1, "--depth", 1e8]), solve(["--period", 6.28, "--thickness", 1,
                                                                                     "--depth", 400, "--modes", 800])
w = 2 * math.pi / 6.28
lmp.check(abs(deep["k1"] - w * w / 9.81) < 1e-12 * deep["k1"], "depth 1e8 m: k1 = omega^2 / g = %.12g 1/m" % deep["k1"])
lmp.check(abs(deep["T_abs"] - finite["T_abs"]) < 5e-4 * finite["T_abs"] and abs(deep["R_abs"] - finite["R_abs"]) < 5e-4 * finite["R_abs"]
          and deep["matched_depth"] < 1e3,
          "depth 1e8 m: |T| = %.6f, |R| = %.6f as at 400 m (%.6f, %.6f), matched over %.0f m"
          % (deep["T_abs"], deep["R_abs"], finite["T_abs"], finite["R_abs"], deep["matched_depth"]))
sound(deep, "depth 1e8 m")

# 1 nm of ice, stiff or soft, is open water; E = 1e-30 Pa on 1 m of ice is a loose mass on it
for extra in ([], ["--youngs", 1e-30]):
    r = solve(["--period", 6.28, "--thickness", 1e-9, "--depth", 100] + extra)
    lmp.check(abs(r["T_abs"] - 1) < 1e-9 and r["R_abs"] < 1e-9 and abs(r["k2"] / r["k1"] - 1) < 1e-9,
              "thickness 1e-9 m %s: |T| = 1 %+.1e, |R| = %.1e, k2/k1 = 1 %+.1e"
              % (" ".join(map(str, extra)), r["T_abs"] - 1, r["R_abs"], r["k2"] / r["k1"] - 1))
    sound(r, "thickness 1e-9 m", 1e-12)
r = solve(["--period", 6.28] + SEA + ["--youngs", 1e-30])
sound(r, "E = 1e-30 Pa", 1e-6)

# the corners of the tested ranges: a sound answer or a refusal for want of modes, never garbage
for period in (2.0, 1e12):
    for h, H in ((1e-12, 1.5e-12), (1e-12, 1e300), (1, 1.5), (1, 1e300)):
        for E in (1e-30, 1e15):
            args = ["--period", period, "--thickness", h, "--depth", H, "--youngs", E, "--json"]
            p = run(args)
            what = " ".join(map(str, args[:-1]))
            if p.returncode == 0:
                r = strict(p.stdout)
                lmp.check(r is not None, "%s: valid JSON" % what)
                sound(r, what)
            else:
                lmp.check(p.returncode == 1 and not p.stdout and "raise --modes" in p.stderr and len(p.stderr.splitlines()) == 1,
                          "%s: refused, exit 1: %s" % (what, p.stderr.strip()))

# a solution that fails its checks is refused, however plausible its numbers: 5 modes over 1e4 m
p = run(["--period", 3.14, "--thickness", 1, "--depth", 1e4, "--modes", 5, "--json"])
lmp.check(p.returncode == 1 and not p.stdout and "the energy balance is off" in p.stderr and "raise --modes" in p.stderr,
          "5 modes at 1e4 m: exit 1, nothing printed, \"%s\"" % p.stderr.strip())

for args, text in ((["--period", "3"], "--thickness is required"),
                   (["--period", "-3"] + SEA, "'--period' needs a positive number"),
                   (["--period", "3"] + SEA + ["--colour", "1"], "unknown option '--colour'"),
                   (["--period", "1e400"] + SEA, "'--period' needs a positive number within the range of double"),
                   (["--period", "1e-400"] + SEA, "'--period' needs a positive number within the range of double"),
                   (["--period", "nan"] + SEA, "'--period' needs a positive number"),
                   (["--period", "inf"] + SEA, "'--period' needs a positive number"),
                   (["--period", "6.28", "--thickness", "1", "--depth", "0"], "'--depth' needs a positive number"),
                   (["--period", "6.28", "--thickness", "100", "--depth", "100"], "--thickness must be below --depth (100 m)"),
                   (["--period", "6.28", "--thickness", "200", "--depth", "100"], "--thickness must be below --depth (100 m)"),
                   (["--period", "6.28"] + SEA + ["--rho-water", "900"], "--rho-water must exceed --rho-ice (922.5 kg/m^3)"),
                   (["--period", "6.28"] + SEA + ["--rho-water", "922.5"], "--rho-water must exceed --rho-ice"),
                   (["--period", "1.9"] + SEA, "--period must exceed 2 pi sqrt(rho_i h / (rho_w g)) = 1.903 s"),
                   (["--period", "1.1e12"] + SEA, "option '--period' must be at most 1e+12 s"),
                   (["--period", "6.28", "--thickness", "1e-13", "--depth", "100"], "option '--thickness' must be at least 1e-12 m"),
                   (["--period", "6.28"] + SEA + ["--youngs", "1e-31"], "option '--youngs' must be in 1e-30..1e+15 Pa"),
                   (["--period", "6.28"] + SEA + ["--youngs", "1e16"], "option '--youngs' must be in 1e-30..1e+15 Pa"),
                   (["--period", "6.28"] + SEA + ["--rho-water", "2e5"], "option '--rho-water' must be in 1..1e+05 kg/m^3"),
                   (["--period", "6.28"] + SEA + ["--poisson", "0.5"], "'--poisson' needs a number below 0.5"),
                   (["--period", "6.28"] + SEA + ["--modes", "1.5"], "'--modes' needs a whole number in 1..5000"),
                   (["--period", "6.28"] + SEA + ["--modes", "6000"], "'--modes' needs a whole number in 1..5000"),
                   (["--period", "6.28"] + SEA + ["--modes", "1e300"], "'--modes' needs a whole number in 1..5000")):
    p = run(args + ["--json"])
    lmp.check(p.returncode == 2 and text in p.stderr and not p.stdout, "%s: stops with \"%s\"" % (" ".join(args), text))
