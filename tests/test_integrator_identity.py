#!/usr/bin/env python3
"""fix ice/2d integrate yes (the layer's integrator and plane constraint in one fix) against the
two fixes it replaces, fix nve/sphere + fix ice/2d, the reference it must equal to the last bit
(tests/decks/noisy_layer.in: random velocities, friction 0.3, so contacts close, slide, roll and
open; bonded with unbreakable bonds, and loose): positions, velocities and spins after 10,000
steps are the same bits on 1 rank and on 2, and 5,000 steps + restart + 5,000 = 10,000 straight.
Its errors are in test_errors.py."""
import os
import lmp

OUT = os.path.join(lmp.ROOT, "out", "test_integrator_identity")
os.makedirs(OUT, exist_ok=True)
spec = lmp.make_packing(os.path.join(OUT, "layer.data"), 2.0, 0.5, 5)


def run(name, deck="tests/decks/noisy_layer.in", np=1, **v):
    final = os.path.join(OUT, name + ".txt")
    v.update({"final": final, "friction": 0.3, "thevery": 5000})
    _, text = lmp.run(deck, dict(v, specimen=spec), np=np)
    return lmp.dump_atoms(final), lmp.thermo(text)


for bonds in ("yes", "no"):
    for np_ in (1, 2):
        tag = "%s_bonds_np%d" % (bonds, np_)
        ref, rows = run("two_" + tag, np=np_, integrator="two", bonds=bonds, steps=10000)
        new, _ = run("fused_" + tag, np=np_, integrator="fused", bonds=bonds, steps=10000)
        moved = rows[-1]["KinEng"] > 0 and rows[-1]["rke"] > 0
        lmp.check(new == ref and len(ref) > 100 and moved,
                  "%s bonds, %d rank(s): fix ice/2d integrate yes = nve/sphere + ice/2d to the last bit after "
                  "10,000 steps (kinetic %.3g J, spin %.3g J)" % (bonds, np_, rows[-1]["KinEng"], rows[-1]["rke"]))

# a run split in two in one deck (the second run's setup re-evaluates the forces with no
# increment of the bonds' history) goes on as one run
split = os.path.join(OUT, "split.in")
with open(split, "w") as f:
    f.write("include tests/decks/noisy_layer.in\nrun 5000\nwrite_dump all custom ${final} id x y vx vy omegaz modify "
            "format \"%d %.17g %.17g %.17g %.17g %.17g\" sort id\n")
ref, _ = run("fused_straight", integrator="fused", bonds="yes", steps=10000)
new, _ = run("fused_split", deck=os.path.relpath(split, lmp.ROOT), integrator="fused", bonds="yes", steps=5000, specimen=spec)
lmp.check(new == ref, "fix ice/2d integrate yes, bonded: run 5000 + run 5000 = run 10000, to the last bit")
restart = os.path.join(OUT, "mid.restart")
run("fused_half", integrator="fused", bonds="yes", steps=5000, save="yes", restart_file=restart)
new, _ = run("fused_resumed", deck="tests/decks/noisy_resume.in", integrator="fused", steps=5000, restart_file=restart)
lmp.check(new == ref, "fix ice/2d integrate yes, bonded: 5000 steps + restart + 5000 = 10000 straight, to the last bit")
