#!/usr/bin/python3
"""Scenario fuzzing: the shipped scenarios, mutated >= 2000 times (types, values, NaN/Inf, huge numbers,
deep nesting, truncation, wrong encodings, duplicate keys, byte flips, missing and unknown keys), each fed to
  * the scenario loader under AddressSanitizer and UBSan (rattle_core's rattle_validate_scenario_asan),
  * the Sim nodelet's loading under the sanitizers (astrobee_sim_lite's sim_scenario_load_harness: the
    loader, then a Simulator on what it accepted and a short flight),
  * `rattle validate` (rattle_tools.cli.main, in this process).
Every outcome must be exit 0, or exit 2 with a message naming a key (`FILE: KEY: problem`); never another
code, a signal, a sanitizer report, a Python exception or a hang (20 s). The random stream is seeded, so a
failure names the mutant (seed, scenario, mutation) and is reproduced by running the test again; failing
mutants are kept in $RATTLE_FUZZ_KEEP (default: a temporary folder, printed). $RATTLE_FUZZ_SEED draws
another set."""
import concurrent.futures
import contextlib
import io
import os
import random
import re
import shutil
import subprocess
import tempfile
import unittest

import yaml

from rattle_tools import cli, workspace

MUTANTS = 2000
SEED = int(os.environ.get("RATTLE_FUZZ_SEED", "20261217"))  # another seed: another 2000 mutants
TIMEOUT_S = 20
# "error: FILE: KEY: problem" (the C++ tools), "rattle: error: FILE: KEY: problem" (the command). KEY is a
# dotted path with indices (robot.truth.inertia[1]), a <tag> (<yaml>, <encoding>, <root>, <file>), or, for
# an unknown key, the key as the file spells it (byte flips make odd ones): so any non-blank text up to the
# first ": " followed by a problem.
KEY = r"\S[^\n]*?"
SANITIZER = re.compile(r"AddressSanitizer|LeakSanitizer|runtime error:|UndefinedBehaviorSanitizer")
ENV = dict(
    os.environ,
    ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:exitcode=70",
    UBSAN_OPTIONS="halt_on_error=1:exitcode=71:print_stacktrace=1",
)

ODD_VALUES = [
    "abc",
    "",
    True,
    False,
    None,
    [],
    {},
    [1, 2],
    {"x": 1},
    float("nan"),
    float("inf"),
    -float("inf"),
    1e308,
    -1e308,
    1e-320,
    0,
    -1,
    2**63,
    2**64 + 1,
    10**30,
    -(10**30),
    "1e999",
    "0x1F",
    ".nan",
    "x" * 100000,
    [float("nan")] * 3,
    [1e308] * 4,
    [[1, 2], [3]],
    3.5,
    "2026-12-17",
    "~",
]


def _scenarios():
    folder = workspace.bringup_path("scenarios")
    return sorted(os.path.join(folder, f) for f in os.listdir(folder) if f.endswith(".yaml"))


def _paths(node, prefix=()):
    """Every path into a parsed YAML tree (dict keys and list indices)."""
    out = [prefix]
    if isinstance(node, dict):
        for k, v in node.items():
            out += _paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out += _paths(v, prefix + (i,))
    return out


def _parent(tree, path):
    for p in path[:-1]:
        tree = tree[p]
    return tree


def _dump(tree):
    return yaml.safe_dump(tree, default_flow_style=None, width=100000).encode("utf-8")


def _tree_mutation(rng, text):
    tree = yaml.safe_load(text)
    paths = [p for p in _paths(tree) if p]
    path = rng.choice(paths)
    parent = _parent(tree, path)
    kind = rng.choice(["value", "value", "value", "delete", "unknown_key", "grow", "shrink", "quote"])
    if kind == "value":
        parent[path[-1]] = rng.choice(ODD_VALUES)
    elif kind == "delete":
        del parent[path[-1]]
    elif kind == "unknown_key" and isinstance(parent, dict):
        parent["no_such_key_%d" % rng.randrange(100)] = rng.choice(ODD_VALUES)
    elif kind == "grow" and isinstance(parent[path[-1]], list):
        parent[path[-1]] = parent[path[-1]] + [rng.choice(ODD_VALUES[9:16])]
    elif kind == "shrink" and isinstance(parent[path[-1]], list) and parent[path[-1]]:
        parent[path[-1]] = parent[path[-1]][:-1]
    elif kind == "quote" and isinstance(parent[path[-1]], (int, float)):
        parent[path[-1]] = str(parent[path[-1]])
    else:
        parent[path[-1]] = rng.choice(ODD_VALUES)
        kind = "value"
    return kind + " at " + ".".join(str(p) for p in path), _dump(tree)


def _deep_nesting(rng, text):
    tree = yaml.safe_load(text)
    path = rng.choice([p for p in _paths(tree) if p])
    depth = rng.choice([50, 500, 5000, 50000])
    marker = "DEEP_%d" % rng.randrange(10**6)
    _parent(tree, path)[path[-1]] = marker
    opener, closer = rng.choice([("[", "]"), ("{a: ", "}")])
    body = _dump(tree).replace(marker.encode(), (opener * depth + "1" + closer * depth).encode())
    return "nesting %d at %s" % (depth, ".".join(str(p) for p in path)), body


def _byte_mutation(rng, raw):
    kind = rng.choice(
        [
            "truncate",
            "invalid_utf8",
            "utf16",
            "utf32",
            "bom",
            "nul",
            "flip",
            "duplicate_key",
            "duplicate_nested_key",
            "tab_indent",
        ]
    )
    if kind == "truncate":
        cut = rng.randrange(len(raw))
        return "truncated at byte %d" % cut, raw[:cut]
    if kind == "invalid_utf8":
        at = rng.randrange(len(raw))
        junk = rng.choice(
            [b"\xff", b"\xfe\xff", b"\xc0\xaf", b"\x80", b"\xed\xa0\x80", b"\xf4\x90\x80\x80", b"\xe2\x82"]
        )
        return "bytes %r at %d" % (junk, at), raw[:at] + junk + raw[at:]
    if kind == "utf16":
        return "UTF-16", raw.decode("utf-8").encode("utf-16")
    if kind == "utf32":
        return "UTF-32", raw.decode("utf-8").encode("utf-32")
    if kind == "bom":
        return "UTF-8 BOM", b"\xef\xbb\xbf" + raw
    if kind == "nul":
        at = rng.randrange(len(raw))
        return "NUL at %d" % at, raw[:at] + b"\x00" + raw[at:]
    if kind == "flip":
        data = bytearray(raw)
        for _ in range(rng.randint(1, 8)):
            data[rng.randrange(len(data))] = rng.randrange(256)
        return "byte flips", bytes(data)
    if kind == "tab_indent":
        return "tabs for indentation", raw.replace(b"\n  ", b"\n\t")
    lines = raw.split(b"\n")
    if kind == "duplicate_key":
        keyed = [i for i, line in enumerate(lines) if re.match(rb"^[a-z_]+:", line)]
    else:
        keyed = [i for i, line in enumerate(lines) if re.match(rb"^\s+[a-z_]+:", line)]
    if not keyed:
        return "unchanged", raw
    i = rng.choice(keyed)
    j = rng.choice(keyed)  # the duplicate goes after another key line of the same kind
    return "%s %r" % (kind, lines[i].split(b":")[0].strip()), b"\n".join(lines[: j + 1] + [lines[i]] + lines[j + 1 :])


def mutants(count, seed):
    rng = random.Random(seed)
    sources = []
    for path in _scenarios():
        with open(path, "rb") as f:
            sources.append((path, f.read()))
    for n in range(count):
        path, raw = sources[n % len(sources)]
        pick = rng.random()
        if pick < 0.55:
            what, data = _tree_mutation(rng, raw.decode("utf-8"))
        elif pick < 0.62:
            what, data = _deep_nesting(rng, raw.decode("utf-8"))
        else:
            what, data = _byte_mutation(rng, raw)
        yield n, os.path.basename(path), what, data


def _check_refusal(text, prefix, path):
    first = text.strip().splitlines()[0] if text.strip() else ""
    pattern = "^" + re.escape(prefix + path + ": ") + KEY + ": ."
    return re.match(pattern, first) is not None, first


class ScenarioFuzz(unittest.TestCase):
    def test_every_mutated_scenario_is_accepted_or_refused_naming_a_key(self):
        validator = workspace.binary("rattle_core", "rattle_validate_scenario_asan")
        harness = workspace.binary("astrobee_sim_lite", "sim_scenario_load_harness")
        keep = os.environ.get("RATTLE_FUZZ_KEEP") or tempfile.mkdtemp(prefix="rattle_fuzz_keep_")
        work = tempfile.mkdtemp(prefix="rattle_fuzz_")
        failures, outcomes, kinds = [], {0: 0, 2: 0}, {}

        def run(binary, path):
            try:
                p = subprocess.run([binary, path], capture_output=True, timeout=TIMEOUT_S, env=ENV)
            except subprocess.TimeoutExpired:
                return None, "hang (> %d s)" % TIMEOUT_S
            return p.returncode, p.stderr.decode("utf-8", "replace")

        items = []
        for n, source, what, data in mutants(MUTANTS, SEED):
            path = os.path.join(work, "mutant_%04d.yaml" % n)
            with open(path, "wb") as f:
                f.write(data)
            items.append((n, source, what, path))
            kind = what.split(" ")[0]
            kinds[kind] = kinds.get(kind, 0) + 1
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
            loads = list(pool.map(lambda it: (run(validator, it[3]), run(harness, it[3])), items))
        try:
            for (n, source, what, path), ((code, err), (sim_code, sim_err)) in zip(items, loads):
                problems = []
                for tool, c, e, prefix in (
                    ("loader", code, err, "error: "),
                    ("Sim loading", sim_code, sim_err, "error: "),
                ):
                    if c not in (0, 2) or SANITIZER.search(e or ""):
                        problems.append("%s: exit %s: %s" % (tool, c, (e or "")[-600:]))
                    elif c == 2:
                        named, first = _check_refusal(e, prefix, path)
                        if not named:
                            problems.append("%s: refused without naming a key: %r" % (tool, first[:300]))
                if code in (0, 2) and sim_code in (0, 2) and code != sim_code:
                    problems.append("loader exit %s but Sim loading exit %s" % (code, sim_code))
                out, errs = io.StringIO(), io.StringIO()
                try:
                    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(errs):
                        rc = cli.main(["validate", path])
                except BaseException as e:  # noqa: B902 - a traceback from the command is the defect sought
                    rc = "exception %s: %s" % (type(e).__name__, e)
                if rc not in (0, 2):
                    problems.append("rattle validate: %s %s" % (rc, errs.getvalue()[-300:]))
                elif rc == 2:
                    named, first = _check_refusal(errs.getvalue(), "rattle: error: ", os.path.abspath(path))
                    if not named:
                        problems.append("rattle validate: refused without naming a key: %r" % first[:300])
                if code in (0, 2) and rc in (0, 2) and rc != code:
                    problems.append("loader exit %s but rattle validate %s" % (code, rc))
                outcomes[code] = outcomes.get(code, 0) + 1
                if problems:
                    kept = os.path.join(keep, os.path.basename(path))
                    shutil.copy(path, kept)
                    failures.append(
                        "mutant %d of %s (%s), kept as %s:\n    %s" % (n, source, what, kept, "\n    ".join(problems))
                    )
        finally:
            shutil.rmtree(work, ignore_errors=True)
        print(
            "%d mutants (%s): accepted %d, refused naming a key %d, failures %d"
            % (
                len(items),
                ", ".join("%s %d" % kv for kv in sorted(kinds.items())),
                outcomes.get(0, 0),
                outcomes.get(2, 0),
                len(failures),
            )
        )
        if not failures:
            shutil.rmtree(keep, ignore_errors=True)
        self.assertGreaterEqual(len(items), 2000)
        self.assertGreater(outcomes.get(2, 0), len(items) // 2)  # the mutations do reach the checks
        self.assertEqual(failures, [], "\n".join(failures[:20]))


if __name__ == "__main__":
    unittest.main()
