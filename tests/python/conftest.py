"""Shared helpers of the Python module's tests: the binary, a scratch folder."""
import json
import os
import subprocess

import pytest

BINARY = os.environ.get("MSLSIM_BINARY", "mslsim")


def run_cli(*args):
    """The command line's (exit code, stdout, stderr)."""
    p = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def cli_result(*args):
    code, out, err = run_cli(*args, "--json", "-", "--quiet")
    assert code == 0, err
    return json.loads(out)


def without_timing(result):
    return {k: v for k, v in result.items() if k != "timing"}


@pytest.fixture
def scratch(tmp_path):
    return tmp_path
