#!/usr/bin/env python3
"""pair_style gran/ice (the package's loop for the seed's Eqs. 1-3) against the engine's pair
gran model hooke/stiffness tangential history, the reference it must equal to the last bit
(tests/decks/noisy_layer.in, random velocities, friction 0.3): positions, velocities and spins
after 20,000 steps are the same bits, with gran/ice's plane form (plane yes, the deck's) and its
space form (plane no), and so is fix ice/contact/energy's ledger (the energy the contacts
dissipated, from the work of their forces, to the 10 digits printed), which sums only the
layer's terms (f_x, f_y, torque_z) under plane yes and all six elsewhere
  - on a loose packing (no bonds: contacts close, slide (energy dissipated by slip), roll and
    open) and on a bonded one, on 1 rank and on 2;
  - with a restart in the middle (10,000 steps, write_restart, read_restart, 10,000 more: the
    contacts' springs go through the restart file mid-slip), as pair gran restarted is: the
    box of the shrink-wrapped y boundary may differ in its last bits across a restart, the atoms
    do not)."""
import os
import lmp

OUT = os.path.join(lmp.ROOT, "out", "test_contact_identity")
os.makedirs(OUT, exist_ok=True)
spec = lmp.make_packing(os.path.join(OUT, "layer.data"), 2.0, 0.5, 3)


def same(a, b):
    return lmp.dump_atoms(a) == lmp.dump_atoms(b) and len(lmp.dump_atoms(a)) > 0


def ledger(rows):
    """the energy the contacts dissipated, D = -W_c - (U_c - U_c0), at each thermo row (the
    engine's header names f_contacts[3] and f_contacts[2] both 'contacts': the latter is kept)"""
    return [r["contacts"] for r in rows]


def run(name, deck="tests/decks/noisy_layer.in", np=1, **v):
    final = os.path.join(OUT, name + ".txt")
    v.update({"final": final, "friction": 0.3, "thevery": 5000})
    _, text = lmp.run(deck, dict(v, specimen=spec) if "noisy_layer" in deck else v, np=np)
    return final, lmp.thermo(text)


for bonds in ("no", "yes"):
    for np_ in (1, 2):
        tag = "%s_bonds_np%d" % (bonds, np_)
        ref, rows = run("gran_" + tag, np=np_, contact="gran", bonds=bonds, steps=20000)
        slip = rows[-1]["contacts"] if bonds == "no" else None
        for plane in ("yes", "no"):   # pair_style gran/ice's plane form (the deck's) and its space form
            new, new_rows = run("ice_%s_plane_%s" % (tag, plane), np=np_, contact="ice", bonds=bonds, steps=20000, plane=plane)
            lmp.check(ledger(rows) == ledger(new_rows) and abs(rows[-1]["contacts"]) > 0,
                      "%s bonds, %d rank(s), plane %s: the contacts' ledger (dissipated %.10g J) the same as with pair gran"
                      % (bonds, np_, plane, rows[-1]["contacts"]))
            lmp.check(same(ref, new),
                      "%s bonds, %d rank(s), plane %s: gran/ice = gran to the last bit after 20,000 steps%s"
                      % (bonds, np_, plane, "" if slip is None else " (%.3g J dissipated by slip, spin energy %.3g J)"
                         % (slip, rows[-1]["rke"])))
        if bonds == "no":
            lmp.check(slip > 0 and rows[-1]["rke"] > 0, "the loose packing slides and rolls")

restart = os.path.join(OUT, "mid.restart")
ref, _ = run("gran_straight", contact="gran", bonds="no", steps=20000)
run("ice_half", contact="ice", bonds="no", steps=10000, save="yes", restart_file=restart)
new, _ = run("ice_resumed", deck="tests/decks/noisy_resume.in", contact="ice", steps=10000, restart_file=restart)
lmp.check(same(ref, new),
          "gran/ice, 10,000 steps + restart + 10,000 = gran straight through, to the last bit")
