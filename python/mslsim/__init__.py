"""mslsim from Python: the simulator's commands, logs as tables, your own corner selector.

corners(), match(), sweep() and tournament() run the same code as the command line and return
its JSON result as a dict (equal outside "timing"). See docs/python.md.
"""
from ._mslsim import corners, match, sweep, tournament, version  # noqa: F401
from .tables import read_log, read_result  # noqa: F401
from .env import CornerDecisionEnv, RobotMotionEnv, Box, Discrete  # noqa: F401

__all__ = ["corners", "match", "sweep", "tournament", "version", "read_log", "read_result",
           "CornerDecisionEnv", "RobotMotionEnv", "Box", "Discrete"]
