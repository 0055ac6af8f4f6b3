"""The per-call time limit of user tools, as the engine drives it (arm, call, disarm)."""

import time

import pytest

import tool_watchdog


def limited(fn, timeout_s=0.2):
    call = tool_watchdog.arm(timeout_s)
    assert call is not None, "pytest runs tests on the main thread"
    try:
        return fn()
    finally:
        # The engine clears the current call by attribute before disarm (see disarm).
        tool_watchdog._current = None
        tool_watchdog.disarm(call)


def spin():
    while True:
        pass


def swallow():
    while True:
        try:
            time.sleep(1000)
        except Exception:
            pass


@pytest.mark.parametrize("fn", [spin, lambda: time.sleep(1000), swallow], ids=["spin", "sleep", "swallow"])
def test_a_call_past_its_limit_is_interrupted(fn):
    started = time.monotonic()
    with pytest.raises(tool_watchdog.ToolTimeout, match="time limit of 0.2 s"):
        limited(fn)
    assert time.monotonic() - started < 5


def test_a_quick_call_returns_and_a_late_signal_does_nothing():
    assert limited(lambda: 42, timeout_s=0.05) == 42
    # The watchdog of the finished call must not fire into later code.
    time.sleep(0.3)
    assert limited(lambda: "still fine") == "still fine"


def test_off_the_main_thread_there_is_no_limit():
    import threading

    seen = []
    t = threading.Thread(target=lambda: seen.append(tool_watchdog.arm(1.0)))
    t.start()
    t.join()
    assert seen == [None]


def test_processes_a_call_forks_are_killed_after_it():
    import os
    import time

    before = tool_watchdog.children()
    pid = os.fork()
    if pid == 0:
        # The forked child forks a grandchild; both sleep as a daemonised helper would.
        if os.fork() == 0:
            time.sleep(60)
            os._exit(0)
        time.sleep(60)
        os._exit(0)
    time.sleep(0.2)
    assert pid in tool_watchdog.children()
    killed = tool_watchdog.end_children(before)
    assert killed == 2, killed
    assert pid not in tool_watchdog.children()
    # Reaped: the pid is gone, not a zombie.
    assert not os.path.exists(f"/proc/{pid}")
    # Processes running before the call are left alone.
    assert tool_watchdog.end_children(tool_watchdog.children()) == 0


def test_a_double_forked_daemon_is_killed_after_the_call(tmp_path):
    """The helper's parent exits at once (a daemon's double fork, with setsid): the
    grandchild is orphaned, yet comes back to this process and is killed."""
    import os
    import time

    pid_file = tmp_path / "daemon.pid"
    before = tool_watchdog.children()
    pid = os.fork()
    if pid == 0:
        os.setsid()
        if os.fork() == 0:
            pid_file.write_text(str(os.getpid()))
            time.sleep(60)
            os._exit(0)
        os._exit(0)
    deadline = time.time() + 5
    while not pid_file.exists() or not pid_file.read_text():
        assert time.time() < deadline, "the daemon never started"
        time.sleep(0.02)
    daemon = int(pid_file.read_text())
    assert os.path.exists(f"/proc/{daemon}")
    tool_watchdog.end_children(before)
    # Killed and reaped (it was re-parented to this process, the subreaper).
    deadline = time.time() + 5
    while os.path.exists(f"/proc/{daemon}"):
        assert time.time() < deadline, f"the daemon {daemon} still runs after the call"
        time.sleep(0.02)
