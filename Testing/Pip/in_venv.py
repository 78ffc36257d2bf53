#!/usr/bin/env python3
"""Runs a script with the python of the venv pip_install.py made.

usage: in_venv.py VENV SCRIPT [ARGUMENTS...]
Exit 77 (skipped) when the venv is not there, which is when pip_install.py was skipped."""
import os
import subprocess
import sys

venv_python = os.path.join(sys.argv[1], "bin", "python")
if not os.access(venv_python, os.X_OK):
    print(f"SKIP: no venv at {sys.argv[1]} (the pip.install test was skipped or failed)")
    sys.exit(77)
# From the venv's folder, so `import affineoctree` finds the installed package, not a source folder.
sys.exit(subprocess.run([venv_python, *sys.argv[2:]], cwd=sys.argv[1]).returncode)
