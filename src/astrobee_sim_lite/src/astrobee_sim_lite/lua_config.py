"""A reader for the subset of Lua that FSW's configuration files use (astrobee/config/*.config): assignments
`name = value` at the top level, table constructors with `key = value` and positional fields, strings,
numbers, booleans, `nil`, `--` comments (also `--[[ ... ]]`), function calls such as `command("noOp")` (read
as {"call": name, "args": [...]}) and references to names assigned before (read as their value). Tables with
only positional fields become lists, others dicts (positional fields under the keys 1, 2, ...).

Enough for fault tables and robot configs; not a Lua interpreter (no expressions, no functions of its own)."""
import re


class LuaError(ValueError):
    """A construct outside the subset, with the line it is on."""


_TOKEN = re.compile(
    r"""
    (?P<space>\s+)
  | (?P<comment>--\[\[.*?\]\]|--[^\n]*)
  | (?P<number>-?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?|0[xX][0-9a-fA-F]+)
  | (?P<string>"(?:[^"\\\n]|\\.)*"|'(?:[^'\\\n]|\\.)*')
  | (?P<name>[A-Za-z_][A-Za-z0-9_]*)
  | (?P<punct>[{}()=,;\[\]])
""",
    re.VERBOSE | re.DOTALL,
)


def _tokens(text):
    pos, line = 0, 1
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if m is None:
            raise LuaError("line %d: unexpected %r" % (line, text[pos : pos + 20]))
        kind = m.lastgroup
        if kind not in ("space", "comment"):
            yield kind, m.group(), line
        line += m.group().count("\n")
        pos = m.end()
    yield "end", "", line


class _Parser:
    def __init__(self, text, env):
        self.tokens = list(_tokens(text))
        self.i = 0
        self.env = env

    def peek(self, k=0):
        return self.tokens[self.i + k]

    def take(self, value=None):
        tok = self.tokens[self.i]
        if value is not None and tok[1] != value:
            raise LuaError("line %d: expected %r, got %r" % (tok[2], value, tok[1]))
        self.i += 1
        return tok

    def chunk(self):
        while self.peek()[0] != "end":
            kind, name, line = self.take()
            if kind != "name":
                raise LuaError("line %d: expected an assignment, got %r" % (line, name))
            if name == "local":
                kind, name, line = self.take()
            self.take("=")
            self.env[name] = self.value()
            if self.peek()[1] == ";":
                self.take()
        return self.env

    def value(self):
        kind, text, line = self.peek()
        if text == "{":
            return self.table()
        self.take()
        if kind == "number":
            return (
                int(text, 16)
                if text.lower().startswith(("0x", "-0x"))
                else (float(text) if any(c in text for c in ".eE") else int(text))
            )
        if kind == "string":
            return bytes(text[1:-1], "utf-8").decode("unicode_escape")
        if kind == "name":
            if text in ("true", "false"):
                return text == "true"
            if text == "nil":
                return None
            if self.peek()[1] == "(":
                self.take("(")
                args = []
                while self.peek()[1] != ")":
                    args.append(self.value())
                    if self.peek()[1] == ",":
                        self.take()
                self.take(")")
                return {"call": text, "args": args}
            if text not in self.env:
                raise LuaError("line %d: %s is not defined" % (line, text))
            return self.env[text]
        raise LuaError("line %d: unexpected %r" % (line, text))

    def table(self):
        self.take("{")
        named, positional = {}, []
        while self.peek()[1] != "}":
            if self.peek()[0] == "name" and self.peek(1)[1] == "=":
                key = self.take()[1]
                self.take("=")
                named[key] = self.value()
            elif self.peek()[1] == "[":
                self.take("[")
                key = self.value()
                self.take("]")
                self.take("=")
                named[key] = self.value()
            else:
                positional.append(self.value())
            if self.peek()[1] in (",", ";"):
                self.take()
        self.take("}")
        if not named:
            return positional
        for k, v in enumerate(positional, 1):
            named[k] = v
        return named


def parse(text, env=None):
    """The names a configuration text assigns, as a dict (starting from `env`, whose names it may use)."""
    return _Parser(text, dict(env or {})).chunk()


def parse_files(paths):
    """The files read one after the other into one set of names, as FSW's config reader does."""
    env = {}
    for path in paths:
        with open(path) as f:
            env = parse(f.read(), env)
    return env
