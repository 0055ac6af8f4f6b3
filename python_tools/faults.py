"""Fault injection hooks called by the harness (scenario `faults:`).

The exception is raised for real inside the embedded interpreter so the engine's
failure path records a genuine traceback, exactly as for a crashing perception tool.
"""


class InjectedFault(RuntimeError):
    """Raised on purpose by a scenario's `inject: python_exception`."""


def _perception_backend_call(tool):
    raise InjectedFault(f"injected python_exception in tool {tool!r}")


def raise_injected(tool):
    _perception_backend_call(tool)
