"""A corner selector of one's own: auto plays what it answers, episode by episode exactly the
forced play of that answer (push: the push strategy, pass: handle); what it raises ends the call
with that exception; it is called from several threads, with the episode's seed."""
import threading

import pytest

import mslsim

EPISODES = 6
SEED = 3


def outcomes(result, strategy):
    return {e["episode"]: (e["outcome"], e["time_to_goal_s"]) for e in result["episode_results"]
            if e["strategy"] == strategy}


@pytest.fixture(scope="module")
def forced():
    return mslsim.corners(EPISODES, seed=SEED, threads=2, strategy="push,handle")


@pytest.mark.parametrize("answer, pinned", [("push", "push"), ("pass", "handle")])
def test_an_always_answer_pins_auto_to_the_forced_play(forced, answer, pinned):
    result = mslsim.corners(EPISODES, seed=SEED, threads=2, strategy="auto", selector=lambda d: answer)
    assert outcomes(result, "auto") == outcomes(forced, pinned)
    for e in result["episode_results"]:
        if e["chosen"] != "none":
            assert e["chosen"] == answer
            assert e["decision"]["chosen"] == answer


def test_the_selector_is_given_the_decision_and_the_episode_seed():
    seen = []
    lock = threading.Lock()
    threads = set()

    def note(decision):
        with lock:
            seen.append(decision)
            threads.add(threading.get_ident())
        return decision["free_choice"]

    result = mslsim.corners(EPISODES, seed=SEED, threads=2, strategy="auto", selector=note)
    plain = mslsim.corners(EPISODES, seed=SEED, threads=1, strategy="auto")
    # Answering the built-in free choice is auto itself.
    assert outcomes(result, "auto") == outcomes(plain, "auto")
    assert sorted(d["episode"] for d in seen) == [e["episode"] for e in plain["episode_results"]
                                                   if e["chosen"] != "none"]
    for d in seen:
        assert d["seed"] == SEED
        assert isinstance(d["noise_seed"], int)
        assert 0.0 <= d["push_rank"] <= 1.0 and 0.0 <= d["pass_rank"] <= 1.0
        assert d["free_choice"] in ("push", "pass")
        assert "chosen" not in d
    assert len(threads) >= 1


def test_a_deterministic_selector_gives_the_same_result_for_any_thread_count():
    def by_seed(d):  # a function of the decision and the episode's seed alone
        return "push" if (d["noise_seed"] + d["episode"]) % 2 else "pass"

    one = mslsim.corners(EPISODES, seed=SEED, threads=1, strategy="auto", selector=by_seed)
    two = mslsim.corners(EPISODES, seed=SEED, threads=2, strategy="auto", selector=by_seed)
    one.pop("timing"), two.pop("timing")
    assert one == two


class Refused(Exception):
    pass


def test_an_exception_in_the_selector_ends_the_call_with_it(scratch):
    def refuse(decision):
        raise Refused(f"no corners today (episode {decision['episode']})")

    with pytest.raises(Refused, match="no corners today"):
        mslsim.corners(EPISODES, seed=SEED, threads=2, strategy="auto", selector=refuse)
    # The module is still usable afterwards.
    assert mslsim.corners(1, seed=SEED, threads=1, strategy="push")["strategies"]["push"]["episodes"] == 1


def test_an_answer_other_than_push_or_pass_is_a_value_error():
    with pytest.raises(ValueError, match="expected \"push\" or \"pass\""):
        mslsim.corners(2, seed=SEED, threads=1, strategy="auto", selector=lambda d: "dribble")
    with pytest.raises(TypeError):
        mslsim.corners(1, selector="push")


def test_forced_strategies_never_ask_the_selector():
    calls = []
    mslsim.corners(3, seed=SEED, threads=1, strategy="push,handle", selector=lambda d: calls.append(d) or "push")
    assert calls == []
