#!/usr/bin/env python3
"""A restart file cut short or damaged stops read_restart with "restart file FILE is truncated or
corrupt (in section NAME)" (patches/0004), never a crash, a hang or a run from garbage; the
package's own restart sections (fix ice/bond/history, fix wave/ice) check their length and
checksum (src/ice_restart_section.h).

A small bonded plate with fix wave/ice writes a restart file at step 10 and runs on to step 30;
read back, the file continues the run to the same kinetic energy. Then:
  format     the file is a sequence of frames (magic, section id, length, FNV-1a checksum) in
             the order header, groups, type arrays, force fields, fixes, atoms, each checksum
             right (recomputed here)
  cuts       the file cut every 37 bytes, at every frame boundary and its neighbours, and every
             8 bytes over its last 1200: each stops with the message naming the section the
             cut falls in (rc != 0, no signal)
  damage     a byte flipped in the header (a flag, the atom count, the box, the version text, the
             frame's length and checksum), in the fixes and in the atoms; data after the end:
             each stops naming the section
  package    with the engine's frame checksum made right again: a wrong checksum, a wrong
             value count and the layout before checksums in fix ice/bond/history's and fix
             wave/ice's sections each stop naming the fix
  legacy     the same file without frames (the stock engine's layout) is read with a warning
             and continues the run the same; cut at 40 places it stops naming the section
  per-proc   a restart.% file (base file + one file per proc): the per-proc file cut or
             damaged stops naming it"""
import os
import shutil
import struct
import subprocess
from concurrent.futures import ThreadPoolExecutor
import lmp

OUT = os.path.join(lmp.ROOT, "out", "test_restart_truncated")
SECTIONS = ["header", "groups", "type arrays", "force fields", "fixes", "atoms"]
MAGIC = 0x31465352   # "RSF1"

PLATE = """include input/common/seed_ice.in
atom_style hybrid granular molecular
atom_modify map array sort 0 0
boundary f f f
processors * * 1
newton off on
communicate single vel yes
units si
read_data input/common/empty_box.data
variable a equal ${D}*1.004
change_box all x final -0.5 $(2*v_a+0.5) y final -0.5 $(v_a*sqrt(3)+0.5) z final -0.2 0.2
lattice custom ${a} a1 1 0 0 a2 0 $(sqrt(3)) 0 a3 0 0 1 basis 0 0 0 basis 0.5 0.5 0
region plate block 0 $(2*v_a-0.01) 0 $(v_a*sqrt(3)-0.01) -0.01 0.01 units box
create_atoms 1 region plate
set atom * diameter ${D} density ${rho_i}
include input/common/contact.in
bond_style ice quasi2d yes
bond_coeff 1 ${kn} ${ks} ${sigma_max} ${tau_max}
create_ice_bonds all 1 0.016
group left id 1 2
velocity all ramp vx -0.02 0.02 y 0 0.2 sum yes
"""
FIXES = """fix wave all wave/ice 0.001 2.0 10.0
fix nve all nve/sphere
fix plane all ice/2d
timestep ${dt}
thermo_style custom step ke f_wave[3]
thermo_modify format float %.15g
thermo 10
"""
WRITE = PLATE + FIXES + "run 10\nwrite_restart ${file}\nrun 20\n"
READ = ("include input/common/seed_ice.in\nread_restart ${file}\nnewton off on\n"
        "communicate single vel yes\ninclude input/common/contact.in\n" + FIXES + "run 20\n")
# serial runs start in a tenth of the time without Open MPI's daemon and network scan
ENV = dict(os.environ, OMPI_MCA_pml="ob1", OMPI_MCA_ess_singleton_isolated="1")


def fnv1a(data, h=14695981039346656037):
    for b in data:
        h = ((h ^ b) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def run(deck, restart):
    cmd = [lmp.binary(), "-in", deck, "-log", "none", "-var", "file", restart]
    for attempt in range(3):
        try:
            p = subprocess.run(cmd, cwd=lmp.ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               text=True, errors="replace", timeout=60, env=ENV)
        except subprocess.TimeoutExpired:
            return "timeout", ""
        if not lmp.mpi_start_failed(p.stdout):
            break
    return p.returncode, p.stdout


def frames(data):
    """[(section id, start, payload start, end)] of a framed file"""
    out, pos = [], 0
    while pos + 24 <= len(data):
        magic, sid, length, _ = struct.unpack_from("<iiqQ", data, pos)
        if magic != MAGIC:
            break
        out.append((sid, pos, pos + 24, pos + 24 + length))
        pos += 24 + length
    return out, pos


def reframe(data, fr, sid, payload):
    """the file with frame number `sid`'s payload replaced and its checksum made right"""
    _, start, _, end = fr[sid]
    chk = fnv1a(payload, fnv1a(struct.pack("<iq", fr[sid][0], len(payload))))
    return data[:start] + struct.pack("<iiqQ", MAGIC, fr[sid][0], len(payload), chk) + payload + data[end:]


def final_ke(text):
    rows = [r for r in lmp.thermo(text) if r["Step"] == 30]
    return rows[-1]["KinEng"] if rows else None


def stops(restart, data, section, label, deck_text=READ, detail=""):
    """run READ on data written to restart; (ok, what happened)"""
    with open(restart, "wb") as f:
        f.write(data)
    deck = restart + ".in"
    with open(deck, "w") as f:
        f.write(deck_text)
    rc, out = run(deck, restart)
    want = "restart file %s is truncated or corrupt (in section %s)" % (restart, section)
    ok = (isinstance(rc, int) and 0 < rc < 128 and "Segmentation" not in out and "signal" not in out
          and want in out and detail in out)
    got = "; ".join(l for l in out.splitlines() if "ERROR" in l) or "rc %s, no ERROR" % rc
    return ok, "%s: %s (%s)" % (label, "ok" if ok else "expected '%s'%s, got %s" % (want, detail and " .. " + detail, got), rc)


shutil.rmtree(OUT, ignore_errors=True)
os.makedirs(OUT)
good = os.path.join(OUT, "plate.restart")
deck = os.path.join(OUT, "write.in")
open(deck, "w").write(WRITE)
rc, out = run(deck, good)
lmp.check(rc == 0, "the plate writes its restart file" + ("" if rc == 0 else ":\n" + out[-2000:]))
ref = final_ke(out)
natoms = int(out.split("Created ")[1].split()[0])
data = open(good, "rb").read()
deck = os.path.join(OUT, "read.in")
open(deck, "w").write(READ)
rc, out = run(deck, good)
lmp.check(rc == 0 and "ERROR" not in out and "no section checksums" not in out and ref is not None and
          final_ke(out) is not None and abs(final_ke(out) - ref) <= 1e-12 * abs(ref),
          "the intact file (%d bytes) continues the run to the same kinetic energy (%r, %r)"
          % (len(data), ref, final_ke(out)))

# format
fr, end = frames(data)
lmp.check(end == len(data) and [f[0] for f in fr] == [0, 1, 2, 3, 4, 5] and all(
    struct.unpack_from("<Q", data, s + 16)[0] == fnv1a(data[p:e], fnv1a(struct.pack("<iq", sid, e - p)))
    for sid, s, p, e in fr), "the file is framed: %s, each checksum right" % ", ".join(
        "%s %d" % (SECTIONS[f[0]], f[3] - f[1]) for f in fr))


def section_at(frame_list, cut):
    return next(SECTIONS[sid] for sid, s, p, e in frame_list if s <= cut < e)


def check_all(cases, what):
    """cases: [(data, section, label, deck_text, detail)]; every one must stop as expected"""
    def one(k):
        d, sec, label, deck_text, detail = cases[k]
        return stops(os.path.join(OUT, "case%d.restart" % k), d, sec, label, deck_text, detail)
    with ThreadPoolExecutor(2) as pool:
        results = list(pool.map(one, range(len(cases))))
    bad = [r for ok, r in results if not ok]
    lmp.check(not bad, "%s: %d of %d stop with the message%s" % (
        what, len(results) - len(bad), len(results), "" if not bad else "; first failures:\n  " + "\n  ".join(bad[:5])))


# cuts
cuts = set(range(0, len(data), 37)) | set(range(len(data) - 1200, len(data), 8))
for _, s, p, _ in fr:
    cuts |= {s - 1, s, s + 1, s + 4, s + 8, s + 16, p - 1, p, p + 1}
cuts = sorted(c for c in cuts if 0 <= c < len(data))
check_all([(data[:c], section_at(fr, c), "cut at %d" % c, READ, "") for c in cuts],
          "the file cut at %d places (every 37 bytes, at and beside every frame boundary, every 8 of "
          "the last 1200)" % len(cuts))


# damage
def flipped(d, at, mask=0xFF):
    return d[:at] + bytes([d[at] ^ mask]) + d[at + 1:]


hdr = fr[0][2]
head = data[hdr:fr[0][3]]
natoms_at = hdr + head.index(struct.pack("<iq", 23, natoms)) + 4     # NATOMS (flag 23): a bigint
boxlo_at = hdr + head.index(struct.pack("<id", 37, -0.5)) + 4        # BOXLO_0 (flag 37): a double
damage = [
    (flipped(data, hdr), "header", "the header's first flag", READ, ""),
    (flipped(data, natoms_at, 0x01), "header", "the atom count off by one", READ, ""),
    (flipped(data, boxlo_at + 6, 0x10), "header", "a digit of the box's lower x bound", READ, ""),
    (flipped(data, hdr + 12), "header", "a letter of the version text", READ, ""),
    (flipped(data, 8, 0x01), "header", "the header frame's length", READ, ""),
    (flipped(data, 16), "header", "the header frame's checksum", READ, ""),
    (flipped(data, 0), "header", "the header frame's magic", READ, ""),
    (flipped(data, fr[4][2] + 40), "fixes", "a byte of the fixes", READ, ""),
    (flipped(data, fr[5][2] + 200), "atoms", "a byte of the atoms", READ, ""),
    (flipped(data, fr[5][3] - 1), "atoms", "the last byte of the file", READ, ""),
    (data + b"\0" * 8, "atoms", "8 bytes after the end", READ, "there is data after the last section"),
]
check_all(damage, "damaged files")


# package sections: parse the fixes payload (Modify: count, then id, style, data per fix)
def fix_sections(payload):
    pos, out = 4, {}
    for _ in range(struct.unpack_from("<i", payload, 0)[0]):
        fields = []
        for _ in range(3):
            n = struct.unpack_from("<i", payload, pos)[0]
            fields.append((pos + 4, pos + 4 + n))
            pos += 4 + n
        out[payload[fields[1][0]:fields[1][1] - 1].decode()] = fields
    return out


fixes = data[fr[4][2]:fr[4][3]]
secs = fix_sections(fixes)
lmp.check({"ice/bond/history", "wave/ice"} <= set(secs), "the fixes section holds %s" % ", ".join(sorted(secs)))
package = []
for style, what, n in (("ice/bond/history", "Fix ice/bond/history", 7), ("wave/ice", "Fix wave/ice", 2)):
    (i0, i1), _, (d0, d1) = secs[style]
    fid = fixes[i0:i1 - 1].decode()
    sec = fixes[d0:d1]
    lmp.check(len(sec) == 24 + 8 * n and sec[:8] == b"ICERST1\0" and struct.unpack_from("<i", sec, 8)[0] == n and
              struct.unpack_from("<Q", sec, 16)[0] == fnv1a(sec[24:], fnv1a(sec[:16])),
              "%s's section: magic, %d values, its FNV-1a checksum" % (what, n))
    who = "%s (ID %s): " % (what, fid)

    def with_section(new):   # the fixes payload with the engine's sizes and checksum made right
        p = fixes[:d0 - 4] + struct.pack("<i", len(new)) + new + fixes[d1:]
        return reframe(data, fr, 4, p)
    package += [
        (with_section(flipped(sec, 18)), who + "its restart data are corrupt (their checksum does not match)",
         "%s: a byte of its checksum" % what),
        (with_section(flipped(sec, 24 + 3)), who + "its restart data are corrupt (their checksum does not match)",
         "%s: a byte of its first value" % what),
        (with_section(sec[:8] + struct.pack("<i", n + 1) + sec[12:] + b"\0" * 8),
         who + "its restart data hold %d values, this version reads %d" % (n + 1, n), "%s: one value more" % what),
        (with_section(struct.pack("<%dd" % (n + 1), -2.0 if n == 7 else -1.0, *struct.unpack_from("<%dd" % n, sec, 24))),
         who + "the restart file holds its data in a layout without length and checksum",
         "%s: the layout before checksums" % what),
    ]


def package_stops(k):
    d, want, label = package[k]
    path = os.path.join(OUT, "package%d.restart" % k)
    open(path, "wb").write(d)
    rc, out = run(os.path.join(OUT, "read.in"), path)
    ok = isinstance(rc, int) and 0 < rc < 128 and "ERROR: " + want in out
    return ok, "%s: %s" % (label, "ok" if ok else "expected '%s', got rc %s: %s" % (
        want, rc, "; ".join(l for l in out.splitlines() if "ERROR" in l)))


with ThreadPoolExecutor(2) as pool:
    results = list(pool.map(package_stops, range(len(package))))
bad = [r for ok, r in results if not ok]
lmp.check(not bad, "package sections: %d of %d damages stop naming the fix%s" % (
    len(results) - len(bad), len(results), "" if not bad else "; failures:\n  " + "\n  ".join(bad)))

# legacy: the payloads alone are the stock engine's layout
legacy = b"".join(data[p:e] for _, _, p, e in fr)
lfr, pos = [], 0
for sid, _, p, e in fr:
    lfr.append((sid, pos, pos, pos + e - p))
    pos += e - p
path = os.path.join(OUT, "legacy.restart")
open(path, "wb").write(legacy)
rc, out = run(os.path.join(OUT, "read.in"), path)
lmp.check(rc == 0 and "has no section checksums" in out and final_ke(out) is not None and
          abs(final_ke(out) - ref) <= 1e-12 * abs(ref),
          "the file without frames (stock layout) is read with a warning and continues the run the same")
lcuts = sorted(set(range(0, len(legacy), len(legacy) // 30)) | set(range(len(legacy) - 1200, len(legacy), 120)))
check_all([(legacy[:c], section_at(lfr, c), "legacy cut at %d" % c, READ, "") for c in lcuts],
          "the file without frames cut at %d places" % len(lcuts))

# per-proc files: write_restart plate.% -> plate.base + plate.0
multi = os.path.join(OUT, "multi.%")
deck = os.path.join(OUT, "write_multi.in")
open(deck, "w").write(PLATE + FIXES + "run 10\nwrite_restart ${file}\n")
rc, out = run(deck, multi)
base, part = os.path.join(OUT, "multi.base"), os.path.join(OUT, "multi.0")
lmp.check(rc == 0 and os.path.exists(base) and os.path.exists(part), "write_restart multi.% writes multi.base and multi.0")
rc, out = run(os.path.join(OUT, "read.in"), multi)
lmp.check(rc == 0 and final_ke(out) is not None and abs(final_ke(out) - ref) <= 1e-12 * abs(ref),
          "read_restart multi.% continues the run the same")
pdata = open(part, "rb").read()
for label, d in (("cut by 1100 bytes", pdata[:-1100]), ("a byte flipped", flipped(pdata, len(pdata) // 2))):
    open(part, "wb").write(d)
    rc, out = run(os.path.join(OUT, "read.in"), multi)
    want = "restart file %s is truncated or corrupt (in section atoms)" % part
    lmp.check(isinstance(rc, int) and 0 < rc < 128 and want in out,
              "the per-proc file %s stops naming it%s" % (label, "" if want in out else ": got rc %s %s" % (
                  rc, "; ".join(l for l in out.splitlines() if "ERROR" in l))))
