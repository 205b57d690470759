"""Shared settings of the Python module's tests: the program beside the module, short scenes."""
import os
import pathlib
import subprocess

import pytest

BIN = os.environ.get("VIBROPISTON_BIN", "vibropiston")
SOURCE = pathlib.Path(os.environ.get("VIBROPISTON_SOURCE", pathlib.Path(__file__).resolve().parents[2]))

# The default scene, shortened (the command line's --set for the same keys).
SHORT = {"duration": 2000, "transient": 500, "trajectories": 2}


def cli(*args, check=True):
    """Runs the vibropiston program; returns the CompletedProcess."""
    done = subprocess.run([BIN, *map(str, args)], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError("vibropiston %s: exit %d: %s" % (" ".join(map(str, args)), done.returncode, done.stderr))
    return done


def sets(keys):
    out = []
    for k, v in keys.items():
        out += ["--set", "%s=%s" % (k, v)]
    return out


@pytest.fixture(scope="session")
def cli_short_run(tmp_path_factory):
    """`vibropiston run --out DIR` of the shortened default scene (once per session)."""
    out = tmp_path_factory.mktemp("cli_short")
    cli("run", "--quiet", "--threads", "2", "--out", out, *sets(SHORT))
    return out
