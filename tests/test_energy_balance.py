#!/usr/bin/env python3
"""The wave deck's energy balance (input/wave/wave.in, its final 'wave: energy balance' line):
kinetic + rotational + bond + contact energy = work of the imposed motion (fix wave/ice) less
the energy released by broken bonds and the energy the contacts dissipate (fix
ice/contact/energy), but for the time integration.

  elastic  a small floe (5.24 m, A2 = 1 mm, omega = 10 1/s, no bond breaks): at the end of the
           preparation the residual is below 1e-10 of the energy at dt and dt/2 (the bond's
           increments at mid-step leave no first-order error: with the increments at the end of
           the step it was 4.2e-10, halving with dt); in the travelling wave the floe's touching
           contacts slip and dissipate (their tally closes the balance, which left 7.9e-4 of
           the work before it) and the residual is below 1e-5 of the work; 2 ranks give the
           same work and balance
  fracture the same floe at A2 = 1 cm: about a third of the bonds break; the released energy
           (the elastic energy of a breaking bond plus the work of the half kick it no longer
           gives) and the contacts' dissipation, both positive, close the balance to 1e-3 of
           the work (without them a third of the work was unaccounted for), and the residual
           falls with dt (second order: more than 2.5x at dt/2)
  restart  the elastic run to tau = 0.5 with write_restart appended, continued from its
           restart file (tests/decks/wave_resume.in) to tau = 1: the same work, energy and
           balance as the uninterrupted run: work and energy to the 15 digits the resumed deck
           prints, the residual (a difference of the tallies) to 1e-15 of the work (fix wave/ice's
           sines go on from the atoms' own values; the atoms keep their order)"""
import math
import os
import re
import lmp

OUT = os.path.join(lmp.ROOT, "out", "test_energy_balance")
os.makedirs(OUT, exist_ok=True)
spec = lmp.make_packing(os.path.join(OUT, "floe.data"), 2 * math.pi / 1.2, 1.0, 4)
BALANCE = re.compile(r"^wave: energy balance: kinetic \+ rotational \+ bonds \+ contacts = (\S+) J .*"
                     r"work of the imposed motion (\S+) J, released by broken bonds (\S+) J, dissipated by the "
                     r"contacts (\S+) J; residual (\S+) J", re.M)


def balance(name, np_=1, **v):
    variables = {"specimen": spec, "omega": 10.0, "A2": 0.001, "ramp": 0.05, "tau_end": 1.0, "frames": 2,
                 "out": os.path.join(OUT, name)}
    variables.update(v)
    _, text = lmp.run("input/wave/wave.in", variables, np=np_)
    e, w, b, d, r = (float(x) for x in BALANCE.findall(text)[-1])
    rows = lmp.thermo(text)
    ramp = [row for row in rows if row["tau"] <= 0.0][-1]   # the end of the preparation
    return {"E": e, "W": w, "B": b, "D": d, "R": r, "broken": rows[-1]["nb[2]"], "R_ramp": ramp["Eres"],
            "E_ramp": ramp["Emech"], "step": rows[-1]["Step"]}


dt = 1.24e-5
a = balance("dt", dt=dt)
h = balance("dt_half", dt=dt / 2)
lmp.check(a["broken"] == 0 and a["W"] > 0, "elastic: no bond broke, the imposed motion did work (%.3e J)" % a["W"])
lmp.check(abs(a["R_ramp"]) < 1e-10 * a["E_ramp"] and abs(h["R_ramp"]) < 1e-10 * h["E_ramp"],
          "end of the preparation: residual %.2e (dt), %.2e (dt/2) of the energy < 1e-10"
          % (a["R_ramp"] / a["E_ramp"], h["R_ramp"] / h["E_ramp"]))
lmp.check(a["D"] > 0 and abs(a["R"]) < 1e-5 * a["W"] and abs(h["R"]) < 1e-5 * h["W"],
          "travelling wave: the contacts dissipate %.2e of the work; residual %.2e of the work at dt, %.2e at dt/2"
          % (a["D"] / a["W"], a["R"] / a["W"], h["R"] / h["W"]))
p = balance("np2", np_=2, dt=dt)
lmp.check(abs(p["W"] - a["W"]) < 1e-6 * a["W"] and abs(p["R"]) < 1e-5 * p["W"],
          "2 ranks: the same work (rel. diff %.1e) and residual (%.2e of the work)" % (abs(p["W"] / a["W"] - 1), p["R"] / p["W"]))

f = balance("fracture", A2=0.01, dt=dt)
lmp.check(f["broken"] > 0 and f["B"] > 0, "fracture: %d bonds broke, releasing %.3e J" % (f["broken"], f["B"]))
fh = balance("fracture_half", A2=0.01, dt=dt / 2)
lmp.check(f["D"] > 0 and abs(f["R"]) < 1e-3 * f["W"],
          "fracture: released %.3f and dissipated by the contacts %.3f of the work; residual %.2e of it (< 1e-3)"
          % (f["B"] / f["W"], f["D"] / f["W"], f["R"] / f["W"]))
lmp.check(abs(fh["R"]) < abs(f["R"]) / 2.5, "fracture at dt/2: residual %.2e of the work, %.1fx smaller"
          % (fh["R"] / fh["W"], abs(f["R"]) / max(abs(fh["R"]), 1e-300)))

# restart: the deck to tau = 0.5 writing a restart file at its end, continued to tau = 1
lines = open(os.path.join(lmp.ROOT, "input", "wave", "wave.in")).read().splitlines()
part = os.path.join(OUT, "wave_then_restart.in")
open(part, "w").write("\n".join(lines + ["write_restart ${out}/end.restart"]) + "\n")
lmp.run(part, {"specimen": spec, "omega": 10.0, "A2": 0.001, "ramp": 0.05, "frames": 2, "dt": dt, "tau_end": 0.5,
               "out": os.path.join(OUT, "part")})
nframe = math.ceil(math.pi / 10.0 / 2 / dt)
_, resumed = lmp.run("tests/decks/wave_resume.in", {"restart_file": os.path.join(OUT, "part", "end.restart"),
                     "out": os.path.join(OUT, "resumed"), "steps": nframe, "A2": 0.001, "omega": 10.0,
                     "ramp": 0.05, "frames": 2, "dt": dt})
e, w, ref_step = a["E"], a["W"], a["step"]   # the uninterrupted run to tau = 1
last = lmp.thermo(resumed)[-1]
lmp.check(last["Step"] == ref_step, "the resumed run ends at the whole run's step %d" % ref_step)
def r15(x):   # as the resumed deck's thermo prints it (%.15g)
    return float("%.15g" % x)


lmp.check(last["wave[3]"] == r15(w) and last["Emech"] == r15(e) and abs(last["Eres"] - a["R"]) <= 1e-15 * abs(w),
          "restart: work %.15g J and energy %.15g J as the whole run's to the 15 digits printed, residual %.3e J "
          "to the last bit of the work "
          "(differences %.1e, %.1e, %.1e J)" % (last["wave[3]"], last["Emech"], last["Eres"], last["wave[3]"] - w,
                                               last["Emech"] - e, last["Eres"] - a["R"]))
