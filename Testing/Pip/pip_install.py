#!/usr/bin/env python3
"""Installs the repository with pip into a fresh virtual environment, as a user without VTK would.

usage: pip_install.py REPOSITORY VENV [PYTHON]
PYTHON: the interpreter to make the venv with (default: $AOC_PIP_PYTHON, else the first python3 on
PATH that is not the distribution's /usr/bin/python3, else that one). Exit 77 (skipped, saying why)
when no Python 3.9+ that can make a venv with pip exists. The build runs with two jobs in pip's
temporary folder: nothing is written into the repository."""
import os
import shutil
import subprocess
import sys

SKIPPED = 77


def candidates(explicit):
    if explicit:
        return [explicit]
    found = [os.environ.get("AOC_PIP_PYTHON")]
    for folder in os.environ.get("PATH", "").split(os.pathsep):
        path = os.path.join(folder, "python3")
        if os.access(path, os.X_OK):
            found.append(path)
    found.append("/usr/bin/python3")
    found = list(dict.fromkeys(p for p in found if p))
    # The distribution's interpreter last: any other one is more like a user's own Python.
    distribution = [p for p in found if os.path.realpath(p) == os.path.realpath("/usr/bin/python3")]
    return [p for p in found if p not in distribution] + distribution


def version_ok(python):
    run = subprocess.run([python, "-c", "import sys; print(sys.version_info >= (3, 9))"],
                         capture_output=True, text=True)
    return run.returncode == 0 and run.stdout.strip() == "True"


def main():
    repository, venv = sys.argv[1], sys.argv[2]
    reasons = []
    shutil.rmtree(venv, ignore_errors=True)
    for python in candidates(sys.argv[3] if len(sys.argv) > 3 else None):
        if not version_ok(python):
            reasons.append(f"{python}: not Python 3.9+")
            continue
        made = subprocess.run([python, "-m", "venv", venv], capture_output=True, text=True)
        if made.returncode == 0:
            break
        reasons.append(f"{python}: python -m venv failed: {made.stderr.strip().splitlines()[-1:]}")
        shutil.rmtree(venv, ignore_errors=True)
    else:
        print("SKIP: no Python 3.9+ that can make a virtual environment (" + "; ".join(reasons) + ")")
        sys.exit(SKIPPED)
    venv_python = os.path.join(venv, "bin", "python")
    print(f"venv {venv} from {python}")
    environment = dict(os.environ, CMAKE_BUILD_PARALLEL_LEVEL="2", PIP_DISABLE_PIP_VERSION_CHECK="1")
    # numpy from pip's cache if it has it; the package itself always built anew from the tree.
    steps = [[venv_python, "-m", "pip", "install", "numpy"],
             [venv_python, "-m", "pip", "install", "--no-cache-dir", "--no-deps", repository]]
    for step in steps:
        print("+ " + " ".join(step), flush=True)
        if subprocess.run(step, env=environment).returncode != 0:
            print("FAIL: " + " ".join(step))
            sys.exit(1)
    check = subprocess.run([venv_python, "-c", "import affineoctree; print(affineoctree.__file__)"],
                           capture_output=True, text=True, cwd=venv)
    print(check.stdout.strip() + check.stderr.strip())
    sys.exit(check.returncode)


main()
