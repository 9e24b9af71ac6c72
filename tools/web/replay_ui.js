// The replay page's controls: play, pause, speed, scrub, frame steps, keys, the event time line
// and list, the robot panel, #t=SECONDS; and the one draw() that ties them together.
"use strict";

mslsim.eventKinds = {
  goal: { lane: 0, colour: "#111", label: "goals" },
  outcome: { lane: 0, colour: "#e0a800", label: "outcome" },
  refbox: { lane: 1, colour: "#607d8b", label: "RefBox" },
  foul: { lane: 2, colour: "#c62828", label: "fouls" },
  out: { lane: 2, colour: "#8d6e63", label: "out of play" },
  push_plan: { lane: 3, colour: "#f9a825", label: "push plans" },
  push: { lane: 3, colour: "#f57f17", label: "pushes" },
  touch: { lane: 3, colour: "#9ccc65", label: "other touches" },
  impact: { lane: 4, colour: "#5e35b1", label: "impacts" },
};
mslsim.laneNames = ["goals", "RefBox", "fouls, out", "touches", "impacts"];
// A touch by the push action (docs/design.md §5c) is a kind of its own in the time line and the list.
mslsim.kindOf = (e) => (e.kind === "touch" && e.how === "push" ? "push" : e.kind);

mslsim.describe = function (e) {
  const who = e.team ? e.team + (e.id !== undefined && e.id !== null ? " " + e.id : "") : "";
  switch (e.kind) {
    case "goal": {
      const by = e.scorer ? " by " + e.scorer.team + " " + e.scorer.id : "";
      const own = e.own_goal ? " (own goal)" : "";
      return (e.valid === false ? "no goal (" + (e.reason || "invalid") + ")" : "GOAL " + (e.team || "")) + by + own;
    }
    case "refbox": return e.command + (e.team ? " " + e.team : "");
    case "foul": return "foul " + who + (e.rule ? ": " + e.rule : "");
    case "out": return "out over the " + e.line + " line" + (e.last_touch ? " (last " + e.last_touch.team + " " + e.last_touch.id + ")" : "");
    case "touch": return who + " " + (e.how || "touch");
    case "impact": {  // v_in, v_out: velocity vectors [x, y] (mslsim.log/2), or speeds
      const speed = (v) => (typeof v === "number" ? v : mslsim.point(v) ? Math.hypot(...mslsim.point(v)) : null);
      const a = speed(e.v_in), b = speed(e.v_out);
      return "impact " + who + " face " + e.face + (a !== null && b !== null ? " " + a.toFixed(2) + " → " + b.toFixed(2) + " m/s" : "");
    }
    case "push_plan": return "push plan " + who + (e.action ? " (" + e.action + ")" : "") + (typeof e.phi_s === "number" ? " φs " + e.phi_s.toFixed(2) : "");
    case "outcome": return "outcome: " + (e.outcome || e.result || JSON.stringify(e));
    case "set_piece_taken": return "set piece taken " + who;
    default: return e.kind + (who ? " " + who : "");
  }
};

// The address shows the time on pause, so that it can be passed on (replaceState: no hashchange).
mslsim.setHash = function (t) {
  try {
    history.replaceState(null, "", "#t=" + t.toFixed(3));
  } catch (e) {  // some browsers refuse it for file:// pages; the address then stays as it was
  }
};

mslsim.ReplayApp = class {
  constructor(data) {
    this.d = data;
    this.replay = new mslsim.Replay(data);
    this.canvas = document.getElementById("field");
    this.painter = new mslsim.Painter(this.canvas, data);
    this.t = this.replay.start;
    this.playing = false;
    this.speed = 1;
    this.selected = null;
    this.$ = (id) => document.getElementById(id);
    this.eventKindsShown = new Set(Object.keys(mslsim.eventKinds).filter((k) => k !== "touch"));
    this.buildHeader();
    this.buildLegend();
    this.bindControls();
    this.buildEventFilters();
    this.painter.layout();
    window.addEventListener("resize", () => {
      this.painter.layout();
      this.buildTimeline();
      this.draw();
    });
    window.addEventListener("hashchange", () => this.seekFromHash());
    this.buildTimeline();
    this.buildEventList();
    this.seekFromHash(true);
  }

  buildHeader() {
    const h = this.d.header;
    const parts = [this.painter.teamName("home") + " v " + this.painter.teamName("away")];
    if (h.episode !== undefined) parts.push("corner episode " + h.episode);
    if (h.strategy) parts.push("strategy " + h.strategy);
    if (h.situation && typeof h.situation === "object") {
      const s = h.situation;
      const spot = mslsim.point(s.spot) || mslsim.point(s);
      if (s.side || s.corner) parts.push("corner " + (s.side || s.corner));
      if (spot) parts.push("spot (" + spot[0].toFixed(2) + ", " + spot[1].toFixed(2) + ")");
    }
    parts.push("seed " + h.seed);
    if (h.version) parts.push("mslsim " + h.version);
    this.$("title").textContent = parts.join(" · ");
    document.title = parts[0] + " — mslsim replay";
  }

  buildLegend() {
    const legend = this.$("legend");
    legend.append(mslsim.el("h2", {}, "Legend"));
    for (const [team, dir] of [["home", "→ attacks the goal on the right (+y)"], ["away", "← attacks the goal on the left (−y)"]]) {
      legend.append(mslsim.el("div", { class: "row" },
        mslsim.el("span", { class: "swatch", style: "background:" + this.painter.colours[team] }),
        mslsim.el("b", {}, this.painter.teamName(team)), " (" + team + ") ", mslsim.el("span", { class: "arrow" }, dir)));
    }
    legend.append(mslsim.el("div", { class: "row hint" },
      "Yellow edge: the front face with the ball mouth. Ring: holds the ball. Orange: the ball, its shadow on the floor, ",
      "raised by its height; trail: its last 2 s. Yellow cross and ring: a push plan's point of intercept and target. ",
      "Roles: GK goalkeeper, AM/AA attacker main/assist, DM/DA/DA2 defender main/assists."));
  }

  bindControls() {
    const $ = this.$;
    $("play").onclick = () => this.setPlaying(!this.playing);
    $("to-start").onclick = () => this.seek(this.replay.start);
    $("step-back").onclick = () => this.stepFrames(-1);
    $("step-forward").onclick = () => this.stepFrames(1);
    $("speed").onchange = (e) => (this.speed = Number(e.target.value));
    const scrub = $("scrub");
    scrub.min = this.replay.start;
    scrub.max = this.replay.end;
    scrub.step = 0.05;
    scrub.oninput = () => this.seek(Number(scrub.value));
    for (const id of ["show-ids", "show-roles", "show-actions", "show-trail", "show-plans"]) $(id).onchange = () => this.draw();
    this.canvas.addEventListener("click", (e) => {
      const rect = this.canvas.getBoundingClientRect();
      const hit = this.painter.robotAt(this.drawn, e.clientX - rect.left, e.clientY - rect.top);
      this.selected = hit ? hit.team + ":" + hit.id : null;
      this.draw();
    });
    document.addEventListener("keydown", (e) => this.key(e));
  }

  key(e) {
    if (e.target && (e.target.tagName === "INPUT" && e.target.type !== "range" && e.target.type !== "checkbox")) return;
    const toggle = (id) => {
      this.$(id).checked = !this.$(id).checked;
      this.draw();
    };
    const speeds = [0.25, 0.5, 1, 2, 4, 8];
    const k = speeds.indexOf(this.speed);
    const actions = {
      " ": () => this.setPlaying(!this.playing),
      ArrowLeft: () => (e.shiftKey ? this.seek(this.t - 5) : this.stepFrames(-1)),
      ArrowRight: () => (e.shiftKey ? this.seek(this.t + 5) : this.stepFrames(1)),
      ArrowUp: () => this.setSpeed(speeds[Math.min(speeds.length - 1, k + 1)]),
      ArrowDown: () => this.setSpeed(speeds[Math.max(0, k - 1)]),
      Home: () => this.seek(this.replay.start),
      End: () => this.seek(this.replay.end),
      i: () => toggle("show-ids"),
      r: () => toggle("show-roles"),
      a: () => toggle("show-actions"),
      t: () => toggle("show-trail"),
    };
    const f = actions[e.key];
    if (!f) return;
    e.preventDefault();
    f();
  }

  setSpeed(s) {
    this.speed = s;
    this.$("speed").value = String(s);
  }

  setPlaying(on) {
    this.playing = on && this.t < this.replay.end;
    this.$("play").innerHTML = this.playing ? "&#x25AE;&#x25AE;" : "&#x25B6;";
    if (!this.playing) {
      mslsim.setHash(this.t);
      return;
    }
    let last = performance.now();
    const tick = (now) => {
      if (!this.playing) return;
      this.t = Math.min(this.replay.end, this.t + ((now - last) / 1000) * this.speed);
      last = now;
      this.draw();
      if (this.t >= this.replay.end) this.setPlaying(false);
      else requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }

  stepFrames(n) {
    const r = this.replay;
    let i = r.frameAt(this.t);
    if (n < 0 && this.t > r.t[i] + 1e-6) n += 1;  // between frames: back to the one before first
    i = Math.max(0, Math.min(r.n - 1, i + n));
    this.setPlaying(false);
    this.seek(r.t[i]);
  }

  seek(t) {
    this.t = Math.max(this.replay.start, Math.min(this.replay.end, t));
    this.draw();
  }

  // #t=SECONDS, and &robot=TEAM:ID to open with a robot's decisions shown.
  seekFromHash(first) {
    const robot = /(?:^#|&)robot=(home|away):(\d+)/.exec(location.hash);
    if (robot) this.selected = robot[1] + ":" + robot[2];
    const m = /(?:^#|&)t=([0-9.eE+-]+)/.exec(location.hash);
    const t = m ? Number(m[1]) : this.replay.start;
    this.seek(isFinite(t) ? t : this.replay.start);
    if (first) mslsim.ready();
  }

  options() {
    const $ = this.$;
    return { ids: $("show-ids").checked, roles: $("show-roles").checked, actions: $("show-actions").checked, trail: $("show-trail").checked, plans: $("show-plans").checked, selected: this.selected };
  }

  draw() {
    const r = this.replay, state = r.stateAt(this.t);
    this.drawn = this.painter.draw(r, state, this.options());
    const score = r.score(this.t);
    this.$("score").innerHTML = "";
    this.$("score").append(mslsim.el("span", { class: "home" }, this.painter.teamName("home") + " " + score.home), " – ",
      mslsim.el("span", { class: "away" }, score.away + " " + this.painter.teamName("away")));
    const half = r.half(this.t);
    this.$("clock").textContent = (half.name ? half.name + " " + mslsim.clock(this.t - half.since) + "  ·  " : "") + "t = " + this.t.toFixed(2) + " s";
    this.$("mode").textContent = state.playMode || "–";
    this.$("mode").className = state.playMode;
    const outcome = r.outcomeAt(this.t);
    this.$("outcome").textContent = outcome ? mslsim.describe(outcome) : "";
    this.$("scrub").value = this.t;
    this.$("time").textContent = this.t.toFixed(2) + " / " + r.end.toFixed(2) + " s";
    this.moveCursor();
    this.markPastEvents();
    this.showRobot(state);
    // What was drawn where, for tests and tools (docs/viewing.md); the canvas' place is taken
    // after the bar above it got its text, which can change its height.
    const rect = this.canvas.getBoundingClientRect();
    this.drawn.canvas = { left: rect.left + window.scrollX, top: rect.top + window.scrollY, width: rect.width, height: rect.height };
    this.$("mslsim-drawn").textContent = JSON.stringify(this.drawn);
  }

  // The time line: one path of marks per kind and colour (a long match has thousands of
  // events), a click jumps to the nearest event in its lane, or to the time clicked.
  buildTimeline() {
    const svg = this.$("timeline"), r = this.replay;
    svg.innerHTML = "";
    const width = svg.clientWidth || 900, laneH = 13, left = 70, right = width - 6;
    this.timelineScale = (t) => left + ((t - r.start) / Math.max(1e-9, r.end - r.start)) * (right - left);
    mslsim.laneNames.forEach((name, k) => {
      svg.append(mslsim.svg("text", { x: 4, y: 4 + laneH * (k + 1) - 3, "font-size": 10, fill: "#5d6874" }, name));
      svg.append(mslsim.svg("line", { x1: left, x2: right, y1: 4 + laneH * (k + 1) - 1, y2: 4 + laneH * (k + 1) - 1, stroke: "#eef0f2" }));
    });
    const paths = {};  // colour -> path data
    this.marks = [];
    for (const e of r.events) {
      const kind = mslsim.eventKinds[mslsim.kindOf(e)];
      if (!kind) continue;
      const x = this.timelineScale(e.t), y = 4 + laneH * kind.lane;
      const colour = (e.kind === "goal" || e.kind === "foul") && this.painter.colours[e.team] ? this.painter.colours[e.team] : kind.colour;
      const w = e.kind === "goal" || e.kind === "push_plan" || mslsim.kindOf(e) === "push" ? 5 : 2.5;
      paths[colour] = (paths[colour] || "") + "M" + (x - w / 2).toFixed(1) + " " + y + "h" + w + "v" + (laneH - 3) + "h" + -w + "z";
      this.marks.push({ x, lane: kind.lane, e });
    }
    for (const [colour, d] of Object.entries(paths)) svg.append(mslsim.svg("path", { class: "marker", d, fill: colour }));
    this.cursor = mslsim.svg("line", { y1: 0, y2: 76, stroke: "#c62828", "stroke-width": 1.5 });
    svg.append(this.cursor);
    const nearest = (ev) => {
      const rect = svg.getBoundingClientRect(), x = ev.clientX - rect.left, lane = Math.floor((ev.clientY - rect.top - 4) / laneH);
      let best = null, bestD = 5;
      for (const m of this.marks) if (m.lane === lane && Math.abs(m.x - x) < bestD) [best, bestD] = [m, Math.abs(m.x - x)];
      return { best, t: r.start + ((x - left) / (right - left)) * (r.end - r.start) };
    };
    svg.onclick = (ev) => {
      const { best, t } = nearest(ev);
      if (best) this.jump(best.e);
      else this.seek(t);
    };
    const tip = mslsim.svg("title", {});  // the time line's tooltip: the event under the pointer
    svg.prepend(tip);
    svg.onmousemove = (ev) => {
      const { best, t } = nearest(ev);
      svg.style.cursor = best ? "pointer" : "crosshair";
      tip.textContent = best ? best.e.t.toFixed(2) + " s  " + mslsim.describe(best.e) : t.toFixed(1) + " s";
    };
  }

  moveCursor() {
    if (!this.cursor) return;
    const x = this.timelineScale(this.t);
    this.cursor.setAttribute("x1", x);
    this.cursor.setAttribute("x2", x);
  }

  jump(e) {
    this.setPlaying(false);
    this.seek(e.t);
    mslsim.setHash(e.t);
  }

  buildEventFilters() {
    const box = this.$("event-filters");
    for (const [kind, info] of Object.entries(mslsim.eventKinds)) {
      const count = this.replay.events.filter((e) => mslsim.kindOf(e) === kind).length;
      if (!count) continue;
      const input = mslsim.el("input", { type: "checkbox", checked: this.eventKindsShown.has(kind) });
      input.onchange = () => {
        if (input.checked) this.eventKindsShown.add(kind);
        else this.eventKindsShown.delete(kind);
        this.buildEventList();
      };
      box.append(mslsim.el("label", {}, input, info.label + " (" + count + ")"));
    }
  }

  // The event list as one block of markup (thousands of rows build fast that way); a click on a
  // row jumps to its event.
  buildEventList() {
    const list = this.$("event-list");
    const kMaxRows = 3000;  // a long match's touches would make the list unwieldy
    this.listed = [];
    for (const e of this.replay.events) {
      const kind = mslsim.kindOf(e);
      if (!this.eventKindsShown.has(kind) && mslsim.eventKinds[kind]) continue;
      if (this.listed.length >= kMaxRows) break;
      this.listed.push(e);
    }
    list.innerHTML = this.listed.map((e, k) => '<div data-k="' + k + '"><span class="t">' + e.t.toFixed(2) + "</span>" + mslsim.escape(mslsim.describe(e)) + "</div>").join("");
    list.onclick = (ev) => {
      const row = ev.target.closest("[data-k]");
      if (row) this.jump(this.listed[Number(row.dataset.k)]);
    };
    this.pastCount = 0;
    this.markPastEvents();
  }

  // Rows of events up to now are greyed; only the rows whose state changed are touched.
  markPastEvents() {
    if (!this.listed) return;
    let lo = 0, hi = this.listed.length;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (this.listed[mid].t <= this.t + 1e-9) lo = mid + 1;
      else hi = mid;
    }
    const rows = this.$("event-list").children;
    for (let k = Math.min(lo, this.pastCount); k < Math.max(lo, this.pastCount); k++) rows[k].classList.toggle("past", k < lo);
    this.pastCount = lo;
  }

  // The selected robot's last decisions before now, each with the skills' rankings (the raw
  // ranking and the weighted one that the skill selector compared) when the log has them.
  showRobot(state) {
    const panel = this.$("robot-panel");
    if (this.shownRobot === this.selected + "@" + state.frame) return;
    this.shownRobot = this.selected + "@" + state.frame;
    panel.innerHTML = "";
    panel.append(mslsim.el("h2", {}, "Decisions"));
    if (!this.selected) {
      panel.append(mslsim.el("p", { class: "hint" }, "Click a robot to see its recent decisions and the rankings that made them."));
      return;
    }
    const [team, id] = this.selected.split(":");
    const now = state.robots.find((r) => r.key === this.selected);
    panel.append(mslsim.el("div", {}, mslsim.el("span", { class: "swatch", style: "background:" + this.painter.colours[team] }),
      mslsim.el("b", {}, this.painter.teamName(team) + " " + id), now ? " — " + now.role + ", " + now.action : " (not on the field now)"));
    const all = (this.replay.decisions[this.selected] || []).filter((d) => d.t <= this.t + 1e-9);
    const recent = all.slice(-6).reverse();
    if (!recent.length) panel.append(mslsim.el("p", { class: "hint" }, "No decision logged yet."));
    for (const d of recent) {
      const box = mslsim.el("div", { class: "decision" }, mslsim.el("b", {}, d.t.toFixed(2) + " s "), d.kind + ": " + (d.from || "–") + " → " + d.to);
      const ranked = d.rankings && typeof d.rankings === "object" ? Object.keys(d.rankings) : [];
      if (ranked.length) {
        const w = d.weighted || {};
        ranked.sort((a, b) => (w[b] ?? d.rankings[b]) - (w[a] ?? d.rankings[a]));
        const best = ranked[0];
        const table = mslsim.el("table", {}, mslsim.el("tr", {}, mslsim.el("th", { class: "name" }, "skill"), mslsim.el("th", {}, "ranking"), mslsim.el("th", {}, "weighted"), mslsim.el("th", {}, "")));
        for (const s of ranked) {
          const v = w[s] ?? d.rankings[s];
          table.append(mslsim.el("tr", { class: s === best ? "chosen" : null }, mslsim.el("td", { class: "name" }, s),
            mslsim.el("td", {}, mslsim.fixed(d.rankings[s], 3)), mslsim.el("td", {}, mslsim.fixed(w[s], 3)),
            mslsim.el("td", {}, mslsim.el("span", { class: "bar", style: "width:" + Math.round(60 * Math.max(0, Math.min(1, v))) + "px" }))));
        }
        box.append(table);
      }
      panel.append(box);
    }
  }
};

window.addEventListener("DOMContentLoaded", () => {
  try {
    mslsim.app = new mslsim.ReplayApp(mslsim.data());  // reachable from the console
  } catch (e) {
    mslsim.fail(e && e.stack ? e.stack : String(e));
  }
});
