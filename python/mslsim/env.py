"""Gymnasium-style environments over the bindings (docs/python.md).

They follow the Gymnasium API's conventions without needing the package (Debian 12 does not carry
it): reset(seed=None, options=None) -> (observation, info); step(action) -> (observation, reward,
terminated, truncated, info); observation_space and action_space are Box or Discrete below, with
sample(), contains() and seed().
"""
import numpy as np

from . import _mslsim


class Discrete:
    """The integers 0 .. n-1."""

    def __init__(self, n, seed=None):
        self.n = int(n)
        self.shape = ()
        self.dtype = np.int64
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def sample(self):
        return int(self._rng.integers(self.n))

    def contains(self, x):
        return isinstance(x, (int, np.integer)) and 0 <= int(x) < self.n

    def __repr__(self):
        return f"Discrete({self.n})"


class Box:
    """Real vectors with elementwise bounds low <= x <= high (infinite bounds allowed)."""

    def __init__(self, low, high, shape=None, dtype=np.float64, names=None, seed=None):
        shape = shape if shape is not None else np.shape(low)
        self.low = np.broadcast_to(np.asarray(low, dtype=dtype), shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=dtype), shape).copy()
        self.shape = tuple(shape)
        self.dtype = dtype
        self.names = list(names) if names is not None else None
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def sample(self):
        lo = np.where(np.isfinite(self.low), self.low, -1.0)
        hi = np.where(np.isfinite(self.high), self.high, 1.0)
        return self._rng.uniform(lo, hi).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low}, {self.high}, {self.shape})"


class CornerDecisionEnv:
    """The corner play's one decision as a one-step episode.

    reset(seed) sets up corner episode 0 of the benchmark at that seed (auto strategy) and returns
    the decision-time features the corner decision record holds (FEATURES) and, in info, the whole
    decision dict a selector is given. step(action) plays the episode with that play: action 1 (or
    "push") is the push, 0 (or "pass") ball handling; reward 1.0 for a goal, else 0.0; the episode
    then terminates. Playing a play is exact: auto plays exactly the forced play it chose.
    """

    FEATURES = ("push_rank", "pass_rank", "push_soft", "pass_soft", "free_choice_push", "at_setup")
    ACTIONS = ("pass", "push")

    def __init__(self, home=None, away=None, set=None, config=None, decide=None):
        self._kw = dict(home=home, away=away, set=set, config=config, decide=decide)
        self.observation_space = Box(np.zeros(len(self.FEATURES)), np.ones(len(self.FEATURES)),
                                     names=self.FEATURES)
        self.action_space = Discrete(2)
        self._seed = None
        self._decision = None
        self._done = True

    def _observe(self, d):
        if d is None:
            return np.zeros(len(self.FEATURES))
        values = dict(d)
        values["free_choice_push"] = 1.0 if d.get("free_choice") == "push" else 0.0
        values["at_setup"] = 1.0 if d.get("at") == "setup" else 0.0
        return np.clip(np.array([float(values.get(k) or 0.0) for k in self.FEATURES]), 0.0, 1.0)

    def reset(self, seed=None, options=None):
        if seed is None:
            seed = 1 if self._seed is None else self._seed + 1
        self._seed = int(seed)
        seen = []

        def capture(decision):
            seen.append(decision)
            return decision["free_choice"]

        _mslsim.corners(1, seed=self._seed, threads=1, strategy="auto", selector=capture, **self._kw)
        self._decision = seen[0] if seen else None
        self._done = False
        return self._observe(self._decision), {"decision": self._decision, "seed": self._seed}

    def step(self, action):
        if self._done:
            raise RuntimeError("step() after the episode ended: call reset()")
        play = action if isinstance(action, str) else self.ACTIONS[int(action)]
        if play not in self.ACTIONS:
            raise ValueError(f"action {action!r}: expected 0 (pass), 1 (push), 'pass' or 'push'")
        result = _mslsim.corners(1, seed=self._seed, threads=1, strategy="auto",
                                 selector=lambda _decision: play, **self._kw)
        record = result["episode_results"][0]
        self._done = True
        reward = 1.0 if record["outcome"] == "goal" else 0.0
        info = {"outcome": record["outcome"], "chosen": record["chosen"], "record": record}
        return self._observe(self._decision), reward, True, False, info


class RobotMotionEnv:
    """One robot's motion: drive home robot 1, alone on the field, to a target pose.

    reset(seed) places the robot and a target at seeded random places in the own half (at least
    min_distance apart). The observation is the target in the robot's frame and the robot's own
    velocity: (dx, dy, dtheta, vx, vy, omega) (m, rad, m/s, rad/s; dx forward, dy left). An action
    (vx, vy, omega) is a robot-frame velocity command held for `period` seconds (the engine's
    limits apply to it); the reward is the distance gained towards the target (m) minus
    heading_weight times the heading error gained. Terminated within `reach` m and `reach_angle`
    rad of the target; truncated after max_steps actions.
    """

    def __init__(self, period=0.05, max_steps=200, reach=0.1, reach_angle=0.2, min_distance=1.0,
                 heading_weight=0.1, set=None, config=None):
        self.period, self.max_steps, self.reach, self.reach_angle = period, max_steps, reach, reach_angle
        self.min_distance, self.heading_weight = min_distance, heading_weight
        self._kw = dict(set=set, config=config)
        probe = _mslsim.MotionWorld(1, **self._kw)
        self._steps_per_action = max(1, int(round(period / probe.dt)))
        v, w = probe.max_speed, probe.max_omega
        self.action_space = Box([-v, -v, -w], [v, v, w], names=("vx", "vy", "omega"))
        inf = np.inf
        self.observation_space = Box([-inf, -inf, -np.pi, -inf, -inf, -inf], [inf, inf, np.pi, inf, inf, inf],
                                     names=("dx", "dy", "dtheta", "vx", "vy", "omega"))
        self._world = None

    @staticmethod
    def _wrap(a):
        return (a + np.pi) % (2.0 * np.pi) - np.pi

    def _observe(self):
        x, y, th, vx, vy, om = self._world.state()
        gx, gy, gth = self._target
        c, s = np.cos(th), np.sin(th)
        dx, dy = gx - x, gy - y
        # the target and the velocity in the robot frame (x forward, y left)
        return np.array([c * dx + s * dy, -s * dx + c * dy, self._wrap(gth - th), c * vx + s * vy, -s * vx + c * vy, om])

    def _errors(self, obs):
        return float(np.hypot(obs[0], obs[1])), abs(float(obs[2]))

    def reset(self, seed=None, options=None):
        rng = np.random.default_rng(seed)
        self._world = _mslsim.MotionWorld(0 if seed is None else int(seed), **self._kw)
        hl, hw = self._world.half_length, self._world.half_width
        while True:
            start = (rng.uniform(-hl + 1, -1), rng.uniform(-hw + 1, hw - 1), rng.uniform(-np.pi, np.pi))
            target = (rng.uniform(-hl + 1, -1), rng.uniform(-hw + 1, hw - 1), rng.uniform(-np.pi, np.pi))
            if np.hypot(start[0] - target[0], start[1] - target[1]) >= self.min_distance:
                break
        self._world.place(*start)
        self._target = target
        self._t = 0
        obs = self._observe()
        return obs, {"target": target, "start": start}

    def step(self, action):
        if self._world is None:
            raise RuntimeError("step() before reset()")
        a = np.asarray(action, dtype=float)
        if a.shape != (3,):
            raise ValueError(f"action {action!r}: expected (vx, vy, omega)")
        a = np.clip(a, self.action_space.low, self.action_space.high)
        before = self._errors(self._observe())
        self._world.drive(float(a[0]), float(a[1]), float(a[2]), self._steps_per_action)
        self._t += 1
        obs = self._observe()
        after = self._errors(obs)
        reward = (before[0] - after[0]) + self.heading_weight * (before[1] - after[1])
        terminated = after[0] <= self.reach and after[1] <= self.reach_angle
        truncated = not terminated and self._t >= self.max_steps
        return obs, reward, terminated, truncated, {"distance": after[0], "heading_error": after[1],
                                                    "time": self._world.time}
