"""gaitcycle: periodic gaits of passive dynamic walkers, from Python.

The C++ library's solvers with numpy arrays in and out. A problem (a problem file, or a
dict of the same content) names a built-in walker, its parameters, an optional guess and
the solver options; the functions answer the questions the CLI answers, with the same
results to the last bit (to_dict() is the CLI's --json object):

    >>> import gaitcycle as gc
    >>> p = gc.load_problem("problems/simplest.json")      # or a dict; gamma=... overrides
    >>> g = gc.find(p)                                       # Ipopt from the guess
    >>> g.fixed_point, g.period, g.section_multipliers, g.stable
    >>> w = gc.simulate(p, steps=3, state=g.fixed_point)    # w.time (N,), w.states (N, 4)
    >>> c = gc.continue_(p, "gamma", 0.009, 0.016)          # branch arrays, bifurcations
    >>> b = gc.basin(p, [("theta_st", 0.15, 0.25, 50), ("theta_st_dot", -0.3, -0.1, 50)])

Functions: load_problem, models, find, find_all, simulate, simulate_step, continue_,
basin. Results: Gait, Search, Walk, Step, Continuation (Branch, Bifurcation), Basin,
Feasibility. Errors: InvalidInput (a ValueError, the CLI's message) for bad input;
SolverError (a RuntimeError) for no gait, only with raise_on_failure=True, else the result
says so. Every long call releases the GIL; the library is thread-safe (Ipopt solves take
turns on one process-wide lock, Newton, simulation, continuation and basins run in
parallel). version_report() is `gaitcycle --version` for this process (which Ipopt, MUMPS
and BLAS it loaded); __version__ is its version.
"""

import sys as _sys

from . import _build_info

try:
    import numpy as _numpy  # noqa: F401
    from ._gaitcycle import InvalidInput, __version__, version_report
except ImportError as _error:
    _built = _build_info.PYTHON_VERSION
    _this = "%d.%d" % _sys.version_info[:2]
    raise ImportError(
        f"gaitcycle: {_error}. Its extension module was built for Python {_built} "
        f"({_build_info.PYTHON_EXECUTABLE}), which has numpy; this is Python {_this} "
        f"({_sys.executable}). Run it with {_build_info.PYTHON_EXECUTABLE}, or configure with "
        "-DPython_EXECUTABLE=... for this one (it needs numpy).") from _error

from ._problem import Problem, load_problem, models
from ._results import (Basin, Bifurcation, Branch, Continuation, Event, Feasibility, Gait,
                       Search, SolverError, Step, Walk)
from ._api import basin, continue_, find, find_all, simulate, simulate_step

__all__ = [
    "__version__", "version_report", "InvalidInput", "SolverError", "Problem", "load_problem",
    "models", "find", "find_all", "simulate", "simulate_step", "continue_", "basin", "Gait",
    "Search", "Walk", "Step", "Event", "Continuation", "Branch", "Bifurcation", "Basin", "Feasibility",
]
