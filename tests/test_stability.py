#!/usr/bin/env python3
"""The compact stability map (scripts/stability --quick) on the coarse Case 2-1 floe:
  - no run ends UNEXPLAINED (every run is stable, or stopped by fix check/timestep/ice with
    the safe time step named, or went wrong only after the check had warned);
  - dt = 0.5 and 0.95 dt_crit are stable; dt = 1.2 dt_crit is not, and was warned about;
  - ice 100 times stiffer at the seed's time step is stopped at the start with a safe time step
    of 0.8 of its critical one, a tenth of E = 6 GPa's (dt_crit ~ E^-1/2), and soft ice
    (E / 10) is stable."""
import os
import re
import subprocess
import lmp

out = os.path.join(lmp.ROOT, "out", "test_stability")
p = subprocess.run(["/usr/bin/python3", os.path.join(lmp.ROOT, "scripts", "stability"), "--quick", "--out", out],
                   cwd=lmp.ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace")
print(p.stdout)
rows = {}
for line in open(os.path.join(out, "map.txt")):
    w = [c.strip() for c in line.split("|")[1:-1]]
    if len(w) == 7 and w[0] not in ("group", "---"):
        rows[w[1]] = w
lmp.check(p.returncode == 0 and rows and all(r[3] != "UNEXPLAINED" for r in rows.values()),
          "%d runs, none UNEXPLAINED" % len(rows))
lmp.check(rows["dt = 0.50 dt_crit"][3] == "stable" and rows["dt = 0.95 dt_crit"][3] == "stable",
          "dt = 0.5 and 0.95 dt_crit: stable")
lmp.check(rows["dt = 1.20 dt_crit"][3] == "unstable", "dt = 1.2 dt_crit: unstable after the check's warning (%s)"
          % rows["dt = 1.20 dt_crit"][6])
stiff = rows["E x 100, seed dt"]
safe = re.findall(r"a safe time step is (\S+) s", stiff[6])
dt_crit = float(re.findall(r": (\S+) s", open(os.path.join(out, "map.txt")).readline())[0])
lmp.check(stiff[3] == "stopped" and safe and abs(float(safe[0]) / (0.8 * 0.1 * dt_crit) - 1) < 0.05,
          "E x 100: stopped with a safe time step of %s s, 0.8 of a tenth of E = 6 GPa's %.3g s ('%s')"
          % (safe[0] if safe else "?", dt_crit, stiff[6]))
lmp.check(rows["E x 0.1, seed dt"][3] == "stable", "E / 10: stable")
