#!/usr/bin/env python3
"""The wave deck's energy balance (input/wave/wave.in, its final 'wave: energy balance' line):
kinetic + rotational + bond + contact energy = work of the imposed motion (fix wave/ice) less
the energy released by broken bonds, but for friction and the time integration.

  elastic  a small floe (5.24 m, A2 = 1 mm, omega = 10 1/s, no bond breaks): at the end of the
           preparation the residual is below 1e-10 of the energy at dt and dt/2 (the bond's
           increments at mid-step leave no first-order error: with the increments at the end of
           the step it was 4.2e-10, halving with dt); in the travelling wave the floe's touching contacts lose energy (their
           tangential springs slip and reset): that residual is the same at dt and dt/2 (to
           5 %), physics rather than integration error; 2 ranks give the same work and balance
  fracture the same floe at A2 = 1 cm: about a third of the bonds break; the released energy is
           positive and brings the balance closer (|E - W + B| < |E - W|); what is left is the
           contacts' losses between the pieces (a quarter of the work here), not integration
           error
  restart  the elastic run to tau = 0.5 with write_restart appended, continued from its
           restart file (tests/decks/wave_resume.in) to tau = 1: the same work and energy as
           the uninterrupted run (1e-8)"""
import math
import os
import re
import lmp

OUT = os.path.join(lmp.ROOT, "out", "test_energy_balance")
os.makedirs(OUT, exist_ok=True)
spec = lmp.make_packing(os.path.join(OUT, "floe.data"), 2 * math.pi / 1.2, 1.0, 4)
BALANCE = re.compile(r"^wave: energy balance: kinetic \+ rotational \+ bonds \+ contacts = (\S+) J .*"
                     r"work of the imposed motion (\S+) J, released by broken bonds (\S+) J; residual (\S+) J", re.M)


def balance(name, np_=1, **v):
    variables = {"specimen": spec, "omega": 10.0, "A2": 0.001, "ramp": 0.05, "tau_end": 1.0, "frames": 2,
                 "out": os.path.join(OUT, name)}
    variables.update(v)
    _, text = lmp.run("input/wave/wave.in", variables, np=np_)
    e, w, b, r = (float(x) for x in BALANCE.findall(text)[-1])
    rows = lmp.thermo(text)
    ramp = [row for row in rows if row["tau"] <= 0.0][-1]   # the end of the preparation
    return {"E": e, "W": w, "B": b, "R": r, "broken": rows[-1]["nb[2]"], "R_ramp": ramp["Eres"],
            "E_ramp": ramp["Emech"], "step": rows[-1]["Step"]}


dt = 1.24e-5
a = balance("dt", dt=dt)
h = balance("dt_half", dt=dt / 2)
lmp.check(a["broken"] == 0 and a["W"] > 0, "elastic: no bond broke, the imposed motion did work (%.3e J)" % a["W"])
lmp.check(abs(a["R_ramp"]) < 1e-10 * a["E_ramp"] and abs(h["R_ramp"]) < 1e-10 * h["E_ramp"],
          "end of the preparation: residual %.2e (dt), %.2e (dt/2) of the energy < 1e-10"
          % (a["R_ramp"] / a["E_ramp"], h["R_ramp"] / h["E_ramp"]))
lmp.check(abs(a["R"] - h["R"]) < 0.05 * abs(a["R"]) and abs(a["R"]) < 0.01 * a["W"],
          "travelling wave: residual %.2e of the work at dt, %.2e at dt/2 (contact losses, not time error)"
          % (a["R"] / a["W"], h["R"] / h["W"]))
p = balance("np2", np_=2, dt=dt)
lmp.check(abs(p["W"] - a["W"]) < 1e-6 * a["W"] and abs(p["R"] - a["R"]) < 0.05 * abs(a["R"]),
          "2 ranks: the same work (rel. diff %.1e) and residual (%.2e of the work)" % (abs(p["W"] / a["W"] - 1), p["R"] / p["W"]))

f = balance("fracture", A2=0.01, dt=dt)
lmp.check(f["broken"] > 0 and f["B"] > 0, "fracture: %d bonds broke, releasing %.3e J" % (f["broken"], f["B"]))
lmp.check(abs(f["R"]) < abs(f["E"] - f["W"]),
          "fracture: the released energy closes part of the gap: |E - W + B| = %.3e J < |E - W| = %.3e J "
          "(the rest: contact losses, %.2f of the work)" % (abs(f["R"]), abs(f["E"] - f["W"]), f["R"] / f["W"]))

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
lmp.check(abs(last["wave[3]"] - w) < 1e-8 * abs(w) and abs(last["Emech"] - e) < 1e-8 * abs(e),
          "restart: work %.12e J and energy %.12e J as the whole run's (rel. diff %.1e, %.1e)"
          % (last["wave[3]"], last["Emech"], abs(last["wave[3]"] / w - 1), abs(last["Emech"] / e - 1)))
