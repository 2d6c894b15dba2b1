"""The RATTLE paper's figures for one run (section IV): Fisher information against the weights Gamma
(Fig. 6 bottom), the tube's invariant set against sigma_m (Fig. 7), global and local plans with the
replans (Fig. 10), compute times against periods (Fig. 11)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from rattle_tools import bag_data, scene  # noqa: E402

PARAM_LABELS = ("m", "Ixx", "Iyy", "Izz")


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def information(data, path):
    """Per parameter: the FIM diagonal of each local plan (log scale) and the weight Gamma it used."""
    plans = [p for p in data.local_plans if len(p[5]) == 4 and len(p[6]) == 4]
    shutoff = bag_data.shutoff_times(data)
    fig, axes = plt.subplots(4, 1, figsize=(9, 9), sharex=True)
    for i, ax in enumerate(axes):
        if plans:
            t = np.array([p[0] for p in plans])
            fim = np.array([max(p[5][i], 1e-12) for p in plans])
            ax.semilogy(t, fim, "o-", color="tab:blue", ms=3, label="plan FIM diagonal")
        ax.set_ylabel("F_%s" % PARAM_LABELS[i], color="tab:blue")
        twin = ax.twinx()
        if len(data.weights_t):
            twin.step(data.weights_t, data.gamma[:, i], where="post", color="tab:orange", label="Gamma")
        elif plans:
            twin.step(t, [p[6][i] for p in plans], where="post", color="tab:orange", label="Gamma")
        twin.set_ylabel("Gamma_%s" % PARAM_LABELS[i], color="tab:orange")
        if shutoff[i] is not None:
            ax.axvline(shutoff[i], color="k", ls=":", label="shut-off %.1f s" % shutoff[i])
        ax.grid(alpha=0.3)
        ax.legend(loc="upper left", fontsize=7)
    axes[-1].set_xlabel("sim time [s] (plan start)")
    fig.suptitle("information of each local plan against the weights (paper Fig. 6, bottom)")
    _save(fig, path)


def tube(data, path):
    """The invariant set Z (position and velocity bound) against sigma_m, and both over time."""
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    if len(data.tube_t):
        z = data.tube_z_max
        ok = data.tube_sigma_mass > 0
        sc = axes[0].scatter(data.tube_sigma_mass[ok], z[ok, 0], c=data.tube_t[ok], cmap="viridis", s=12)
        fig.colorbar(sc, ax=axes[0], label="sim time [s]")
        axes[0].set_xscale("log")
        axes[0].set_yscale("log")
        axes[1].semilogy(data.tube_t, z[:, 0], label="Z position bound [m]")
        axes[1].semilogy(data.tube_t, z[:, 1], label="Z velocity bound [m/s]")
        axes[1].semilogy(data.tube_t, data.tube_sigma_mass, color="gray", ls="--", label="sigma_m [kg]")
        axes[1].legend(fontsize=8)
    axes[0].set_xlabel("sigma_m [kg]")
    axes[0].set_ylabel("Z position bound [m]")
    axes[0].set_title("invariant set against mass uncertainty")
    axes[1].set_xlabel("sim time [s]")
    axes[1].set_title("tube over the run")
    for ax in axes:
        ax.grid(alpha=0.3, which="both")
    fig.suptitle("robust tube MPC: Z shrinks as the mass is learned (paper Fig. 7)")
    _save(fig, path)


def plans(data, scenario, path):
    """Top view: every global plan (the replans), the local plans and the flown path."""
    fig, ax = plt.subplots(figsize=(7, 8))
    scene.draw_bounds_and_obstacles(ax, data, scenario, 0, 1, show_times=True)
    colors = plt.cm.plasma(np.linspace(0.0, 0.8, max(1, len(data.global_paths))))
    for k, (t, plan_id, xyz) in enumerate(data.global_paths):
        if len(xyz):
            ax.plot(
                xyz[:, 0], xyz[:, 1], "--", color=colors[k], lw=1.5, label="global plan %d (t = %.1f s)" % (plan_id, t)
            )
            ax.plot(xyz[0, 0], xyz[0, 1], "o", color=colors[k], ms=5)
    for k, (_, _, xyz) in enumerate(data.local_paths):
        if len(xyz):
            ax.plot(xyz[:, 0], xyz[:, 1], color="tab:green", lw=0.8, alpha=0.7, label="local plans" if k == 0 else None)
    if len(data.position):
        ax.plot(data.position[:, 0], data.position[:, 1], color="tab:blue", lw=1.2, label="flown (truth)")
    g = scenario["goal"]["position"]
    ax.plot(g[0], g[1], "k*", ms=12, label="goal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower left", fontsize=7)
    ax.set_title("global plans (dashed; a new one per replan) and local plans (paper Fig. 10)")
    _save(fig, path)


def timing(timing_ms, path):
    """Compute time per component (p50, p95, max) against its period, log scale."""
    names = [n for n in ("estimator", "controller", "mrpi", "local_planner", "global_planner") if timing_ms.get(n)]
    fig, ax = plt.subplots(figsize=(9, 4.5))
    x = np.arange(len(names))
    for offset, key, color in ((-0.2, "p50", "tab:blue"), (0.0, "p95", "tab:orange"), (0.2, "max", "tab:red")):
        ax.bar(x + offset, [max(timing_ms[n][key], 1e-4) for n in names], width=0.2, color=color, label=key)
    for k, n in enumerate(names):
        period = timing_ms[n].get("period")
        if period:
            ax.hlines(period, k - 0.35, k + 0.35, color="k", lw=2, label="period" if k == 0 else None)
            ax.annotate(
                "%d missed" % timing_ms[n].get("missed", 0),
                (k, period),
                textcoords="offset points",
                xytext=(0, 4),
                ha="center",
                fontsize=8,
            )
    ax.set_xticks(x)
    ax.set_xticklabels(["%s\n(n = %d)" % (n, timing_ms[n]["n"]) for n in names], fontsize=8)
    ax.set_yscale("log")
    ax.set_ylabel("wall-clock compute time [ms]")
    ax.grid(alpha=0.3, axis="y", which="both")
    ax.legend(fontsize=8, loc="upper left")
    ax.set_title("compute time per component against its period (paper Fig. 11)")
    _save(fig, path)
