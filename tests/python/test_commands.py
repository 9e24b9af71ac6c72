"""The module's commands equal the command line's results outside timing, and bad arguments
raise ValueError with the message the command line prints."""
import pytest

import mslsim
from conftest import cli_result, run_cli, without_timing


def test_corners_equal_the_command_line_outside_timing():
    cli = cli_result("corners", "--episodes", 3, "--seed", 5, "--threads", 2)
    py = mslsim.corners(3, seed=5, threads=2)
    assert py["schema"] == "mslsim.corners/1"
    assert without_timing(py) == without_timing(cli)


def test_corners_with_strategies_and_sets_equal_the_command_line():
    cli = cli_result("corners", "--episodes", 2, "--seed", 2, "--threads", 1, "--strategy", "push,auto",
                     "--set", "corner.duration=6")
    by_list = mslsim.corners(2, seed=2, threads=1, strategy=["push", "auto"], set=["corner.duration=6"])
    by_dict = mslsim.corners(2, seed=2, threads=2, strategy="push,auto", set={"corner.duration": 6})
    assert without_timing(by_list) == without_timing(cli)
    assert without_timing(by_dict) == without_timing(cli)


def test_match_equals_the_command_line_outside_timing():
    cli = cli_result("match", "--seed", 3, "--half-duration", 5)
    py = mslsim.match(seed=3, half_duration=5)
    assert without_timing(py) == without_timing(cli)


def test_sweep_equals_the_command_line_outside_timing():
    cli = cli_result("sweep", "--param", "agents.skill_selector.weights.push=0.5,1", "--episodes", 2, "--threads", 2)
    py = mslsim.sweep("agents.skill_selector.weights.push=0.5,1", episodes=2, threads=2)
    assert without_timing(py) == without_timing(cli)


def test_tournament_equals_the_command_line_outside_timing():
    cli = cli_result("tournament", "--teams", "thesis2013,rigid_planner", "--games", 1, "--half-duration", 3,
                     "--threads", 2)
    py = mslsim.tournament(["thesis2013", "rigid_planner"], games=1, half_duration=3, threads=2)
    assert without_timing(py) == without_timing(cli)


def cli_message(*args):
    code, _, err = run_cli(*args)
    assert code == 2
    first = err.strip().splitlines()[0]
    return first.removeprefix("mslsim: error: ")


@pytest.mark.parametrize("cli_args, call", [
    (("corners", "--episodes", 1, "--set", "impact.e_n=7"), lambda: mslsim.corners(1, set="impact.e_n=7")),
    (("corners", "--episodes", 1, "--set", "no.such_key=1"), lambda: mslsim.corners(1, set={"no.such_key": 1})),
    (("corners", "--episodes", 1, "--home", "no_such_team"), lambda: mslsim.corners(1, home="no_such_team")),
    (("corners", "--episodes", -2), lambda: mslsim.corners(-2)),
    (("match", "--away", "no_such_team"), lambda: mslsim.match(away="no_such_team")),
    (("sweep", "--param", "nokey"), lambda: mslsim.sweep("nokey")),
    (("tournament", "--teams", "thesis2013,nobody", "--games", 1), lambda: mslsim.tournament("thesis2013,nobody", 1)),
])
def test_bad_arguments_raise_value_error_with_the_command_lines_message(cli_args, call):
    expected = cli_message(*cli_args)
    with pytest.raises(ValueError) as e:
        call()
    assert str(e.value) == expected


def test_a_strategy_outside_the_list_is_a_value_error_naming_it():
    with pytest.raises(ValueError, match="--strategy"):
        mslsim.corners(1, strategy="sideways")


def test_draws_other_than_one_are_refused_until_the_batch_has_them():
    with pytest.raises(ValueError, match="--draws"):
        mslsim.corners(1, draws=2)
