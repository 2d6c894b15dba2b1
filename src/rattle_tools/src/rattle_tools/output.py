"""Output folders of the commands: written in a staging folder that replaces the target only when the
run completed, so a failed or interrupted run never leaves half-written results."""
import contextlib
import json
import os
import shutil

from rattle_tools.workspace import InputError


def prepare(out):
    """(absolute out, fresh staging folder next to it with a logs/ subfolder)."""
    out = os.path.abspath(out)
    if os.path.exists(out) and not os.path.isdir(out):
        raise InputError("--out %s exists and is not a folder" % out)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    staging = out + ".partial"
    shutil.rmtree(staging, ignore_errors=True)
    os.makedirs(os.path.join(staging, "logs"))
    return out, staging


def commit(staging, out):
    """Replaces `out` by the completed staging folder."""
    shutil.rmtree(out, ignore_errors=True)
    os.rename(staging, out)


@contextlib.contextmanager
def staged(out):
    """with staged(out) as (out, staging): ... -- prepare(), then commit() when the block completes, or the
    staging folder removed when it raises (Ctrl-C included)."""
    out, staging = prepare(out)
    try:
        yield out, staging
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    commit(staging, out)


def write_json(path, data, **dump_args):
    """`data` as JSON at `path`, whole or not at all: written aside, then renamed over it (a reader, or a run
    interrupted mid-write, never sees half a file)."""
    with open(path + ".tmp", "w") as f:
        json.dump(data, f, **dump_args)
    os.replace(path + ".tmp", path)


def write_results(folder, json_name, result, table_name, table):
    """A command's result as JSON and its markdown table, side by side."""
    with open(os.path.join(folder, json_name), "w") as f:
        json.dump(result, f, indent=2)
    with open(os.path.join(folder, table_name), "w") as f:
        f.write(table)
