"""Fresh virtual environments for the tests that install robot_nav, seeing what this
environment has installed (pip, the ``test`` extra's setuptools, robot_nav's
dependencies) and nothing of the base interpreter's that this environment does not see.

``venv --system-site-packages`` made from a virtual environment's Python sees the *base*
interpreter's site-packages, not that environment's: on a base Python with setuptools
65.5 and no ``wheel`` a build there fails (``invalid command 'bdist_wheel'``) although
``pip install -e ".[test]"`` brought a setuptools that builds wheels itself.
"""

from __future__ import annotations

import site
import subprocess
import sys
import venv
from pathlib import Path

from tests.timeouts import QUICK_S

SEEN_PTH = "zz_outer_site_packages.pth"
"""The ``.pth`` file that shows a fresh environment this one's site-packages (named to be
read after any other ``.pth`` file there, and without "robot_nav" in its name: the
packaging test checks that uninstalling leaves no such file)."""


def site_dirs() -> list[str]:
    """This interpreter's site-packages folders (its virtual environment's, the base's
    where it sees those, the user's where it reads them), in its import order."""
    candidates = set(site.getsitepackages())
    if site.ENABLE_USER_SITE:
        candidates.add(site.getusersitepackages())
    return [entry for entry in dict.fromkeys(sys.path) if entry in candidates]


def purelib(python: Path) -> Path:
    """Where ``python`` installs pure-Python packages (its site-packages)."""
    code = "import sysconfig; print(sysconfig.get_path('purelib'))"
    done = subprocess.run([str(python), "-c", code], capture_output=True, text=True, timeout=QUICK_S)
    assert done.returncode == 0, done.stderr
    return Path(done.stdout.strip())


def venv_seeing_this_environment(folder: Path) -> Path:
    """A fresh virtual environment in ``folder``, without a pip of its own, whose Python
    imports from its own site-packages first, then from this environment's
    (:func:`site_dirs`, listed in a ``.pth`` file: their own ``.pth`` files are not run, so
    an editable robot_nav of this environment stays out). Returns its Python. Raises
    OSError when the folder cannot be written."""
    venv.EnvBuilder(system_site_packages=False, with_pip=False, symlinks=True).create(folder)
    python = folder / "bin" / "python"
    site_packages = purelib(python)
    assert site_packages.is_relative_to(folder), site_packages
    (site_packages / SEEN_PTH).write_text("".join(f"{entry}\n" for entry in site_dirs()))
    return python
