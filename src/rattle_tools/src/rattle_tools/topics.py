"""The topic names, read from their one source: rattle_core's topics.h (the nodelets' constants), so that the
tools and the nodes cannot disagree. `NAMES` maps the header's constant (kGncEkf) to its name ("gnc/ekf");
each is also a module attribute in Python's spelling (GNC_EKF). The header is found in rattle_core's source
folder (devel space) or in its share folder, where the install puts a copy."""
import os
import re

from rattle_tools import workspace

# constexpr char kName[] = "value";  (clang-format may break the line after the '=')
_CONSTANT = re.compile(r'constexpr\s+char\s+(k\w+)\[\]\s*=\s*"([^"]*)"\s*;')


def header_path():
    base = workspace.package_dir("rattle_core")
    for path in (os.path.join(base, "include", "rattle_core", "topics.h"), os.path.join(base, "topics.h")):
        if os.path.isfile(path):
            return path
    raise workspace.InputError("rattle_core's topics.h is not in %s (nor its include/rattle_core/)" % base)


def parse(text):
    """{constant: name} of a topics.h text."""
    return dict(_CONSTANT.findall(text))


def python_name(constant):
    """kGncEkf -> GNC_EKF."""
    return re.sub(r"(?<!^)(?=[A-Z])", "_", constant[1:]).upper()


with open(header_path()) as _f:
    NAMES = parse(_f.read())
globals().update({python_name(k): v for k, v in NAMES.items()})
