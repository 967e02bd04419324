"""The reachgrasp command of the build tree the package comes from, which the tests
compare Python with, and Python results made JSON data again."""

import math
import os
import pathlib
import subprocess

import numpy

import reachgrasp

SOURCE = pathlib.Path(__file__).resolve().parents[2]
# <build>/python/reachgrasp/__init__.py
BUILD = pathlib.Path(reachgrasp.__file__).resolve().parents[2]
COMMAND = os.environ.get("REACHGRASP_COMMAND", str(BUILD / "bin" / "reachgrasp"))
PAPER = SOURCE / "experiments" / "paper"
EX1A = PAPER / "ex1a_rectangle_open6.1.ini"
EX2 = PAPER / "ex2_trapezium_open6.1.ini"
EX4 = PAPER / "ex4_sah_ellipse.ini"


def python_environment(**variables):
    """The environment of a Python subprocess that imports this build's package."""
    return dict(os.environ, PYTHONPATH=str(BUILD / "python"), **variables)


def run_command(*args, cwd=None):
    """`reachgrasp ARGS...`: its exit status, stdout and stderr."""
    return subprocess.run([COMMAND, *map(str, args)], cwd=cwd, capture_output=True, text=True, timeout=600)


def error_message(completed):
    """The message of a command that refused its input: exit status 2, 'error: MESSAGE'."""
    assert completed.returncode == 2, completed
    assert completed.stderr.startswith("error: ") and completed.stderr.endswith("\n"), completed.stderr
    return completed.stderr[len("error: "):-1]


def plain(value):
    """A result as the JSON data it came from: Records as dicts, arrays as lists, NaN as null."""
    if isinstance(value, reachgrasp.Record):
        return {key: plain(item) for key, item in vars(value).items()}
    if isinstance(value, numpy.ndarray):
        return plain(value.tolist())
    if isinstance(value, list):
        return [plain(item) for item in value]
    if isinstance(value, float) and math.isnan(value):
        return None
    return value
