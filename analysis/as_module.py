"""Start an entry script given as a file (``python analysis/make_tables.py``) as its module
(``python -m analysis.make_tables``), with this checkout on ``PYTHONPATH``.

``analysis`` is not an installed package (pyproject.toml installs ``gaitlab*`` only), so a script
run as a file cannot import it; the script calls :func:`rerun_as_module` before its first
``analysis`` import. Under ``python -m`` nothing here runs.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import NoReturn

REPO = Path(__file__).resolve().parent.parent


def module_name(script: str | Path) -> str:
    """The dotted module of a file inside this checkout: analysis/make_tables.py -> analysis.make_tables."""
    return ".".join(Path(script).resolve().relative_to(REPO).with_suffix("").parts)


def rerun_as_module(script: str | Path) -> NoReturn:
    """Replace this process by ``python -P -m <module of script> <the same arguments>`` (``-P``: the
    current directory, which may hold another checkout, is not searched first)."""
    python_path = os.pathsep.join(p for p in (str(REPO), os.environ.get("PYTHONPATH", "")) if p)
    argv = [sys.executable, "-P", "-m", module_name(script), *sys.argv[1:]]
    os.execve(sys.executable, argv, {**os.environ, "PYTHONPATH": python_path})
