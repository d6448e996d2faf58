"""Python results equal the CLI's --json output, bit for bit, on the same questions.

Each test runs the built CLI and the bindings on the same problem and compares the whole
JSON object (to_dict()) with every wall-clock figure removed, then the numpy attributes
with the CLI's numbers (np.array_equal: the same doubles, not close ones). The CLI prints
doubles in shortest round-trip form, so json.loads gives back its exact values.
"""

import csv
import json

import numpy as np
import pytest

import gaitcycle as gc
from conftest import run_cli, without_timing


def complex_of(pairs):
    return np.array([complex(re, im) for re, im in pairs])


def assert_gait_matches(gait, cli):
    assert without_timing(gait.to_dict()) == without_timing(cli)
    assert np.array_equal(gait.fixed_point, np.array(cli["fixed_point"]))
    assert gait.period == cli["period"]
    assert np.array_equal(gait.multipliers, complex_of(cli["eigenvalues"]))
    assert np.array_equal(gait.section_multipliers, complex_of(cli["section_eigenvalues"]))
    assert gait.max_abs_multiplier == cli["max_abs_eigenvalue"]
    assert gait.stable == cli["stable"]
    assert gait.residual == cli["residual"]
    for name in ("step_length", "speed", "froude_number", "cost_of_transport",
                 "gravity_cost_of_transport"):
        assert getattr(gait, name) == cli[name]
    assert np.array_equal(gait.eigenvectors.T, np.array([complex_of(v) for v in cli["eigenvectors"]]))
    assert gait.solver == cli["solver"]["name"]
    assert gait.iterations == cli["solver"]["iterations"]
    if cli["feasibility"] is None:
        assert gait.feasibility is None
    else:
        assert gait.feasibility.min_normal_force == cli["feasibility"]["min_normal_force"]
        assert gait.feasibility.valid == cli["feasibility"]["valid"]


@pytest.mark.parametrize("solver", ["ipopt", "newton"])
def test_find_from_the_problems_guess(simplest, solver):
    cli = run_cli("find", simplest, "--solver", solver, "--json").json
    assert_gait_matches(gc.find(simplest, solver=solver), cli)


@pytest.mark.parametrize("name", ["compass_goswami.json", "table1_curved_long.json",
                                  "table1_flat_long.json", "kneed_hsu_chen.json"])
def test_find_on_other_walkers(problems, name):
    path = str(problems / name)
    cli = run_cli("find", path, "--json").json
    gait = gc.find(path)
    assert_gait_matches(gait, cli)
    assert gait.phase_durations is not None
    assert np.array_equal(gait.phase_durations, np.array(cli["phase_durations"]))


def test_find_with_overrides_state_and_period(simplest):
    state = [0.207, 0.414, -0.206, -0.0175]
    cli = run_cli("find", simplest, "--set", "gamma=0.01", "--state", ",".join(map(repr, state)),
                  "--period", "3.9", "--segments", "2", "--json").json
    p = gc.load_problem(simplest, gamma=0.01)
    assert_gait_matches(gc.find(p, state=np.array(state), period=3.9, segments=2), cli)
    # The same through with_params on the loaded problem.
    q = gc.load_problem(simplest).with_params(gamma=0.01)
    assert_gait_matches(gc.find(q, state=state, period=3.9, segments=2), cli)


def test_find_from_a_dict_equals_the_file(simplest):
    with open(simplest) as f:
        document = json.load(f)
    cli = run_cli("find", simplest, "--json").json
    gait = gc.find(document)
    expected = without_timing(cli)
    assert without_timing(gait.to_dict()) == expected


def test_find_by_search_and_by_the_ivp_route(simplest):
    cli = run_cli("find", simplest, "--warm-start", "search", "--seed", "3", "--json").json
    assert_gait_matches(gc.find(simplest, warm_start="search", seed=3), cli)
    cli = run_cli("find", simplest, "--warm-start", "ivp", "--json").json
    assert_gait_matches(gc.find(simplest, warm_start="ivp"), cli)


def test_find_a_period_two_gait(simplest):
    # Past the first period doubling (0.01509): the direct 2-step solve from the long
    # gait's guess lands on the period-one gait, so find takes the cascade route.
    cli = run_cli("find", simplest, "--set", "gamma=0.016", "--cycle-steps", "2", "--json").json
    gait = gc.find(gc.load_problem(simplest, gamma=0.016), cycle_steps=2)
    assert_gait_matches(gait, cli)
    assert gait.cycle_steps == 2
    assert gait.section_states.shape == (2, 4)
    assert np.array_equal(gait.step_periods, np.array(cli["step_periods"]))
    assert gait.note == cli.get("note")


def test_find_all_equals_find_all_json(simplest):
    cli = run_cli("find", simplest, "--all", "--json").json
    search = gc.find_all(simplest)
    assert without_timing(search.to_dict()) == without_timing(cli)
    assert len(search) == len(cli["gaits"]) == 2
    for gait, entry in zip(search, cli["gaits"]):
        assert np.array_equal(gait.fixed_point, np.array(entry["fixed_point"]))
        assert np.array_equal(gait.multipliers, complex_of(entry["eigenvalues"]))
    # find() without a guess reports the most stable of them.
    assert search.most_stable.period == max(g.period for g in search)


def test_simulate_equals_simulate_json_and_its_trajectory(simplest, tmp_path):
    out = tmp_path / "walk.json"
    cli = run_cli("simulate", simplest, "--steps", "4", "--json", "--out", out).json
    with open(out) as f:
        written = json.load(f)
    walk = gc.simulate(simplest, steps=4)
    assert walk.to_dict() == cli
    assert walk.to_dict(trajectory=True) == written
    rows = np.array(written["trajectory"]["rows"], dtype=float)
    assert np.array_equal(walk.time, rows[:, 0])
    assert np.array_equal(walk.step, rows[:, 1].astype(np.int32))
    assert np.array_equal(walk.phase, rows[:, 2].astype(np.int32))
    assert np.array_equal(walk.states, rows[:, 3:])
    assert [e.time for e in walk.events] == [e["time"] for e in cli["events"]]


def test_simulate_a_walker_whose_phases_have_their_own_coordinates(problems, tmp_path):
    # The kneed walker: 6 coordinates while the knee is free, 4 once it is locked; a phase
    # without a column leaves it NaN (null in the CLI's file).
    path = problems / "kneed_hsu_chen.json"
    out = tmp_path / "kneed.json"
    cli = run_cli("simulate", path, "--steps", "2", "--json", "--out", out).json
    with open(out) as f:
        written = json.load(f)
    walk = gc.simulate(path, steps=2)
    assert walk.to_dict() == cli
    assert walk.to_dict(trajectory=True) == written
    assert list(walk.state_names) == written["trajectory"]["columns"][3:]
    assert len(walk.state_names) > 4 and np.isnan(walk.states).any()


def test_simulate_a_fall_and_output_dt(simplest, tmp_path):
    state = "0.3,0.6,-0.1,0"
    out = tmp_path / "fall.json"
    cli = run_cli("simulate", simplest, "--state", state, "--json", "--out", out).json
    with open(out) as f:
        written = json.load(f)
    walk = gc.simulate(simplest, state=[0.3, 0.6, -0.1, 0.0])
    assert walk.fell and walk.status == cli["status"] != "completed"
    assert walk.to_dict(trajectory=True) == written
    # Sampling on the dense output: the problem's integrator.output_dt.
    with open(simplest) as f:
        document = json.load(f)
    document["integrator"] = {"output_dt": 0.05}
    path = tmp_path / "sampled.json"
    path.write_text(json.dumps(document))
    out = tmp_path / "sampled_walk.json"
    run_cli("simulate", path, "--steps", "2", "--out", out)
    with open(out) as f:
        written = json.load(f)
    walk = gc.simulate(simplest, steps=2, integrator={"output_dt": 0.05})
    assert np.array_equal(walk.time, np.array(written["trajectory"]["rows"])[:, 0])


def test_continue_equals_continue_json(simplest):
    cli = run_cli("continue", simplest, "--param", "gamma", "--from", "0.009", "--to", "0.016",
                  "--json").json
    c = gc.continue_(simplest, "gamma", 0.009, 0.016)
    assert without_timing(c.to_dict()) == without_timing(cli)
    branch, expected = c.branches[0], cli["branches"][0]
    assert np.array_equal(branch.parameter, np.array([p["parameter"] for p in expected["points"]]))
    assert np.array_equal(branch.fixed_points,
                          np.array([p["fixed_point"] for p in expected["points"]]))
    assert np.array_equal(branch.multipliers[:, 0],
                          complex_of([p["eigenvalues"][0] for p in expected["points"]]))
    assert [b.type for b in c.bifurcations] == ["period_doubling"]
    assert c.bifurcations[0].parameter == expected["bifurcations"][0]["parameter"]


def test_a_continuation_dumped_to_json_is_what_gaitcycle_plot_draws(simplest, tmp_path):
    c = gc.continue_(simplest, "gamma", 0.009, 0.012)
    path = tmp_path / "branch.json"
    path.write_text(json.dumps(c.to_dict(), allow_nan=False))
    run_cli("plot", "branch", path, "--out", tmp_path / "branch.png")
    assert (tmp_path / "branch.png").stat().st_size > 1000


def test_continue_a_cascade_from_the_file_section(problems):
    path = str(problems / "simplest_cascade.json")
    cli = run_cli("continue", path, "--to", "0.0178", "--json").json
    c = gc.continue_(path, stop=0.0178)
    assert without_timing(c.to_dict()) == without_timing(cli)
    assert [b.cycle_steps for b in c.branches] == [1, 2, 4]


def read_basin_csv(path):
    with open(path) as f:
        rows = [line for line in f if not line.startswith("#")]
    reader = csv.DictReader(rows)
    return list(reader)


def test_basin_equals_the_cli_csv_and_summary(simplest, tmp_path):
    out = tmp_path / "basin.csv"
    grid = [("theta_st", 0.18, 0.22, 12), ("theta_st_dot", -0.22, -0.18, 10)]
    cli = run_cli("basin", simplest, "--grid", "theta_st=0.18:0.22:12",
                  "--grid", "theta_st_dot=-0.22:-0.18:10", "--threads", "2", "--quiet",
                  "--json", "--out", out).json
    b = gc.basin(simplest, grid, threads=2)
    expected = without_timing(cli)
    expected["out"] = None
    assert without_timing(b.to_dict()) == expected
    rows = read_basin_csv(out)
    assert len(rows) == 120
    n1 = 12
    for k, row in enumerate(rows):
        i2, i1 = divmod(k, n1)
        assert b.values[0][i1] == float(row["theta_st"])
        assert b.values[1][i2] == float(row["theta_st_dot"])
        assert b.outcome_names[b.outcome[i2, i1]] == row["outcome"]
        assert b.steps[i2, i1] == int(row["steps"])
        d = float(row["distance"])
        assert b.distance[i2, i1] == d or (np.isnan(d) and np.isnan(b.distance[i2, i1]))
    assert b.counts["converged"] == int(b.converged.sum()) > 0
