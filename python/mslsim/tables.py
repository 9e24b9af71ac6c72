"""Logs and results as pandas tables (docs/python.md)."""
import gzip
import json

from typing import NamedTuple

import pandas as pd

from . import _mslsim


def _frame(columns):
    data = {}
    for name, column in columns.items():
        if isinstance(column, tuple):  # a category: (codes, names)
            codes, names = column
            data[name] = pd.Categorical.from_codes(codes, categories=names)
        else:
            data[name] = column
    return pd.DataFrame(data, copy=False)


class Log(NamedTuple):
    header: dict
    robots: pd.DataFrame
    ball: pd.DataFrame
    events: pd.DataFrame


def read_log(path):
    """A match or corner log (plain or .gz) as Log(header, robots, ball, events).

    header: the header line as a dict (its "summary" key the last line's, when there is one);
    robots: one row per robot per frame (t_ms int64, team, id, x, y, theta, vx, vy, omega,
    has_ball, role, action); ball: one row per frame (t_ms, x, y, z, vx, vy, vz, play_mode);
    events: one row per event (t_ms, kind, team, id, then each kind's fields, nested ones as
    "a.b"). Parsed in C++; the numeric columns are numpy arrays handed over without a copy.
    """
    columns = _mslsim.read_log_columns(str(path))
    header = columns["header"]
    header["summary"] = columns["summary"]
    return Log(header, _frame(columns["robots"]), _frame(columns["ball"]), _frame(columns["events"]))


def read_result(path_or_result):
    """A corners result (a file, plain or .gz, or the dict corners() returned): episode_results
    as a DataFrame, nested records flattened as "decision.push_rank", "situation.corner_x_sign"."""
    result = path_or_result
    if not isinstance(result, dict):
        path = str(path_or_result)
        opener = gzip.open if path.endswith(".gz") else open
        with opener(path, "rt") as f:
            result = json.load(f)
    if "episode_results" not in result:
        raise ValueError(f"{path_or_result if not isinstance(path_or_result, dict) else 'result'}: "
                         "no episode_results (not a corners result)")
    return pd.json_normalize(result["episode_results"])
