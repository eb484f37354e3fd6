#!/usr/bin/env python3
"""The free floe on water (fix ice/water; input/wave/wave.in -var forcing free).

still:  a flat floe at rest on still water stays at rest: every |v_y| below 1e-9 m/s over 10 s
        (tests/decks/still_water.in, in the free deck's configuration: the water under the bonded
        spheres, the packing's rattlers riding; a wrong reference, a mean force or a rider's
        spring acting at rest would move it); a reference fix store/state that refreshes
        (N = 10) stops the deck with a message.
ranks:  an elastic free wave (1 mm, k2 = 0.6 1/m, no friction) on 1 rank and on 2, 3 and 4 (the
        last two oversubscribed): the wave's amplitude on cos and sin (wave.txt) and the energy of
        ice and water agree to round-off (1e-9 of the amplitude and of the energy) to tau = 0.5,
        1100 steps (the ranks send each other the sums of the columns they share and each owned
        column's right-hand side; every rank solves the same system). Later the runs part: the
        contacts that open and close amplify the round-off (about 20x per 0.35 tau, the same on
        the dry floe, rho_w = 1e-6), to 0.5 % of the amplitude by tau = 4.
energy: the same wave over 10 periods with the water (rho_w = 1025) and without (rho_w = 1e-6):
        the water's energy exchanges with the ice's (it holds more than a third of it at times),
        and the total ice + water drifts within the dry floe's bound, 0.5 % over 10 periods (the
        contacts' and the time step's drift; measured 8.2e-5 wet, 1.4e-4 dry). The two drifts are
        not compared more closely: each moves by 2x with the runs' last bits; the water's own
        conservation, 1e-5 over 20 periods, is in tests/unit/test_ice_water_columns.cpp.
        Issue #16's check 3, 1e-5 over 10 periods: (a) the wave on water with the contact springs
        at 1e-6 of the seed's (tests/decks/no_contacts.in) at the decks' step (9.2e-6 measured):
        the bonds, the water's implicit added mass and the time step conserve it; (b) the seed's
        contact law at a quarter of the decks' step, 3.1e-6 s (4.7e-6 measured), and its drift
        smaller than at the decks' step by more than 2 times (17 measured): what the seed's
        contacts add at the decks' step (8.2e-5) is their switch at the bonded pairs' rest length
        and falls with dt (docs/wave-cases.md, "Its energy").
sea:    'start modes FILE' (the irregular sea of scripts/jonswap): a file holding the travelling
        wave's one mode gives the same run as 'start travelling' to round-off; two modes (k2 and
        2 k2, phase 0.7 on the first) start as their sum: just after tau = 0 the amplitude on
        cos(k2 x) and sin(k2 x) is A (cos, -sin)(0.7 - omega t) within 2 % of A; a mode whose k is not a multiple
        of 2 pi/L, and a missing file, stop the deck naming the file and the line.
dispersion: issue #16's check 2 by scripts/free-wave-check --k 0.36 (coarse spheres, seed 1: 446
        spheres, 7 of them rattlers that no bond holds): the water carries exactly the spheres that
        have a partner within create_ice_bonds' tolerance (counted here from the data file), and
        each of the floe's two standing shapes rings on water, started travelling, within 1 % of
        the dispersion relation with that shape's own rigidity from its vibration in vacuum (and
        so does the standing start's well excited shape), and within 0.5 % of the frequency of the
        linear floe's mode on the same water (scripts/floe_linear.py: an eigenproblem of the bonds'
        stiffness and fix ice/water's columns, buoyancy and added mass, independent of the engine's
        steps and solve; 0.01-0.07 % measured). The same check with the rattlers
        in the water (before they were left dry) missed by +3.2 and +2.9 %: a rattler given the
        water's pressure by mass share, with no bond to hold it, swings against the floe.
riders: a flat floe at rest with its rattlers lifted 2 m (tests/decks/riders.in): with 'riders all'
        each feels f_y = -kappa_r (2 m - s d_r), kappa_r = G m_r / M_c (G = rho_w g S; the column's
        bonded mass M_c, the rattlers, their diameters d_r and the columns from the data file with
        numpy), to 1e-9, at slack s = 1 (the default), 0 and 0.4; the water holds their spring energy
        kappa_r (2 m - s d_r)^2 / 2, and they fall back; with a slack of 30 diameters they
        feel nothing and the water holds no energy; a bonded atom lifted 2 m: the water holds
        G W_c^2 / 2 + sum kappa stretch(u - W_c)^2 / 2 over its column's atoms (the
        smallest of them, at rest, lie beyond their slack from W_c = m 2 m / M_c too), and all
        atoms together feel -G W_c to 1e-9 (the springs' reactions spread over the column; with the
        rattlers lifted, 0: their reaction joins the column's force); slack 1 and the lifted atom
        also on 2 and 3 ranks (the atom in column 3, which the edge of 3 ranks' subdomains at L/3
        cuts: its W_c, F_c and springs' reaction summed over two ranks); with no atom outside
        the fix's group among the riders ('riders floe') no force acts on them (they would stay up: the defect of a floe whose pieces left it for good);
        a riders group that does not exist stops the fix with its name.
restart: the free wave to tau = 1 with a restart file at its end, continued one frame by
        tests/decks/free_resume.in: the ice's and the water's energy at the end equal those of the
        uninterrupted run to tau = 2 to 1e-12 (the continued run is the uninterrupted one to the
        last bit: the atoms keep their order and fix wave/ice's and the water's state go on; the
        two decks sum the energies in other orders; a water that lost its start's clock or its
        reference positions would be off by order 1)."""
import json
import math
import os
import re
import shutil
import subprocess
import sys
import numpy as np
import lmp

OUT = os.path.join(lmp.ROOT, "out", "test_free_wave")
os.makedirs(OUT, exist_ok=True)
mode = sys.argv[1]


def bonded_pairs(path):
    """A data file's spheres (rows x y z d density), the x distances between them (periodic in x)
    and the pairs that create_ice_bonds bonds, found independently: a partner within 1 % of the
    smaller radius."""
    lines = open(path).read().splitlines()
    atoms = np.array([[float(v) for v in l.split()[2:7]] for l in lines[lines.index("Atoms") + 2:] if l.strip()])
    L = lmp.data_box(path)[0]
    dx = atoms[:, None, 0] - atoms[None, :, 0]
    dx -= L * np.round(dx / L)
    gap = np.hypot(dx, atoms[:, None, 1] - atoms[None, :, 1]) - (atoms[:, None, 3] + atoms[None, :, 3]) / 2
    near = gap <= 0.01 * np.minimum(atoms[:, None, 3], atoms[None, :, 3]) / 2
    np.fill_diagonal(near, False)
    return atoms, dx, near

if mode == "still":
    spec = lmp.make_packing(os.path.join(OUT, "still.data"), 2.5, 1.0, 4)
    _, text = lmp.run("tests/decks/still_water.in", {"specimen": spec, "steps": int(round(10.0 / 1.24e-5))})
    carried, total = map(int, re.search(r"the water carries (\d+) of (\d+) spheres", text).groups())
    lmp.check(0 < carried < total, "still water: the water carries %d of %d spheres, the rest ride" % (carried, total))
    rows = lmp.thermo(text)
    worst = max(r["vmax"] for r in rows)
    lmp.check(len(rows) > 50 and worst < 1e-9, "still water: largest |v_y| over 10 s is %.3g m/s (< 1e-9)" % worst)
    # a reference that refreshes its positions is no rest state: the fix stops, naming it
    deck = os.path.join(OUT, "still_refreshing.in")
    text = open(os.path.join(lmp.ROOT, "tests", "decks", "still_water.in")).read()
    with open(deck, "w") as f:
        f.write(text.replace("fix water floe ice/water 100 ${rho_w} thickness ${D}",
                             "fix ref all store/state 10 x y\nfix water floe ice/water 100 ${rho_w} thickness ${D} "
                             "reference ref"))
    rc, out = lmp.run(deck, {"specimen": spec, "steps": 10}, check=False)
    lmp.check(rc != 0 and "reference 'ref' must hold the positions at rest" in out,
              "a refreshing reference stops: " + (out.strip().splitlines() or [""])[-1][-160:])
    sys.exit(0)

if mode == "riders":
    # atoms lifted above the floe: pulled back beyond their slack by their column's hydrostatic spring
    spec = lmp.make_packing(os.path.join(OUT, "still.data"), 2.5, 1.0, 4)
    atoms, _, near = bonded_pairs(spec)
    L = lmp.data_box(spec)[0]
    bonded = near.any(axis=1)
    mass = atoms[:, 4] * math.pi / 6 * atoms[:, 3] ** 3
    column = np.floor(atoms[:, 0] / (L / 10)).astype(int) % 10   # make-packing's box starts at x = 0
    M = np.bincount(column[bonded], weights=mass[bonded], minlength=10)
    G = 1025.0 * 9.81 * (L / 10) * 0.1   # rho_w g S, S = L/N x D
    kappa = G * mass / M[column]
    lmp.check((~bonded).sum() > 0, "the packing has %d rattlers" % (~bonded).sum())
    for slack, ranks in ((1.0, 1), (0.0, 1), (0.4, 1), (1.0, 2), (1.0, 3)):
        stretch = 2.0 - slack * atoms[~bonded, 3]   # DY beyond s d (W_c = 0: the floe is at rest)
        force, energy = -(kappa[~bonded] * stretch).sum(), 0.5 * (kappa[~bonded] * stretch ** 2).sum()
        _, text = lmp.run("tests/decks/riders.in", {"specimen": spec, "slack": "slack %g" % slack}, np=ranks)
        rows = lmp.thermo(text)
        f0, e0, total = rows[0]["fr"], rows[0]["water[1]"], rows[0]["fall"]
        lmp.check(abs(f0 / force - 1) < 1e-9 and abs(e0 / energy - 1) < 1e-6,
                  "slack %g, %d rank(s), lifted 2 m: the rattlers' force %.6g N against -kappa (2 m - s d) = %.6g N "
                  "(kappa = G m_r / M_c, d from the data file), the water's spring energy %.6g J against %.6g J"
                  % (slack, ranks, f0, force, e0, energy))
        # their reaction joins the columns' force in the solve: all atoms together feel -G sum W_c = 0
        lmp.check(abs(total) < 1e-6 * abs(force), "the vertical force on all atoms %.3g N (the rattlers' reaction "
                  "balances their pull: 0 within 1e-6 of it)" % total)
        top = max(r["ymax"] for r in rows)
        lmp.check(rows[-1]["ymax"] < top, "they fall back: highest %.4f m at the start, %.4f m after 4000 steps"
                  % (top, rows[-1]["ymax"]))
    # within the slack nothing pulls: lifted 2 m with a slack of 30 diameters (over 2.25 m)
    _, text = lmp.run("tests/decks/riders.in", {"specimen": spec, "slack": "slack 30"})
    row = lmp.thermo(text)[0]
    lmp.check(row["fr"] == 0 and row["water[1]"] == 0, "slack 30, lifted 2 m, within 30 diameters: force %g N, "
              "energy %g J" % (row["fr"], row["water[1]"]))
    # a bonded atom of the floe lifted 2 m (its bonds break): the column's displacement W_c = m DY / M_c
    # moves with it, buoyancy G W_c^2 / 2 plus its spring beyond the slack
    # in column 3 (x from 0.3 L to 0.4 L), which the edge of 3 ranks' subdomains at L / 3 cuts: on 3
    # ranks its springs' reaction and W_c are sums over two ranks
    three = np.flatnonzero(bonded & (column == 3))
    one = int(three[len(three) // 2])
    lmp.check((atoms[three, 0] < L / 3).any() and (atoms[three, 0] >= L / 3).any(),
              "column 3's bonded atoms lie on both sides of x = L/3 (%d, %d)"
              % ((atoms[three, 0] < L / 3).sum(), (atoms[three, 0] >= L / 3).sum()))
    W = 2.0 * mass[one] / M[column[one]]
    delta = np.where(np.arange(len(atoms)) == one, 2.0, 0.0) - W   # u - W_c of the column's atoms
    stretch = np.sign(delta) * np.maximum(np.abs(delta) - atoms[:, 3], 0.0)
    mine = column == column[one]   # its carried atoms and its riders
    energy = 0.5 * G * W * W + 0.5 * (kappa[mine] * stretch[mine] ** 2).sum()
    for ranks in (1, 2, 3):
        _, text = lmp.run("tests/decks/riders.in", {"specimen": spec, "lift": "one", "one": one + 1}, np=ranks)
        e0, total = lmp.thermo(text)[0]["water[1]"], lmp.thermo(text)[0]["fall"]
        lmp.check(abs(e0 / energy - 1) < 1e-6, "%d rank(s), a bonded atom lifted 2 m: the water's energy %.8g J against "
                  "G W_c^2 / 2 + sum kappa stretch(u - W_c)^2 / 2 over its column = %.8g J (W_c = %.4f m)"
                  % (ranks, e0, energy, W))
        # the springs' reactions are spread over the column: all atoms together feel the buoyancy -G W_c alone
        lmp.check(abs(total / (-G * W) - 1) < 1e-9, "the vertical force on all atoms %.8g N against -G W_c = %.8g N"
                  % (total, -G * W))
    _, text = lmp.run("tests/decks/riders.in", {"specimen": spec, "riders": "riders floe"})   # none outside floe
    rows = lmp.thermo(text)
    lmp.check(rows[0]["fr"] == 0 and rows[-1]["ymax"] == rows[0]["ymax"],
              "with no rider outside the fix's group ('riders floe') nothing holds them: force %g N, height %.4f m throughout" % (rows[0]["fr"],
                                                                                          rows[-1]["ymax"]))
    rc, out = lmp.run("tests/decks/riders.in", {"specimen": spec, "riders": "riders nobody"}, check=False)
    lmp.check(rc != 0 and "riders group 'nobody' does not exist" in out, "a riders group that does not exist stops")
    # a restart file of a run without riders, continued with them: its reference has no rest position for them
    restart = os.path.join(OUT, "no_riders.restart")
    lmp.run("tests/decks/riders.in", {"specimen": spec, "riders": "tolerance 1e-12", "restart": restart})
    rc, out = lmp.run("tests/decks/riders_resume.in", {"restart": restart}, check=False)
    lmp.check(rc != 0 and "holds the rest positions of the fix's group only" in out,
              "a restart file written without riders, continued with 'riders all', stops: "
              + (out.strip().splitlines() or [""])[-1][-140:])
    sys.exit(0)

if mode == "dispersion":
    out = os.path.join(OUT, "dispersion")
    shutil.rmtree(out, ignore_errors=True)
    p = subprocess.run(["/usr/bin/python3", os.path.join(lmp.ROOT, "scripts", "free-wave-check"), "--k", "0.36",
                        "--jobs", "1", "--out", out], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       cwd=lmp.ROOT)
    lmp.check(p.returncode == 0, "scripts/free-wave-check --k 0.36 ran (rc %d)%s" % (p.returncode, "" if p.returncode
                                                                                      == 0 else ":\n" + p.stdout[-2000:]))
    row = json.load(open(os.path.join(out, "free_wave_check.json")))[0]
    atoms, dx, near = bonded_pairs(os.path.join(out, "k0.36", "floe.data"))   # the bonded spheres, independently
    bonded = int(near.any(axis=1).sum())
    log = open(os.path.join(out, "k0.36", "vacuum", "log.liggghts")).read()
    carried = re.search(r"^wave: the water carries (\d+) of (\d+) spheres", log, re.M)
    lmp.check(carried and int(carried.group(1)) == bonded and int(carried.group(2)) == len(atoms) > bonded,
              "the water carries the %d bonded of the %d spheres (deck: %s)" % (bonded, len(atoms),
                                                                                  carried and carried.group(0)))
    # the bonds across the floe's sections, independently: the same pairs' spans x_i .. x_i + dx (closest image)
    i, j = np.nonzero(np.triu(near))
    span = lambda x: ((x - atoms[i, 0]) % row["L"] < -dx[i, j]) | ((x - atoms[j, 0]) % row["L"] < dx[i, j])
    crossing = lambda x: int(span(x).sum())
    grid = np.linspace(0, row["L"], 4001)[:-1]
    counts = np.array([crossing(x) for x in grid])
    sec = row["sections"]
    lmp.check(crossing(sec["x"]) == sec["fewest"] <= counts.min() and abs(counts.mean() / sec["mean"] - 1) < 0.01,
              "the weakest section: %d bonds at x = %.2f m (a count from the data file: %d there, at least %d on a grid; "
              "mean %.2f against %.2f)" % (sec["fewest"], sec["x"], crossing(sec["x"]), counts.min(), sec["mean"],
                                           counts.mean()))
    for vac, moving, standing in zip(row["vacuum"], row["travelling"], row["standing"]):
        gaps = [w["omega"] / vac["expect"] - 1 for w in (moving, standing) if w["omega"] and w["share"] > 0.3]
        lmp.check(moving["omega"] and gaps and all(abs(g) < 0.01 for g in gaps),
                  "shape at %+.2f rad (E_free %.3f GPa): water omega against the relation with it: %s (within 1 %%)"
                  % (vac["angle"], vac["E_free"] / 1e9, ", ".join("%+.2f %%" % (100 * g) for g in gaps)))
        # the same shape against the linear floe's mode on the same water (scripts/floe_linear.py: the
        # bonds' stiffness from the data file, the fix's columns, buoyancy and added mass; no plate)
        lw = vac["water_linear"]
        off = [w["omega"] / lw["omega"] - 1 for w in (moving, standing) if w["omega"] and w["share"] > 0.3]
        lmp.check(abs(math.sin(lw["angle"] - moving["angle"])) < 0.1 and off and all(abs(g) < 0.005 for g in off),
                  "the linear floe on water: a mode at %+.2f rad, %.5f rad/s; the run's against it: %s (within 0.5 %%)"
                  % (lw["angle"], lw["omega"], ", ".join("%+.3f %%" % (100 * g) for g in off)))
    sys.exit(0)

spec = lmp.make_packing(os.path.join(OUT, "floe.data"), 2 * math.pi / 0.6, 1.0, 2)


def wave(name, np_=1, tau_end=4, **extra):
    run = os.path.join(OUT, name)
    v = {"specimen": spec, "out": run, "A2": 0.001, "omega": 90, "ramp": 0.05, "tau_end": tau_end, "frames": 1,
         "forcing": "free", "friction": 0}
    v.update(extra)
    _, text = lmp.run("input/wave/wave.in", v, np=np_)
    lmp.check("broken 0 " in text, "%s: elastic, no bond broke" % name)
    return np.loadtxt(os.path.join(run, "wave.txt"))


if mode == "ranks":
    one = wave("np1", tau_end=1)
    early = one[:, 0] <= 0.5
    for ranks in (2, 3, 4):   # 3 and 4 oversubscribed: columns shared by 3 or 4 subdomains' edges
        other = wave("np%d" % ranks, np_=ranks, tau_end=1)
        lmp.check(one.shape == other.shape and len(one) > 20, "the same rows of wave.txt (%d)" % len(one))
        da = np.abs(one[early, 1:3] - other[early, 1:3]).max() / 0.001
        de = np.abs(one[early, 3] - other[early, 3]).max() / one[0, 3]
        lmp.check(da < 1e-9 and de < 1e-9, "1 vs %d ranks to tau = 0.5: amplitudes agree to %.2g A2, energies to %.2g"
                  % (ranks, da, de))
elif mode == "energy":
    wet, dry = wave("wet", tau_end=20), wave("dry", tau_end=20, rho_w=1e-6)
    drift_wet = np.abs(wet[:, 3] - wet[0, 3]).max() / wet[0, 3]
    drift_dry = np.abs(dry[:, 3] - dry[0, 3]).max() / dry[0, 3]
    log = open(os.path.join(OUT, "wet", "log.liggghts")).read()
    share = max(r["water"] / (r["Emech"] + r["water"]) for r in lmp.thermo(log) if r.get("water", 0) > 0)
    lmp.check(share > 0.3, "the water holds up to %.2f of the wave's energy" % share)
    lmp.check(drift_dry < 5e-3 and drift_wet < 5e-3,
              "ice + water drift %.3g of their energy over 10 periods, the dry floe %.3g (both < 5e-3)"
              % (drift_wet, drift_dry))
    bare = wave("wet_no_contacts", tau_end=20, material=os.path.join(lmp.ROOT, "tests", "decks", "no_contacts.in"))
    drift_bare = np.abs(bare[:, 3] - bare[0, 3]).max() / bare[0, 3]
    lmp.check(drift_bare < 1e-5, "without the contacts' switch ice + water keep their energy to %.3g over 10 periods "
              "(< 1e-5)" % drift_bare)
    fine = wave("wet_dt_quarter", tau_end=20, dt=3.1e-6)
    drift_fine = np.abs(fine[:, 3] - fine[0, 3]).max() / fine[0, 3]
    lmp.check(drift_fine < 1e-5 and drift_fine < drift_wet / 2,
              "the seed's contacts at dt/4: ice + water keep their energy to %.3g over 10 periods (< 1e-5; %.3g at the "
              "decks' dt, more than 2 times that)" % (drift_fine, drift_wet))
elif mode == "sea":
    length = lmp.data_box(spec)[0]
    k = 2 * math.pi / length
    one = os.path.join(OUT, "one_mode.txt")
    with open(one, "w") as f:
        f.write("# the travelling start as a modes file\n%r %r 90 0\n" % (0.001, k))
    ref, mod = wave("travelling", tau_end=1), wave("one_mode", tau_end=1, start="modes", sea=one)
    early = ref[:, 0] <= 0.5   # as for the ranks: round-off stays round-off until the contacts amplify it
    diff = np.abs(ref[early, 1:3] - mod[early, 1:3]).max() / 0.001
    lmp.check(ref.shape == mod.shape and diff < 1e-9,
              "one mode from a file = start travelling to %.2g A2 (k written to 16 digits)" % diff)
    two = os.path.join(OUT, "two_modes.txt")
    with open(two, "w") as f:
        f.write("%r %r 90 0.7\n%r %r 250 0\n" % (0.001, k, 0.0005, 2 * k))
    sea = wave("two_modes", tau_end=1, start="modes", sea=two)
    # the first row, t1 after the start (tau = 2 t omega / 2 pi with the deck's omega 90): the k2
    # mode has travelled by 90 t1: A (cos(0.7 - 90 t1), -sin(0.7 - 90 t1))
    t1 = sea[0, 0] * math.pi / 90
    got, want = sea[0, 1:3], 0.001 * np.array([math.cos(0.7 - 90 * t1), -math.sin(0.7 - 90 * t1)])
    lmp.check(np.abs(got - want).max() < 0.02 * 0.001, "two modes: at t = %.2g s the k2 amplitude is (%.4g, %.4g) "
              "mm, A (cos, -sin)(0.7 - omega t) = (%.4g, %.4g) mm" % (t1, got[0] * 1e3, got[1] * 1e3, want[0] * 1e3,
                                                                   want[1] * 1e3))
    bad = os.path.join(OUT, "bad_modes.txt")
    with open(bad, "w") as f:
        f.write("0.001 %r 90 0\n0.001 %r 90 0\n" % (k, 1.5 * k))
    for path, expect in ((bad, "line 2: k is not a multiple of 2 pi / L"), (bad + ".missing", "cannot open it")):
        rc, text = lmp.run("input/wave/wave.in", {"specimen": spec, "out": os.path.join(OUT, "bad"), "A2": 0.001,
                                                  "forcing": "free", "start": "modes", "sea": path}, check=False)
        lmp.check(rc != 0 and expect in text and os.path.basename(path) in text,
                  "start modes %s stops with: %s" % (os.path.basename(path), expect))
elif mode == "restart":
    lines = open(os.path.join(lmp.ROOT, "input", "wave", "wave.in")).read().splitlines()
    part = os.path.join(OUT, "wave_then_restart.in")
    with open(part, "w") as f:
        f.write("\n".join(lines + ["write_restart ${out}/end.restart"]) + "\n")
    common = {"specimen": spec, "A2": 0.001, "omega": 90, "ramp": 0.05, "frames": 1, "forcing": "free",
              "friction": 0}
    lmp.run(part, dict(common, out=os.path.join(OUT, "part"), tau_end=1))
    _, whole = lmp.run("input/wave/wave.in", dict(common, out=os.path.join(OUT, "whole"), tau_end=2))
    nframe = math.ceil(math.pi / 90 / 1 / 1.24e-5)
    _, resumed = lmp.run("tests/decks/free_resume.in", {"restart_file": os.path.join(OUT, "part", "end.restart"),
                         "out": os.path.join(OUT, "resumed"), "steps": nframe, "friction": 0})
    e_whole, w_whole = (float(v) for v in re.findall(
        r"kinetic \+ rotational \+ bonds \+ contacts = (\S+) J .*water (\S+) J, work", whole)[-1])
    c_whole = float(re.findall(r"contacts (\S+)\), water", whole)[-1])
    e_res, w_res = (float(v) for v in re.findall(r"resume: energy (\S+) J, water (\S+) J", resumed)[-1])
    lmp.check(abs(e_res + c_whole - e_whole) < 1e-12 * e_whole and abs(w_res - w_whole) < 1e-12 * w_whole,
              "restart: ice %.12e J (+ contacts %.2e), water %.12e J against the whole run's %.12e, %.12e J"
              % (e_res, c_whole, w_res, e_whole, w_whole))
else:
    sys.exit("usage: test_free_wave.py still|ranks|energy|sea|restart|riders|dispersion")
