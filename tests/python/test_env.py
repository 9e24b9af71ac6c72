"""The Gymnasium-style environments: the API's shapes and conventions, a random and a scripted
policy on each."""
import numpy as np

import mslsim


def test_corner_decision_env_random_and_scripted_policies():
    env = mslsim.CornerDecisionEnv()
    assert env.action_space.n == 2
    env.action_space.seed(7)
    random_goals, scripted_goals = 0.0, 0.0
    forced = mslsim.corners(4, seed=11, threads=2, strategy="push,handle")
    goals = {(e["episode"], e["strategy"]): e["outcome"] == "goal" for e in forced["episode_results"]}
    for episode_seed in (11,):
        obs, info = env.reset(seed=episode_seed)
        assert env.observation_space.contains(obs)
        assert obs.shape == (len(env.FEATURES),)
        action = env.action_space.sample()
        obs2, reward, terminated, truncated, info2 = env.step(action)
        assert terminated and not truncated
        assert reward in (0.0, 1.0)
        # The reward is the forced play's goal on the same situation (episode 0 of that seed).
        assert reward == float(goals[(0, "push" if action == 1 else "handle")])
        random_goals += reward
    # Scripted: the better ranking (the push when it ranks above the pass).
    for seed in (1, 2):
        obs, info = env.reset(seed=seed)
        push = obs[0] > obs[1]
        _, reward, terminated, _, info = env.step("push" if push else "pass")
        assert terminated
        assert info["chosen"] in ("push", "pass", "none")
        scripted_goals += reward
    assert 0.0 <= random_goals + scripted_goals <= 3.0


def test_robot_motion_env_a_scripted_controller_reaches_the_target_and_random_moves_do_not():
    env = mslsim.RobotMotionEnv(max_steps=150)
    obs, info = env.reset(seed=5)
    first_obs = obs
    assert env.observation_space.contains(obs)
    assert env.action_space.shape == (3,)
    # Scripted: a proportional controller in the robot frame, clipped by the action space.
    total, steps = 0.0, 0
    while True:
        action = np.clip([2.0 * obs[0], 2.0 * obs[1], 2.0 * obs[2]], env.action_space.low, env.action_space.high)
        obs, reward, terminated, truncated, info = env.step(action)
        total += reward
        steps += 1
        if terminated or truncated:
            break
    assert terminated, info
    assert info["distance"] <= env.reach
    # The rewards add up to the distance and heading error gained from the start to the end.
    d0, h0 = np.hypot(first_obs[0], first_obs[1]), abs(first_obs[2])
    expected = (d0 - info["distance"]) + env.heading_weight * (h0 - info["heading_error"])
    assert abs(total - expected) < 1e-9
    # Random actions from the same start: reaching the target within as many steps is not expected.
    env.action_space.seed(3)
    obs, _ = env.reset(seed=5)
    first = np.hypot(obs[0], obs[1])
    for _ in range(steps):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        if terminated or truncated:
            break
    assert not terminated
    assert info["distance"] > env.reach and first >= env.min_distance
    # The same seed, the same episode.
    a, _ = env.reset(seed=9)
    b, _ = env.reset(seed=9)
    assert np.array_equal(a, b)
