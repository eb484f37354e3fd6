#!/usr/bin/env python3
"""Bad input stops with a message that names the command, the argument and what is allowed.
Each case edits one line of a small valid deck (two bonded spheres, run 1) and expects the
engine to stop (non-zero exit) with the given text; the unedited deck must run cleanly."""
import math
import os
import tempfile
import lmp

BASE = lmp.BONDED_PAIR + """timestep ${dt}
run 1
"""

CASES = [
    # (line to replace, replacement, expected text)
    ("bond_style ice", "bond_style ice moments sideways", "'moments' must be 'seed' or 'potyondy'"),
    ("bond_style ice", "bond_style ice colour blue", "unknown keyword 'colour' (allowed: moments, quasi2d, breakage, seed, stiffness_scale, strength_scale)"),
    ("bond_style ice", "bond_style ice quasi2d", "keyword 'quasi2d' needs a value"),
    ("bond_style ice", "bond_style ice stiffness_scale soft", "stiffness_scale 'soft' is no per-atom scalar"),
    ("bond_style ice", "fix soft all property/atom soft scalar yes no no 1.0\nbond_style ice strength_scale soft",
     "does not send its values to ghost atoms"),
    ("bond_style ice", "bond_style ice quasi2d yes", "it needs 'fix ID all ice/2d'"),
    ("bond_coeff 1 ${kn} ${ks} ${sigma_max} ${tau_max}", "bond_coeff 1 -6e10 ${ks} ${sigma_max} ${tau_max}",
     "kn and ks must be > 0"),
    ("bond_coeff 1 ${kn} ${ks} ${sigma_max} ${tau_max}", "bond_coeff 1 ${kn} ${ks} 0 ${tau_max}",
     "sigma_max and tau_max must be > 0"),
    ("bond_coeff 1 ${kn} ${ks} ${sigma_max} ${tau_max}", "bond_coeff 1 ${kn} ${ks}",
     "bond_coeff N kn ks sigma_max tau_max"),
    ("bond_coeff 1 ${kn} ${ks} ${sigma_max} ${tau_max}", "bond_coeff 1 youngs 6e9 0.1 poisson 0.7",
     "poisson must lie in (-1, 0.5)"),
    ("bond_coeff 1 ${kn} ${ks} ${sigma_max} ${tau_max}", "bond_coeff 1 youngs 6e9 0.1 hardness 3",
     "unexpected 'hardness'"),
    # numbers beyond a double or an int, or not numbers (the engine's parsers take 1e400 as inf,
    # wrap 3000000000 and accept nan)
    ("bond_coeff 1 ${kn} ${ks} ${sigma_max} ${tau_max}", "bond_coeff 1 1e400 ${ks} ${sigma_max} ${tau_max}",
     "'kn' must be a finite number (got '1e400')"),
    ("bond_coeff 1 ${kn} ${ks} ${sigma_max} ${tau_max}", "bond_coeff 1 youngs nan 0.1", "'E' must be a finite number"),
    ("bond_style ice", "bond_style ice seed 3000000000", "'seed' must be an integer within +-2147483647"),
    ("create_ice_bonds all 1 0.01", "create_ice_bonds all 1 inf", "'tol' must be a finite number"),
    ("compute nb all ice/bonds", "fix c all check/timestep/ice every 1e400", "'every' must be an integer"),
    ("compute nb all ice/bonds", "fix w all wave/ice 1e999 0.06 1.0", "'A2' must be a finite number"),
    ("create_ice_bonds all 1 0.01", "create_ice_bonds all 2 0.01", "bond type 2 is not in 1..1"),
    # engine messages that named the wrong thing: bond_style hybrid, a bond type beyond the data file's
    ("bond_style ice\nbond_coeff 1 ${kn}", "bond_style hybrid ice\nbond_coeff 1 ice ${kn}",
     "bond_style hybrid is not supported with ice"),
    ("bond_coeff 1 ${kn} ${ks} ${sigma_max} ${tau_max}", "bond_coeff 3 ${kn} ${ks} ${sigma_max} ${tau_max}",
     "bond type 3 is not in 1..1"),
    ("read_data input/common/empty_box.data", "read_data out/test_errors_nobonds.data",
     "give the data file's header 'N extra bond per atom' with N >= 1"),
    ("create_ice_bonds all 1 0.01", "create_ice_bonds nobody 1 0.01", "group 'nobody' does not exist"),
    ("create_ice_bonds all 1 0.01", "create_ice_bonds all 1 2.5", "tol must lie in [0, 1]"),
    ("create_ice_bonds all 1 0.01", "create_ice_bonds all 1", "'create_ice_bonds group-ID btype tol [bonded group-ID] [diameter D]'"),
    ("create_ice_bonds all 1 0.01", "create_ice_bonds all 1 0.01 bonded", "keyword 'bonded' needs a value"),
    ("create_ice_bonds all 1 0.01", "create_ice_bonds all 1 0.01 group floe", "unknown keyword 'group' (allowed: bonded, diameter)"),
    ("create_ice_bonds all 1 0.01", "create_ice_bonds all 1 0.01 diameter 0.1 diameter 0.1", "keyword 'diameter' given twice"),
    # the deck's D (stiffnesses, a layer's depth) against the packing's spheres (0.1 m here)
    ("create_ice_bonds all 1 0.01", "create_ice_bonds all 1 0.01 diameter 0.2",
     "mean diameter of 0.1 m, -50 % from 'diameter 0.2'"),
    ("create_ice_bonds all 1 0.01", "create_ice_bonds all 1 0.01 bonded floe diameter 0.089",
     "mean diameter of 0.1 m, +12 % from 'diameter 0.089'"),
    ("create_ice_bonds all 1 0.01", "create_ice_bonds all 1 0.01 diameter 0", "diameter must be > 0 [m]"),
    ("create_ice_bonds all 1 0.01", "create_ice_bonds all 1 0.01 diameter wide", "'diameter' must be a finite number"),
    ("create_ice_bonds all 1 0.01", "create_ice_bonds all 1 0.01 bonded all", "bonded group-ID cannot be 'all'"),
    # gaps beyond the neighbor lists' reach (2 r + skin 0.01 m = 0.11 m here) cannot be found
    ("create_ice_bonds all 1 0.01", "create_ice_bonds all 1 0.5", "the largest tol they reach is 0.2"),
    ("bond_style ice", "bond_style ice quasi2d yes\ngroup one id 1\nfix flat one ice/2d",
     "bonded atom 2 is in no fix ice/2d group"),
    ("newton off on", "newton off off", "Bond style ice requires newton_bond on"),
    ("communicate single vel yes", "communicate single vel no", "requires ghost atoms store velocity"),   # pair gran checks first
    ("atom_style hybrid granular molecular", "atom_style granular", "No bonds allowed with this atom style"),
    ("compute nb all ice/bonds", "compute nb all ice/bonds extra", "it takes no arguments"),
    ("compute nb all ice/bonds", "compute f all ice/fragments big", "it takes no arguments"),
    ("compute nb all ice/bonds", "compute nb all ice/bond/local", "give one or more of"),
    ("compute nb all ice/bonds", "compute nb all ice/bond/local sigma colour", "unknown value 'colour'"),
    ("compute nb all ice/bonds", "fix b all ice/breaks", "expected 'fix ID group ice/breaks file NAME'"),
    ("compute nb all ice/bonds", "fix c all check/timestep/ice fraction 2", "'fraction' must lie in (0, 1]"),
    ("compute nb all ice/bonds", "fix c all check/timestep/ice action panic", "'action' must be 'warn' or 'error'"),
    ("compute nb all ice/bonds", "fix c all check/timestep/ice every", "keyword 'every' needs a value"),
    ("compute nb all ice/bonds", "fix c all check/timestep/ice speed 2",
     "unknown keyword 'speed' (allowed: fraction, action, every, contact, iterations, closed)"),
    ("compute nb all ice/bonds", "fix c all check/timestep/ice closed 2", "'closed' must be 'none' or lie in (0, 1]"),
    ("compute nb all ice/bonds", "dump d all ice/vtk 10 out/bonds.vtp", "the file name must end in .pvd"),
    ("compute nb all ice/bonds", "dump d all ice/vtk 10 out/run.pvd\ndump_modify d pieces maybe",
     "pieces needs 'yes' (each rank writes its own piece) or 'no'"),
    ("compute nb all ice/bonds", "dump d all ice/vtk 10 out/run.pvd id colour",
     "unknown particle attribute 'colour' (allowed: those of dump custom/vtk"),
    ("compute nb all ice/bonds", "dump d all ice/vtk 10 out/run.pvd\ndump_modify d time tau",
     "time needs 'v_name' (an equal-style variable) or 'seconds'"),
    ("compute nb all ice/bonds", "dump d all ice/vtk 10 out/run.pvd\ndump_modify d time v_tau",
     "the time variable 'tau' of dump_modify time does not exist"),
    ("compute nb all ice/bonds", "dump d all ice/vtk 10 out/run.pvd\nvariable tau atom x\ndump_modify d time v_tau",
     "the time variable 'tau' of dump_modify time is not equal-style"),
    ("compute nb all ice/bonds", "fix p all ice/2d now", "'fix ID group ice/2d [integrate yes|no]'"),
    ("compute nb all ice/bonds", "fix p all ice/2d spin yes", "unknown keyword 'spin' (allowed: integrate)"),
    ("compute nb all ice/bonds", "fix p all ice/2d integrate maybe", "'integrate' must be yes or no, not 'maybe'"),
    ("compute nb all ice/bonds", "fix p all ice/2d integrate yes",
     "Fix ice/2d integrate yes: fix nve (nve/sphere) also integrates atoms of group all; remove it"),
    ("compute nb all ice/bonds", "fix s all ice/servo y 0 0.01 6e9", "the servo acts on 'x'"),
    ("compute nb all ice/bonds", "fix s all ice/servo x 0 0 6e9", "tau and K must be > 0"),
    ("compute nb all ice/bonds", "fix s all ice/servo x 0 0.01", "expected 'fix ID group ice/servo x|z sigma_target"),
    ("compute nb all ice/bonds", "fix s all ice/servo z 0 0.01 6e9 thickness 0.1", "'thickness' is for the x servo of a layer"),
    ("compute nb all ice/bonds", "fix s all ice/servo z 0 0.01 6e9", "Fix ice/servo z needs a 3D slab with a periodic z boundary"),
    ("compute nb all ice/bonds", "fix s all ice/servo x 0 0.01 6e9 depth 2", "unknown keyword 'depth' (allowed: thickness)"),
    ("compute nb all ice/bonds", "fix s all ice/servo x nan 0.01 6e9", "'sigma_target' must be a finite number"),
    ("compute nb all ice/bonds", "fix s all ice/servo x 0 0.01 6e9", "Fix ice/servo needs a periodic x boundary"),
    ("compute nb all ice/bonds", "fix w all wave/ice 1.0 0.06", "expected 'fix ID group wave/ice A2 k2 omega"),
    ("compute nb all ice/bonds", "fix w all wave/ice 1.0 -0.06 1.0", "k2 and omega must be > 0"),
    ("compute nb all ice/bonds", "fix w all wave/ice 1.0 0.06 1.0 ramp -1", "'ramp' must be >= 0"),
    ("compute nb all ice/bonds", "fix w all wave/ice 1.0 0.06 1.0 tide 2", "unknown keyword 'tide' (allowed: ramp, phase)"),
    ("compute nb all ice/bonds", "fix w all wave/ice 1.0 0.06 1.0 ramp", "keyword 'ramp' needs a value"),
    ("compute nb all ice/bonds", "fix w all ice/water 100", "expected 'fix ID group ice/water H rho_w"),
    ("compute nb all ice/bonds", "fix w all ice/water 0 1025", "the depth H and the density rho_w must be > 0"),
    ("compute nb all ice/bonds", "fix w all ice/water 100 1025 columns 1", "'columns' must be an integer >= 2 or 'auto'"),
    ("compute nb all ice/bonds", "fix w all ice/water 100 1025 tide 2",
     "unknown keyword 'tide' (allowed: gravity, columns, thickness, reference, tolerance, start, riders, slack)"),
    ("compute nb all ice/bonds", "fix w all ice/water 100 1025 slack -0.5", "'slack' must be >= 0 (diameters)"),
    ("compute nb all ice/bonds", "fix w all ice/water 100 1025 start sloshing 1 0.3 20 0.1",
     "'start' takes travelling, standing or modes, got 'sloshing'"),
    ("compute nb all ice/bonds", "fix w all ice/water 100 1025 start standing 1 0.3 20",
     "'start' needs 5 values: travelling|standing A k omega T"),
    ("compute nb all ice/bonds", "fix w all ice/water 100 1025", "Fix ice/water needs a periodic x boundary"),
    ("include input/common/contact.in", "include input/common/contact.in\npair_style gran/ice 2",
     "'pair_style gran/ice [plane yes|no]'"),
    ("include input/common/contact.in", "include input/common/contact.in\npair_style gran/ice flat yes",
     "unknown keyword 'flat' (allowed: plane)"),
    ("include input/common/contact.in", "include input/common/contact.in\npair_style gran/ice plane 1",
     "'plane' must be yes or no, not '1'"),
    ("include input/common/contact.in", "variable plane index yes\ninclude input/common/contact.in",
     "Pair style gran/ice plane yes needs every atom in the x-y plane: 'fix ID all ice/2d'"),
    ("include input/common/contact.in", "variable plane index yes\ninclude input/common/contact.in\nfix p all ice/2d\n"
     "set atom 2 z 0.001", "Pair style gran/ice plane yes: the atoms are not in one x-y plane (z from 0 to 0.001)"),
    ("include input/common/contact.in", "change_box all z final -0.05 0.05 boundary f f p\nvariable plane index yes\n"
     "include input/common/contact.in\nfix p all ice/2d", "Pair style gran/ice plane yes: the box is periodic in z and "
     "0.1 deep, within the neighbor cutoff"),
    ("include input/common/contact.in", "pair_style gran/ice\npair_coeff * *",
     "Pair style gran/ice needs fix property/global kn peratomtypepair 1"),
    # an error on one rank (Error::one) reaches the piped output before the abort (patches/0003)
    ("include input/common/seed_ice.in", "include input/common/no_such_file.in",
     "Cannot open input script input/common/no_such_file.in"),
]


def run(text):
    deck = os.path.join(tempfile.mkdtemp(), "case.in")
    with open(deck, "w") as f:
        f.write(text)
    return lmp.run(deck, check=False)


os.makedirs("out", exist_ok=True)   # a data file without room for bonds
with open("out/test_errors_nobonds.data", "w") as f:
    f.write(open("input/common/empty_box.data").read().replace("16 extra bond per atom", "0 extra bond per atom"))
rc, out = run(BASE)
lmp.check(rc == 0 and "ERROR" not in out, "the unedited deck runs" + ("" if rc == 0 else ":\n" + out[-1500:]))
lmp.check(BASE.count("create_ice_bonds all 1 0.01") == 1, "the base deck has each line once")
for old, new, expect in CASES:
    assert old in BASE, old
    rc, out = run(BASE.replace(old, new, 1))
    lmp.check(rc != 0 and expect in out, "'%s' stops with: %s" % (new, expect)
              + ("" if expect in out else "\n  got: " + "\n".join(l for l in out.splitlines() if "ERROR" in l)))

# bond capacity: one big sphere (the lowest ID, which stores the bonds) touched by 20 small ones,
# with room for 16 bonds per atom
ring = "".join("create_atoms 1 single %.9f %.9f 0\n" % (0.275 * math.cos(2 * math.pi * k / 20),
                                                       0.275 * math.sin(2 * math.pi * k / 20)) for k in range(20))
crowd = BASE.replace("create_atoms 1 single -0.05 0 0\ncreate_atoms 1 single 0.05 0 0\n"
                     "set atom * diameter 0.1 density 922.5\n",
                     "create_atoms 1 single 0 0 0\n" + ring +
                     "set atom * diameter 0.05 density 922.5\nset atom 1 diameter 0.5\n")
rc, out = run(crowd)
lmp.check(rc != 0 and "atom 1 would get more than 16 bonds" in out,
          "an atom past its bond capacity stops create_ice_bonds, naming the atom")

# create_ice_bonds with a skin that reaches the tolerance bonds a pair 0.4 r apart (0 bonds before)
apart = BASE.replace("create_atoms 1 single 0.05 0 0", "create_atoms 1 single 0.07 0 0").replace(
    "create_ice_bonds all 1 0.01", "neighbor 0.03 bin\ncreate_ice_bonds all 1 0.5")
rc, out = run(apart)
lmp.check(rc == 0 and "create_ice_bonds: 1 bonds created" in out,
          "tol 0.5 with a skin of 0.03 m bonds two spheres 0.4 r apart" + ("" if rc == 0 else ":\n" + out[-800:]))

# quasi2d: a bond out of the x-y plane stops the run at its start, naming the atoms
tilted = BASE.replace("create_atoms 1 single 0.05 0 0", "create_atoms 1 single 0.0499 0 0.003").replace(
    "bond_style ice\n", "bond_style ice quasi2d yes\nfix flat all ice/2d\n")
rc, out = run(tilted)
lmp.check(rc != 0 and "the bond of atoms 1 and 2 is not in the x-y plane" in out,
          "a quasi2d bond out of the x-y plane stops the run" + ("" if rc else ":\n" + out[-800:]))

# an atom that leaves the box stops the package's decks (thermo_modify lost error; the engine's
# default, lost ignore, went on without a word): the plate example with a free sphere thrown out of
# its box during the run (the engine's check compares thermo outputs: an atom lost before the
# first goes unseen)
plate = open("input/examples/plate_tension.in").read()
assert plate.count("\nrun 3000\n") == 1
thrown = plate.replace("\nrun 3000\n", "\nset atom 230 y 2.2 vy 50.0\nrun 3000\n")
thrown = thrown.replace("variable out   index out/example", "variable out   index out/test_errors_lost")
rc, out = run(thrown)
lmp.check(rc != 0 and "Lost atoms" in out, "a sphere thrown out of the plate example's box stops the run (Lost atoms)"
          + ("" if rc else ":\n" + out[-800:]))
