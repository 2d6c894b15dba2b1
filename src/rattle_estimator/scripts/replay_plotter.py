#!/usr/bin/python3
"""Plays a recorded bag through the estimator (launch/replay.launch) and collects rattle/param_est: it
subscribes first, waits until the estimator publishes to it, then starts `rosbag play` itself (waiting for
the inverse FAM's and the estimator's subscriptions), so no estimate is lost to a slow start. Once the
estimate with the stamp of the last one recorded in the bag has come (or nothing has come for
~idle_timeout wall seconds) it writes into ~out and shuts the launch down: replay_estimate.json (the final
estimate, and the replayed estimate at the stamp of the last one recorded in the bag, with their largest
relative difference, and the recorded stamps with no replayed estimate) and replay_estimates.png
(replayed estimates with 3-sigma bounds over the recorded ones)."""
import json
import os
import subprocess
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import rosbag  # noqa: E402
import rospy  # noqa: E402
from rattle_msgs.msg import ParamEstimate  # noqa: E402

NAMES = ("mass", "ixx", "iyy", "izz")
LABELS = ("m [kg]", "Ixx [kg m^2]", "Iyy [kg m^2]", "Izz [kg m^2]")


def recorded_estimates(bag_path):
    """[(stamp, theta, sigma)] of rattle/param_est recorded in the bag (any namespace)."""
    out = []
    with rosbag.Bag(bag_path) as bag:
        topics = [t for t in bag.get_type_and_topic_info().topics if t.endswith("rattle/param_est")]
        for _, msg, _ in bag.read_messages(topics=topics):
            out.append((msg.header.stamp.to_sec(), list(msg.theta), list(msg.sigma)))
    return out


class ReplayPlotter:
    def __init__(self):
        self.out = rospy.get_param("~out")
        self.bag = rospy.get_param("~bag")
        self.idle_timeout = rospy.get_param("~idle_timeout", 10.0)
        self.series = []
        self.last_arrival = None
        self.written = False
        self.play = None
        # Subscribed before anything else (reading the bag below takes seconds on a busy machine).
        self.sub = rospy.Subscriber("rattle/param_est", ParamEstimate, self.on_estimate, queue_size=100000)
        self.recorded = recorded_estimates(self.bag)
        self.final_stamp = self.recorded[-1][0] if self.recorded else None

    def start_playback(self, rate, topics, connect_timeout):
        """rosbag play of `topics` once the estimator publishes to this node; it waits for a subscriber on
        each topic (the inverse FAM's, the estimator's) before it publishes."""
        deadline = time.monotonic() + connect_timeout
        while self.sub.get_num_connections() == 0:
            if rospy.is_shutdown():
                return False
            if time.monotonic() > deadline:
                rospy.logfatal(
                    "replay_plotter: no estimator publishes rattle/param_est after %.0f s; not playing %s",
                    connect_timeout,
                    self.bag,
                )
                return False
            time.sleep(0.05)
        env = dict(os.environ)
        env.pop("ROS_NAMESPACE", None)  # the bag's topic names are absolute; /clock is global
        self.play = subprocess.Popen(
            [
                "rosbag",
                "play",
                "--clock",
                "-q",
                "--queue=100000",
                "--wait-for-subscribers",
                "-r",
                str(rate),
                self.bag,
                "--topics",
            ]
            + topics,
            env=env,
        )
        return True

    def stop_playback(self):
        if self.play is not None and self.play.poll() is None:
            self.play.terminate()
            try:
                self.play.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.play.kill()

    def on_estimate(self, msg):
        self.series.append((msg.header.stamp.to_sec(), list(msg.theta), list(msg.sigma)))
        self.last_arrival = time.monotonic()

    def finished(self):
        if self.series and self.final_stamp is not None and self.series[-1][0] >= self.final_stamp - 1e-6:
            return True
        return self.last_arrival is not None and time.monotonic() - self.last_arrival > self.idle_timeout

    def write(self):
        if self.written:
            return
        self.written = True
        os.makedirs(self.out, exist_ok=True)
        recorded = self.recorded
        # The recorder may join the estimator's topic a moment after the run began (another process): count
        # the replayed estimates over the recorded span, and those before it apart.
        first = recorded[0][0] - 1e-6 if recorded else float("-inf")
        last = self.final_stamp + 1e-6 if recorded else float("inf")
        in_span = [s for s in self.series if first <= s[0] <= last]
        result = {
            "bag": self.bag,
            "estimates": len(in_span),
            "recorded_estimates": len(recorded),
            "estimates_before_recording": sum(1 for s in self.series if s[0] < first),
        }
        replayed_stamps = set(round(s[0], 6) for s in in_span)
        missing = [r[0] for r in recorded if round(r[0], 6) not in replayed_stamps]
        result["missing_recorded_stamps"] = {"count": len(missing), "first": missing[:20]}
        if self.series:
            result["final"] = {
                "stamp": self.series[-1][0],
                "theta": dict(zip(NAMES, self.series[-1][1])),
                "sigma": dict(zip(NAMES, self.series[-1][2])),
            }
        if recorded and self.series:
            stamp, theta, _ = recorded[-1]
            same = [s for s in self.series if abs(s[0] - stamp) < 1e-6]
            result["recorded_final"] = {"stamp": stamp, "theta": dict(zip(NAMES, theta))}
            if same:
                replayed = same[-1][1]
                result["replayed_at_recorded_final"] = dict(zip(NAMES, replayed))
                result["max_relative_difference"] = max(abs(a - b) / abs(b) for a, b in zip(replayed, theta))
        with open(os.path.join(self.out, "replay_estimate.json"), "w") as f:
            json.dump(result, f, indent=2)
        self.plot(recorded)
        rospy.loginfo(
            "replay_plotter: %d estimates; wrote %s/replay_estimate.json and replay_estimates.png%s",
            len(self.series),
            self.out,
            " (max relative difference to the recorded estimate %.2e)" % result["max_relative_difference"]
            if "max_relative_difference" in result
            else "",
        )

    def plot(self, recorded):
        fig, axes = plt.subplots(4, 1, figsize=(9, 9), sharex=True)
        for i, ax in enumerate(axes):
            if self.series:
                t = [s[0] for s in self.series]
                est = [s[1][i] for s in self.series]
                sig = [s[2][i] for s in self.series]
                ax.plot(t, est, color="tab:blue", label="replayed")
                ax.fill_between(
                    t,
                    [e - 3 * s for e, s in zip(est, sig)],
                    [e + 3 * s for e, s in zip(est, sig)],
                    color="tab:blue",
                    alpha=0.2,
                    label="3 sigma",
                )
            if recorded:
                ax.plot([r[0] for r in recorded], [r[1][i] for r in recorded], "k--", lw=0.8, label="recorded")
                final = recorded[-1][1][i]
                ax.set_ylim(final * 0.6, final * 1.4)
            ax.set_ylabel(LABELS[i])
            ax.grid(alpha=0.3)
            ax.legend(loc="upper right", fontsize=7)
        axes[-1].set_xlabel("time [s]")
        fig.suptitle("estimator replayed over %s" % os.path.basename(self.bag))
        fig.tight_layout()
        fig.savefig(os.path.join(self.out, "replay_estimates.png"), dpi=110)
        plt.close(fig)


def main():
    rospy.init_node("replay_plotter")
    plotter = ReplayPlotter()
    rospy.on_shutdown(plotter.write)
    rospy.on_shutdown(plotter.stop_playback)
    topics = rospy.get_param("~topics", [])
    if topics and not plotter.start_playback(
        rospy.get_param("~rate", 10.0), topics, rospy.get_param("~connect_timeout", 60.0)
    ):
        rospy.signal_shutdown("no estimator")
        sys.exit(1)
    while not rospy.is_shutdown() and not plotter.finished():
        time.sleep(0.1)  # wall time: the bag's clock stops with the bag
    plotter.write()
    plotter.stop_playback()
    rospy.signal_shutdown("replay finished")


if __name__ == "__main__":
    main()
