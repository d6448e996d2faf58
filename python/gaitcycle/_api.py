"""The solvers: find, find_all, simulate, simulate_step, continue_, basin."""

import operator
from collections.abc import Mapping

import numpy as np

from . import _gaitcycle as _core
from ._gaitcycle import InvalidInput
from ._problem import OPTION_SECTIONS, Problem, _echo, _real, load_problem
from ._results import (Basin, Continuation, Gait, Search, SolverError, Step, Walk)

__all__ = ["find", "find_all", "simulate", "simulate_step", "continue_", "basin"]


def _problem(problem, options, what):
    """A Problem from a Problem, path or dict, with `options` (problem-file sections)."""
    p = problem if isinstance(problem, Problem) else load_problem(problem)
    for name, value in options.items():
        if name not in OPTION_SECTIONS:
            raise TypeError(f"{what}() got an unexpected keyword argument {name!r} (options "
                            "are problem-file sections: " + ", ".join(OPTION_SECTIONS) + ")")
        if not isinstance(value, Mapping) and name not in ("guess", "description"):
            # None would remove the section (Problem.with_options), not keep it.
            raise TypeError(f"{what}(): {name} = {_echo(value)}: must be a dict of the "
                            f"problem file's {name!r} fields")
    return p.with_options(**options) if options else p


def _vector(value, name):
    """A 1-d float64 array of real numbers, refusing what a float conversion would change:
    complex (the imaginary part), bools, strings, a masked array (the mask)."""
    if value is None:
        return None
    if isinstance(value, np.ma.MaskedArray):
        raise InvalidInput(f"{name} = {_echo(value)}: must be plain numbers, not a masked array "
                           "(its mask would be ignored: fill or compress it first)")
    if isinstance(value, (str, bytes)):
        raise InvalidInput(f"{name} = {_echo(value)}: must be a 1-d sequence of numbers, not a string")
    try:
        a = np.asarray(value)
    except (TypeError, ValueError, RecursionError):
        raise InvalidInput(f"{name} = {_echo(value)}: must be a 1-d sequence of numbers") from None
    if a.ndim != 1:
        raise InvalidInput(f"{name} = {_echo(value)}: must be a 1-d sequence of numbers, got "
                           f"shape {a.shape}")
    if a.dtype.kind == "O":  # e.g. Python ints beyond 64 bits, or Fractions
        return np.array([_real(v, f"{name}[{i}]") for i, v in enumerate(a)], dtype=float)
    kinds = {"b": "bools", "c": "complex numbers (the imaginary part would be lost)",
             "U": "strings", "S": "bytes", "M": "dates", "m": "time spans", "V": "records"}
    if a.dtype.kind not in "iuf":
        raise InvalidInput(f"{name} = {_echo(value)}: must be real numbers, got "
                           + kinds.get(a.dtype.kind, f"dtype {a.dtype}"))
    return a.astype(float)


def _integer(value, name):
    if value is None:
        return None
    if isinstance(value, bool):
        raise TypeError(f"{name} must be an integer, got {value!r}")
    try:
        value = operator.index(value)
    except TypeError:
        raise TypeError(f"{name} must be an integer, got {value!r}") from None
    # The library's integers are 64-bit: a larger one is out of every accepted range.
    if not -2**63 <= value < 2**63:
        raise InvalidInput(f"{name} = {value}: must be an integer of at most 64 bits "
                           f"(and in the argument's range)")
    return value


def _number(value, name):
    if value is None:
        return None
    return _real(value, name)


def _string(value, name, required=False):
    if value is None and not required:
        return None
    if not isinstance(value, str):
        raise TypeError(f"{name} must be a str, got {_echo(value)}")
    return value


def find(problem, solver="ipopt", *, state=None, period=None, segments=None, warm_start=None,
         seed=None, cycle_steps=1, raise_on_failure=False, **options):
    """Finds a gait, as `gaitcycle find PROBLEM.json` does.

    With a guess (the problem's guess.state, or `state`) it solves from it with `solver`:
    "ipopt" (multiple shooting, `segments` per phase) or "newton" (on the step map). Without
    one it runs the global search and returns its most stable gait (find_all lists them).
    The long calls release the GIL: several threads may solve at once.

    Args:
        problem: a Problem, or a path or dict for load_problem().
        solver: "ipopt" (default) or "newton".
        state: guess state (n numbers, the state just after heel strike) for the run's own
            parameters; default the problem's guess.state (which belongs to the file's
            parameters, before overrides).
        period: the period asked for (of all K steps with cycle_steps=K); default
            guess.period with guess.state, else the guess's own simulated step.
        segments: shooting segments per phase (default the problem's, 4).
        warm_start: "guess", "ivp" (the paper's IVP route) or "search"; default "guess"
            when there is a guess, else "search".
        seed: the search's seed (default the problem's, 1): the same seed, the same bits.
        cycle_steps: K > 1 finds a period-K gait (a fixed point of the K-step map; falls
            back on the routes `find --cycle-steps` takes, see Gait.note).
        raise_on_failure: raise SolverError instead of returning a failed Gait.
        **options: problem-file sections to change for this call (see
            Problem.with_options), e.g. ipopt={"tol": 1e-13}, integrator={"abs_tol": 1e-12}.

    Returns:
        Gait: `converged` says whether it is one; to_dict() is `find --json`'s object.

    Raises:
        InvalidInput (ValueError): bad problem, option or argument (the CLI's message, each
            flag written as the keyword, e.g. "solver='x': accepted: ipopt, newton").
        SolverError: no gait, with raise_on_failure=True.

    >>> g = gaitcycle.find("problems/simplest.json")
    >>> g.period, g.stable, abs(g.section_multipliers)
    """
    p = _problem(problem, options, "find")
    d = _core.find(p._core, _string(solver, "solver", required=True), _vector(state, "state"),
                   _number(period, "period"), _integer(segments, "segments"),
                   _string(warm_start, "warm_start") or "", _integer(seed, "seed"),
                   _integer(cycle_steps, "cycle_steps"))
    gait = Gait(d["json"], converged=d["converged"], status=d["status"], failure=d["failure"],
                dP_dx=d["jacobian"], cycle_steps=d["cycle_steps"])
    if raise_on_failure and not gait.converged:
        raise SolverError(gait.failure, gait)
    return gait


def find_all(problem, *, seed=None, raise_on_failure=False, **options):
    """Every period-one gait the global search finds (`gaitcycle find --all`).

    Multistart from Sobol points of the model's search region (or the problem's
    search.lower/upper), each candidate polished by Ipopt and verified by the event
    simulation; duplicates dropped. Deterministic for a seed. Releases the GIL.

    Args:
        problem: a Problem, or a path or dict for load_problem().
        seed: default the problem's search.seed (1).
        raise_on_failure: raise SolverError when nothing is found.
        **options: problem-file sections (e.g. search={"starts": 128}).

    Returns:
        Search: a list of Gait by increasing period, with the search's statistics;
        to_dict() is `find --all --json`'s object.
    """
    p = _problem(problem, options, "find_all")
    d = _core.find_all(p._core, _integer(seed, "seed"))
    result = Search(d["json"], d["jacobians"], d["failure"])
    if raise_on_failure and result.failure:
        raise SolverError(result.failure, result)
    return result


def simulate(problem, steps=10, state=None, **options):
    """Walks `steps` steps (`gaitcycle simulate`), from `state` or the problem's guess.

    The trajectory is sampled at every accepted integrator step, or every
    integrator.output_dt (e.g. simulate(p, integrator={"output_dt": 0.01})). A fall is a
    result (Walk.fell, Walk.status), not an exception. Releases the GIL.

    Args:
        problem: a Problem, or a path or dict for load_problem().
        steps: number of steps (default 10, as the CLI).
        state: start state (n numbers); default guess.state.
        **options: problem-file sections (integrator, ...).

    Returns:
        Walk: time (N,), states (N, n), events, status; to_dict() is `simulate --json`'s.
    """
    p = _problem(problem, options, "simulate")
    return Walk(_core.simulate(p._core, _integer(steps, "steps"), _vector(state, "state")))


def simulate_step(problem, state=None, sensitivity="state", **options):
    """One step of the step map P from `state` (default the guess): simulate_step().

    Args:
        sensitivity: "none", "state" (default: also the exact dP/dx and dT/dx from the
            variational equations and saltation) or "parameters" (and dP/dp, dT/dp, the
            columns in the order of Problem.params).

    Returns:
        Step: final_state = P(state), period, events, dP_dx (n, n), dT_dx (n,), ...
    """
    p = _problem(problem, options, "simulate_step")
    return Step(_core.simulate_step(p._core, _vector(state, "state"),
                                    _string(sensitivity, "sensitivity", required=True)))


def continue_(problem, param=None, start=None, stop=None, *, step=None, min_step=None,
              max_step=None, method=None, cycle_steps=None, cascade=None, state=None,
              raise_on_failure=False, **options):
    """Follows a gait while a parameter changes (`gaitcycle continue`).

    The start is the gait near the guess (`state`, else guess.state; without either the
    search's last stable gait) at `param` = `start`; the branch is followed to `stop` by
    pseudo-arclength (passes folds) or natural continuation, with the exact Jacobian, and
    folds, period doublings and Neimark-Sacker points are located on it. With `cascade` K
    it switches at each period doubling onto the doubled branch, up to period K. Unset
    arguments come from the problem's "continuation" section, then the defaults. Releases
    the GIL.

    Args:
        param: the parameter's name, e.g. "gamma".
        start, stop: its first and last value.
        step: first step (default 1e-3); min_step (1e-7), max_step (2e-2).
        method: "arclength" (default) or "natural".
        cycle_steps: follow a period-k gait (default 1).
        cascade: follow period doublings onto doubled branches up to this period.
        state: start guess (n numbers).
        raise_on_failure: raise SolverError when no branch can start.
        **options: problem-file sections.

    Returns:
        Continuation: branches (each with arrays parameter, fixed_points, period,
        multipliers, stable, ...) and bifurcations; to_dict() is `continue --json`'s object.
    """
    p = _problem(problem, options, "continue_")
    d = _core.continue_(p._core, _string(param, "param"), _number(start, "start"),
                        _number(stop, "stop"), _number(step, "step"),
                        _number(min_step, "min_step"), _number(max_step, "max_step"),
                        _string(method, "method"), _integer(cycle_steps, "cycle_steps"),
                        _integer(cascade, "cascade"), _vector(state, "state"))
    if d["json"] is None:  # no gait to start from: nothing was continued
        if raise_on_failure:
            raise SolverError(d["failure"], None)
        d["json"] = {"model": p.model, "params": p.params, "parameter": param or "",
                     "state_names": list(p.state_names), "branches": []}
    result = Continuation(d)
    if raise_on_failure and not result.ok:
        raise SolverError(result.failure, result)
    return result


def _grid(grid):
    if isinstance(grid, Mapping):
        grid = [(name,) + tuple(spec) for name, spec in grid.items()]
    axes = []
    for axis in grid:
        try:
            name, lo, hi, count = axis
        except (TypeError, ValueError):
            raise InvalidInput(f"grid axis {axis!r}: accepted: (NAME, LO, HI, N)") from None
        axes.append((_string(name, "grid NAME"), _number(lo, "grid LO"), _number(hi, "grid HI"),
                     _integer(count, "grid N")))
    return axes


def basin(problem, grid, *, fix=None, steps=30, tolerance=1e-6, threads=None,
          raise_on_failure=False, **options):
    """Which starts on the section walk into the gait (`gaitcycle basin`).

    The gait is the one find() reports with its defaults (Ipopt from the problem's guess,
    else the search's most stable). Each start is the fixed point with the two grid values
    (and `fix`) put in, completed onto the section (phi = 2 theta_st for the bipeds), and is
    walked at most `steps` steps: converged (max-norm distance below `tolerance` after some
    step), fell_forward, fell_backward, no_heel_strike, walking (never converged),
    off_section, integration_failed. Runs on `threads` worker threads (default every core
    this process may use), with the GIL released; the result is bit-identical for any
    thread count. Ctrl-C stops it (KeyboardInterrupt).

    Args:
        grid: two axes, the first varying fastest: [(NAME, LO, HI, N), (NAME, LO, HI, N)]
            or {NAME: (LO, HI, N), NAME: (LO, HI, N)}; NAME a free state coordinate
            (theta_st, theta_st_dot, phi_dot for the bipeds); N values from LO to HI, both
            included, like numpy.linspace.
        fix: {NAME: VALUE} for other free coordinates (default the gait's).
        steps: most steps walked from each start (default 30).
        tolerance: default 1e-6.
        threads: worker threads.
        raise_on_failure: raise SolverError when there is no gait.

    Returns:
        Basin: outcome, steps, distance arrays of shape (N2, N1); to_dict() is
        `basin --json`'s summary (with "out": None). Without a gait, ok is False.
    """
    p = _problem(problem, options, "basin")
    if fix is not None and not isinstance(fix, Mapping):
        raise TypeError(f"fix = {_echo(fix)}: must be a dict {{NAME: VALUE}}")
    fixes = [(_string(k, "fix NAME", required=True), _real(v, f"fix {k}"))
             for k, v in (fix or {}).items()]
    d = _core.basin(p._core, _grid(grid), fixes, _integer(steps, "steps"),
                    _number(tolerance, "tolerance"), _integer(threads, "threads"))
    result = Basin(d, p)
    if raise_on_failure and not result.ok:
        raise SolverError(result.failure, result)
    return result
