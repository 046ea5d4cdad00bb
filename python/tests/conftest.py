"""Fixtures of the Python module's tests: the repository, the `omnisteer` program of the same
build (to compare with) and a runner for it.

The module is imported from PYTHONPATH (build/<preset>/python); the program is taken from the
same build tree (build/<preset>/apps/omnisteer/omnisteer), or from $OMNISTEER_PROGRAM.
"""
import os
import pathlib
import subprocess

import pytest

import omnisteer

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def repo():
    return REPO


@pytest.fixture(scope="session")
def program():
    given = os.environ.get("OMNISTEER_PROGRAM")
    path = (pathlib.Path(given) if given else
            pathlib.Path(omnisteer.__file__).resolve().parent.parent / "apps" / "omnisteer" / "omnisteer")
    assert path.is_file(), f"the omnisteer program of this build is missing: {path} (set OMNISTEER_PROGRAM)"
    return path


@pytest.fixture(scope="session")
def cli(program):
    """Runs `omnisteer ARGS…`; returns the CompletedProcess (text)."""
    def run(*args, check=True):
        done = subprocess.run([str(program), *map(str, args)], capture_output=True, text=True,
                              cwd=REPO)
        if check and done.returncode != 0:
            raise AssertionError(f"omnisteer {' '.join(map(str, args))} exited {done.returncode}:\n"
                                 f"{done.stderr}")
        return done
    return run


def read_csv(path):
    """A CSV file as (header, columns of text): the cells exactly as written."""
    lines = pathlib.Path(path).read_text().splitlines()
    header = lines[0].split(",")
    rows = [line.split(",") for line in lines[1:]]
    return header, [[row[i] for row in rows] for i in range(len(header))]


def general9(value):
    """A number as the result files write it: 9 significant digits, printf's %.9g
    (omnisteer/io/number_text.h)."""
    return "%.9g" % value
