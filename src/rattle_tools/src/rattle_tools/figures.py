"""PNG figures of a run (matplotlib from Debian, headless Agg backend)."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from rattle_tools import bag_data, paper_figures, scene  # noqa: E402

_AXES = "xyz"


def _plan_view(ax, data, scenario, i, j):
    scene.draw_bounds_and_obstacles(ax, data, scenario, i, j, bounds_label="bounds (robot centre)")
    if len(data.position):
        ax.plot(data.position[:, i], data.position[:, j], color="tab:blue", lw=1.5, label="truth path")
    s, g = scenario["start"]["position"], scenario["goal"]["position"]
    ax.plot(s[i], s[j], "go", label="start")
    ax.plot(g[i], g[j], "k*", ms=12, label="goal")
    ax.add_patch(plt.Circle((g[i], g[j]), scenario["goal"]["tolerance"], fill=False, color="k"))
    ax.set_xlabel(_AXES[i] + " [m]")
    ax.set_ylabel(_AXES[j] + " [m]")
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)


def trajectory(data, scenario, path):
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.5))
    _plan_view(axes[0], data, scenario, 0, 1)
    axes[0].set_title("top view (x-y)")
    _plan_view(axes[1], data, scenario, 0, 2)
    axes[1].set_title("side view (x-z)")
    axes[0].legend(loc="lower left", fontsize=7)
    fig.suptitle("%s: truth trajectory" % scenario["name"])
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _finish_stacked(fig, axes, path):
    """Grid and legend on every axis, then save and close."""
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def states(data, path):
    fig, axes = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    for k in range(3):
        if len(data.pose_t):
            axes[0].plot(data.pose_t, data.position[:, k], label=_AXES[k])
        if len(data.twist_t):
            axes[1].plot(data.twist_t, data.velocity[:, k], label="v" + _AXES[k])
            axes[2].plot(data.twist_t, data.omega[:, k], label="w" + _AXES[k])
    axes[0].set_ylabel("position [m]")
    axes[1].set_ylabel("velocity, world [m/s]")
    axes[2].set_ylabel("rate, body [rad/s]")
    axes[2].set_xlabel("sim time [s]")
    _finish_stacked(fig, axes, path)


def wrench(data, path):
    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for k in range(3):
        if len(data.wrench_t):
            axes[0].step(data.wrench_t, data.wrench[:, k], where="post", label="F" + _AXES[k] + " applied")
            axes[1].step(data.wrench_t, data.wrench[:, 3 + k], where="post", label="tau" + _AXES[k] + " applied")
        if len(data.command_t):
            axes[0].plot(data.command_t, data.command[:, k], ls=":", color="gray")
            axes[1].plot(data.command_t, data.command[:, 3 + k], ls=":", color="gray")
    axes[0].set_ylabel("force, body [N]")
    axes[1].set_ylabel("torque, body [N m]")
    axes[1].set_xlabel("sim time [s]  (dotted: commanded)")
    _finish_stacked(fig, axes, path)


def clearance(t, clear, path):
    fig, ax = plt.subplots(figsize=(9, 3.5))
    finite = np.isfinite(clear)
    ax.plot(t[finite], clear[finite])
    ax.axhline(0.0, color="tab:red", lw=1)
    ax.set_xlabel("sim time [s]")
    ax.set_ylabel("clearance [m]")
    ax.set_title("robot sphere to nearest obstacle (< 0 = collision)")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def estimates(data, truth, path):
    """Parameter estimates with 3-sigma bounds against the truth, and the times COVARWEIGHT switched each
    weight off (paper Fig. 6, top). `truth` is the final truth; a payload event changes it mid-run."""
    labels = [("mass", "m [kg]"), ("ixx", "Ixx [kg m^2]"), ("iyy", "Iyy [kg m^2]"), ("izz", "Izz [kg m^2]")]
    shutoff = bag_data.shutoff_times(data)
    fig, axes = plt.subplots(4, 1, figsize=(9, 9), sharex=True)
    for i, (key, label) in enumerate(labels):
        ax = axes[i]
        if len(data.estimate_t):
            est, sig = data.theta[:, i], data.sigma[:, i]
            ax.plot(data.estimate_t, est, color="tab:blue", label="estimate")
            ax.fill_between(data.estimate_t, est - 3 * sig, est + 3 * sig, color="tab:blue", alpha=0.2, label="3 sigma")
        ax.axhline(truth[key], color="k", ls="--", label="truth (final)")
        if shutoff[i] is not None:
            ax.axvline(shutoff[i], color="tab:green", ls=":", label="weight off at %.1f s" % shutoff[i])
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        if len(data.estimate_t):
            # Show the converged part: zoom to the truth +/- the larger of 20 % and the final 3 sigma.
            span = max(0.2 * truth[key], 3 * float(data.sigma[-1, i]))
            ax.set_ylim(truth[key] - 2 * span, truth[key] + 2 * span)
    for ax in axes:
        ax.legend(loc="upper right", fontsize=7)
    axes[-1].set_xlabel("sim time [s]")
    fig.suptitle("online parameter estimates (rattle/param_est)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_all(data, scenario, clear, out_dir, truth=None, timing_ms=None):
    """Writes every figure into out_dir and returns their file names (the paper's figures when the run
    has the planners' and the tube's messages). A figure that cannot be drawn is left out with a warning
    on stderr: the run's summary does not depend on it."""
    jobs = [
        ("trajectory.png", lambda p: trajectory(data, scenario, p)),
        ("states.png", lambda p: states(data, p)),
        ("wrench.png", lambda p: wrench(data, p)),
        ("clearance.png", lambda p: clearance(data.pose_t, clear, p)),
    ]
    if truth is not None and len(data.estimate_t):
        jobs.append(("estimates.png", lambda p: estimates(data, truth, p)))
    if data.local_plans:
        jobs.append(("information.png", lambda p: paper_figures.information(data, p)))
    if len(data.tube_t):
        jobs.append(("tube.png", lambda p: paper_figures.tube(data, p)))
    if data.global_paths:
        jobs.append(("plans.png", lambda p: paper_figures.plans(data, scenario, p)))
    if timing_ms:
        jobs.append(("timing.png", lambda p: paper_figures.timing(timing_ms, p)))
    names = []
    for name, draw in jobs:
        try:
            draw(os.path.join(out_dir, name))
            names.append(name)
        except Exception as e:  # noqa: BLE001 (a figure is not worth the run)
            plt.close("all")
            print(
                "rattle: warning: figure %s not written: %s: %s" % (name, type(e).__name__, str(e).strip()[:200]),
                file=sys.stderr,
            )
    return names
