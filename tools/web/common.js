// Shared by the replay and report pages (embedded by `mslsim replay` / `mslsim report`; no
// network, no library). Errors are caught so that a test and the user both see them: the body
// gets data-error and a red banner; data-ready="1" is set only after a complete first draw.
"use strict";

const mslsim = {};

mslsim.fail = function (message) {
  document.body.dataset.error = message;
  let banner = document.getElementById("error-banner");
  if (!banner) {
    banner = document.createElement("div");
    banner.id = "error-banner";
    document.body.prepend(banner);
  }
  banner.textContent = "Error: " + message;
};
window.addEventListener("error", (e) => mslsim.fail(e.message + (e.lineno ? " (line " + e.lineno + ")" : "")));
window.addEventListener("unhandledrejection", (e) => mslsim.fail(String(e.reason)));

// The page's data: the JSON in <script id="mslsim-data" type="application/json">.
mslsim.data = function () {
  return JSON.parse(document.getElementById("mslsim-data").textContent);
};

// data-ready-ms: milliseconds from the start of navigation to the first complete draw.
mslsim.ready = function () {
  if (document.body.dataset.error) return;
  document.body.dataset.readyMs = String(Math.round(performance.now()));
  // The drawn page's width in CSS pixels (the browser tests hold it to the window's).
  document.body.dataset.documentWidth = String(document.documentElement.scrollWidth);
  document.body.dataset.ready = "1";
};

// Element builders: el("div", {class: "x"}, child, "text") and the SVG twin.
mslsim.el = function (tag, attrs, ...children) {
  const e = document.createElement(tag);
  mslsim.fill(e, attrs, children);
  return e;
};
mslsim.svg = function (tag, attrs, ...children) {
  const e = document.createElementNS("http://www.w3.org/2000/svg", tag);
  mslsim.fill(e, attrs, children);
  return e;
};
mslsim.fill = function (e, attrs, children) {
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === undefined || v === null || v === false) continue;
    if (k.startsWith("on")) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v === true ? "" : String(v));
  }
  for (const c of children.flat()) {
    if (c === undefined || c === null || c === false) continue;
    e.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
};

// The replay's mark of the selected robot (a dashed square), apart from the ring of "holds the ball".
mslsim.selectionColour = "#00e5ff";

// Numbers as people read them.
mslsim.fixed = (v, digits) => (typeof v === "number" && isFinite(v) ? v.toFixed(digits) : "–");
mslsim.percent = (v, digits = 1) => (typeof v === "number" && isFinite(v) ? (100 * v).toFixed(digits) + "%" : "–");
// As the terminal prints it (matches/p_value_text.h): "< 0.0001" below 0.0001, else four decimals.
mslsim.pValue = function (p) {
  if (typeof p !== "number" || !isFinite(p)) return "–";
  return p < 1e-4 ? "< 0.0001" : p.toFixed(4);
};
mslsim.clock = function (t) {
  const s = Math.max(0, t);
  const m = Math.floor(s / 60);
  const r = s - 60 * m;
  return m + ":" + (r < 10 ? "0" : "") + r.toFixed(1);
};
mslsim.escape = (s) => String(s).replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[c]);

// A point given as [x, y] or {x, y} (logs written by other tools may use either); null if neither.
mslsim.point = function (p) {
  if (Array.isArray(p) && p.length >= 2 && isFinite(p[0]) && isFinite(p[1])) return [Number(p[0]), Number(p[1])];
  if (p && typeof p === "object" && isFinite(p.x) && isFinite(p.y)) return [Number(p.x), Number(p.y)];
  return null;
};

// The world -> screen map that `mslsim` hands the page (tools/field_view.h): u and v in screen
// metres are the axes' dot products with the world point; the page only scales and shifts them.
mslsim.View = class {
  constructor(view, widthPx, heightPx, padPx) {
    this.axes = view.axes;
    const uSpan = view.u_max - view.u_min, vSpan = view.v_max - view.v_min;
    this.ppm = Math.min((widthPx - 2 * padPx) / uSpan, (heightPx - 2 * padPx) / vSpan);
    // The pixel of the world origin, the picture centred in the canvas.
    this.ou = (widthPx - this.ppm * uSpan) / 2 - this.ppm * view.u_min;
    this.ov = (heightPx - this.ppm * vSpan) / 2 - this.ppm * view.v_min;
  }
  u(x, y) {
    return this.ou + this.ppm * (this.axes.u[0] * x + this.axes.u[1] * y);
  }
  v(x, y) {
    return this.ov + this.ppm * (this.axes.v[0] * x + this.axes.v[1] * y);
  }
  // The screen angle (radians, clockwise from +u as canvas angles go) of a world direction.
  angle(theta) {
    const c = Math.cos(theta), s = Math.sin(theta);
    return Math.atan2(this.axes.v[0] * c + this.axes.v[1] * s, this.axes.u[0] * c + this.axes.u[1] * s);
  }
};
