"""Bad input raises the documented exceptions with the CLI's message; no gait is a status.

InvalidInput is a ValueError. For problems, parameters and options the message is the
CLI's word for word (the library writes both); for an argument the CLI's, with the flag
written as the keyword ("--solver 'x'" -> "solver='x'"). Wrong types are TypeError.
SolverError (a RuntimeError) only with raise_on_failure=True.
"""

import json
import re

import numpy as np
import pytest

import gaitcycle as gc
from conftest import run_cli


def cli_error(*args):
    """The CLI's message for bad input: exit 2, "gaitcycle: error: MESSAGE"."""
    run = run_cli(*args, check=False)
    assert run.returncode == 2, run.stderr
    prefix = "gaitcycle: error: "
    assert run.error.startswith(prefix)
    return run.error[len(prefix):]


def test_invalid_input_is_a_value_error():
    assert issubclass(gc.InvalidInput, ValueError)
    assert issubclass(gc.SolverError, RuntimeError)
    assert gc.InvalidInput.__module__ == "gaitcycle"


def test_problem_file_errors_have_the_clis_message(tmp_path, simplest):
    missing = str(tmp_path / "missing.json")
    with pytest.raises(gc.InvalidInput) as e:
        gc.load_problem(missing)
    assert str(e.value) == cli_error("find", missing)

    cases = {
        "malformed.json": "{\"model\": \"simplest\",",
        "model.json": json.dumps({"model": "bipedal"}),
        "key.json": json.dumps({"model": "simplest", "integrator": {"abs_tol": 1e-10, "atol": 1}}),
        "range.json": json.dumps({"model": "simplest", "params": {"gamma": 2}}),
        "guess.json": json.dumps({"model": "simplest", "guess": {"state": [0.2, 0.4]}}),
        "type.json": json.dumps({"model": "simplest", "newton": {"max_iterations": "many"}}),
    }
    for name, text in cases.items():
        path = tmp_path / name
        path.write_text(text)
        with pytest.raises(ValueError) as e:
            gc.load_problem(str(path))
        assert str(e.value) == cli_error("find", path), name


def test_parameter_overrides_have_the_clis_message(simplest):
    for name, value in [("gamma", 2.0), ("beta", 0.5), ("gamma", float("nan"))]:
        with pytest.raises(gc.InvalidInput) as e:
            gc.load_problem(simplest, **{name: value})
        if value == value:  # the CLI's --set refuses a NaN itself, before the library
            assert str(e.value) == cli_error("find", simplest, "--set", f"{name}={value!r}")
    with pytest.raises(TypeError):
        gc.load_problem(simplest, gamma="steep")
    with pytest.raises(TypeError):
        gc.load_problem(42)


def test_dict_problems_are_checked_like_files():
    with pytest.raises(gc.InvalidInput, match="<dict>"):
        gc.load_problem({"model": "simplest", "params": {"gamma": 0.009}, "typo": 1})
    with pytest.raises(gc.InvalidInput, match="'params.gamma' is not a finite number"):
        gc.load_problem({"model": "simplest", "params": {"gamma": float("inf")}})
    p = gc.load_problem({"model": "simplest", "guess": {"state": np.array([0.2, 0.4, -0.2, -0.015])}})
    assert np.array_equal(p.guess_state, [0.2, 0.4, -0.2, -0.015])


# find's flags and the keywords the bindings take for them.
FIND_KEYWORDS = {"--warm-start": "warm_start", "--cycle-steps": "cycle_steps", "--solver": "solver",
                 "--segments": "segments", "--period": "period", "--state": "state", "--seed": "seed"}


def as_keywords(message):
    """The CLI's message with each flag written as the keyword: "--segments = 0: ..." ->
    "segments = 0: ..."."""
    for flag, keyword in FIND_KEYWORDS.items():
        message = message.replace(flag, keyword)
    return message


# The bindings check their arguments by the rules of the CLI's flags and run `find`'s own
# checks between them (src/cli/find_outcome.cpp): the same words, each flag as its keyword.
@pytest.mark.parametrize("flags, kwargs", [
    (["--solver", "bfgs"], {"solver": "bfgs"}),
    (["--segments", "0"], {"segments": 0}),
    (["--segments", "1001"], {"segments": 1001}),
    (["--cycle-steps", "65"], {"cycle_steps": 65}),
    (["--warm-start", "magic"], {"warm_start": "magic"}),
    (["--period", "-1"], {"period": -1.0}),
    (["--seed", "4294967296"], {"seed": 4294967296}),
    (["--solver", "newton", "--warm-start", "search"], {"solver": "newton", "warm_start": "search"}),
    (["--warm-start", "ivp", "--period", "3.9"], {"warm_start": "ivp", "period": 3.9}),
    (["--warm-start", "ivp", "--cycle-steps", "2"], {"warm_start": "ivp", "cycle_steps": 2}),
])
def test_argument_errors_have_the_clis_message(simplest, flags, kwargs):
    with pytest.raises(gc.InvalidInput) as e:
        gc.find(simplest, **kwargs)
    assert str(e.value) == as_keywords(cli_error("find", simplest, *flags))


def test_option_errors_have_the_clis_message(simplest, tmp_path):
    with open(simplest) as f:
        document = json.load(f)
    document["ipopt"] = {"no_such_option": 1}
    path = tmp_path / "ipopt.json"
    path.write_text(json.dumps(document))
    expected = cli_error("find", path)
    with pytest.raises(gc.InvalidInput) as e:
        gc.find(str(path))
    assert str(e.value) == expected
    # The same option given for one call names the same field.
    with pytest.raises(gc.InvalidInput, match="no_such_option"):
        gc.find(simplest, ipopt={"no_such_option": 1})


def test_state_errors(simplest):
    with pytest.raises(gc.InvalidInput, match="state has 3 components; model 'simplest' has state size 4"):
        gc.find(simplest, state=[0.2, 0.4, -0.2])
    with pytest.raises(gc.InvalidInput, match=r"state component 2 \(theta_st_dot\) = nan: must be finite"):
        gc.simulate(simplest, state=[0.2, 0.4, float("nan"), 0.0])
    with pytest.raises(gc.InvalidInput, match="1-d"):
        gc.simulate(simplest, state=np.zeros((2, 2)))
    with pytest.raises(gc.InvalidInput, match="'guess.state' is missing and no state was given"):
        gc.simulate({"model": "simplest"})


def test_integers_beyond_64_bits_are_invalid_input(simplest):
    with pytest.raises(gc.InvalidInput, match=r"seed = 1180591620717411303424: must be an integer of at most 64 bits"):
        gc.find(simplest, seed=2**70)
    with pytest.raises(gc.InvalidInput, match="steps = -"):
        gc.simulate(simplest, steps=-2**64)


def test_type_errors(simplest):
    with pytest.raises(TypeError, match="segments must be an integer"):
        gc.find(simplest, segments=2.5)
    with pytest.raises(TypeError, match="unexpected keyword argument 'tolerance'"):
        gc.find(simplest, tolerance=1e-3)
    with pytest.raises(TypeError, match="unknown section"):
        gc.load_problem(simplest).with_options(params={"gamma": 0.01})
    with pytest.raises(TypeError):
        gc.find(simplest, solver=1)


def test_combinations_the_cli_refuses(simplest):
    with pytest.raises(gc.InvalidInput, match="polishes its candidates with ipopt"):
        gc.find(simplest, solver="newton", warm_start="search")
    with pytest.raises(gc.InvalidInput, match="period goes with a guess"):
        gc.find(simplest, warm_start="ivp", period=3.9)
    with pytest.raises(gc.InvalidInput, match=r"period = -1: must be"):
        gc.find(simplest, period=-1)
    with pytest.raises(gc.InvalidInput, match="steps = 0: must be an integer in"):
        gc.simulate(simplest, steps=0)
    with pytest.raises(gc.InvalidInput, match='method = "secant": must be one of arclength or natural'):
        gc.continue_(simplest, "gamma", 0.009, 0.01, method="secant")
    with pytest.raises(gc.InvalidInput, match=r"give param, start and stop"):
        gc.continue_(simplest, "gamma")
    with pytest.raises(gc.InvalidInput, match="'slope' is not a parameter|slope"):
        gc.continue_(simplest, "slope", 0.009, 0.01)


def test_basin_argument_errors(simplest):
    good = ("theta_st_dot", -0.21, -0.19, 3)
    with pytest.raises(gc.InvalidInput, match="phi is fixed by the section"):
        gc.basin(simplest, [("phi", 0.3, 0.5, 3), good])
    with pytest.raises(gc.InvalidInput, match="'psi' is not a state of model 'simplest'"):
        gc.basin(simplest, [("psi", 0.3, 0.5, 3), good])
    with pytest.raises(gc.InvalidInput, match="exactly two"):
        gc.basin(simplest, [good])
    with pytest.raises(gc.InvalidInput, match="already the first axis"):
        gc.basin(simplest, [good, good])
    with pytest.raises(gc.InvalidInput, match="is a grid axis"):
        gc.basin(simplest, [("theta_st", 0.19, 0.21, 3), good], fix={"theta_st_dot": -0.2})
    with pytest.raises(gc.InvalidInput, match=r"tolerance = 1e-14: must be above .*: walks cannot settle"):
        gc.basin(simplest, [("theta_st", 0.19, 0.21, 3), good], tolerance=1e-14)
    with pytest.raises(gc.InvalidInput, match=r"threads = 0: must be an integer in \[1, 1024\]"):
        gc.basin(simplest, [("theta_st", 0.19, 0.21, 3), good], threads=0)


# basin's --steps, --tolerance and --threads and the keywords for them: the same rules, the
# same words (the grid is a list of tuples here, NAME=LO:HI:N strings there).
@pytest.mark.parametrize("flag, value, keyword", [
    ("--steps", "0", "steps"), ("--steps", "100001", "steps"), ("--tolerance", "-1", "tolerance"),
    ("--tolerance", "1e-14", "tolerance"), ("--threads", "0", "threads"), ("--threads", "1025", "threads"),
])
def test_basin_argument_errors_have_the_clis_message(simplest, tmp_path, flag, value, keyword):
    cli = cli_error("basin", simplest, "--grid", "theta_st=0.19:0.21:3", "--grid", "theta_st_dot=-0.21:-0.19:3",
                    flag, value, "--out", tmp_path / "b.csv")
    number = float(value) if keyword == "tolerance" else int(value)
    with pytest.raises(gc.InvalidInput) as e:
        gc.basin(simplest, [("theta_st", 0.19, 0.21, 3), ("theta_st_dot", -0.21, -0.19, 3)],
                 **{keyword: number})
    assert str(e.value) == cli.replace(flag, keyword)


# continue's flags and the keywords for them (--from and --to are start and stop).
CONTINUE_KEYWORDS = [("--param", "param"), ("--from", "start"), ("--to", "stop"),
                     ("--min-step", "min_step"), ("--max-step", "max_step"), ("--step", "step"),
                     ("--method", "method"), ("--cycle-steps", "cycle_steps"),
                     ("--cascade", "cascade"), ("--state", "state")]


@pytest.mark.parametrize("flags, kwargs", [
    (["--step", "0"], {"step": 0.0}),
    (["--min-step", "0.1", "--max-step", "0.01"], {"min_step": 0.1, "max_step": 0.01}),
    (["--step", "0.5", "--max-step", "0.01"], {"step": 0.5, "max_step": 0.01}),
    (["--method", "secant"], {"method": "secant"}),
    (["--cycle-steps", "4", "--cascade", "2"], {"cycle_steps": 4, "cascade": 2}),
    (["--cascade", "65"], {"cascade": 65}),
])
def test_continue_argument_errors_have_the_clis_message(simplest, flags, kwargs):
    cli = cli_error("continue", simplest, "--param", "gamma", "--from", "0.009", "--to", "0.01", *flags)
    with pytest.raises(gc.InvalidInput) as e:
        gc.continue_(simplest, "gamma", 0.009, 0.01, **kwargs)
    expected = cli
    for flag, keyword in CONTINUE_KEYWORDS:
        expected = re.sub(re.escape(flag) + r"(?![\w-])", keyword, expected)
    assert str(e.value) == expected


def test_simulate_steps_have_the_clis_message(simplest):
    for value in (0, 100001):
        with pytest.raises(gc.InvalidInput) as e:
            gc.simulate(simplest, steps=value)
        assert str(e.value) == cli_error("simulate", simplest, "--steps", str(value)).replace("--steps", "steps")


def test_no_gait_is_a_status_or_a_solver_error(simplest):
    falls = [0.5, 1.0, 0.5, 0.0]  # the guess's own step falls
    g = gc.find(simplest, solver="newton", state=falls)
    assert not g.converged and g.status == "guess_failed"
    assert g.fixed_point is None or g.fixed_point.shape == (4,)
    assert g.period is None and g.multipliers is None
    assert "no gait" in repr(g)
    run = run_cli("find", simplest, "--solver", "newton", "--state", "0.5,1.0,0.5,0.0", check=False)
    assert run.returncode == 1
    assert run.error == "gaitcycle find: " + g.failure
    assert g.to_dict()["failure"] == g.failure
    with pytest.raises(gc.SolverError) as e:
        gc.find(simplest, solver="newton", state=falls, raise_on_failure=True)
    assert str(e.value) == g.failure and e.value.result.status == "guess_failed"
    # Uphill there is no gait at all: the search says so.
    uphill = gc.load_problem(simplest, gamma=-0.01)
    s = gc.find_all(uphill)
    assert len(s) == 0 and s.failure.startswith("no gait: ")
    with pytest.raises(gc.SolverError):
        gc.find_all(uphill, raise_on_failure=True)
    b = gc.basin({"model": "simplest", "params": {"gamma": -0.01}},
                 [("theta_st", 0.19, 0.21, 3), ("theta_st_dot", -0.21, -0.19, 3)])
    assert not b.ok and b.failure.startswith("no gait: ") and b.outcome is None


def test_a_continuation_without_a_start_is_a_status(tmp_path):
    path = tmp_path / "uphill.json"
    path.write_text(json.dumps({"model": "simplest", "params": {"gamma": -0.01}}))
    c = gc.continue_(str(path), "gamma", -0.01, -0.02)
    assert not c.ok and c.status == "start_failed" and c.branches == []
    run = run_cli("continue", path, "--param", "gamma", "--from", "-0.01", "--to", "-0.02",
                  check=False)
    assert run.returncode == 1 and run.error == "gaitcycle continue: " + c.failure
    assert c.message == c.failure and c.failure in repr(c)
    with pytest.raises(gc.SolverError, match="no gait: "):
        gc.continue_(str(path), "gamma", -0.01, -0.02, raise_on_failure=True)


@pytest.mark.parametrize("kwargs", [{"solver": "bfgs"}, {"segments": 0}, {"cycle_steps": 65},
                                    {"warm_start": "magic"}])
def test_argument_errors_raise_invalid_input(simplest, kwargs):
    keyword = next(iter(kwargs))
    with pytest.raises(gc.InvalidInput, match=keyword):
        gc.find(simplest, **kwargs)


GUESS = [0.2, 0.4, -0.2, -0.016]


def deep_list(depth):
    value = [0.2]
    for _ in range(depth):
        value = [value]
    return value


# What a float conversion would change or drop is refused, naming the argument, in one
# line, with no numpy warning on the way (warnings are errors here).
@pytest.mark.filterwarnings("error")
@pytest.mark.parametrize("state, reason", [
    (np.array(GUESS) + 1e-3j, "got complex numbers (the imaginary part would be lost)"),
    (np.ma.masked_array(GUESS, [0, 1, 0, 0]), "not a masked array (its mask would be ignored"),
    (np.array([str(v) for v in GUESS]), "got strings"),
    ([str(v) for v in GUESS], "got strings"),
    ([True, False, True, False], "got bools"),
    ("0.2,0.4,-0.2,-0.016", "not a string"),
    (deep_list(100000), "state = <list nested too deep>: must be a 1-d sequence of numbers"),
    ([10**400, 0.4, -0.2, -0.016], "state[0] = 1000000"),
])
def test_states_that_are_not_real_numbers_are_invalid_input(simplest, state, reason):
    with pytest.raises(gc.InvalidInput) as e:
        gc.simulate(simplest, steps=1, state=state)
    message = str(e.value)
    assert message.startswith("state") and reason in message, message
    assert "\n" not in message and len(message) < 400


def test_numbers_no_float_holds_are_invalid_input(simplest):
    with pytest.raises(gc.InvalidInput, match=r"^period = 1000000\d*\.\.\.: must be a finite number"):
        gc.find(simplest, period=10**400)
    with pytest.raises(gc.InvalidInput, match=r"parameter gamma = 1000000\d*\.\.\.: must be a finite number"):
        gc.load_problem(simplest, gamma=10**400)
    with pytest.raises(gc.InvalidInput, match=r"<dict>: nested too deep for a problem"):
        gc.load_problem({"model": "simplest", "guess": {"state": deep_list(100000)}})


def test_arguments_of_the_wrong_kind_are_type_errors_naming_them(simplest):
    good = [("theta_st", 0.19, 0.21, 3), ("theta_st_dot", -0.21, -0.19, 3)]
    cases = [
        (lambda: gc.find(simplest, solver=None), "solver must be a str, got None"),
        # None would remove the section (Problem.with_options), not keep it as it is.
        (lambda: gc.simulate(simplest, steps=1, integrator=None),
         "simulate(): integrator = None: must be a dict of the problem file's 'integrator' fields"),
        (lambda: gc.basin(simplest, good, fix=[("phi_dot", 0.1)]),
         "fix = [('phi_dot', 0.1)]: must be a dict {NAME: VALUE}"),
    ]
    for call, message in cases:
        with pytest.raises(TypeError) as e:
            call()
        assert str(e.value) == message
