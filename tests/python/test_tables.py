"""Logs as tables: read_log's columns against a second reading of the same log with Python's
json module; plain and gzip alike; read_result against the result's own records."""
import gzip
import json
import os
import resource
import time

import numpy as np
import pandas as pd
import pytest

import mslsim


@pytest.fixture(scope="module")
def logs(tmp_path_factory):
    folder = tmp_path_factory.mktemp("logs")
    plain, packed = folder / "m.log", folder / "m.log.gz"
    mslsim.match(seed=4, half_duration=8, log=str(plain))
    mslsim.match(seed=4, half_duration=8, log=str(packed))
    return plain, packed


def records(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def test_the_tables_hold_every_frame_robot_and_event_of_the_log(logs):
    plain, _ = logs
    lines = records(plain)
    frames = [r for r in lines if r["type"] == "frame"]
    events = [r for r in lines if r["type"] == "event"]
    log = mslsim.read_log(plain)
    assert log.header["schema"] == lines[0]["schema"] and log.header["seed"] == 4
    assert log.header["summary"]["score"] == lines[-1]["score"]
    robots = [(f["t"], r) for f in frames for r in f["robots"]]
    assert len(log.robots) == len(robots)
    assert len(log.ball) == len(frames)
    assert len(log.events) == len(events)
    assert log.robots["t_ms"].dtype == np.int64
    assert list(log.robots.columns[:12]) == ["t_ms", "team", "id", "x", "y", "theta", "vx", "vy", "omega",
                                             "has_ball", "role", "action"]
    rng = np.random.default_rng(1)
    for i in rng.integers(0, len(robots), 50):
        t, r = robots[i]
        row = log.robots.iloc[i]
        assert row["t_ms"] == round(t * 1000)
        assert (row["team"], row["id"], row["has_ball"]) == (r["team"], r["id"], r["has_ball"])
        assert (row["x"], row["y"], row["theta"], row["vx"], row["vy"], row["omega"]) == \
            (r["x"], r["y"], r["theta"], r["vx"], r["vy"], r["omega"])
        assert (row["role"] if isinstance(row["role"], str) else "") == r["role"]
        assert (row["action"] if isinstance(row["action"], str) else "") == r["action"]
    for i in rng.integers(0, len(frames), 20):
        b, row = frames[i]["ball"], log.ball.iloc[i]
        assert [row[k] for k in ("x", "y", "z", "vx", "vy", "vz")] == [b[k] for k in ("x", "y", "z", "vx", "vy", "vz")]
    kinds = pd.Series([e["kind"] for e in events])
    assert (log.events["kind"].astype(str).values == kinds.values).all()
    touches = [e for e in events if e["kind"] == "touch"]
    if touches:
        rows = log.events[log.events["kind"] == "touch"]
        assert list(rows["how"]) == [e["how"] for e in touches]
        assert list(rows["id"]) == [e["id"] for e in touches]


def test_gzip_reads_as_plain(logs):
    plain, packed = logs
    a, b = mslsim.read_log(plain), mslsim.read_log(packed)
    pd.testing.assert_frame_equal(a.robots, b.robots)
    pd.testing.assert_frame_equal(a.ball, b.ball)
    pd.testing.assert_frame_equal(a.events, b.events)


def test_what_is_not_a_log_is_a_value_error_naming_it(tmp_path):
    bad = tmp_path / "bad.log"
    bad.write_text('{"schema": "mslsim.corners/1"}\n')
    with pytest.raises(ValueError, match="bad.log"):
        mslsim.read_log(bad)
    with pytest.raises(ValueError, match="missing.log"):
        mslsim.read_log(tmp_path / "missing.log")


def test_read_result_gives_the_episode_records(tmp_path):
    result = mslsim.corners(3, seed=2, threads=2, strategy="push,auto")
    path = tmp_path / "r.json.gz"
    with gzip.open(path, "wt") as f:
        json.dump(result, f)
    table = mslsim.read_result(path)
    assert len(table) == len(result["episode_results"]) == 6
    assert list(table["outcome"]) == [e["outcome"] for e in result["episode_results"]]
    pd.testing.assert_frame_equal(table, mslsim.read_result(result))
    if "decision.push_rank" in table:
        with_decision = [e for e in result["episode_results"] if "decision" in e]
        assert table["decision.push_rank"].dropna().tolist() == [e["decision"]["push_rank"] for e in with_decision]
