#!/usr/bin/env python3
"""The simplest walker from Python, with matplotlib (Agg backend: PNG files, no display).

  fig8_gait.png           the paper's Fig. 8: the stable gait at slope 0.009 over three
                          steps (a: the angles against time, heel strikes as dashed jumps)
                          and its limit cycle (b: each angle against its rate, closed by the
                          impact's jump; the fixed point marked)
  bifurcation_diagram.png the period-doubling cascade in the slope (problems/
                          simplest_cascade.json): the step angle theta_st*, every step's
                          period (the forks) and the largest multiplier; stable solid,
                          unstable dashed, period doublings marked

From the repository's top, after scripts/build (Debian's python3 has the numpy and
matplotlib that scripts/setup-deps installs):

    PYTHONPATH=build/python /usr/bin/python3 examples/python/simplest_walker_figures.py --out figures
"""

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import gaitcycle as gc  # noqa: E402

# Okabe-Ito colours, as the CLI's pictures.
BLUE, ORANGE, GREEN, VERMILION, PURPLE = "#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7"
ANGLE = "rad"
RATE = r"rad/$\sqrt{l/g}$"
TIME = r"$t$ [$\sqrt{l/g}$]"


def fig8(problem, out):
    gait = gc.find(problem, raise_on_failure=True)
    # Sampled every 0.01 (about 390 points a step): smooth curves, not the integrator's steps.
    walk = gc.simulate(problem, steps=3, state=gait.fixed_point, integrator={"output_dt": 0.01})
    theta, phi = walk.states[:, 0], walk.states[:, 1]
    theta_dot, phi_dot = walk.states[:, 2], walk.states[:, 3]

    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 5), constrained_layout=True)
    for k in np.unique(walk.step):
        steps = walk.step == k
        first = k == 0
        left.plot(walk.time[steps], theta[steps], color=BLUE,
                  label=r"$\theta_{st}$ (stance leg)" if first else None)
        left.plot(walk.time[steps], phi[steps], color=ORANGE,
                  label=r"$\phi$ (swing leg to stance leg)" if first else None)
        right.plot(theta[steps], theta_dot[steps], color=BLUE,
                   label=r"$(\theta_{st}, \dot\theta_{st})$" if first else None)
        right.plot(phi[steps], phi_dot[steps], color=ORANGE,
                   label=r"$(\phi, \dot\phi)$" if first else None)
    for i, e in enumerate(walk.events):
        label = "heel strike" if i == 0 else None
        left.plot([e.time] * 2, [e.x_minus[0], e.x_plus[0]], "--", color=BLUE, lw=1, label=label)
        left.plot([e.time] * 2, [e.x_minus[1], e.x_plus[1]], "--", color=ORANGE, lw=1)
        right.plot([e.x_minus[0], e.x_plus[0]], [e.x_minus[2], e.x_plus[2]], "--", color=BLUE,
                   lw=1, label="impact" if i == 0 else None)
        right.plot([e.x_minus[1], e.x_plus[1]], [e.x_minus[3], e.x_plus[3]], "--", color=ORANGE, lw=1)
    x = gait.fixed_point
    right.plot([x[0], x[1]], [x[2], x[3]], "kx", ms=9, mew=2, label="fixed point (after heel strike)")

    params = ", ".join(f"{k} = {v:g}" for k, v in gait.params.items())
    left.set(title=f"(a) {gait.model} walker ({params}): three steps of its stable gait",
             xlabel=TIME, ylabel=f"angle [{ANGLE}]")
    right.set(title=f"(b) its limit cycle: period {gait.period:.6f}, "
                    f"max |multiplier| {gait.max_abs_multiplier:.4f}",
              xlabel=f"angle [{ANGLE}]", ylabel=f"rate [{RATE}]")
    for ax in (left, right):
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=9)
    path = out / "fig8_gait.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path, gait


def runs(mask):
    """(start, stop) slices of consecutive equal values of a boolean array, each run
    overlapping the next by one point so that the curve stays connected."""
    edges = np.flatnonzero(np.diff(mask.astype(int))) + 1
    bounds = np.concatenate(([0], edges, [len(mask)]))
    return [(a, min(b + 1, len(mask))) for a, b in zip(bounds[:-1], bounds[1:])]


def bifurcation_diagram(problem, out, stop=None):
    c = gc.continue_(problem, stop=stop, raise_on_failure=True)
    colours = [BLUE, ORANGE, GREEN, VERMILION, PURPLE]
    fig, (angle, periods, mult) = plt.subplots(3, 1, figsize=(10, 11), sharex=True,
                                               constrained_layout=True)
    for i, b in enumerate(c.branches):
        colour = colours[i % len(colours)]
        for start, end in runs(b.stable):
            style = "-" if b.stable[start] else "--"
            part = slice(start, end)
            label = f"period {b.cycle_steps}" if start == 0 else None
            angle.plot(b.parameter[part], b.fixed_points[part, 0], style, color=colour, label=label)
            for k in range(b.cycle_steps):
                periods.plot(b.parameter[part], b.step_periods[part, k], style, color=colour,
                             label=label if k == 0 else None)
            mult.semilogy(b.parameter[part], b.max_abs_multiplier[part], style, color=colour,
                          label=label)
    labelled = -np.inf
    for bif in c.bifurcations:
        kind = {"period_doubling": "PD", "fold": "LP", "neimark_sacker": "NS"}[bif.type]
        angle.plot(bif.parameter, bif.fixed_point[0], "ko", mfc="none", ms=7)
        mult.plot(bif.parameter, bif.max_abs_multiplier, "ko", mfc="none", ms=7)
        if bif.parameter - labelled > 3e-4:  # the cascade's last doublings crowd together
            angle.annotate(f"{kind} {bif.cycle_steps}->{2 * bif.cycle_steps}"
                           if kind == "PD" else kind, (bif.parameter, bif.fixed_point[0]),
                           textcoords="offset points", xytext=(-20, 8), fontsize=8)
            labelled = bif.parameter
    mult.axhline(1.0, color="grey", lw=0.8)
    param = c.param
    angle.set(title=f"{c.model} walker: the period-doubling cascade in {param} "
                    "(stable solid, unstable dashed, PD: period doubling)",
              ylabel=r"$\theta_{st}^*$ [" + ANGLE + "]")
    periods.set(ylabel=r"step periods [$\sqrt{l/g}$]")
    mult.set(ylabel="max |multiplier|", xlabel=f"{param} (slope) [rad]")
    for ax in (angle, periods, mult):
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=9)
    path = out / "bifurcation_diagram.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path, c


def main():
    here = Path(__file__).resolve().parents[2] / "problems"
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--problems", type=Path, default=here, help="the problems/ folder")
    parser.add_argument("--out", type=Path, default=Path("figures"), help="folder for the PNGs")
    parser.add_argument("--stop", type=float, default=None,
                        help="last slope of the cascade (default: the file's, 0.0186)")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)

    path, gait = fig8(gc.load_problem(args.problems / "simplest.json"), args.out)
    print(f"{path}: period {gait.period:.10f}, fixed point {np.round(gait.fixed_point, 10)}")
    path, c = bifurcation_diagram(gc.load_problem(args.problems / "simplest_cascade.json"),
                                  args.out, args.stop)
    doublings = ", ".join(f"{b.parameter:.10f}" for b in c.bifurcations
                          if b.type == "period_doubling")
    print(f"{path}: {len(c.branches)} branches, period doublings at {c.param} = {doublings}")
    for path in (args.out / "fig8_gait.png", args.out / "bifurcation_diagram.png"):
        assert path.stat().st_size > 10000 and path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", path


if __name__ == "__main__":
    main()
