#!/usr/bin/env python3
"""The liggghts binary carries the package's styles: 'liggghts -h' lists its fix, compute,
pair and command styles; bond styles are not in that list, so a deck defines bond_style ice (and, as a
control, an unknown bond style, which the engine must refuse)."""
import os
import subprocess
import tempfile
import lmp

out = subprocess.run([lmp.binary(), "-h"], stdout=subprocess.PIPE, text=True).stdout


def section(title):
    """The words of one style list of 'liggghts -h' (a title line, then names in columns)."""
    lines = out.split(title, 1)[1].splitlines()[1:]
    words = []
    for line in lines:
        if not line.strip():
            if words:
                break
            continue
        words += line.split()
    return set(words)


EXPECTED = {
    "Compute styles:": {"ice/bonds", "ice/bond/local", "ice/fragments", "ice/contacts"},
    "Fix styles": {"ice/bond/history", "ice/breaks", "ice/2d", "check/timestep/ice", "wave/ice", "ice/contact/energy",
                   "ice/servo", "ice/water"},
    "Dump styles:": {"ice/vtk"},
    "Pair styles:": {"gran/ice"},
    "Command styles": {"create_ice_bonds"},
}
for title, names in EXPECTED.items():
    have = section(title)
    for name in names:
        lmp.check(name in have, "'%s' listed under '%s'" % (name, title.rstrip(":")))


def bond_style_accepted(style):
    deck = os.path.join(tempfile.mkdtemp(), "bond_style.in")
    with open(deck, "w") as f:
        f.write("atom_style hybrid granular molecular\natom_modify map array\n"
                "read_data %s/input/common/empty_box.data\nbond_style %s\n" % (lmp.ROOT, style))
    rc, text = lmp.run(deck, check=False)
    return rc == 0 and "ERROR" not in text, text


ok, text = bond_style_accepted("ice")
lmp.check(ok, "bond_style ice is compiled in" + ("" if ok else ":\n" + text[-800:]))
ok, text = bond_style_accepted("no_such_style")
lmp.check(not ok and "Invalid bond style" in text, "an unknown bond style is refused (control)")
