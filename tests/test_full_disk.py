#!/usr/bin/env python3
"""A full disk stops the run with "WRITER: cannot write FILE: No space left on device" and a
non-zero exit, for every writer the package's decks use, instead of a crash or an exit 0 with
truncated files (patches/0004, 0005 and 0006, dump ice/vtk, fix ice/breaks).

The deck is input/examples/plate_tension.in (with 'restart 1000' and the engine's own dumps
added: dump custom/vtk, dump local, dump custom), each writer's files in
a folder of their own. A reference run with every folder on the normal disk measures what each
writer writes. Then, for each writer in turn, its folder is a tmpfs holding about half of that
(so that the disk fills during the run; as root, mount -t tmpfs), or, where mounting is not
allowed, a folder whose second file (or only file) is a link to /dev/full. Each run must stop
with the writer's message naming a file of that folder (rc 1-127, no signal), before the deck's
end, and leave no truncated VTK or restart file there (a VTK file ends with </VTKFile>, a
restart file's frames run to its end)."""
import os
import re
import shutil
import struct
import subprocess
import lmp

OUT = os.path.join(lmp.ROOT, "out", "test_full_disk")
ENOSPC = os.strerror(28)   # "No space left on device"
# writer: (deck variable of its folder, the message's start, its files, the second file's name)
WRITERS = {
    "dump custom/vtk": ("d_particles", "Dump custom/vtk", r"particles_(boundingBox_)?\d+\.vt[pr]", "particles_200.vtp"),
    "dump ice/vtk": ("d_frames", "Dump ice/vtk", r"run(_\d{8}_(particles|bonds|breaks|cracks)\.vtp|\.pvd)",
                     "run_00000000_bonds.vtp"),
    "fix ice/breaks": ("d_breaks", "Fix ice/breaks", r"breaks\.txt", "breaks.txt"),
    "fix print": ("d_print", "Fix print", r"stress_strain\.txt", "stress_strain.txt"),
    "log file": ("d_log", "Log file", r"log\.liggghts", "log.liggghts"),
    "restart": ("d_restart", "Restart file", r"r\.\d+\.restart", "r.2000.restart"),
    "dump local (text)": ("d_local", "Dump local", r"bonds_\d+\.txt", "bonds_200.txt"),
    "dump custom (text)": ("d_text", "Dump text", r"atoms\.txt", "atoms.txt"),
}
ENV = dict(os.environ, OMPI_MCA_pml="ob1", OMPI_MCA_ess_singleton_isolated="1")   # faster serial start

deck_text = open(os.path.join(lmp.ROOT, "input", "examples", "plate_tension.in")).read()
for old, new in (("log ${out}/log.liggghts", "log ${d_log}/log.liggghts"),
                 ("${out}/stress_strain.txt", "${d_print}/stress_strain.txt"),
                 ("${out}/run.pvd", "${d_frames}/run.pvd"),
                 ("${out}/breaks.txt", "${d_breaks}/breaks.txt"),
                 ("\nrun 3000\n", "\nrestart 1000 ${d_restart}/r.*.restart\n"
                  "dump vtk all custom/vtk ${dump_every} ${d_particles}/particles_*.vtp id x y z radius\n"
                  "compute bl all ice/bond/local fn sigma\n"
                  "dump local all local ${dump_every} ${d_local}/bonds_*.txt c_bl[1] c_bl[2]\n"
                  "dump text all custom ${dump_every} ${d_text}/atoms.txt id x y\nrun 3000\n")):
    assert deck_text.count(old) == 1, old
    deck_text = deck_text.replace(old, new)


def run(out, folders):
    deck = os.path.join(OUT, "plate.in")
    cmd = [lmp.binary(), "-in", deck, "-log", "none", "-var", "out", out]
    for var, _, _, _ in WRITERS.values():
        cmd += ["-var", var, folders.get(var, out)]
    for attempt in range(3):
        try:
            p = subprocess.run(cmd, cwd=lmp.ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                               errors="replace", timeout=300, env=ENV)
        except subprocess.TimeoutExpired:
            return "timeout", ""
        if not lmp.mpi_start_failed(p.stdout):
            break
    return p.returncode, p.stdout


def mounted(path):
    return any(line.split()[1] == path for line in open("/proc/mounts"))


def umount(path):
    if mounted(path):
        subprocess.run(["umount", path], check=True)


def page_bytes(files):
    return sum(-(-os.path.getsize(f) // 4096) * 4096 for f in files)


def complete(path):
    """a VTK file ends with </VTKFile>; a restart file's frames run to its end"""
    data = open(path, "rb").read()
    if path.endswith(".restart"):
        pos = 0
        while pos + 24 <= len(data) and struct.unpack_from("<i", data, pos)[0] == 0x31465352:
            pos += 24 + struct.unpack_from("<q", data, pos + 8)[0]
        return pos == len(data)
    if re.search(r"\.(vtp|vtr|vtu|pvd)$", path):
        return data.rstrip().endswith(b"</VTKFile>")
    return True


shutil.rmtree(OUT, ignore_errors=True)
os.makedirs(OUT)
open(os.path.join(OUT, "plate.in"), "w").write(deck_text)
ref = os.path.join(OUT, "reference")
os.makedirs(ref)
rc, text = run(ref, {})
lmp.check(rc == 0 and "example: outputs in" in text, "the deck runs to its end with every folder on the normal disk"
          + ("" if rc == 0 else ":\n" + text[-2000:]))
sizes = {}
for name, (_, _, pattern, _) in WRITERS.items():
    files = [os.path.join(ref, f) for f in os.listdir(ref) if re.fullmatch(pattern, f)]
    sizes[name] = page_bytes(files)
    lmp.check(len(files) >= 1 and all(complete(f) for f in files),
              "%s writes %d complete file(s), %d kB in pages" % (name, len(files), sizes[name] // 1024))

disk = os.path.join(OUT, "disk")
os.makedirs(disk)
umount(disk)
can_mount = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", disk],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT).returncode == 0
umount(disk)
print("full disk: " + ("a tmpfs holding half of what the writer writes" if can_mount else
                       "mount not allowed here: links to /dev/full"))
try:
    for name, (var, what, pattern, second) in WRITERS.items():
        out = os.path.join(OUT, name.replace(" ", "_").replace("/", "_"))
        os.makedirs(out)
        if can_mount:
            room = max(4096, sizes[name] // 2 // 4096 * 4096)
            subprocess.run(["mount", "-t", "tmpfs", "-o", "size=%dk" % (room // 1024), "tmpfs", disk], check=True)
        else:
            os.symlink("/dev/full", os.path.join(disk, second))
        rc, text = run(out, {var: disk})
        want = re.compile(r"ERROR(?: on proc \d+)?: %s: cannot write %s/(%s): %s" % (
            re.escape(what), re.escape(disk), pattern, re.escape(ENOSPC)))
        hit = want.search(text)
        left = sorted(f for f in os.listdir(disk) if not os.path.islink(os.path.join(disk, f)))
        broken = [f for f in left if not complete(os.path.join(disk, f))]
        errors = "; ".join(l for l in text.splitlines() if "ERROR" in l)
        lmp.check(isinstance(rc, int) and 0 < rc < 128 and hit and "Segmentation" not in text and
                  "example: outputs in" not in text and not broken,
                  "%s on a full disk stops the run (rc %s): %s%s" % (
                      name, rc, hit.group(0) if hit else "expected '%s', got: %s" % (want.pattern, errors or "no ERROR"),
                      "" if not broken else "; truncated files left: %s" % ", ".join(broken)))
        if can_mount:
            umount(disk)
        else:
            for f in os.listdir(disk):
                os.unlink(os.path.join(disk, f))
finally:
    umount(disk)
