"""Prints the requirements of geoik with the given extras, one per line, from pyproject.toml
(an extra that names geoik[...] is expanded): what `pip install ".[extra]"` would install
besides geoik, so that scripts/setup.sh can install them while the wheel compiles. Needs
tomllib (Python 3.11+); exits 1 without it, and setup.sh then lets pip do both in turn."""

import re
import sys
from pathlib import Path

try:
    import tomllib
except ModuleNotFoundError:
    sys.exit(1)

project = tomllib.loads((Path(__file__).parents[1] / "pyproject.toml").read_text())["project"]
extras = project.get("optional-dependencies", {})
wanted, seen, out = list(sys.argv[1:]), set(), list(project.get("dependencies", []))
while wanted:
    extra = wanted.pop()
    if extra in seen:
        continue
    seen.add(extra)
    for req in extras[extra]:
        own = re.fullmatch(r"geoik\[([\w,\s-]+)\]", req.strip())
        if own:
            wanted += [e.strip() for e in own.group(1).split(",")]
        else:
            out.append(req)
print("\n".join(dict.fromkeys(out)))
