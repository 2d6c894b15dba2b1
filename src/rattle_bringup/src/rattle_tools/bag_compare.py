"""Compares two run bags topic by topic, message by message, to tell whether two runs are the same run:
`python3 -m rattle_tools.bag_compare A.bag B.bag`.

What carries wall-clock figures is left out: the topics /diagnostics (solve times, rates), /rosout, the
status and heartbeat topics (their texts quote solve times in ms) and the plan markers; and the fields
Plan.solve_time and Tube.compute_time (set to 0 before comparing), and Header.seq (what the transport
counted). Everything else is compared byte for byte as serialized."""
import hashlib
import io
import sys

import rosbag

WALL_TIME_TOPICS = ("/diagnostics", "/rosout", "/rosout_agg", "rattle/status", "/heartbeat", "rattle/global_plan/markers")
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
            out.setdefault(topic, []).append((t.to_sec(), hashlib.sha1(data).hexdigest()))
    return out


def compare(a_path, b_path, ignore=WALL_TIME_TOPICS):
    """[(topic, what)] of every topic that differs: its message count, or the first message that differs
    (index and receipt times). Empty when the bags hold the same messages."""
    a, b = digests(a_path, ignore), digests(b_path, ignore)
    diffs = []
    for topic in sorted(set(a) | set(b)):
        x, y = a.get(topic, []), b.get(topic, [])
        first = next((i for i, (p, q) in enumerate(zip(x, y)) if p[1] != q[1]), None)
        if first is not None:
            diffs.append((topic, "message %d of %d/%d differs (recorded at %.3f / %.3f s)" %
                          (first, len(x), len(y), x[first][0], y[first][0])))
        elif len(x) != len(y):
            diffs.append((topic, "%d against %d messages (the same up to the shorter)" % (len(x), len(y))))
    return diffs


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 2:
        print("usage: python3 -m rattle_tools.bag_compare A.bag B.bag", file=sys.stderr)
        return 2
    diffs = compare(argv[0], argv[1])
    for topic, what in diffs:
        print("%s: %s" % (topic, what))
    print("the same messages on every compared topic" if not diffs else "%d topics differ" % len(diffs))
    return 0 if not diffs else 1


if __name__ == "__main__":
    sys.exit(main())
