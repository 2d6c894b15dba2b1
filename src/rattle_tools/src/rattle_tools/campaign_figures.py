"""A campaign's comparison figures: informative against non-informative information gained (paper Fig. 8)
and parameter estimates (Fig. 9), every seed of each mode, read from the runs' bags."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import rosbag  # noqa: E402

_PARAMS = (("mass", "m"), ("ixx", "Ixx"), ("iyy", "Iyy"), ("izz", "Izz"))
_COLORS = {"informative": "tab:blue", "non-informative": "tab:orange"}


def _estimate_series(folder):
    """(t, theta n x 4, sigma n x 4) of rattle/param_est: from the run's estimates.npz (report.py), or from
    its bag when the run predates that file."""
    saved = os.path.join(folder, "estimates.npz")
    if os.path.isfile(saved):
        with np.load(saved) as f:
            return f["t"], f["theta"].reshape(-1, 4), f["sigma"].reshape(-1, 4)
    bag_path = os.path.join(folder, "run.bag")
    if not os.path.isfile(bag_path):
        return np.zeros(0), np.zeros((0, 4)), np.zeros((0, 4))
    t, theta, sigma = [], [], []
    with rosbag.Bag(bag_path) as bag:
        topics = [name for name in bag.get_type_and_topic_info().topics if name.endswith("rattle/param_est")]
        for _, msg, _ in bag.read_messages(topics=topics):
            t.append(msg.header.stamp.to_sec())
            theta.append(list(msg.theta))
            sigma.append(list(msg.sigma))
    return np.asarray(t), np.asarray(theta).reshape(-1, 4), np.asarray(sigma).reshape(-1, 4)


def _series(runs):
    out = []
    for r in runs:
        if r["summary"] is None:
            continue
        t, theta, sigma = _estimate_series(r["folder"])
        if len(t):
            out.append((r, t, theta, sigma))
    return out


def _every_run(series, path, value, ylabel, legend_loc, title):
    """Per parameter, value(run, t, theta, sigma, i) of every run on a log scale, coloured by mode."""
    fig, axes = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
    for i, (_, label) in enumerate(_PARAMS):
        ax = axes[i]
        for mode, color in _COLORS.items():
            first = True
            for r, t, theta, sigma in series:
                if r["mode"] != mode:
                    continue
                ax.semilogy(t, value(r, theta, sigma, i), color=color, lw=0.8, alpha=0.6, label=mode if first else None)
                first = False
        ax.set_ylabel(ylabel % label)
        ax.grid(alpha=0.3, which="both")
        ax.legend(loc=legend_loc, fontsize=8)
    axes[-1].set_xlabel("sim time [s]")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _information(series, path):
    _every_run(
        series,
        path,
        lambda r, theta, sigma, i: 1.0 / np.maximum(sigma[:, i], 1e-300) ** 2,
        "1/sigma_%s^2",
        "lower right",
        "information on each parameter, informative vs non-informative, every seed (paper Fig. 8)",
    )


def _relative_error_pct(r, theta, sigma, i):
    truth = r["summary"]["truth"][_PARAMS[i][0]]
    return np.maximum(np.abs(theta[:, i] - truth) / truth, 1e-7) * 100.0


def _estimates(series, path):
    _every_run(
        series,
        path,
        _relative_error_pct,
        "|%s error| [%%]",
        "upper right",
        "estimate error against the truth, informative vs non-informative, every seed (paper Fig. 9)",
    )


def _final_sigma(result, path):
    fig, ax = plt.subplots(figsize=(8, 4))
    x = np.arange(len(_PARAMS))
    for offset, mode in ((-0.2, "informative"), (0.2, "non-informative")):
        values = [result["modes"][mode]["final_sigma"][key] or np.nan for key, _ in _PARAMS]
        ax.bar(x + offset, values, width=0.4, color=_COLORS[mode], label=mode)
    ax.set_xticks(x)
    ax.set_xticklabels([label for _, label in _PARAMS])
    ax.set_yscale("log")
    ax.set_ylabel("mean final sigma [kg, kg m^2]")
    ax.grid(alpha=0.3, axis="y", which="both")
    ax.legend(fontsize=8)
    ax.set_title("final uncertainty, mean over %d seeds" % len(result["seeds"]))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_all(runs, result, out_dir):
    """Writes the comparison figures into out_dir and returns their file names."""
    series = _series(runs)
    names = []
    if series:
        _information(series, os.path.join(out_dir, "campaign_information.png"))
        _estimates(series, os.path.join(out_dir, "campaign_estimates.png"))
        names += ["campaign_information.png", "campaign_estimates.png"]
    _final_sigma(result, os.path.join(out_dir, "campaign_sigma.png"))
    names.append("campaign_sigma.png")
    return names
