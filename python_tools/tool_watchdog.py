"""Per-call time limit of user tools (SPEC `timeout_s`), as the engine uses it:

    call = arm(timeout_s)     # on the interpreter's main thread, just before the tool runs
    ... run(args, context) ...
    disarm(call)              # just after, whatever happened

When the limit passes and the call is still the current one, a watchdog thread sends
SIGUSR1 to the main thread; the handler raises `ToolTimeout` there. A Python loop stops at
its next bytecode, and a blocking sleep or read is woken (EINTR) first. Code that never comes
back to the interpreter (a C loop holding the GIL, `os._exit`, a crash) cannot be stopped from
inside: the process that supervises the episode (`harnessvln run --timeout`) is the backstop.

A tool that forks (`os.fork()`, a daemonised helper) would leave its processes running after
the call, copies of the whole engine among them. `children()` before the call and
`end_children(before)` after it kill every process the call started (its children and their
descendants, found through /proc) and reap the children. A helper that double-forks (its
parent exits at once, as a daemon does) would be re-parented to init and out of reach, so
`children()` first makes this process a child subreaper (Linux `PR_SET_CHILD_SUBREAPER`):
orphaned descendants are re-parented to it instead, and are found as its children.

The handler stays installed and raises only while an expired call is current, so a signal
that arrives late (after `disarm`) does nothing. Signals reach only the main thread: on any
other thread `arm` returns None and the call runs without a limit.
"""

import os
import signal
import threading

SIGNAL = signal.SIGUSR1
# While the limit has passed, send again this often, in case the tool caught the first.
RESEND_S = 0.5


class ToolTimeout(BaseException):
    """A BaseException, so that a tool's `except Exception:` does not swallow it."""


class _Call:
    def __init__(self, timeout_s):
        self.timeout_s = timeout_s
        self.expired = False
        self.done = threading.Event()


_current = None
_installed = False


def _on_signal(signum, frame):
    call = _current
    if call is not None and call.expired:
        raise ToolTimeout(f"the call ran past its time limit of {call.timeout_s} s")


def _watch(call, main_ident):
    if call.done.wait(call.timeout_s):
        return
    while _current is call:
        call.expired = True
        signal.pthread_kill(main_ident, SIGNAL)
        if call.done.wait(RESEND_S):
            return


def arm(timeout_s):
    """Start the clock of one call; returns the call to `disarm`, or None off the main thread."""
    global _current, _installed
    if threading.current_thread() is not threading.main_thread():
        return None
    if not _installed:
        signal.signal(SIGNAL, _on_signal)
        _installed = True
    call = _Call(float(timeout_s))
    _current = call
    threading.Thread(
        target=_watch, args=(call, threading.get_ident()), name="tool-watchdog", daemon=True
    ).start()
    return call


def disarm(call):
    """Stop the clock. `_current` is cleared first, so the handler no longer raises."""
    global _current
    _current = None
    if call is not None:
        call.done.set()


def _parents():
    """{pid: parent pid} of every process visible in /proc (Linux)."""
    out = {}
    try:
        names = os.listdir("/proc")
    except OSError:
        return out
    for name in names:
        if not name.isdigit():
            continue
        try:
            with open(f"/proc/{name}/stat", "rb") as f:
                stat = f.read()
        except OSError:
            continue
        # "pid (comm) state ppid ...": comm may hold spaces and parentheses.
        fields = stat[stat.rfind(b")") + 2 :].split()
        if len(fields) >= 2:
            out[int(name)] = int(fields[1])
    return out


PR_SET_CHILD_SUBREAPER = 36
_subreaper = False


def _become_subreaper():
    """Orphaned descendants (a double fork) come back to this process, not to init."""
    global _subreaper
    if _subreaper:
        return
    _subreaper = True
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0)
    except (OSError, AttributeError):
        pass


def children():
    """The pids of this process's children now (what a tool call must leave running)."""
    _become_subreaper()
    me = os.getpid()
    return frozenset(pid for pid, parent in _parents().items() if parent == me)


def _started_since(before):
    """Children not in `before`, and all their descendants, deepest first."""
    parents = _parents()
    me = os.getpid()
    roots = [pid for pid, parent in parents.items() if parent == me and pid not in before]
    found, frontier = [], roots
    while frontier:
        found.extend(frontier)
        wanted = set(frontier)
        frontier = [pid for pid, parent in parents.items() if parent in wanted and pid not in found]
    return roots, found[::-1]


def end_children(before):
    """Kill every process started since `children()` returned `before`, and reap ours.

    Stopped first, so none can fork again between the scan and the kill; scanned again
    until nothing new appears. Returns how many processes were killed.
    """
    if before is None:
        return 0
    killed = set()
    roots_seen = set()
    for _ in range(10):
        roots, tree = _started_since(before)
        roots_seen.update(roots)
        fresh = [pid for pid in tree if pid not in killed]
        if not fresh:
            break
        for pid in fresh:
            try:
                os.kill(pid, signal.SIGSTOP)
            except OSError:
                pass
        for pid in fresh:
            try:
                os.kill(pid, signal.SIGKILL)
            except OSError:
                pass
            killed.add(pid)
    # Reap the roots first: once one has exited, the descendants it leaves are re-parented
    # to this process (the subreaper) and must be reaped too, or they stay as zombies.
    for pid in list(roots_seen) + [p for p in killed if p not in roots_seen]:
        try:
            os.waitpid(pid, 0)
        except OSError:
            pass
    return len(killed)
