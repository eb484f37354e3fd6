"""What every script in scripts/ shares on its command line: argument checks that say in one
line what is wrong, a clean stop, writes that happen as a whole or not at all, and locks.

  PROG: what is wrong (see --help)   exit 2  a bad argument or input file (usage error)
  PROG: what failed                  exit 1  a run or a write failed (runtime failure),
                                             e.g. 'cannot write FILE: No space left on device'
  PROG: interrupted                  exit 130  Ctrl-C, SIGTERM or SIGHUP (children stopped too)

Writes go through atomic(): a temporary file in the same folder, renamed over the target
(os.replace) only once it is complete, so a reader never sees half a file and a failed write
leaves the old file (or none). Lock() is an flock(2) lock on a file: a run holds the lock of
its folder for as long as it runs, and its engine inherits it (pass_fds), so the folder stays
locked even if the script is killed before the engine.

A module, not a command: `import icecli as ic` from a script in scripts/, before numpy (it stops
with what to do where numpy is missing)."""
import argparse
import concurrent.futures
import contextlib
import fcntl
import math
import os
import signal
import subprocess
import sys
import tempfile
import threading

_UMASK = os.umask(0)
os.umask(_UMASK)


def prog():
    """The script's name, as messages begin."""
    name = os.path.basename(sys.argv[0]) if sys.argv and sys.argv[0] else "script"
    return name[:-3] if name.endswith(".py") else name


def fail(message, status=1):
    """Stop with 'PROG: message' on stderr: status 2 for usage errors, 1 for failures."""
    sys.stdout.flush()
    print("%s: %s" % (prog(), message), file=sys.stderr, flush=True)
    sys.exit(status)


def need_numpy():
    """Stop (exit 1) with what to do if this Python has no numpy, the module every script needs
    (before scripts/setup, or a script run with another python3 than Debian's), not a traceback."""
    import importlib.util
    if importlib.util.find_spec("numpy") is None:
        fail("Debian's python3-numpy is missing for %s: run scripts/setup (it installs numpy, scipy, matplotlib "
             "and VTK's Python module), and the scripts with /usr/bin/python3" % sys.executable)


def note(message):
    """A one-line remark on stderr ('PROG: message') that does not stop the script."""
    sys.stdout.flush()
    print("%s: %s" % (prog(), message), file=sys.stderr, flush=True)


class BadFile(ValueError):
    """An input file that is missing, empty, garbage or truncated; the text names it."""


class Busy(Exception):
    """A lock held by another process; the text is the holder's pid (or '?')."""


class Parser(argparse.ArgumentParser):
    """argparse with one-line errors: 'PROG: argument --x: what is wrong (see --help)', exit 2."""

    def __init__(self, doc, **kw):
        super().__init__(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter, **kw)

    def error(self, message):
        fail("%s (see --help)" % message, 2)


def number(kind=float, lo=None, hi=None, lo_open=False, hi_open=False):
    """An argparse type: a finite number (float or int) in [lo, hi] (or open at either end)."""
    what = "an integer" if kind is int else "a number"
    if lo is not None and hi is not None:
        what += " in %s%g, %g%s" % ("(" if lo_open else "[", lo, hi, ")" if hi_open else "]")
    elif lo is not None:
        what += " %s %g" % (">" if lo_open else ">=", lo)
    elif hi is not None:
        what += " %s %g" % ("<" if hi_open else "<=", hi)

    def parse(text):
        try:
            v = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError("expected %s, got '%s'" % (what, text))
        if not math.isfinite(v) or (lo is not None and (v < lo or (lo_open and v == lo))) \
                or (hi is not None and (v > hi or (hi_open and v == hi))):
            raise argparse.ArgumentTypeError("must be %s, got '%s'" % (what, text))
        return v
    parse.__name__ = what
    return parse


positive = number(float, 0, lo_open=True)        # a finite number > 0
count = number(int, 1)                           # an integer >= 1
seed = number(int, 0)                            # a random seed: an integer >= 0


def listed(item):
    """An argparse type: a comma-separated list of `item`s."""
    def parse(text):
        words = text.split(",")
        if not all(w.strip() for w in words):
            raise argparse.ArgumentTypeError("expected a comma-separated list, got '%s'" % text)
        return [item(w) for w in words]
    return parse


def out_file(text):
    """An argparse type: the name of a file to write (not an existing folder)."""
    if os.path.isdir(text):
        raise argparse.ArgumentTypeError("'%s' is a folder, expected a file name" % text)
    return text


def out_dir(text):
    """An argparse type: a folder to write into (made if missing; not an existing file)."""
    if os.path.exists(text) and not os.path.isdir(text):
        raise argparse.ArgumentTypeError("'%s' is a file, expected a folder" % text)
    return text


def in_file(text):
    """An argparse type: an existing, readable file."""
    if not os.path.exists(text):
        raise argparse.ArgumentTypeError("no such file '%s'" % text)
    if os.path.isdir(text):
        raise argparse.ArgumentTypeError("'%s' is a folder, expected a file" % text)
    if not os.access(text, os.R_OK):
        raise argparse.ArgumentTypeError("cannot read '%s'" % text)
    return text


def in_dir(text):
    """An argparse type: an existing folder."""
    if not os.path.isdir(text):
        raise argparse.ArgumentTypeError(("'%s' is a file, expected a folder" if os.path.exists(text)
                                          else "no such folder '%s'") % text)
    return text


def executable(text):
    """An argparse type: an executable file (the engine, --exe)."""
    if not (os.path.isfile(text) and os.access(text, os.X_OK)):
        raise argparse.ArgumentTypeError("'%s' is not an executable file%s" % (
            text, "" if os.path.exists(text) else " (no such file; build it with scripts/build)"))
    return text


def make_dir(path, target=None):
    """os.makedirs(path, exist_ok=True), or stop (exit 1): 'cannot make folder PATH: why', or
    'cannot write TARGET: why' if the folder is made for the file TARGET."""
    what = "write %s" % target if target else "make folder %s" % path
    try:
        os.makedirs(path, exist_ok=True)
    except FileExistsError:
        fail("cannot %s: %s is a file, not a folder" % (what, path))
    except OSError as e:
        fail("cannot %s: %s" % (what, e.strerror or e))


def remove(path):
    """Remove a file if it is there, or stop: 'cannot remove PATH: why' (exit 1)."""
    try:
        os.remove(path)
    except FileNotFoundError:
        pass
    except OSError as e:
        fail("cannot remove %s: %s" % (path, e.strerror or e))


@contextlib.contextmanager
def atomic(path):
    """Write `path` as a whole or not at all: yields a temporary name in the same folder (with
    the same suffix, for writers that go by it, e.g. matplotlib); once the block is done the
    file is synced and renamed over `path`. On any OSError (a full disk, no permission, `path`
    a folder) the temporary file is removed and the script stops: 'cannot write PATH: why'."""
    folder = os.path.dirname(os.path.abspath(path))
    base, ext = os.path.splitext(os.path.basename(path))
    make_dir(folder, path)
    tmp = None
    try:
        fd, tmp = tempfile.mkstemp(prefix=".%s." % base, suffix=".tmp" + ext, dir=folder)
        os.close(fd)
        os.chmod(tmp, 0o666 & ~_UMASK)       # as open() would make it, not mkstemp's 0600
        yield tmp
        fd = os.open(tmp, os.O_RDONLY)
        try:
            os.fsync(fd)                      # a full disk may only say so here
        finally:
            os.close(fd)
        os.replace(tmp, path)
        tmp = None
    except OSError as e:
        fail("cannot write %s: %s" % (path, e.strerror or e))
    finally:
        if tmp is not None:
            with contextlib.suppress(OSError):
                os.remove(tmp)


def write_text(path, text):
    """Write a text file atomically (see atomic())."""
    with atomic(path) as tmp:
        with open(tmp, "w") as f:
            f.write(text)


def save_figure(fig, path, **kw):
    """fig.savefig(path) atomically (see atomic()); the format follows path's suffix."""
    fmt = os.path.splitext(path)[1][1:] or "png"
    with atomic(path) as tmp:
        fig.savefig(tmp, format=fmt, **kw)


def read_table(path, columns, what="a table of numbers"):
    """A whitespace-separated table of finite numbers ('#' comments) with at least `columns`
    columns, as a 2-D numpy array; raises BadFile naming the file and the line otherwise."""
    import numpy as np
    try:
        with open(path, errors="replace") as f:
            lines = f.read().splitlines()
    except OSError as e:
        raise BadFile("cannot read %s: %s" % (path, e.strerror or e))
    rows, width = [], None
    for k, line in enumerate(lines, 1):
        w = line.split("#", 1)[0].split()
        if not w:
            continue
        try:
            row = [float(v) for v in w]
        except ValueError:
            raise BadFile("%s line %d: expected %s, got '%s'" % (path, k, what, line.strip()[:60]))
        if len(row) < columns or (width is not None and len(row) != width):
            raise BadFile("%s line %d: expected %s (%d columns), got %d columns%s"
                          % (path, k, what, width or columns, len(row), " (truncated?)" if k == len(lines) else ""))
        if not all(math.isfinite(v) for v in row):
            raise BadFile("%s line %d: not a finite number: '%s'" % (path, k, line.strip()[:60]))
        width = len(row)
        rows.append(row)
    if not rows:
        raise BadFile("%s: no rows (expected %s)" % (path, what))
    return np.array(rows)


class Lock:
    """An exclusive flock(2) lock on the file `path` (made if missing), held until release()
    or until this process and every child given its descriptor (pass_fds=[lock.fd]) have
    ended. wait=False: raise Busy(pid of the holder) if another process holds it; wait=True:
    wait for it, saying `waiting` first if given."""

    def __init__(self, path, wait=False, waiting=None):
        make_dir(os.path.dirname(os.path.abspath(path)), path)
        try:
            self.fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o666)
        except OSError as e:
            fail("cannot write %s: %s" % (path, e.strerror or e))
        try:
            fcntl.flock(self.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            if not wait:
                holder = os.pread(self.fd, 32, 0).decode(errors="replace").strip() or "?"
                os.close(self.fd)
                raise Busy(holder)
            if waiting:
                note(waiting)
            fcntl.flock(self.fd, fcntl.LOCK_EX)
        with contextlib.suppress(OSError):      # the holder's pid, for others' messages
            os.ftruncate(self.fd, 0)
            os.pwrite(self.fd, b"%d\n" % os.getpid(), 0)

    def release(self):
        if self.fd is not None:
            os.close(self.fd)
            self.fd = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.release()


def locked(path):
    """The pid (text) of the process that holds the Lock on `path`, or None if none does."""
    if not os.path.exists(path):
        return None
    try:
        Lock(path).release()
        return None
    except Busy as e:
        return str(e)


def stop(p, grace=10.0):
    """Stop a child process (subprocess.Popen): SIGTERM, a second one after 2 s (the engine quits
    on its first SIGTERM at its next check, which a long setup under load can put off, and at
    once on a second), then SIGKILL after `grace` s more."""
    if p.poll() is None:
        p.terminate()
        try:
            p.wait(2.0)
            return
        except subprocess.TimeoutExpired:
            p.terminate()
        try:
            p.wait(grace)
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()


# The children of call() and run_child(), which stop_children() stops; once it has, none starts
# in this process again (every script stops after an interruption or a failure). "stopping": set
# by stop_children() or main()'s handler at the first interruption (a plain flag: the handler must
# not wait on a lock the main thread holds); "making": the main thread is inside Popen, where an
# interruption raised after the fork would leave a child that nothing stops, so the handler leaves
# it to _started to raise once the child is registered
_children, _children_lock = set(), threading.Lock()
_state = {"stopping": False, "making": False}


def _started(cmd, **kw):
    """A registered child (subprocess.Popen), or KeyboardInterrupt once stop_children() has run
    (or an interruption came while the main thread made it: main() then stops it)."""
    main_thread = threading.current_thread() is threading.main_thread()
    with _children_lock:
        if _state["stopping"]:
            raise KeyboardInterrupt
        _state["making"] = main_thread
        try:
            p = subprocess.Popen(cmd, **kw)
            _children.add(p)
        except OSError:
            if _state["stopping"]:
                raise KeyboardInterrupt   # the interruption came first
            raise
        finally:
            _state["making"] = False
    if _state["stopping"]:   # an interruption while it was made: raised now that it is registered
        raise KeyboardInterrupt
    return p


_INTERRUPTED = {130, -signal.SIGINT, -signal.SIGTERM, -signal.SIGHUP}   # a script's exit 130, or the signal


def _ended(p):
    """Unregister a child that has ended (one still running stays registered, for stop_children);
    KeyboardInterrupt if stop_children() ran meanwhile or the child was interrupted itself (Ctrl-C
    or a kill of the process group reaches the children as the script: this thread must not start
    the next one before the main thread stops them all)."""
    if p.poll() is not None:
        with _children_lock:
            _children.discard(p)
    if p.returncode in _INTERRUPTED:
        stop_children()
    if _state["stopping"]:
        raise KeyboardInterrupt


def call(cmd, **kw):
    """subprocess.call, but an interrupted script stops the child too (SIGTERM, then SIGKILL
    after 10 s) before it goes on with the interruption; stop_children() stops it as well (a
    child of a thread)."""
    p = _started(cmd, **kw)
    try:
        p.wait()
    except BaseException:
        stop(p)
        raise
    finally:
        _ended(p)
    return p.returncode


def run_child(cmd, **kw):
    """subprocess.run(cmd) with stdout and stderr as one text, as a child that stop_children()
    (parallel() on an interruption or a failure) stops; once it has, a child is not started
    (KeyboardInterrupt)."""
    p = _started(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace", **kw)
    try:
        out, _ = p.communicate()
    finally:
        _ended(p)
    return subprocess.CompletedProcess(cmd, p.returncode, out)


def stop_children():
    """Stop every child of call() and run_child() now, all at once (SIGTERM to each, then SIGKILL
    to each still there 10 s later), and refuse any later one: for a script's threads on an
    interruption or a failure, once for the process (parallel() does it; a script with a pool of
    its own calls it before it leaves the pool)."""
    with _children_lock:
        _state["stopping"] = True
        running = list(_children)
    for p in running:
        if p.poll() is None:
            p.terminate()
    for p in running:
        stop(p)


def parallel(calls, jobs):
    """The results of calls (functions of no argument) run on `jobs` threads, in order. The first
    failure or an interruption (Ctrl-C, SIGTERM) cancels the calls not started and stops the
    children (run_child) of those running, all of them at once, before it goes on, so nothing
    keeps running behind the script."""
    pool = concurrent.futures.ThreadPoolExecutor(jobs)
    futures = []
    try:
        futures = [pool.submit(c) for c in calls]
        done, _ = concurrent.futures.wait(futures, return_when=concurrent.futures.FIRST_EXCEPTION)
        for f in futures:
            if f in done and f.exception() is not None:
                raise f.exception()
        return [f.result() for f in futures]
    except BaseException:
        for f in futures:
            f.cancel()
        stop_children()
        raise
    finally:
        pool.shutdown(wait=True)


def main(fn):
    """Run a script's main(): Ctrl-C, SIGTERM and SIGHUP interrupt it (no child starts after);
    an interruption stops with 'PROG: interrupted' (exit 130), an unexpected I/O error with
    'PROG: FILE: why' (exit 1), a closed pipe (| head) quietly; never a traceback for these."""
    def interrupt(signum, frame):
        # the first interruption only: a second one (a second Ctrl-C, SIGTERM then SIGHUP) must not
        # break off the stop of the children, nor wait on a lock the main thread holds
        if _state["stopping"]:
            return
        _state["stopping"] = True   # from here on no child starts (_started; a thread's next run among them)
        if not _state["making"]:   # else raised when the child is registered (_started)
            raise KeyboardInterrupt
    for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(s, interrupt)
    try:
        fn()
    except KeyboardInterrupt:
        stop_children()   # any child the interruption left registered (e.g. one made just before it)
        fail("interrupted", 130)
    except BrokenPipeError:
        with contextlib.suppress(OSError):
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        sys.exit(1)
    except OSError as e:
        stop_children()
        fail("%s%s" % ("%s: " % e.filename if e.filename else "", e.strerror or e))


need_numpy()   # at import: the scripts import icecli before numpy
