"""The scene under a plotted path: the bounds on the robot's centre and every obstacle that appeared."""
from matplotlib.patches import Ellipse, Rectangle


def draw_bounds_and_obstacles(ax, data, scenario, i, j, bounds_label=None, show_times=False):
    """Bounds (dashed) and each obstacle's cross-section in the (i, j) axes plane, once per name,
    labelled with its name (and the time it appeared, with show_times)."""
    lo, hi = scenario["bounds"]["min"], scenario["bounds"]["max"]
    ax.add_patch(
        Rectangle((lo[i], lo[j]), hi[i] - lo[i], hi[j] - lo[j], fill=False, ls="--", color="gray", label=bounds_label)
    )
    seen = set()
    for t, obstacles in data.obstacle_sets or [(0.0, scenario["obstacles"])]:
        for o in obstacles:
            if o["name"] in seen:
                continue
            seen.add(o["name"])
            ax.add_patch(
                Ellipse(
                    (o["center"][i], o["center"][j]),
                    2 * o["semi_axes"][i],
                    2 * o["semi_axes"][j],
                    color="tab:red",
                    alpha=0.35,
                )
            )
            text = "%s (t = %.0f s)" % (o["name"], t) if show_times else o["name"]
            ax.annotate(text, (o["center"][i], o["center"][j]), ha="center", fontsize=8)
