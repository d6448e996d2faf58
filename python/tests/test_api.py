"""The documented Python surface: shapes, dtypes, attributes, reprs, to_dict, docstrings."""

import json
import pickle
import pydoc

import numpy as np
import pytest

import gaitcycle as gc

GARCIA_THETA = 0.20031090049483  # Garcia et al.'s long gait at slope 0.009 (README)


@pytest.fixture(scope="module")
def problem(simplest):
    return gc.load_problem(simplest)


@pytest.fixture(scope="module")
def gait(problem):
    return gc.find(problem)


def test_problem_attributes(problem, simplest):
    assert problem.model == "simplest"
    assert problem.source == simplest
    assert problem.params == {"gamma": 0.009} == problem.file_params
    assert problem.state_names == ("theta_st", "phi", "theta_st_dot", "phi_dot")
    assert problem.state_dim == 4
    assert problem.guess_state.dtype == np.float64 and problem.guess_state.shape == (4,)
    assert problem.guess_period == 3.9
    assert problem.continuation is None
    assert "simplest" in repr(problem) and "gamma=0.009" in repr(problem)
    # Immutable: with_params makes another problem, the guess keeps the file's parameters.
    q = problem.with_params(gamma=0.012)
    assert q.params == {"gamma": 0.012} and q.file_params == {"gamma": 0.009}
    assert q.overrides == {"gamma": 0.012} and problem.params == {"gamma": 0.009}
    again = gc.load_problem(q.to_dict(), **q.overrides)
    assert again.params == q.params and again.source == "<dict>"
    # A changed section: merged key by key, checked like a file.
    r = problem.with_options(integrator={"abs_tol": 1e-12})
    assert r.to_dict()["integrator"] == {"abs_tol": 1e-12}
    assert gc.load_problem(problem) is problem


def test_problems_and_results_pickle(problem, gait):
    q = pickle.loads(pickle.dumps(problem.with_params(gamma=0.01)))
    assert q.params == {"gamma": 0.01} and q.file_params == {"gamma": 0.009}
    assert q.source == problem.source and q.to_dict() == problem.to_dict()
    g = pickle.loads(pickle.dumps(gait))
    assert np.array_equal(g.fixed_point, gait.fixed_point) and g.to_dict() == gait.to_dict()


def test_gait_measures_and_eigenvectors(gait):
    # Point feet 2 sin(theta*) apart at heel strike; l = g = 1; passive on slope 0.009.
    # The step ends at P(x*), x* to the residual; 2 sin has slope <= 2.
    theta = gait.fixed_point[0]
    assert gait.step_length == pytest.approx(2 * np.sin(theta), abs=4 * gait.residual)
    assert gait.speed == pytest.approx(gait.step_length / gait.period, rel=1e-15)
    assert gait.froude_number == pytest.approx(gait.speed ** 2, rel=1e-15)
    assert gait.cost_of_transport == 0.0
    assert gait.gravity_cost_of_transport == pytest.approx(np.sin(0.009), abs=1e-8)
    # Columns are eigenvectors of dP_dx; the eigensolver's backward error is ~ n eps |J|.
    n = len(gait.fixed_point)
    assert gait.eigenvectors.shape == (n, n) and gait.eigenvectors.dtype == np.complex128
    tol = 100 * n * np.finfo(float).eps * max(1.0, np.linalg.norm(gait.dP_dx))
    for mu, v in zip(gait.multipliers, gait.eigenvectors.T):
        assert np.linalg.norm(gait.dP_dx @ v - mu * v) <= tol


def test_branch_measures_and_eigenvectors(simplest):
    branch = gc.continue_(simplest, "gamma", 0.009, 0.0095).branches[0]
    n = branch.fixed_points.shape[1]
    assert branch.eigenvectors.shape == (len(branch), n, n - 1)
    assert np.allclose(branch.gravity_cost_of_transport, np.sin(branch.parameter), atol=1e-8)
    assert np.allclose(branch.step_length, 2 * np.sin(branch.fixed_points[:, 0]), atol=1e-10)
    assert np.all(branch.cost_of_transport == 0.0)


def test_models_lists_the_builtin_walkers():
    models = gc.models()
    assert set(models) == {"simplest", "compass", "curved", "flat", "kneed"}
    assert models["flat"]["phase_names"] == ["heel", "toe"]
    gamma = models["simplest"]["params"][0]
    assert gamma["name"] == "gamma" and gamma["default"] == 0.009
    assert models["compass"]["section_dependent"] == ["phi"]


def test_gait_shapes_and_dtypes(gait):
    assert gait.converged and gait.status == "converged" and gait.failure == ""
    assert abs(gait.fixed_point[0] - GARCIA_THETA) < 1e-8
    assert gait.fixed_point.shape == (4,) and gait.fixed_point.dtype == np.float64
    assert isinstance(gait.period, float) and abs(gait.period - 3.8824637525) < 1e-9
    assert gait.multipliers.shape == (4,) and gait.multipliers.dtype == np.complex128
    assert gait.section_multipliers.shape == (3,)
    assert gait.section_multipliers.dtype == np.complex128
    assert np.all(np.diff(np.abs(gait.multipliers)) <= 0)  # by decreasing modulus
    assert gait.max_abs_multiplier == pytest.approx(0.589113, abs=1e-6)
    assert gait.stable is True
    assert gait.dP_dx.shape == (4, 4) and gait.dP_dx.dtype == np.float64
    assert np.allclose(np.sort_complex(np.linalg.eigvals(gait.dP_dx)),
                       np.sort_complex(gait.multipliers), atol=1e-9)
    assert gait.phase_durations.shape == (1,) and gait.phase_durations[0] == gait.period
    assert gait.solver == "ipopt" and gait.iterations > 0 and gait.seconds > 0
    assert gait.solver_info["segments"] == 4
    assert gait.warm_start["origin"] == "guess.state"
    assert gait.cycle_steps == 1 and gait.section_states is None
    assert gait.feasibility.valid and gait.feasibility.min_normal_force > 0
    assert "stable period-one gait" in repr(gait) and "Feasibility valid" in repr(gait.feasibility)
    d = gait.to_dict()
    json.dumps(d, allow_nan=False)  # JSON-ready
    d["period"] = 0
    assert gait.to_dict()["period"] == gait.period  # a copy


def test_newton_gait_has_no_phase_durations(problem):
    g = gc.find(problem, solver="newton")
    assert g.solver == "newton" and g.phase_durations is None
    assert "segments" not in g.solver_info


def test_walk_shapes_and_dtypes(problem, gait):
    w = gc.simulate(problem, steps=3, state=gait.fixed_point)
    n = len(w.time)
    # A sample at every integrator step: DOP853 takes about 15 for a step of this walker.
    assert n > 3 * 10 and w.time.shape == (n,) and w.time.dtype == np.float64
    assert w.states.shape == (n, 4) and w.states.dtype == np.float64
    assert w.step.shape == (n,) and w.step.dtype == np.int32
    assert w.phase.dtype == np.int32 and set(w.step.tolist()) == {0, 1, 2}
    assert w.state_names == problem.state_names
    assert np.all(np.diff(w.time) >= 0) and w.time[0] == 0
    assert w.completed and not w.fell and w.status == "completed" and w.steps_completed == 3
    assert len(w.events) == 3 and w.event_times.shape == (3,)
    assert w.events[0].x_minus.shape == (4,)
    assert np.allclose(w.final_state, gait.fixed_point, atol=1e-9)
    assert w.step_periods.shape == (3,)
    assert np.allclose(w.step_periods, gait.period, atol=1e-9)
    assert "3 steps" in repr(w)
    json.dumps(w.to_dict(trajectory=True), allow_nan=False)


@pytest.mark.parametrize("name", ["simplest.json", "compass_goswami.json",
                                  "table1_curved_long.json", "table1_flat_long.json",
                                  "kneed_hsu_chen.json"])
def test_every_builtin_walker_works(problems, name):
    p = gc.load_problem(problems / name)
    g = gc.find(p)
    assert g.converged and g.stable and g.fixed_point.shape == (4,)
    w = gc.simulate(p, steps=2, state=g.fixed_point)
    assert w.completed and np.allclose(w.final_state, g.fixed_point, atol=1e-8)
    phases = len(gc.models()[p.model]["phase_names"])
    assert sorted(set(w.phase.tolist())) == list(range(phases))
    assert len(w.events) == 2 * phases
    c = gc.continue_(p, "gamma", p.params["gamma"], p.params["gamma"] * 1.05)
    assert c.ok and c.branches[0].parameter[-1] == p.params["gamma"] * 1.05


def test_a_fall_is_a_result(problem):
    w = gc.simulate(problem, state=[0.3, 0.6, -0.1, 0.0])
    assert w.fell and not w.completed and w.status.startswith("fell")
    assert w.steps_completed < 10 and w.message
    assert w.status in repr(w)


def test_simulate_step_with_jacobians(problem, gait):
    s = gc.simulate_step(problem, gait.fixed_point, sensitivity="parameters")
    assert s.completed and s.dP_dx.shape == (4, 4) and s.dP_dp.shape == (4, 1)
    assert s.dT_dx.shape == (4,) and s.dT_dp.shape == (1,)
    assert s.section_basis.shape == (4, 3)
    assert np.allclose(s.final_state, gait.fixed_point, atol=1e-9)
    assert np.allclose(s.dP_dx, gait.dP_dx, atol=1e-9)
    assert s.period == pytest.approx(gait.period, abs=1e-9)
    plain = gc.simulate_step(problem, gait.fixed_point, sensitivity="none")
    # (Without the variational equations the step sizes differ: equal to integration error.)
    assert plain.dP_dx is None and np.allclose(plain.final_state, s.final_state, atol=1e-9)
    json.dumps(s.to_dict())


def test_continuation_arrays(simplest):
    c = gc.continue_(simplest, "gamma", 0.009, 0.016)
    assert c.ok and c.failure == "" and c.param == "gamma" and c.status == "reached_end"
    b = c.branches[0]
    n = len(b)
    assert n > 10
    assert b.parameter.shape == (n,) and b.parameter.dtype == np.float64
    assert b.parameter[0] == 0.009 and b.parameter[-1] == 0.016
    assert b.fixed_points.shape == (n, 4)
    assert b.period.shape == (n,) and b.step_periods.shape == (n, 1)
    assert b.multipliers.shape == (n, 3) and b.multipliers.dtype == np.complex128
    assert b.max_abs_multiplier.shape == (n,)
    assert b.stable.dtype == np.bool_ and b.stable[0] and not b.stable[-1]
    assert len(b.feasibility) == n
    (pd,) = c.bifurcations
    assert pd.type == "period_doubling" and pd.cycle_steps == 1
    assert pd.parameter == pytest.approx(0.0150884380, abs=1e-8)
    assert np.min(np.abs(pd.multipliers + 1)) < 1e-6
    assert "period_doubling" in repr(c)
    json.dumps(c.to_dict(), allow_nan=False)


def test_basin_arrays(problem):
    b = gc.basin(problem, {"theta_st": (0.19, 0.21, 6), "theta_st_dot": (-0.21, -0.19, 5)},
                 threads=1)
    assert b.ok and b.names == ("theta_st", "theta_st_dot")
    assert b.values[0].shape == (6,) and b.values[1].shape == (5,)
    assert np.array_equal(b.values[0], np.linspace(0.19, 0.21, 6))
    assert b.outcome.shape == (5, 6) and b.outcome.dtype == np.uint8
    assert b.steps.shape == (5, 6) and b.steps.dtype == np.int32
    assert b.distance.shape == (5, 6) and b.distance.dtype == np.float64
    assert b.converged.dtype == np.bool_
    assert b.outcome_names == gc.Basin.OUTCOMES
    assert sum(b.counts.values()) == 30 and b.counts["converged"] == b.converged.sum()
    assert b.stable and b.threads == 1
    assert np.array_equal(b.fixed_point, gc.find(problem).fixed_point)
    assert "6 x 5 grid" in repr(b)
    # fix= sets another free coordinate; the fixed point fills the rest.
    f = gc.basin(problem, [("theta_st", 0.19, 0.21, 3), ("theta_st_dot", -0.21, -0.19, 2)],
                 fix={"phi_dot": -0.02}, steps=5, threads=1)
    assert f.to_dict()["fixed"] == {"phi_dot": -0.02} and f.to_dict()["steps"] == 5


def test_find_all_statistics(simplest):
    s = gc.find_all(simplest, seed=2)
    # Garcia et al. 1998's short and long gaits at slope 0.009 among them, by period (their
    # code's theta* to about 1e-10: shared/reference/literature.md); seed 2 also finds an
    # unstable one whose swing leg swings twice.
    periods = [g.period for g in s]
    assert periods == sorted(periods)
    for theta in (0.19393736960624, 0.20031090049483):
        assert any(abs(g.fixed_point[0] - theta) < 1e-8 for g in s), theta
    assert s.statistics["seed"] == 2 and s.statistics["algorithm"] == "multistart-bobyqa"
    assert s.failure == "" and s.most_stable.stable
    assert all(g.dP_dx.shape == (4, 4) for g in s)
    assert f"{len(s)} period-one gait(s)" in repr(s)


def test_help_is_useful():
    for f in (gc.load_problem, gc.find, gc.find_all, gc.simulate, gc.simulate_step,
              gc.continue_, gc.basin):
        text = pydoc.render_doc(f, renderer=pydoc.plaintext)
        assert "Returns" in text or "Returns:" in text, f
    text = pydoc.render_doc(gc.find, renderer=pydoc.plaintext)
    for word in ("solver", "state", "period", "raise_on_failure", "SolverError", "InvalidInput"):
        assert word in text
    assert "fixed_point" in gc.Gait.__doc__ and "multipliers" in gc.Gait.__doc__
    assert gc.__version__ == "0.1.0"
