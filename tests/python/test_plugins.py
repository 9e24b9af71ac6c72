"""Plugin teams at the command line and from Python: refused with exit 2 naming the file; the
examples play corners and a tournament against thesis2013."""
import json
import os

import pytest

import mslsim
from conftest import run_cli, without_timing

EXAMPLES = os.environ.get("MSLSIM_EXAMPLES_DIR", "build/examples")


def write_team(folder, plugin):
    path = folder / "team.json"
    path.write_text(json.dumps({"name": "mine", "extends": "thesis2013", "plugin": plugin}))
    return path


@pytest.mark.parametrize("make, why", [
    (lambda d: "missing.so", "no such file"),
    (lambda d: (d / "text.so").write_text("not a library") and "text.so", "not a shared library"),
])
def test_a_team_naming_a_missing_or_non_plugin_file_is_exit_2_naming_it(tmp_path, make, why):
    plugin = make(tmp_path)
    team = write_team(tmp_path, plugin)
    code, _, err = run_cli("corners", "--episodes", 1, "--home", team)
    assert code == 2
    assert str(team) in err and plugin in err and why in err
    with pytest.raises(ValueError, match=why):
        mslsim.corners(1, home=str(team))


def test_the_example_teams_play_corners_and_a_tournament_against_thesis2013():
    striker = os.path.join(EXAMPLES, "striker_team.json")
    selector = os.path.join(EXAMPLES, "corner_selector.json")
    corners = mslsim.corners(2, seed=1, threads=2, home=selector, strategy="auto")
    assert corners["teams"]["home"]["name"] == "corner_selector"
    assert corners["strategies"]["auto"]["episodes"] == 2
    plain = mslsim.corners(2, seed=1, threads=2, home=striker, strategy="handle")
    assert plain["strategies"]["handle"]["episodes"] == 2
    t = mslsim.tournament([striker, selector, "thesis2013"], games=1, half_duration=4, threads=2)
    assert t["games_played"] == t["games_total"] == 6
    assert sorted(s["team"] for s in t["standings"]) == ["corner_selector", "striker", "thesis2013"]
    # The same games at the command line, and for any thread count.
    code, out, err = run_cli("tournament", "--teams", f"{striker},{selector},thesis2013", "--games", 1,
                             "--half-duration", 4, "--threads", 1, "--json", "-", "--quiet")
    assert code == 0, err
    assert without_timing(json.loads(out)) == without_timing(t)
