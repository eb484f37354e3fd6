#!/usr/bin/env python3
"""scripts/hinged-floe (rigid pieces joined by free hinges on fix ice/water's water) against
closed forms: the floe's heave rings at omega^2 = rho_w g / m (the mean mode has no added mass);
64 hinges equally spaced carry the sinusoid with no rigidity, omega_0^2 (rho_w + m k tanh kH) =
rho_w g k tanh kH; two hinges half the length apart make a triangle wave, whose Fourier series
(odd n, amplitudes 1/n^2) gives omega^2 = rho_w g sum n^-4 / sum n^-4 (m + rho_w / (n k tanh nkH));
bad --hinges stop with a message."""
import math
import os
import subprocess
import sys

import lmp

SCRIPT = os.path.join(lmp.ROOT, "scripts", "hinged-floe")
L, M, H, RHO, G = 104.864564848, 490.0, 100.0, 1025.0, 9.81


def modes(hinges):
    out = subprocess.run([sys.executable, SCRIPT, "--length", repr(L), "--mass", repr(M), "--hinges",
                          ",".join(repr(h) for h in hinges)], capture_output=True, text=True, cwd=lmp.ROOT)
    lmp.check(out.returncode == 0, "hinged-floe ran: %s" % out.stderr.strip()[-300:], quiet=True)
    return [float(line.split()[2]) for line in out.stdout.splitlines() if line.startswith("mode:")]


k = 2 * math.pi / L
heave = modes([10.0, 60.0])[-1]
lmp.check(abs(heave / math.sqrt(RHO * G / M) - 1) < 1e-6, "heave %.7f rad/s = sqrt(rho_w g / m) (1e-6)" % heave)
t = k * math.tanh(k * H)
omega0 = math.sqrt(RHO * G * t / (RHO + M * t))
even = modes([L * i / 64 for i in range(64)])
lmp.check(abs(even[0] / omega0 - 1) < 1e-4 and abs(even[1] / omega0 - 1) < 1e-4,
          "64 hinges: the sinusoid %.6f, %.6f against omega_0 %.6f (1e-4)" % (even[0], even[1], omega0))
odd = range(1, 20001, 2)
series = math.sqrt(RHO * G * sum(n ** -4.0 for n in odd) /
                   sum(n ** -4.0 * (M + RHO / (n * k * math.tanh(n * k * H))) for n in odd))
tri = modes([10.0, 10.0 + L / 2])[0]
lmp.check(abs(tri / series - 1) < 1e-6, "triangle wave %.6f rad/s against its series %.6f (1e-6)" % (tri, series))
bad = subprocess.run([sys.executable, SCRIPT, "--length", "10", "--mass", "490", "--hinges", "5"],
                     capture_output=True, text=True, cwd=lmp.ROOT)
lmp.check(bad.returncode == 2 and "--hinges: at least 2" in bad.stderr and "Traceback" not in bad.stderr,
          "one hinge stops: %s" % bad.stderr.strip().splitlines()[-1])
