"""Problems: load_problem(), Problem, models()."""

import json
import math
import numbers
import os
from collections.abc import Mapping

import numpy as np

from . import _gaitcycle as _core
from ._gaitcycle import InvalidInput

__all__ = ["Problem", "load_problem", "models"]

# The problem file's sections that with_options() may change (README "Problem files").
OPTION_SECTIONS = ("description", "guess", "integrator", "newton", "shooting", "ipopt",
                   "search", "ivp", "continuation")


def _echo(value, limit=80):
    """repr(value) bounded, as the CLI echoes a value (a huge or deeply nested one included)."""
    try:
        text = repr(value)
    except RecursionError:
        text = f"<{type(value).__name__} nested too deep>"
    text = " ".join(text.split())  # one line (numpy's reprs wrap)
    return text if len(text) <= limit else text[:limit - 3] + "..."


def _real(value, name):
    """A real number (not a bool) as a float; InvalidInput if no float holds it (10**400)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a number, got {_echo(value)}")
    try:
        return float(value)
    except OverflowError:
        raise InvalidInput(f"{name} = {_echo(value)}: must be a finite number (a float holds at "
                           "most 1.8e308)") from None


def _overrides(params, what):
    out = {}
    for name, value in params.items():
        out[str(name)] = _real(value, f"{what}: parameter {name}")
    return out


def _nonfinite_path(value, path=""):
    """The field holding a NaN or infinity in a JSON-like value, or None."""
    if isinstance(value, float) and not math.isfinite(value):
        return path or "(top)"
    if isinstance(value, Mapping):
        for k, v in value.items():
            found = _nonfinite_path(v, f"{path}.{k}" if path else str(k))
            if found:
                return found
    elif isinstance(value, (list, tuple)):
        for i, v in enumerate(value):
            found = _nonfinite_path(v, f"{path}[{i}]")
            if found:
                return found
    return None


def _json_default(value):
    # numpy arrays and scalars in a problem dict (e.g. a guess state from a result).
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    raise TypeError(f"{type(value).__name__} is not a JSON value")


def _dumps(document, source):
    try:
        document = json.loads(json.dumps(document, default=_json_default))  # numpy -> plain
    except RecursionError:
        raise InvalidInput(f"{source}: nested too deep for a problem (JSON values nest at "
                           "most a few levels)") from None
    bad = _nonfinite_path(document)
    if bad:
        raise InvalidInput(f"{source}: '{bad}' is not a finite number (a problem holds "
                           "finite numbers only, as JSON does)")
    return json.dumps(document, allow_nan=False)


class Problem:
    """A checked problem: a model, its parameters, an optional guess and every solver
    option, as a problem file holds them (README "Problem files"). Immutable:
    with_params() and with_options() make new problems.

    Attributes:
        model (str): the model's name (gaitcycle.models() lists them: "simplest", "kneed", ...).
        model_info (dict): its states, phases and parameters with their ranges.
        description (str), source (str: the file as given, or "<dict>").
        params (dict): the run's parameters (defaults, the file's, then overrides).
        file_params (dict): the file's own (before overrides): those guess.state belongs to.
        overrides (dict): the parameter overrides applied (as `--set NAME=VALUE`).
        state_names (tuple), state_dim (int), phase_names (tuple).
        guess_state (ndarray or None), guess_period (float or None).
        continuation (dict or None): the file's "continuation" section (continue_'s defaults).
    """

    __slots__ = ("_core", "_info")

    def __init__(self, core):
        if not isinstance(core, _core.Problem):
            raise TypeError("make a Problem with gaitcycle.load_problem(path or dict)")
        self._core = core
        self._info = core.info()

    model = property(lambda self: self._info["model"]["name"])
    model_info = property(lambda self: self._info["model"])
    description = property(lambda self: self._info["description"])
    source = property(lambda self: self._info["source"])
    params = property(lambda self: dict(self._info["params"]))
    file_params = property(lambda self: dict(self._info["file_params"]))
    overrides = property(lambda self: dict(self._info["overrides"]))
    state_names = property(lambda self: tuple(self._info["model"]["state_names"]))
    state_dim = property(lambda self: len(self._info["model"]["state_names"]))
    phase_names = property(lambda self: tuple(self._info["model"]["phase_names"]))
    guess_period = property(lambda self: self._info["guess_period"])
    continuation = property(lambda self: self._info["continuation"])

    @property
    def guess_state(self):
        g = self._info["guess_state"]
        return None if g is None else g.copy()

    def with_params(self, **params):
        """The same problem with parameters overridden, exactly as the CLI's
        `--set NAME=VALUE` (the guess keeps belonging to the file's own parameters).

        >>> p.with_params(gamma=0.012).params
        {'gamma': 0.012}
        """
        return Problem(self._core.derive(None, _overrides(params, "with_params")))

    def with_options(self, **sections):
        """The same problem with some of its file's sections changed: each keyword names a
        section (integrator, newton, shooting, ipopt, search, ivp, continuation, guess,
        description) and its dict is merged into it key by key (guess and description are
        replaced whole; None removes the section). Checked like a file: an unknown key is
        InvalidInput naming it.

        >>> p.with_options(integrator={"abs_tol": 1e-12, "rel_tol": 1e-12}, ipopt={"tol": 1e-13})
        """
        document = self.to_dict()
        for name, value in sections.items():
            if name not in OPTION_SECTIONS:
                raise TypeError(f"with_options() got the unknown section {name!r}; accepted: "
                                + ", ".join(OPTION_SECTIONS) + " (parameters: with_params)")
            if value is None:
                document.pop(name, None)
            elif (name not in ("guess", "description") and isinstance(value, Mapping)
                  and isinstance(document.get(name), Mapping)):
                document[name] = {**document[name], **value}
            else:
                document[name] = value
        return Problem(self._core.derive(_dumps(document, self.source), {}))

    def to_dict(self):
        """The problem's JSON document (the file as read, or the dict given, as a new dict).
        load_problem(p.to_dict(), **p.overrides) is the same problem again."""
        return json.loads(self._info["text"])

    def __reduce__(self):
        # Pickled as what it was parsed from (for multiprocessing and caches).
        return (_restore, (self._info["text"], self.source, self.overrides))

    def __repr__(self):
        guess = ""
        if self._info["guess_state"] is not None:
            g = ", ".join(f"{v:.6g}" for v in self._info["guess_state"])
            guess = f", guess [{g}]"
            if self.guess_period is not None:
                guess += f" period {self.guess_period:.6g}"
        params = ", ".join(f"{k}={v:.6g}" for k, v in self.params.items())
        return f"<Problem {self.model} ({params}) from {self.source!r}{guess}>"


def _restore(text, source, overrides):
    return Problem(_core.load_text(text, source, overrides))


def load_problem(source, **params):
    """Reads and checks a problem: a problem file's path, or a dict of the same content.

    Args:
        source: a path (str or os.PathLike) of a problem file (README "Problem files"), or
            a dict, e.g. {"model": "simplest", "params": {"gamma": 0.009},
            "guess": {"state": [0.2, 0.4, -0.2, -0.015], "period": 3.9}} (numpy arrays
            allowed). Only "model" is required.
        **params: parameter overrides, as the CLI's `--set NAME=VALUE`.

    Returns:
        Problem.

    Raises:
        InvalidInput (a ValueError): a missing or malformed file, an unknown model, key or
            parameter, a value out of range; the message is the CLI's.
        TypeError: a source that is neither a path nor a dict, a parameter that is not a
            number.

    >>> import gaitcycle as gc
    >>> p = gc.load_problem("problems/simplest.json", gamma=0.01)
    """
    if isinstance(source, Problem):
        return source.with_params(**params) if params else source
    overrides = _overrides(params, "load_problem")
    if isinstance(source, (str, os.PathLike)):
        return Problem(_core.load_file(os.fspath(source), overrides))
    if isinstance(source, Mapping):
        return Problem(_core.load_text(_dumps(dict(source), "<dict>"), "<dict>", overrides))
    raise TypeError(f"load_problem: expected a path or a dict, got {type(source).__name__}")


def models():
    """The built-in walkers: {name: info}, each info a dict with description,
    state_names, phase_names, phase_state_names, section_dependent (coordinates the
    section fixes, e.g. phi) and params (name, description, default, range and its
    bounds), as `gaitcycle models --json` lists them."""
    return {m["name"]: m for m in _core.models()}
