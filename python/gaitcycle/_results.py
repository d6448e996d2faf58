"""Result classes of gaitcycle: numpy arrays for the numbers, to_dict() for the CLI's JSON.

Every result keeps the object the CLI prints for the same question (`gaitcycle find
--json`, `find --all --json`, `simulate --json`, `continue --json`, `basin --json`) and
reads its attributes from it: the arrays hold the same doubles, bit for bit. to_dict()
returns a copy of that object (JSON-ready: lists, floats, None for JSON's null).
"""

import copy

import numpy as np

__all__ = [
    "SolverError", "Feasibility", "Gait", "Search", "Event", "Walk", "Step", "Bifurcation",
    "Branch", "Continuation", "Basin",
]


class SolverError(RuntimeError):
    """No gait came out (the solver did not converge, its point failed the event check,
    the guess falls, the search found nothing, the branch could not start).

    Raised only with raise_on_failure=True; otherwise the result says so (its
    `converged`/`ok` is False and `failure` holds this message). `result` is that result.
    The message is the CLI's line, "no gait: SOURCE: WHAT".
    """

    def __init__(self, message, result=None):
        super().__init__(message)
        self.result = result


def _array(values, dtype=float):
    return np.array(values, dtype=dtype)


def _complex(pairs):
    """[[re, im], ...] -> complex128 array."""
    a = np.array(pairs, dtype=float).reshape(-1, 2)
    return a[:, 0] + 1j * a[:, 1]


def _vectors(columns):
    """The JSON's eigenvectors, one list of [re, im] pairs each -> (n, count) complex128,
    column i the eigenvector of eigenvalue i (numpy.linalg.eig's layout)."""
    return np.array([_complex(c) for c in columns], dtype=complex).T


def _number(value):
    """JSON number or null -> float (null: nan, for a model without a body)."""
    return float("nan") if value is None else float(value)


_MEASURES = ("step_length", "speed", "froude_number", "cost_of_transport",
             "gravity_cost_of_transport")


def _short(values, digits=7):
    return "[" + ", ".join(f"{v:.{digits}g}" for v in np.asarray(values).ravel()) + "]"


def _params_text(params):
    return ", ".join(f"{k}={v:.6g}" for k, v in params.items())


class _Result:
    """Base: the CLI's JSON object in `_json`."""

    __slots__ = ("_json",)

    def to_dict(self):
        """The CLI's --json object for the same question (a deep copy)."""
        return copy.deepcopy(self._json)


class Feasibility:
    """Is the gait physically possible? (feasibility.hpp; README "feasibility").

    Attributes (float unless said): min_normal_force (ground reaction's normal part over the
    weight, minimum over the step; < 0: the stance foot lifts off), max_friction_ratio
    (|R_t / R_n| needed; inf where R_n <= 0), heel_strike_impulse_ratio,
    heel_strike_impulse_normal (> 0: the landing foot is pushed out of the ground),
    trailing_foot_normal_velocity (> 0: it lifts off, as the model assumes),
    min_swing_foot_height (leg lengths; < 0: the foot passes through the slope),
    scuff_duration, valid (bool), message (str: what fails, "" when valid).
    """

    _RATIOS = ("max_friction_ratio", "heel_strike_impulse_ratio")
    _FIELDS = ("min_normal_force", "max_friction_ratio", "heel_strike_impulse_ratio",
               "heel_strike_impulse_normal", "trailing_foot_normal_velocity",
               "min_swing_foot_height", "scuff_duration")
    __slots__ = _FIELDS + ("valid", "message", "_json")

    def __init__(self, j):
        self._json = j
        for name in self._FIELDS:
            value = j[name]
            # JSON has no infinity: an unbounded ratio (normal force <= 0) is null.
            setattr(self, name, float(value) if value is not None
                    else (np.inf if name in self._RATIOS else np.nan))
        self.valid = bool(j["valid"])
        self.message = j["message"]

    def to_dict(self):
        """The gait's `feasibility` object of the CLI's JSON."""
        return copy.deepcopy(self._json)

    def __repr__(self):
        head = "valid" if self.valid else f"NOT valid ({self.message})"
        return (f"<Feasibility {head}: min normal force {self.min_normal_force:.4g}, friction "
                f"needed {self.max_friction_ratio:.4g}, swing foot lowest "
                f"{self.min_swing_foot_height:.4g}>")


def _feasibility(j):
    return Feasibility(j) if j is not None else None


class Gait(_Result):
    """A gait found by find() (or one of find_all()'s), or the failure to find one.

    Attributes:
        converged (bool): a verified gait (else see `failure`, `status`).
        status (str): the solver's status, e.g. "converged", "not_converged", "spurious",
            "guess_failed" (ipopt), "max_iterations", "line_search_failed" (newton);
            "not_found" when no solver answered (search, ivp route, period-K route).
        failure (str): why there is no gait ("no gait: SOURCE: WHAT", the CLI's line), or "".
        model (str), params (dict), state_names (tuple): the problem's.
        fixed_point (ndarray (n,)): the state just after heel strike (for a period-K gait
            the first of its K section states). For a failed solve the last iterate
            (or None).
        period (float): step period (of all K steps), in sqrt(l/g).
        phase_durations (ndarray or None): one per phase (ipopt and the search).
        multipliers (ndarray (n,), complex128): eigenvalues of the step map's Jacobian, by
            decreasing modulus (they include the structural zero along the flow).
        eigenvectors (ndarray (n, n), complex128): column i a unit eigenvector of the
            step map's Jacobian for multipliers[i].
        step_length (float): distance along the slope advanced per step (per cycle for
            K > 1), in leg lengths; speed (float): step_length / period; froude_number
            (float): speed^2 / (g l); cost_of_transport (float): the mechanical cost of
            transport (0: passive); gravity_cost_of_transport (float): gravity's work per
            step / (weight x step_length), sin(gamma). nan for a model without a body.
        section_multipliers (ndarray (n-1,), complex128): of the map on the section.
        max_abs_multiplier (float), stable (bool): every multiplier strictly inside the
            unit circle.
        residual (float): max |P(x) - x| of an event simulation from the fixed point.
        feasibility (Feasibility or None): None for a model without a body description.
        solver (str): "ipopt" or "newton"; solver_info (dict): the JSON's `solver` object
            (iterations, seconds, and for ipopt ipopt_status, constraint_violation, segments).
            For find_all's gaits None and {} (the Search has the figures).
        iterations (int), seconds (float): the solver's.
        warm_start (dict or None): how the guess was made (JSON's `warm_start`).
        note (str or None): when the answer is far from the guess or took another route.
        cycle_steps (int): K; section_states (ndarray (K, n)) and step_periods (ndarray
            (K,)) for K > 1, else None.
        dP_dx (ndarray (n, n) or None): the step map's Jacobian at the fixed point (for K > 1
            of the K-step map).
    """

    __slots__ = ("converged", "status", "failure", "model", "params", "state_names",
                 "fixed_point", "period", "phase_durations", "multipliers", "eigenvectors",
                 "step_length", "speed", "froude_number", "cost_of_transport",
                 "gravity_cost_of_transport", "section_multipliers", "max_abs_multiplier", "stable", "residual",
                 "feasibility", "solver", "solver_info", "warm_start", "note", "cycle_steps",
                 "section_states", "step_periods", "dP_dx")

    def __init__(self, j, converged=True, status="converged", failure="", dP_dx=None,
                 cycle_steps=1, context=None):
        self._json = j
        context = context or j
        self.converged = converged
        self.status = status
        self.failure = failure
        self.model = context["model"]
        self.params = dict(context["params"])
        self.state_names = tuple(context["state_names"])
        self.dP_dx = dP_dx
        self.cycle_steps = j.get("cycle_steps", cycle_steps)
        self.note = j.get("note")
        self.warm_start = j.get("warm_start")
        self.solver_info = j.get("solver", {})  # none for find_all's gaits
        self.solver = self.solver_info.get("name")
        if not converged:
            last = j.get("last_iterate")
            self.fixed_point = _array(last) if last else None
            for name in ("period", "phase_durations", "multipliers", "eigenvectors",
                         *_MEASURES, "section_multipliers",
                         "max_abs_multiplier", "stable", "residual", "feasibility",
                         "section_states", "step_periods"):
                setattr(self, name, None)
            return
        self.fixed_point = _array(j["fixed_point"])
        self.period = float(j["period"])
        self.phase_durations = _array(j["phase_durations"]) if "phase_durations" in j else None
        self.multipliers = _complex(j["eigenvalues"])
        self.eigenvectors = _vectors(j["eigenvectors"])
        for name in _MEASURES:
            setattr(self, name, _number(j[name]))
        self.section_multipliers = _complex(j["section_eigenvalues"])
        self.max_abs_multiplier = float(j["max_abs_eigenvalue"])
        self.stable = bool(j["stable"])
        self.residual = float(j["residual"])
        self.feasibility = _feasibility(j["feasibility"])
        self.section_states = _array(j["section_states"]) if "section_states" in j else None
        self.step_periods = _array(j["step_periods"]) if "step_periods" in j else None

    @property
    def iterations(self):
        """Solver iterations (0 for the search's gaits: see Search)."""
        return self.solver_info.get("iterations", 0)

    @property
    def seconds(self):
        """Wall-clock time of the solve (the search's, for its gaits)."""
        return self.solver_info.get("seconds")

    def __repr__(self):
        where = f"{self.model} ({_params_text(self.params)})"
        if not self.converged:
            return f"<Gait {where}: {self.failure}>"
        kind = "period-one" if self.cycle_steps == 1 else f"period-{self.cycle_steps}"
        return (f"<Gait {where}: {'stable' if self.stable else 'unstable'} {kind} gait, "
                f"period {self.period:.8g}, fixed point {_short(self.fixed_point)}, "
                f"max |multiplier| {self.max_abs_multiplier:.6g}>")


class Search(_Result):
    """Every period-one gait find_all() found, by increasing period.

    A sequence of Gait (len(), indexing, iteration). Attributes: gaits (list of Gait),
    model, params, state_names, statistics (dict: the JSON's `warm_start`: algorithm, seed,
    starts, local_searches, step_evaluations, falls, candidates, polished, polish_failures,
    duplicates, seconds, message), message (str), seconds (float), failure (str: "" unless
    nothing was found), most_stable (Gait or None: the smallest max |multiplier|, the one
    find() reports).
    """

    __slots__ = ("gaits", "model", "params", "state_names", "statistics", "failure")

    def __init__(self, j, jacobians, failure):
        self._json = j
        self.model = j["model"]
        self.params = dict(j["params"])
        self.state_names = tuple(j["state_names"])
        self.statistics = j["warm_start"]
        self.failure = failure
        self.gaits = [Gait(g, dP_dx=jac, context=j) for g, jac in zip(j["gaits"], jacobians)]

    @property
    def message(self):
        return self.statistics["message"]

    @property
    def seconds(self):
        return self.statistics["seconds"]

    @property
    def most_stable(self):
        if not self.gaits:
            return None
        return min(self.gaits, key=lambda g: g.max_abs_multiplier)

    def __len__(self):
        return len(self.gaits)

    def __iter__(self):
        return iter(self.gaits)

    def __getitem__(self, i):
        return self.gaits[i]

    def __repr__(self):
        lines = [f"<Search {self.model} ({_params_text(self.params)}): {len(self.gaits)} "
                 f"period-one gait(s) in {self.seconds:.3g} s"]
        for g in self.gaits:
            lines.append(f"  period {g.period:.8g}  {_short(g.fixed_point)}  max|mult| "
                         f"{g.max_abs_multiplier:.5g}  {'stable' if g.stable else 'unstable'}")
        return "\n".join(lines) + ">"


class Event:
    """One event of a walk: the phase it ended, its time, the states around the reset.

    Attributes: step (int), phase (int), time (float), x_minus (ndarray, just before the
    reset), x_plus (ndarray, just after it: the next phase's start or the section state).
    """

    __slots__ = ("step", "phase", "time", "x_minus", "x_plus")

    def __init__(self, step, phase, time, x_minus, x_plus):
        self.step, self.phase, self.time = int(step), int(phase), float(time)
        self.x_minus, self.x_plus = _array(x_minus), _array(x_plus)

    def __repr__(self):
        return (f"<Event step {self.step} phase {self.phase} t={self.time:.8g}: "
                f"{_short(self.x_minus, 6)} -> {_short(self.x_plus, 6)}>")


class Walk(_Result):
    """A walk of simulate(): the trajectory, its events, and how it ended.

    Attributes:
        time (ndarray (N,)): sample times (every accepted integrator step, or every
            integrator.output_dt), from 0.
        states (ndarray (N, d)): the state at each sample, columns `state_names` (for models
            whose phases have their own coordinates, every phase's; NaN where a phase lacks
            one).
        step, phase (ndarray (N,), int32): each sample's step and phase index.
        state_names (tuple): the columns of `states`.
        events (list of Event); event_times (ndarray).
        status (str): "completed" or how the walk ended ("fell_forward", "fell_backward",
            "no_event", "non_finite", "integration_failed"); message (str).
        completed (bool), fell (bool): a fall is a result, not an error.
        steps_completed (int), end_time (float), initial_state, final_state (ndarray),
        step_periods (ndarray): one per completed step.
    """

    __slots__ = ("time", "states", "step", "phase", "state_names", "events", "model",
                 "params")

    def __init__(self, d):
        j = d["json"]
        self._json = j
        self.model = j["model"]
        self.params = dict(j["params"])
        self.state_names = tuple(d["columns"])
        self.time = d["time"]
        self.states = d["states"]
        self.step = d["step"]
        self.phase = d["phase"]
        self.events = [Event(e["step"], e["phase"], e["time"], e["x_minus"], e["x_plus"])
                       for e in j["events"]]

    status = property(lambda self: self._json["status"])
    message = property(lambda self: self._json["message"])
    steps_completed = property(lambda self: self._json["steps_completed"])
    end_time = property(lambda self: self._json["time"])
    initial_state = property(lambda self: _array(self._json["initial_state"]))
    final_state = property(lambda self: _array(self._json["final_state"]))
    step_periods = property(lambda self: _array(self._json["step_periods"]))
    event_times = property(lambda self: _array([e.time for e in self.events]))
    completed = property(lambda self: self._json["status"] == "completed")
    fell = property(lambda self: self._json["status"] != "completed")

    def to_dict(self, trajectory=False):
        """The CLI's `simulate --json` object; with trajectory=True also its `trajectory`
        {columns, rows} (as `simulate --out FILE.json` writes it; NaN -> None)."""
        j = copy.deepcopy(self._json)
        if trajectory:
            columns = ["time", "step", "phase"] + list(self.state_names)
            rows = []
            for t, s, p, x in zip(self.time.tolist(), self.step.tolist(), self.phase.tolist(),
                                  self.states.tolist()):
                rows.append([t, float(s), float(p)] + [v if v == v else None for v in x])
            j["trajectory"] = {"columns": columns, "rows": rows}
        return j

    def __repr__(self):
        head = f"<Walk {self.model} ({_params_text(self.params)}): "
        if self.completed:
            what = f"{self.steps_completed} steps in {self.end_time:.6g}"
        else:
            what = (f"{self.status} after {self.steps_completed} complete steps "
                    f"({self.message})")
        return head + what + f", {len(self.time)} samples, {len(self.events)} events>"


class Step:
    """One step of simulate_step(): P(x0), its period and the exact Jacobians.

    Attributes: status (str), message (str), completed (bool), initial_state, final_state
    (ndarray (n,): P(x0), or the state at a failure), period (float), phase_durations
    (ndarray), events (list of Event), dP_dx (ndarray (n, n)), dT_dx (ndarray (n,)), dP_dp
    (ndarray (n, m)), dT_dp (ndarray (m,)) (None when not asked for or the step failed),
    section_basis (ndarray (n, n-1)): the section's tangent space at P(x0),
    min_guard_speed (float): smallest |g_x f| at the events (near 0: grazing).
    """

    __slots__ = ("status", "message", "initial_state", "final_state", "period",
                 "phase_durations", "events", "dP_dx", "dT_dx", "dP_dp", "dT_dp",
                 "section_basis", "min_guard_speed", "sensitivity", "phase_reached",
                 "failure_time")

    def __init__(self, d):
        for name in self.__slots__:
            if name == "events":
                self.events = [Event(**e) for e in d["events"]]
            elif name == "phase_durations":
                self.phase_durations = _array(d[name])
            else:
                setattr(self, name, d[name])

    completed = property(lambda self: self.status == "completed")

    def to_dict(self):
        """The step as plain Python values (lists for arrays)."""
        out = {}
        for name in self.__slots__:
            value = getattr(self, name)
            if name == "events":
                value = [{k: (getattr(e, k).tolist() if k.startswith("x_") else getattr(e, k))
                          for k in Event.__slots__} for e in value]
            elif isinstance(value, np.ndarray):
                value = value.tolist()
            out[name] = value
        return out

    def __repr__(self):
        if not self.completed:
            return f"<Step {self.status}: {self.message}>"
        return (f"<Step completed: period {self.period:.8g}, P(x) = {_short(self.final_state)}"
                f"{', with dP/dx' if self.dP_dx is not None else ''}>")


class Bifurcation:
    """A bifurcation located on a branch.

    Attributes: type ("fold", "period_doubling", "neimark_sacker"), cycle_steps (int: the
    branch's), parameter (float), fixed_point (ndarray), period (float), step_periods
    (ndarray), multipliers (ndarray complex128: of the map on the section),
    max_abs_multiplier (float), stable (bool), feasibility (Feasibility or None);
    eigenvectors (ndarray (n, n-1) complex128: column i for multipliers[i]) and the
    measures as Gait's (step_length, speed, froude_number, cost_of_transport,
    gravity_cost_of_transport).
    """

    __slots__ = ("type", "cycle_steps", "parameter", "fixed_point", "period", "step_periods",
                 "multipliers", "eigenvectors", "max_abs_multiplier", "stable", "feasibility",
                 *_MEASURES, "_json")

    def __init__(self, j, cycle_steps):
        self._json = j
        self.type = j["type"]
        self.cycle_steps = cycle_steps
        self.parameter = float(j["parameter"])
        self.fixed_point = _array(j["fixed_point"])
        self.period = float(j["period"])
        self.step_periods = _array(j["step_periods"])
        self.multipliers = _complex(j["eigenvalues"])
        self.eigenvectors = _vectors(j["eigenvectors"])
        for name in _MEASURES:
            setattr(self, name, _number(j[name]))
        self.max_abs_multiplier = float(j["max_abs_eigenvalue"])
        self.stable = bool(j["stable"])
        self.feasibility = _feasibility(j["feasibility"])

    def to_dict(self):
        return copy.deepcopy(self._json)

    def __repr__(self):
        return (f"<Bifurcation {self.type} of the period-{self.cycle_steps} branch at "
                f"{self.parameter:.10g}: multipliers {_short(self.multipliers, 6)}>")


class Branch(_Result):
    """One branch of a continuation: arrays over its points, in the order computed.

    Attributes: cycle_steps (int: k of the period-k gaits), status ("reached_end",
    "left_range", "step_too_small", "max_points", "start_failed"), message (str), seconds;
    parameter (ndarray (N,)): the continued parameter's values; fixed_points (ndarray
    (N, n)); period (ndarray (N,): of the k steps); step_periods (ndarray (N, k));
    multipliers (ndarray (N, n-1), complex128: of the k-step map on the section, by
    modulus); eigenvectors (ndarray (N, n, n-1), complex128: [i, :, k] for
    multipliers[i, k]); max_abs_multiplier (ndarray (N,)); stable (ndarray (N,), bool);
    step_length, speed, froude_number, cost_of_transport, gravity_cost_of_transport
    (ndarray (N,) each, as Gait's); feasibility (list of Feasibility or None);
    bifurcations (list of Bifurcation). len() is N.
    """

    __slots__ = ("cycle_steps", "parameter", "fixed_points", "period", "step_periods",
                 "multipliers", "eigenvectors", "max_abs_multiplier", "stable", "feasibility",
                 "bifurcations", *_MEASURES)

    def __init__(self, j, state_dim):
        self._json = j
        self.cycle_steps = j["cycle_steps"]
        points = j["points"]
        self.parameter = _array([p["parameter"] for p in points])
        self.fixed_points = _array([p["fixed_point"] for p in points]).reshape(-1, state_dim)
        self.period = _array([p["period"] for p in points])
        self.step_periods = _array([p["step_periods"] for p in points]).reshape(
            -1, self.cycle_steps)
        self.multipliers = np.array([_complex(p["eigenvalues"]) for p in points],
                                    dtype=complex).reshape(-1, state_dim - 1)
        self.eigenvectors = np.array([_vectors(p["eigenvectors"]) for p in points],
                                     dtype=complex).reshape(-1, state_dim, state_dim - 1)
        for name in _MEASURES:
            setattr(self, name, _array([_number(p[name]) for p in points]))
        self.max_abs_multiplier = _array([p["max_abs_eigenvalue"] for p in points])
        self.stable = _array([p["stable"] for p in points], dtype=bool)
        self.feasibility = [_feasibility(p["feasibility"]) for p in points]
        self.bifurcations = [Bifurcation(b, self.cycle_steps) for b in j["bifurcations"]]

    status = property(lambda self: self._json["status"])
    message = property(lambda self: self._json["message"])
    seconds = property(lambda self: self._json["seconds"])

    def __len__(self):
        return len(self.parameter)

    def __repr__(self):
        if len(self) == 0:
            return f"<Branch period-{self.cycle_steps}: {self.status}: {self.message}>"
        bifs = "".join(f", {b.type} at {b.parameter:.8g}" for b in self.bifurcations)
        return (f"<Branch period-{self.cycle_steps}: {self.status}, {len(self)} points from "
                f"{self.parameter[0]:.6g} to {self.parameter[-1]:.6g}{bifs}>")


class Continuation(_Result):
    """A gait followed in one parameter by continue_(): its branches (the first is the
    starting branch; with cascade, each period-doubled branch follows the one it was born
    on) and their bifurcations.

    Attributes: param (str: the parameter's name), branches (list of Branch), bifurcations
    (list of Bifurcation: every branch's, in order), ok (bool: the first branch started),
    failure (str: "no gait: ..." when it did not, else ""), status and message (the first
    branch's), model, params (dict: the run's, the continued one at `start`), state_names.
    """

    __slots__ = ("param", "branches", "model", "params", "state_names", "ok", "failure")

    def __init__(self, d):
        j = d["json"]
        self._json = j
        self.ok = d["ok"]
        self.failure = d["failure"]
        self.param = j["parameter"]
        self.model = j["model"]
        self.params = dict(j["params"])
        self.state_names = tuple(j["state_names"])
        self.branches = [Branch(b, len(self.state_names)) for b in j["branches"]]

    @property
    def bifurcations(self):
        return [b for branch in self.branches for b in branch.bifurcations]

    @property
    def status(self):
        return self.branches[0].status if self.branches else "start_failed"

    @property
    def message(self):
        return self.branches[0].message if self.branches else self.failure

    def __repr__(self):
        if not self.ok:
            return f"<Continuation {self.model} in {self.param}: {self.failure}>"
        lines = [f"<Continuation {self.model} in {self.param}: {len(self.branches)} branch(es)"]
        lines += ["  " + repr(b) for b in self.branches]
        return "\n".join(lines) + ">"


class Basin(_Result):
    """Which starts of a grid walk into the gait: basin().

    The grid is (first axis) x (second axis); arrays have the shape (n2, n1), row i2 at the
    second axis' i2-th value, column i1 at the first's (so imshow(..., origin="lower")
    draws the first axis across). Point k of the CLI's CSV is [k // n1, k % n1].

    Attributes: names (tuple: the two coordinates), values (tuple of two ndarrays: each
    axis' values, like numpy.linspace); outcome (ndarray uint8): codes into outcome_names
    ("converged", "fell_forward", "fell_backward", "no_heel_strike", "walking",
    "off_section", "integration_failed"); steps (ndarray int32); distance (ndarray float64:
    max-norm distance to the fixed point after the last step, NaN off the section);
    converged (ndarray bool); fixed_point (ndarray), period, stable, max_abs_multiplier
    (the gait's); counts (dict: points per outcome), converged_fraction, seconds, threads.
    ok (bool): False when there is no gait to walk into (then `failure` says why and the
    arrays are None).
    """

    OUTCOMES = ("converged", "fell_forward", "fell_backward", "no_heel_strike", "walking",
                "off_section", "integration_failed")
    __slots__ = ("names", "values", "outcome", "steps", "distance", "outcome_names",
                 "fixed_point", "model", "params", "state_names", "ok", "failure")

    def __init__(self, d, problem=None):
        self.ok = d["ok"]
        self.failure = d["failure"]
        if not self.ok:  # no gait: nothing was walked
            self._json = {"model": problem.model, "params": problem.params,
                          "state_names": list(problem.state_names), "failure": self.failure}
            self.model, self.params = problem.model, problem.params
            self.state_names = problem.state_names
            for name in ("names", "values", "outcome", "steps", "distance", "fixed_point"):
                setattr(self, name, None)
            self.outcome_names = self.OUTCOMES
            return
        j = d["json"]
        self._json = j
        self.model = j["model"]
        self.params = dict(j["params"])
        self.state_names = tuple(j["state_names"])
        self.names = tuple(axis["name"] for axis in j["grid"])
        self.values = tuple(d["values"])
        self.outcome = d["outcome"]
        self.steps = d["steps"]
        self.distance = d["distance"]
        self.outcome_names = tuple(d["outcome_names"])
        self.fixed_point = _array(j["fixed_point"])

    period = property(lambda self: self._json["period"])
    stable = property(lambda self: self._json["stable"])
    max_abs_multiplier = property(lambda self: self._json["max_abs_multiplier"])
    counts = property(lambda self: dict(self._json["counts"]))
    converged_fraction = property(lambda self: self._json["converged_fraction"])
    seconds = property(lambda self: self._json["seconds"])
    threads = property(lambda self: self._json["threads"])
    converged = property(lambda self: self.outcome == 0)

    def __repr__(self):
        if not self.ok:
            return f"<Basin {self.model} ({_params_text(self.params)}): {self.failure}>"
        n2, n1 = self.outcome.shape
        return (f"<Basin {self.model} ({_params_text(self.params)}): {n1} x {n2} grid "
                f"({self.names[0]} x {self.names[1]}), converged "
                f"{100 * self.converged_fraction:.3g} % of the starts, "
                f"{self.seconds:.3g} s on {self.threads} thread(s)>")
