// Drawing one moment of a replay on the canvas: the field from the shapes `mslsim` computed,
// robots as their housing outline, the ball with its height, labels placed apart, push plans.
// Returns what it drew, in canvas pixels, for #mslsim-drawn (the browser tests read it).
"use strict";

mslsim.roleShort = {
  goalkeeper: "GK",
  attacker_main: "AM",
  attacker_assist: "AA",
  defender_main: "DM",
  defender_assist: "DA",
  defender_assist_2: "DA2",
};

mslsim.Painter = class {
  constructor(canvas, data) {
    this.canvas = canvas;
    this.d = data;
    this.colours = data.team_colours || { home: "#1f5fd6", away: "#d62f8c" };
  }

  // Sizes the canvas to its box (CSS pixels times the device's ratio) and fits the view.
  layout() {
    const v = this.d.view;
    const cssWidth = Math.max(320, this.canvas.clientWidth || 960);
    const cssHeight = cssWidth * (v.v_max - v.v_min) / (v.u_max - v.u_min);
    const ratio = window.devicePixelRatio || 1;
    this.canvas.style.height = cssHeight + "px";
    this.canvas.width = Math.round(cssWidth * ratio);
    this.canvas.height = Math.round(cssHeight * ratio);
    this.ratio = ratio;
    this.view = new mslsim.View(v, cssWidth, cssHeight, 0);
    this.cssWidth = cssWidth;
    this.cssHeight = cssHeight;
  }

  draw(replay, state, options) {
    const g = this.canvas.getContext("2d");
    const view = this.view;
    g.setTransform(this.ratio, 0, 0, this.ratio, 0, 0);
    g.clearRect(0, 0, this.cssWidth, this.cssHeight);
    this.drawField(g);
    this.drawDirections(g);
    const drawn = { t: state.t, frame: state.frame, alpha: state.alpha, ppm: view.ppm, origin: [view.ou, view.ov], robots: [], labels: [], plans: [] };
    if (options.plans) for (const plan of replay.plansAt(state.t)) drawn.plans.push(this.drawPlan(g, plan));
    if (options.trail) this.drawTrail(g, replay.trail(state.frame, 2.0));
    const impacts = replay.impactsAt(state.t, 0.4);
    for (const r of state.robots) drawn.robots.push(this.drawRobot(g, r, options, impacts));
    drawn.ball = this.drawBall(g, state.ball);
    drawn.labels = this.drawLabels(g, state, options, drawn);
    return drawn;
  }

  path(g, points, closed) {
    const view = this.view;
    g.beginPath();
    points.forEach((p, k) => (k ? g.lineTo(view.u(p[0], p[1]), view.v(p[0], p[1])) : g.moveTo(view.u(p[0], p[1]), view.v(p[0], p[1]))));
    if (closed) g.closePath();
  }

  drawField(g) {
    const fills = { border: "#2f7a35", field: "#3a9142", net_home: "rgba(240,240,240,0.55)", net_away: "rgba(240,240,240,0.55)" };
    g.lineJoin = "round";
    for (const s of this.d.shapes) {
      if (s.kind === "surface") {
        this.path(g, s.points, true);
        g.fillStyle = fills[s.name] || "#3a9142";
        g.fill();
        if (s.name.startsWith("net")) {
          g.strokeStyle = "#f4f4f4";
          g.lineWidth = 2;
          g.stroke();
        }
      } else if (s.kind === "line") {
        this.path(g, s.points, s.closed);
        g.strokeStyle = "white";
        g.lineWidth = Math.max(1, this.d.line_width * this.view.ppm);
        g.stroke();
      } else if (s.kind === "dot") {
        const p = s.points[0];
        g.beginPath();
        g.arc(this.view.u(p[0], p[1]), this.view.v(p[0], p[1]), Math.max(2, s.radius * this.view.ppm), 0, 2 * Math.PI);
        g.fillStyle = s.name === "post" ? "#fafafa" : "white";
        g.fill();
        if (s.name === "post") {
          g.strokeStyle = "#333";
          g.lineWidth = 1;
          g.stroke();
        }
      }
    }
  }

  // Which way each team plays (docs/design.md §2: home attacks +y, the whole match), drawn in the border
  // beside the touch line at -x, as an arrow along the screen direction of +y or -y.
  drawDirections(g) {
    const view = this.view, f = this.d.header.field || {};
    const halfW = (f.width || 14) / 2, border = f.border || 1;
    const x = -halfW - border / 2;
    g.font = "bold 13px 'DejaVu Sans', sans-serif";
    g.textBaseline = "middle";
    for (const [team, sign] of [["home", 1], ["away", -1]]) {
      const y0 = sign * 1.0, y1 = sign * 4.0;
      const a = [view.u(x, y0), view.v(x, y0)], b = [view.u(x, y1), view.v(x, y1)];
      g.strokeStyle = g.fillStyle = this.colours[team];
      g.lineWidth = 3;
      g.beginPath();
      g.moveTo(a[0], a[1]);
      g.lineTo(b[0], b[1]);
      g.stroke();
      const ang = Math.atan2(b[1] - a[1], b[0] - a[0]);
      g.beginPath();
      g.moveTo(b[0] + 8 * Math.cos(ang), b[1] + 8 * Math.sin(ang));
      g.lineTo(b[0] + 8 * Math.cos(ang + 2.4), b[1] + 8 * Math.sin(ang + 2.4));
      g.lineTo(b[0] + 8 * Math.cos(ang - 2.4), b[1] + 8 * Math.sin(ang - 2.4));
      g.fill();
      const name = this.teamName(team) + " attacks";
      const w = g.measureText(name).width;
      const tx = Math.cos(ang) > 0 ? b[0] + 14 : b[0] - 14 - w;
      g.fillStyle = "white";
      g.fillText(name, tx, b[1]);
    }
  }

  teamName(team) {
    const t = this.d.header.teams && this.d.header.teams[team];
    return (t && t.name) || team;
  }

  drawTrail(g, points) {
    const view = this.view;
    for (let k = 1; k < points.length; k++) {
      const [x0, y0, age] = points[k - 1], [x1, y1] = points[k];
      g.strokeStyle = "rgba(255, 190, 60, " + (0.9 * (1 - age / 2)).toFixed(2) + ")";
      g.lineWidth = 3;
      g.beginPath();
      g.moveTo(view.u(x0, y0), view.v(x0, y0));
      g.lineTo(view.u(x1, y1), view.v(x1, y1));
      g.stroke();
    }
  }

  drawPlan(g, e) {
    const view = this.view, poi = mslsim.point(e.poi), target = mslsim.point(e.target), v2 = mslsim.point(e.v2);
    g.strokeStyle = g.fillStyle = "#ffeb3b";
    g.lineWidth = 2;
    if (poi && target) {
      g.setLineDash([6, 5]);
      g.beginPath();
      g.moveTo(view.u(poi[0], poi[1]), view.v(poi[0], poi[1]));
      g.lineTo(view.u(target[0], target[1]), view.v(target[0], target[1]));
      g.stroke();
      g.setLineDash([]);
    }
    if (poi) {  // the point of intercept: a cross
      const u = view.u(poi[0], poi[1]), v = view.v(poi[0], poi[1]);
      g.beginPath();
      g.moveTo(u - 7, v - 7);
      g.lineTo(u + 7, v + 7);
      g.moveTo(u - 7, v + 7);
      g.lineTo(u + 7, v - 7);
      g.stroke();
      if (v2) {  // the predicted ball velocity after the push, 0.3 s of it
        g.beginPath();
        g.moveTo(u, v);
        g.lineTo(view.u(poi[0] + 0.3 * v2[0], poi[1] + 0.3 * v2[1]), view.v(poi[0] + 0.3 * v2[0], poi[1] + 0.3 * v2[1]));
        g.stroke();
      }
    }
    if (target) {  // the target: a ring
      g.beginPath();
      g.arc(view.u(target[0], target[1]), view.v(target[0], target[1]), 9, 0, 2 * Math.PI);
      g.stroke();
    }
    const px = (p) => (p ? [view.u(p[0], p[1]), view.v(p[0], p[1])] : null);
    return { team: e.team, id: e.id, poi: px(poi), target: px(target) };
  }

  drawRobot(g, r, options, impacts) {
    const view = this.view, outline = this.d.housing.outline, c = Math.cos(r.theta), s = Math.sin(r.theta);
    const world = outline.map(([px, py]) => [r.x + c * px - s * py, r.y + s * px + c * py]);
    this.path(g, world, true);
    g.fillStyle = this.colours[r.team] || "#888";
    g.fill();
    g.strokeStyle = r.key === options.selected ? "#ffeb3b" : "#111";
    g.lineWidth = r.key === options.selected ? 3 : 1.5;
    g.stroke();
    // The front face (the mouth, docs/design.md §3) drawn thick: the heading at a glance.
    const f = this.d.housing.front_face || 0;
    this.path(g, [world[f], world[(f + 1) % world.length]], false);
    g.strokeStyle = "#ffd54f";
    g.lineWidth = 4;
    g.stroke();
    for (const e of impacts)
      if (e.team === r.team && e.id === r.id && Number.isInteger(e.face)) {
        this.path(g, [world[e.face % world.length], world[(e.face + 1) % world.length]], false);
        g.strokeStyle = "white";
        g.lineWidth = 6;
        g.stroke();
      }
    const u = view.u(r.x, r.y), v = view.v(r.x, r.y);
    if (r.hasBall) {
      g.beginPath();
      g.arc(u, v, 0.36 * view.ppm, 0, 2 * Math.PI);
      g.strokeStyle = "#ffd54f";
      g.lineWidth = 2;
      g.stroke();
    }
    if (options.ids) {
      g.fillStyle = "white";
      g.font = "bold " + Math.max(10, Math.round(0.28 * view.ppm)) + "px 'DejaVu Sans', sans-serif";
      g.textAlign = "center";
      g.textBaseline = "middle";
      g.fillText(String(r.id), u, v);
      g.textAlign = "left";
    }
    const m = this.d.housing.mouth || [0.258, 0];
    const mx = r.x + c * m[0] - s * m[1], my = r.y + s * m[0] + c * m[1];
    return { team: r.team, id: r.id, u, v, mouth: [view.u(mx, my), view.v(mx, my)], theta: r.theta };
  }

  // The ball: its shadow on the floor, the ball raised by its height (and drawn larger, as
  // seen from above), with the height written when it flies.
  drawBall(g, b) {
    const view = this.view, r = this.d.ball_radius * view.ppm;
    const u = view.u(b.x, b.y), v = view.v(b.x, b.y);
    const lift = b.z * view.ppm, grow = 1 + Math.min(1, b.z / 2);
    g.beginPath();
    g.ellipse(u, v, r, r * 0.8, 0, 0, 2 * Math.PI);
    g.fillStyle = "rgba(0,0,0,0.35)";
    g.fill();
    if (b.z > 0.02) {
      g.beginPath();
      g.moveTo(u, v);
      g.lineTo(u, v - lift);
      g.strokeStyle = "rgba(0,0,0,0.4)";
      g.lineWidth = 1;
      g.stroke();
    }
    g.beginPath();
    g.arc(u, v - lift, Math.max(3, r * grow), 0, 2 * Math.PI);
    g.fillStyle = "#ff8c00";
    g.fill();
    g.strokeStyle = "#222";
    g.lineWidth = 1;
    g.stroke();
    if (b.z > 0.05) {
      g.fillStyle = "white";
      g.font = "12px 'DejaVu Sans', sans-serif";
      g.textBaseline = "middle";
      g.fillText("z " + b.z.toFixed(2) + " m", u + r * grow + 4, v - lift);
    }
    return { u, v, z: b.z, drawn_v: v - lift };
  }

  // Role and action labels, each put at the first of a ring of places around its robot where
  // it overlaps no robot, ball or label already placed and stays inside the canvas; a leader
  // line joins a label pushed farther out.
  drawLabels(g, state, options, drawn) {
    if (!options.roles && !options.actions) return [];
    const view = this.view, reach = 0.33 * view.ppm;
    g.font = "11px 'DejaVu Sans', sans-serif";
    const blocked = drawn.robots.map((r) => [r.u - reach, r.v - reach, 2 * reach, 2 * reach]);
    blocked.push([drawn.ball.u - 6, drawn.ball.drawn_v - 6, 12, 12]);
    const overlaps = (a, b) => a[0] < b[0] + b[2] && b[0] < a[0] + a[2] && a[1] < b[1] + b[3] && b[1] < a[1] + a[3];
    const placed = [];
    state.robots.forEach((r, k) => {
      const parts = [];
      if (options.roles && r.role) parts.push(mslsim.roleShort[r.role] || r.role);
      if (options.actions && r.action) parts.push(r.action);
      if (!parts.length) return;
      const text = parts.join(" ");
      const w = g.measureText(text).width + 8, h = 15;
      const c = drawn.robots[k];
      let box = null;
      for (const ring of [1.0, 1.6, 2.3, 3.1]) {
        for (let a = 0; a < 12 && !box; a++) {
          const ang = Math.PI / 2 + (a * Math.PI) / 6;  // below first, then round
          const du = Math.cos(ang) * (reach * ring + w / 2), dv = Math.sin(ang) * (reach * ring + h / 2);
          const cand = [c.u + du - w / 2, c.v + dv - h / 2, w, h];
          if (cand[0] < 1 || cand[1] < 1 || cand[0] + w > this.cssWidth - 1 || cand[1] + h > this.cssHeight - 1) continue;
          if (blocked.some((b) => overlaps(b, cand))) continue;
          box = cand;
        }
        if (box) break;
      }
      if (!box) return;  // no free place: left out rather than drawn over another
      blocked.push(box);
      const centre = [box[0] + w / 2, box[1] + h / 2];
      if (Math.hypot(centre[0] - c.u, centre[1] - c.v) > reach * 1.6 + w / 2) {
        g.beginPath();
        g.moveTo(c.u, c.v);
        g.lineTo(centre[0], centre[1]);
        g.strokeStyle = "rgba(255,255,255,0.7)";
        g.lineWidth = 1;
        g.stroke();
      }
      g.fillStyle = "rgba(20,24,30,0.78)";
      g.fillRect(box[0], box[1], w, h);
      g.fillStyle = r.team === "home" ? "#bcd2ff" : "#ffc4e3";
      g.textBaseline = "middle";
      g.fillText(text, box[0] + 4, box[1] + h / 2 + 0.5);
      placed.push({ team: r.team, id: r.id, text, box: box.map((x) => Math.round(x * 10) / 10) });
    });
    return placed;
  }

  // The robot under a click, if any (within its housing's reach of its centre).
  robotAt(drawn, u, v) {
    let best = null, bestD = 0.35 * this.view.ppm;
    for (const r of drawn.robots) {
      const d = Math.hypot(r.u - u, r.v - v);
      if (d < bestD) [best, bestD] = [r, d];
    }
    return best;
  }
};
