"""Per-call time limit of user tools (SPEC `timeout_s`), as the engine uses it:

    call = arm(timeout_s)     # on the interpreter's main thread, just before the tool runs
    ... run(args, context) ...
    disarm(call)              # just after, whatever happened

When the limit passes and the call is still the current one, a watchdog thread sends
SIGUSR1 to the main thread; the handler raises `ToolTimeout` there. A Python loop stops at
its next bytecode, and a blocking sleep or read is woken (EINTR) first. Code that never comes
back to the interpreter (a C loop holding the GIL, `os._exit`, a crash) cannot be stopped from
inside: the process that supervises the episode (`harnessvln run --timeout`) is the backstop.

The handler stays installed and raises only while an expired call is current, so a signal
that arrives late (after `disarm`) does nothing. Signals reach only the main thread: on any
other thread `arm` returns None and the call runs without a limit.
"""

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
