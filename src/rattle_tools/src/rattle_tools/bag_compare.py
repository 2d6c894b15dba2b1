"""Compares two run bags topic by topic, message by message, to tell whether two runs are the same run:
`python3 -m rattle_tools.bag_compare A.bag B.bag`.

What carries wall-clock figures is left out: the topics /diagnostics (solve times, rates), /rosout, the
status, events and heartbeat topics (their texts quote solve times in ms) and the plan markers; and the fields
Plan.solve_time and Tube.compute_time (set to 0 before comparing), and Header.seq (what the transport
counted). Everything else is compared byte for byte as serialized; with `rel_tol` (`--rel-tol X`), two
messages that differ are equal when every number in them is within X of the other, relative to the larger
(the largest such difference is reported: an ulp-level divergence is told apart from a different run)."""
import hashlib
import io
import sys

import rosbag

from rattle_tools import topics

WALL_TIME_TOPICS = (
    topics.DIAGNOSTICS,
    "/rosout",
    "/rosout_agg",
    topics.STATUS,
    topics.EVENTS,
    "/heartbeat",
    topics.GLOBAL_PLAN_MARKERS,
)
WALL_TIME_FIELDS = {"rattle_msgs/Plan": "solve_time", "rattle_msgs/Tube": "compute_time"}


def _ignored(topic, ignore):
    return any(topic == i or topic.endswith("/" + i.lstrip("/")) or topic == i.lstrip("/") for i in ignore)


def digests(bag_path, ignore=WALL_TIME_TOPICS):
    """{topic: [(stamp or receipt time, sha1 of the serialized message), ...]} of the bag."""
    out = {}
    with rosbag.Bag(bag_path) as bag:
        for topic, raw, t in bag.read_messages(raw=True):
            if _ignored(topic, ignore):
                continue
            data = raw[1]
            if getattr(raw[4], "_has_header", False):
                data = b"\0\0\0\0" + data[4:]  # Header.seq: the transport's count (1-process vs TCP)
            field = WALL_TIME_FIELDS.get(raw[0])
            if field:
                msg = raw[4]()
                msg.deserialize(data)
                setattr(msg, field, 0.0)
                buf = io.BytesIO()
                msg.serialize(buf)
                data = buf.getvalue()
            out.setdefault(topic, []).append((t.to_sec(), hashlib.sha1(data).hexdigest(), raw[4], data))
    return out


def _numbers_differ(x, y, rel_tol, worst):
    """Whether the deserialized values x and y differ by more than rel_tol; worst[0] keeps the largest
    relative difference of the numbers that were within it."""
    if isinstance(x, float) or isinstance(y, float):
        if not isinstance(x, (int, float)) or not isinstance(y, (int, float)):
            return True
        scale = max(abs(x), abs(y))
        rel = abs(x - y) / scale if scale > 0.0 else 0.0
        if rel > rel_tol:
            return True
        worst[0] = max(worst[0], rel)
        return False
    if isinstance(x, (list, tuple)):
        return len(x) != len(y) or any(_numbers_differ(p, q, rel_tol, worst) for p, q in zip(x, y))
    if hasattr(x, "__slots__"):
        return any(_numbers_differ(getattr(x, f), getattr(y, f), rel_tol, worst) for f in x.__slots__)
    return x != y


def _same(p, q, rel_tol, worst):
    if p[1] == q[1]:
        return True
    if rel_tol <= 0.0:
        return False
    x, y = p[2](), q[2]()
    x.deserialize(p[3])
    y.deserialize(q[3])
    return not _numbers_differ(x, y, rel_tol, worst)


def compare(a_path, b_path, ignore=WALL_TIME_TOPICS, rel_tol=0.0, worst=None):
    """[(topic, what)] of every topic that differs: its message count, or the first message that differs
    (index and receipt times). Empty when the bags hold the same messages. `worst`, a list, gets the
    largest relative difference that rel_tol let pass."""
    a, b = digests(a_path, ignore), digests(b_path, ignore)
    worst = worst if worst is not None else [0.0]
    worst[:] = [0.0]
    diffs = []
    for topic in sorted(set(a) | set(b)):
        x, y = a.get(topic, []), b.get(topic, [])
        first = next((i for i, (p, q) in enumerate(zip(x, y)) if not _same(p, q, rel_tol, worst)), None)
        if first is not None:
            diffs.append(
                (
                    topic,
                    "message %d of %d/%d differs (recorded at %.3f / %.3f s)"
                    % (first, len(x), len(y), x[first][0], y[first][0]),
                )
            )
        elif len(x) != len(y):
            diffs.append((topic, "%d against %d messages (the same up to the shorter)" % (len(x), len(y))))
    return diffs


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    rel_tol = 0.0
    if "--rel-tol" in argv:
        i = argv.index("--rel-tol")
        try:
            rel_tol = float(argv[i + 1])
        except (IndexError, ValueError):
            print("bag_compare: --rel-tol needs a number", file=sys.stderr)
            return 2
        del argv[i : i + 2]
    if len(argv) != 2:
        print("usage: python3 -m rattle_tools.bag_compare A.bag B.bag [--rel-tol X]", file=sys.stderr)
        return 2
    worst = [0.0]
    diffs = compare(argv[0], argv[1], rel_tol=rel_tol, worst=worst)
    for topic, what in diffs:
        print("%s: %s" % (topic, what))
    print("the same messages on every compared topic" if not diffs else "%d topics differ" % len(diffs))
    if rel_tol > 0.0:
        print("largest relative difference within --rel-tol: %.3g" % worst[0])
    return 0 if not diffs else 1


if __name__ == "__main__":
    sys.exit(main())
