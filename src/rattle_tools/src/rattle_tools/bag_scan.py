"""Reads a bag with uncompressed chunks (format 2.0, as the recorders write it) straight through, record by
record, for the messages of some topics.

rosbag's reader first loads every chunk's index (a Time object per message) and then seeks to each message;
for the 134k messages of a 150 s run that was most of a run's report (1.8 s). A run's bag is read once and
whole, so this reads the file in one go and walks its records (http://wiki.ros.org/Bags/Format/2.0): the
same messages, each connection's in file order, merged by bag time (ties to the lower connection id): the
order rosbag yields for a bag whose connections are each in time order, as a recorder writes them. Message
classes are made
from the definitions in the bag, as rosbag does. Anything else (a compressed or unindexed bag, another
version) raises Unsupported, and the caller reads the bag with rosbag."""
import heapq
import struct

import genpy.dynamic

_VERSION = b"#ROSBAG V2.0\n"
_OP_MESSAGE, _OP_CHUNK, _OP_CONNECTION = 0x02, 0x05, 0x07
_U32 = struct.Struct("<I")
_TIME = struct.Struct("<II")


class Unsupported(Exception):
    """A bag this reader does not read (rosbag does)."""


def _fields(buf, start, end):
    """A record header's fields {name: value bytes}."""
    out = {}
    while start < end:
        (n,) = _U32.unpack_from(buf, start)
        start += 4
        eq = buf.index(b"=", start, start + n)
        out[buf[start:eq]] = buf[eq + 1 : start + n]
        start += n
    return out


def _records(buf, start, end):
    """(header fields, data start, data end) of each record in buf[start:end]."""
    while start < end:
        (header_len,) = _U32.unpack_from(buf, start)
        header_end = start + 4 + header_len
        fields = _fields(buf, start + 4, header_end)
        (data_len,) = _U32.unpack_from(buf, header_end)
        data_start = header_end + 4
        yield fields, data_start, data_start + data_len
        start = data_start + data_len


def read(path, suffixes, raw=()):
    """(counts {topic: messages}, [(topic, message)] of the topics ending with one of `suffixes`, in rosbag's
    order). A topic that also ends with one of `raw` comes as its serialized bytes."""
    with open(path, "rb") as f:
        buf = f.read()
    raw = tuple(raw)
    if not buf.startswith(_VERSION):
        raise Unsupported("not a version 2.0 bag")
    connections = {}  # id -> (topic, wanted, datatype, definition)
    counts = {}
    found = {}  # connection id -> [(time, topic, datatype, data start, data end)] in file order

    def connection(fields, start, end):
        header = _fields(buf, start, end)
        topic = fields[b"topic"].decode()
        connections[_U32.unpack(fields[b"conn"])[0]] = (
            topic,
            topic.endswith(suffixes),
            header[b"type"].decode(),
            header.get(b"message_definition", b"").decode(),
        )

    for fields, start, end in _records(buf, len(_VERSION), len(buf)):
        op = fields.get(b"op")
        if op == bytes([_OP_CONNECTION]):
            connection(fields, start, end)
        elif op == bytes([_OP_CHUNK]):
            if fields.get(b"compression") != b"none":
                raise Unsupported("compressed chunks")
            for inner, s, e in _records(buf, start, end):
                inner_op = inner.get(b"op")
                if inner_op == bytes([_OP_MESSAGE]):
                    conn = _U32.unpack(inner[b"conn"])[0]
                    topic, wanted, datatype, _ = connections[conn]
                    counts[topic] = counts.get(topic, 0) + 1
                    if wanted:
                        found.setdefault(conn, []).append((_TIME.unpack(inner[b"time"]), topic, datatype, s, e))
                elif inner_op == bytes([_OP_CONNECTION]):
                    connection(inner, s, e)
    classes = {}
    for topic, wanted, datatype, definition in connections.values():
        if wanted and not topic.endswith(raw) and datatype not in classes:
            classes[datatype] = genpy.dynamic.generate_dynamic(datatype, definition)[datatype]
    merged = heapq.merge(*(found[conn] for conn in sorted(found)), key=lambda m: m[0])
    messages = [
        (topic, buf[s:e] if topic.endswith(raw) else classes[datatype]().deserialize(buf[s:e]))
        for _, topic, datatype, s, e in merged
    ]
    return counts, messages
