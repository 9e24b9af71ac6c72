// The replay's model: the packed columns of mslsim.replay/1 (tools/replay_data.h) turned back
// into numbers, and the state of the match at any time, interpolated between logged frames.
"use strict";

mslsim.Replay = class {
  constructor(d) {
    this.d = d;
    const f = d.frames, units = d.units;
    this.n = f.count;
    this.strings = d.strings;
    const sum = (deltas, unit) => {
      const out = new Float64Array(this.n);
      let s = 0;
      for (let i = 0; i < this.n; i++) {
        s += deltas[i];
        out[i] = s * unit;
      }
      return out;
    };
    this.t = sum(f.t, units.t);
    this.ball = { x: sum(f.ball.x, units.position), y: sum(f.ball.y, units.position), z: sum(f.ball.z, units.position) };
    this.mode = f.play_mode;
    // The ball as each team saw it (a RefBox log's worldstates), when the data has it.
    this.ballViews = (f.ball_views || []).map((v) => ({ team: v.team, x: sum(v.x, units.position), y: sum(v.y, units.position), present: v.present }));
    this.robots = f.robots.map((r) => ({
      team: r.team,
      id: r.id,
      key: r.team + ":" + r.id,
      x: sum(r.x, units.position),
      y: sum(r.y, units.position),
      theta: sum(r.theta, units.angle),
      present: r.present,
      role: r.role,
      action: r.action,
      hasBall: r.has_ball,
    }));
    this.events = (d.events || []).filter((e) => typeof e.t === "number").sort((a, b) => a.t - b.t);
    this.decisions = {};
    for (const e of d.decisions || []) {
      const key = e.team + ":" + e.id;
      (this.decisions[key] = this.decisions[key] || []).push(e);
    }
    this.goals = this.events.filter((e) => e.kind === "goal" && e.valid !== false);
    this.start = this.n ? this.t[0] : 0;
    // The end: the last frame, or a last event after it (a corner log's goal and outcome).
    this.end = Math.max(this.n ? this.t[this.n - 1] : 0, ...this.events.slice(-1).map((e) => e.t));
  }

  // The last frame at or before t (the first when t precedes it).
  frameAt(t) {
    let lo = 0, hi = this.n - 1;
    if (t <= this.t[0]) return 0;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (this.t[mid] <= t + 1e-9) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  }

  static runAt(runs, i) {
    let lo = 0, hi = runs.length - 1;
    if (hi < 0 || runs[0][0] > i) return null;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (runs[mid][0] <= i) lo = mid;
      else hi = mid - 1;
    }
    return runs[lo][1];
  }

  string(runs, i) {
    const id = mslsim.Replay.runAt(runs, i);
    return id === null ? "" : this.strings[id];
  }

  // The state at time t: frame i, and a step of alpha towards frame i + 1. A jump longer than a
  // robot or ball can move between two frames (a robot put at its place, the ball placed) is not
  // smoothed over.
  stateAt(t) {
    const i = this.frameAt(t);
    const j = Math.min(i + 1, this.n - 1);
    const span = this.t[j] - this.t[i];
    let alpha = span > 0 ? (t - this.t[i]) / span : 0;
    alpha = Math.max(0, Math.min(1, alpha));
    if (alpha < 1e-6) alpha = 0;
    const dt = Math.max(span, 1e-3);
    const lerp = (a, k, maxSpeed) => {
      if (alpha === 0) return a[k === undefined ? i : k];
      const d = a[j] - a[i];
      return Math.abs(d) > maxSpeed * dt ? a[i] : a[i] + alpha * d;
    };
    const kRobotJump = 8, kBallJump = 15;  // m/s: faster than robot (5) or ball (10) ever go
    const ball = { x: lerp(this.ball.x, undefined, kBallJump), y: lerp(this.ball.y, undefined, kBallJump), z: lerp(this.ball.z, undefined, kBallJump) };
    const robots = [];
    for (const r of this.robots) {
      if (!mslsim.Replay.runAt(r.present, i)) continue;
      let theta = r.theta[i];
      if (alpha > 0) {
        let d = r.theta[j] - r.theta[i];
        d = Math.atan2(Math.sin(d), Math.cos(d));
        theta += alpha * d;
      }
      robots.push({
        team: r.team,
        id: r.id,
        key: r.key,
        x: lerp(r.x, undefined, kRobotJump),
        y: lerp(r.y, undefined, kRobotJump),
        theta,
        role: this.string(r.role, i),
        action: this.string(r.action, i),
        hasBall: mslsim.Replay.runAt(r.hasBall, i) === 1,
      });
    }
    const ballViews = this.ballViews.filter((v) => mslsim.Replay.runAt(v.present, i) === 1).map((v) => ({ team: v.team, x: v.x[i], y: v.y[i] }));
    return { t, frame: i, alpha, ball, ballViews, robots, playMode: this.string(this.mode, i) };
  }

  score(t) {
    const s = { home: 0, away: 0 };
    for (const g of this.goals) if (g.t <= t + 1e-9 && (g.team === "home" || g.team === "away")) s[g.team]++;
    return s;
  }

  // The ball's positions over the last `seconds` before frame i (for the trail).
  trail(i, seconds) {
    const out = [];
    for (let k = i; k >= 0 && this.t[i] - this.t[k] <= seconds; k--) out.push([this.ball.x[k], this.ball.y[k], this.t[i] - this.t[k]]);
    return out;
  }

  // The half and its clock from the RefBox's FIRST_HALF / SECOND_HALF commands, when logged.
  half(t) {
    let name = "", since = this.start;
    for (const e of this.events) {
      if (e.t > t + 1e-9) break;
      if (e.kind !== "refbox") continue;
      if (e.command === "FIRST_HALF") [name, since] = ["1st half", e.t];
      else if (e.command === "SECOND_HALF") [name, since] = ["2nd half", e.t];
      else if (e.command === "HALF_TIME") [name, since] = ["half time", e.t];
      else if (e.command === "END_GAME") [name, since] = ["full time", e.t];
    }
    return { name, since };
  }

  // Push plans in force at t: from a push_plan event until the pusher next touches the ball or
  // kPlanSeconds pass.
  plansAt(t) {
    const kPlanSeconds = 3;
    const out = [];
    for (const e of this.events) {
      if (e.t > t + 1e-9) break;
      if (e.kind !== "push_plan" || t - e.t > kPlanSeconds) continue;
      const touched = this.events.some((o) => o.kind === "touch" && o.team === e.team && o.id === e.id && o.t > e.t + 1e-9 && o.t <= t);
      if (!touched) out.push(e);
    }
    return out;
  }

  // Impacts in the last `seconds` before t (a face of a housing lit for a moment).
  impactsAt(t, seconds) {
    return this.events.filter((e) => e.kind === "impact" && e.t <= t + 1e-9 && t - e.t <= seconds);
  }

  outcomeAt(t) {
    let out = null;
    for (const e of this.events) if (e.kind === "outcome" && e.t <= t + 1e-9) out = e;
    return out;
  }
};
