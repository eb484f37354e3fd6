#!/usr/bin/env python3
"""Engine commands that remove or add bonds between runs leave each bond with its own history.

Four spheres: atom 1 bonded to atoms 2, 3 and 4 (the bonds stored on atom 1, in that order),
each bond loaded differently (the three partners moved and spun in different directions for 50
steps).
Every bond's state (F^n, |F^s|, |M^s|, M^n from compute ice/bond/local, no increment) is dumped
before and after each edit:
- delete_bonds of the bond 1-2 with `remove` (the engine moves the last bond, 1-4, into the
  freed place): the bonds 1-3 and 1-4 keep their state exactly, and 1-2 is gone;
- create_ice_bonds makes 1-2 again: a new bond, unloaded, beside the others unchanged (the
  history's slots per atom, fitted to the most bonds an atom holds, shrink from 3 to 2 at the
  dump's run 0 and grow back to 3 here);
- the same with no run between delete_bonds and create_ice_bonds (the slots still hold the
  removed bond's history, in the order before the edit);
- delete_bonds without `remove` (the bond turned off) and `undo`: the state comes back;
- a run after the edits continues the loaded bonds as a run without the edit does;
- delete_atoms of a bonded atom stops the next run with the engine's message naming the
  missing bond atoms (not a crash, not silence).
The same four spheres as a layer (z = 0, moved and spun in the plane, fix ice/2d): bond_style
ice re-issued with quasi2d no and back between runs turns the history from its plane form (5
values a bond) into the space form (9) and back, and the bonds go on as in one quasi2d run (to
the round-off of the two kernels' arithmetic).
"""
import os
import tempfile
import lmp

# four spheres, atom 1 touching the others; {style}: the bond style's options
SPHERES = lmp.EMPTY_SCENE + """change_box all x final -0.5 0.5 y final -0.5 0.5 z final -0.5 0.5
create_atoms 1 single 0.0 0.0 0.0
create_atoms 1 single 0.1 0.0 0.0
create_atoms 1 single 0.0 0.1 0.0
create_atoms 1 single -0.1 0.0 0.0
set atom * diameter 0.1 density 922.5
include input/common/contact.in
bond_style ice {style}breakage no
bond_coeff 1 ${{kn}} ${{ks}} ${{sigma_max}} ${{tau_max}}
create_ice_bonds all 1 0.01
group one id 1
group two id 2
group three id 3
group four id 4
"""

DECK = SPHERES.replace("{style}", "") + """group pair12 id 1 2
fix m1 one move linear 0 0 0
fix m2 two move linear 0.001 0.02 0.003
fix m3 three move linear -0.03 -0.002 0.01
fix m4 four move linear -0.004 -0.01 -0.025
timestep ${{dt}}
compute bl all ice/bond/local id1 id2 fn fs mb mt
set atom 2 omegax 0.2 omegaz 0.5
set atom 3 omegay -0.4
set atom 4 omegax 0.1 omegay 0.3 omegaz -0.2
run 50
set atom * omegax 0 omegay 0 omegaz 0
unfix m2
unfix m3
unfix m4
fix m2 two move linear 0 0 0
fix m3 three move linear 0 0 0
fix m4 four move linear 0 0 0
{edits}
"""

# the same spheres as a layer, moved and spun in the plane
PLANE = SPHERES.replace("{style}", "quasi2d yes ") + """fix m1 one move linear 0 0 0
fix m2 two move linear 0.001 0.02 0
fix m3 three move linear -0.03 -0.002 0
fix m4 four move linear -0.004 -0.01 0
fix plane all ice/2d
timestep ${{dt}}
compute bl all ice/bond/local id1 id2 fn fs mb mt
set atom 2 omegaz 0.5
set atom 3 omegaz -0.4
set atom 4 omegaz -0.2
{edits}
"""


def dump(name):
    return ("dump {0} all local 1 ${{out}}/{0}.txt c_bl[1] c_bl[2] c_bl[3] c_bl[4] c_bl[5] c_bl[6]\n"
            "dump_modify {0} format \"%.17g %.17g %.17g %.17g %.17g %.17g\"\nrun 0\nundump {0}\n").format(name)


def bonds(path):
    """{(id1, id2): (fn, fs, mb, mt)} from a dump local file."""
    rows = open(path).read().split("ITEM: ENTRIES")[-1].splitlines()[1:]
    out = {}
    for line in rows:
        w = line.split()
        if len(w) == 6:
            out[(int(float(w[0])), int(float(w[1])))] = tuple(float(x) for x in w[2:])
    return out


def run(edits, check=True, deck=DECK):
    with tempfile.TemporaryDirectory() as out, \
            tempfile.NamedTemporaryFile("w", suffix=".in", dir=lmp.ROOT, delete=False) as f:
        f.write(deck.format(edits=edits))
        f.close()
        try:
            rc, text = lmp.run(os.path.relpath(f.name, lmp.ROOT), {"out": out}, check=check)
        finally:
            os.unlink(f.name)
        files = {n[:-4]: bonds(os.path.join(out, n)) for n in os.listdir(out) if n.endswith(".txt")}
    return rc, text, files


def main():
    _, _, b = run(dump("before") + "delete_bonds pair12 multi remove\n" + dump("removed") +
                  "create_ice_bonds all 1 0.01\n" + dump("recreated") +
                  "delete_bonds pair12 multi\n" + dump("off") + "delete_bonds pair12 multi undo\n" + dump("undone"))
    before = b["before"]
    lmp.check(len(before) == 3 and all(abs(v[1]) > 0 and v[2] > 0 for v in before.values()) and
              len(set(v[1] for v in before.values())) == 3,
              "three bonds, each with its own shear force and bending moment")
    rem = b["removed"]
    lmp.check(sorted(rem) == [(1, 3), (1, 4)] and all(rem[k] == before[k] for k in rem),
              "delete_bonds 1-2 remove: bonds 1-3 and 1-4 keep their state exactly %s" % rem)
    rec = b["recreated"]
    lmp.check(sorted(rec) == [(1, 2), (1, 3), (1, 4)] and rec[(1, 2)] == (0.0, 0.0, 0.0, 0.0) and
              all(rec[k] == before[k] for k in [(1, 3), (1, 4)]),
              "create_ice_bonds 1-2 again: a new, unloaded bond; the others unchanged")
    lmp.check(sorted(b["off"]) == [(1, 3), (1, 4)] and b["undone"] == rec,
              "delete_bonds without remove turns 1-2 off, undo brings every bond's state back")

    _, _, b = run("delete_bonds pair12 multi remove\ncreate_ice_bonds all 1 0.01\n" + dump("recreated"))
    lmp.check(b["recreated"] == rec, "delete_bonds remove and create_ice_bonds with no run between: 1-2 new and "
              "unloaded, 1-3 and 1-4 unchanged %s" % b["recreated"])

    # the loaded bonds continue as without the edit
    _, _, ref = run("fix m3 three move linear 0.01 0 0\nrun 20\n" + dump("end"))
    _, _, edited = run("delete_bonds pair12 multi remove\nfix m3 three move linear 0.01 0 0\nrun 20\n" + dump("end"))
    lmp.check(all(edited["end"][k] == ref["end"][k] for k in [(1, 3), (1, 4)]),
              "20 more steps after removing 1-2: 1-3 and 1-4 as in the run without the edit")

    # the plane's history in the space form and back
    def style(quasi2d):
        return "bond_style ice quasi2d %s breakage no\nbond_coeff 1 ${kn} ${ks} ${sigma_max} ${tau_max}\n" % quasi2d
    _, _, one = run("run 150\n" + dump("end"), deck=PLANE)
    _, _, switched = run("run 50\n" + style("no") + "run 50\n" + style("yes") + "run 50\n" + dump("end"), deck=PLANE)
    a, b = one["end"], switched["end"]
    worst = max(abs(b[k][q] - a[k][q]) / max(abs(x) for x in a[k]) for k in a for q in range(4)) if sorted(a) == sorted(b) else 1.0
    lmp.check(len(a) == 3 and all(abs(v[1]) > 0 and v[2] > 0 for v in a.values()) and worst < 1e-9,
              "quasi2d yes -> no -> yes between runs: each bond's state as in one quasi2d run (largest difference "
              "%.1e of the bond's largest value)" % worst)

    group3 = "group gone id 3\ndelete_atoms group gone\nrun 1\n"
    rc, text, _ = run(group3, check=False)
    lmp.check(rc != 0 and "Bond atoms 1 3 missing" in text and "Segmentation" not in text,
              "delete_atoms of a bonded atom: the next run stops, naming the bond's atoms")


if __name__ == "__main__":
    main()
