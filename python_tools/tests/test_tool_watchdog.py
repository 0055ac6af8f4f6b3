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
