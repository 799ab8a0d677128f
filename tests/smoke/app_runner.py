"""``python -m gaitlab ...`` run inside the test process, for smoke tests whose subject is what a
command does, not the command line itself: the app's imports (torch, SB3, PyBullet) are paid once
per test session instead of once per command. Tests of signals, exit codes of killed workers
or launchers that start processes of their own keep real subprocesses."""

from __future__ import annotations

import contextlib
import io
import logging
import os
import subprocess
import sys
from pathlib import Path
from typing import Optional

import gaitlab
from gaitlab import app

ENTRY = Path(gaitlab.__file__).with_name("__main__.py")  # not imported: it runs the app


@contextlib.contextmanager
def _argv_and_cwd(args: list[str], cwd: Optional[Path]):
    old_argv, old_cwd = sys.argv, os.getcwd()
    sys.argv = [str(ENTRY), *args]  # provenance records it as python -m gaitlab ...
    if cwd is not None:
        os.chdir(cwd)
    try:
        yield
    finally:
        sys.argv = old_argv
        os.chdir(old_cwd)


def _drop_handlers() -> None:
    """Close the file handlers a Hydra job left on the root logger (the next job makes its own)."""
    root = logging.getLogger()
    for handler in list(root.handlers):
        if isinstance(handler, logging.FileHandler):
            handler.close()
            root.removeHandler(handler)


# Launchers that start job processes of their own run in a fresh interpreter: joblib reuses its
# loky workers across calls, and they keep the working directory of the call that started them.
OWN_PROCESS_PREFIXES = ("hydra/launcher=joblib", "hydra/launcher=submitit", "hparams_search=")


def needs_own_process(args: tuple[str, ...]) -> bool:
    """Whether the command's launcher starts processes that must not outlive it (see above)."""
    return any(arg.startswith(OWN_PROCESS_PREFIXES) for arg in args)


def run_gaitlab(*args: str, cwd: Optional[Path] = None, timeout: Optional[float] = None) -> subprocess.CompletedProcess:
    """Run the app with ``args`` as its command line; stdout, stderr (the console log included)
    and the exit code as a :class:`subprocess.CompletedProcess`, as ``subprocess.run`` gives them.
    ``timeout`` applies to the commands that run in a process of their own."""
    if needs_own_process(args):
        return subprocess.run([sys.executable, "-m", "gaitlab", *args], cwd=cwd, capture_output=True, text=True,
                              timeout=timeout)
    out, err = io.StringIO(), io.StringIO()
    code = 0
    with _argv_and_cwd(list(args), cwd), contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            app.main()
        except SystemExit as exit_:
            code = exit_.code if isinstance(exit_.code, int) else (0 if exit_.code is None else 1)
        except Exception:  # what the CLI would print before exiting 1
            import traceback

            traceback.print_exc(file=err)
            code = 1
        finally:
            _drop_handlers()
    return subprocess.CompletedProcess([sys.executable, "-m", "gaitlab", *args], code, out.getvalue(), err.getvalue())
