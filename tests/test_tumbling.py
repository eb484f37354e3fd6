#!/usr/bin/env python3
"""Objectivity of the 3D bond (quasi2d no) in the engine: a free bonded body turning as a rigid
body carries only its inertial loads.

A triangle and a tetrahedron of unequal spheres (radii 0.046-0.054 m, touching, bonded by
create_ice_bonds), free, no gravity, start as a rigid body spinning at 2 rad/s about an axis
along a bond, normal to the triangle, in its plane and oblique, or (1,2,3)/sqrt14 (the
tetrahedron and the oblique triangle then tumble). Over a quarter turn at the seed's dt and
at dt/2:
- the bonds' shear force and bending moment stay below 3 x the largest centripetal force
  m w^2 r of a sphere (and that force times the bond length): an unobjective bond builds up
  loads that grow with time, a thousand times larger after a quarter turn;
- the energy (kinetic, rotational, bond, contact) stays within 1e-6 of the kinetic energy.
"""
import math
import tempfile
import os
import lmp

RHO, W = 922.5, 2.0
RADII = [0.05, 0.054, 0.046, 0.05]

DECK = lmp.EMPTY_SCENE + """{atoms}
include input/common/contact.in
bond_style ice
bond_coeff 1 ${{kn}} ${{ks}} ${{sigma_max}} ${{tau_max}}
create_ice_bonds all 1 1e-6
{motion}
compute bl all ice/bond/local fs mb length
compute mx all reduce max c_bl[1] c_bl[2] c_bl[3]
compute erot all erotate/sphere
compute eb all pe bond
compute ec all ice/contacts
variable k equal ke+c_erot
variable e equal v_k+c_eb+c_ec[1]+c_ec[2]
fix nve all nve/sphere
timestep {dt}
thermo_style custom step ke v_k v_e c_mx[1] c_mx[2] c_mx[3]
thermo_modify format float %.15g lost error
thermo {every}
run {steps}
"""


def body(n):
    """Centres of n = 3 (triangle in x-y) or 4 (tetrahedron) touching spheres of RADII."""
    r = RADII
    p = [(0.0, 0.0, 0.0), (r[0] + r[1], 0.0, 0.0)]
    a, b, c = r[0] + r[2], r[1] + r[2], r[0] + r[1]
    x = (a * a - b * b + c * c) / (2 * c)
    p.append((x, math.sqrt(a * a - x * x), 0.0))
    if n == 4:   # touching all three: trilateration
        d0, d1, d2 = r[0] + r[3], r[1] + r[3], r[2] + r[3]
        x = (d0 * d0 - d1 * d1 + c * c) / (2 * c)
        px, py = p[2][0], p[2][1]
        y = (d0 * d0 - d2 * d2 + px * px + py * py - 2 * px * x) / (2 * py)
        p.append((x, y, math.sqrt(d0 * d0 - x * x - y * y)))
    return p


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def run(n, axis, dt):
    p = body(n)
    m = [RHO * 4.0 / 3.0 * math.pi * RADII[i] ** 3 for i in range(n)]
    c = [sum(m[i] * p[i][k] for i in range(n)) / sum(m) for k in range(3)]
    norm = math.sqrt(sum(a * a for a in axis))
    w = [W * a / norm for a in axis]
    atoms = ["change_box all x final -0.5 0.5 y final -0.5 0.5 z final -0.5 0.5"]
    motion = []
    for i in range(n):
        atoms.append("create_atoms 1 single %.17g %.17g %.17g" % p[i])
        atoms.append("set atom %d diameter %.17g density %g" % (i + 1, 2 * RADII[i], RHO))
        v = cross(w, [p[i][k] - c[k] for k in range(3)])
        motion.append("set atom %d vx %.17g vy %.17g vz %.17g omegax %.17g omegay %.17g omegaz %.17g"
                      % ((i + 1,) + tuple(v) + tuple(w)))
    steps = int(round(0.25 * math.pi / W / dt))   # a quarter turn
    deck = DECK.format(atoms="\n".join(atoms), motion="\n".join(motion), dt=repr(dt), steps=steps,
                       every=steps // 20)
    with tempfile.NamedTemporaryFile("w", suffix=".in", dir=lmp.ROOT, delete=False) as f:
        f.write(deck)
    try:
        _, out = lmp.run(os.path.relpath(f.name, lmp.ROOT))
    finally:
        os.unlink(f.name)
    rows = lmp.thermo(out)
    f_in = max(m[i] * W * W * math.dist(p[i], c) for i in range(n))
    return rows, f_in


def main():
    dt = 1.24e-5
    cases = [(3, (1, 0, 0), "triangle, spin along a bond"),
             (3, (0, 0, 1), "triangle, spin normal to its plane"),
             (3, (0, 1, 0), "triangle, spin in its plane, oblique to its bonds"),
             (3, (1, 2, 3), "triangle, spin (1,2,3)/sqrt14: tumbling"),
             (4, (1, 2, 3), "tetrahedron, spin (1,2,3)/sqrt14: tumbling")]
    for n, axis, what in cases:
        for step in (dt, dt / 2):
            rows, f_in = run(n, axis, step)
            lmp.check(len(rows) > 10 and rows[-1]["mx[3]"] > 0, "%s, dt %.3g: ran, %d bonds intact"
                      % (what, step, n * (n - 1) // 2))
            fs = max(r["mx[1]"] for r in rows)
            mb = max(r["mx[2]"] for r in rows)
            d = rows[-1]["mx[3]"]
            lmp.check(fs < 3 * f_in and mb < 3 * f_in * d,
                      "%s, dt %.3g: shear force %.3g N, bending moment %.3g N m below 3 x the "
                      "centripetal force %.3g N (x length)" % (what, step, fs, mb, f_in))
            ke = rows[0]["k"]
            drift = max(abs(r["e"] - rows[0]["e"]) for r in rows) / ke
            lmp.check(drift < 1e-6, "%s, dt %.3g: energy within %.2g of the kinetic energy (< 1e-6)"
                      % (what, step, drift))


if __name__ == "__main__":
    main()
