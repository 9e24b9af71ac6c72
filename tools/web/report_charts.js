// The report's charts, drawn as plain SVG (no library): bars with interval error bars, stacked
// bars, histograms, lines with interval bands, heat maps, interval dot plots, a field map, and
// tables, generic ones for fields the report does not know.
"use strict";

mslsim.palette = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"];
// One colour per strategy in every report, whichever strategies a result holds and in whatever order.
mslsim.strategyColours = { push: "#1f77b4", handle: "#d62728", auto: "#2ca02c" };
mslsim.strategyColour = (name, k = 0) => mslsim.strategyColours[name] || mslsim.palette[(3 + k) % 10];
mslsim.outcomeColours = { goal: "#2e7d32", saved: "#1565c0", blocked: "#6d4c41", intercepted: "#f9a825", out: "#90a4ae", timeout: "#7e57c2", failed: "#c62828" };

// A goal's dot on the green field maps: the outcome's green would vanish on the grass.
mslsim.goalOnGrass = "#ffd600";

mslsim.chart = {};

// Nice round axis ticks covering [lo, hi].
mslsim.chart.ticks = function (lo, hi, count = 5) {
  if (!(hi > lo)) hi = lo + 1;
  const raw = (hi - lo) / count, mag = Math.pow(10, Math.floor(Math.log10(raw)));
  const step = [1, 2, 2.5, 5, 10].map((m) => m * mag).find((s) => s >= raw) || raw;
  const out = [];
  for (let v = Math.ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) out.push(Math.abs(v) < 1e-12 ? 0 : v);
  return out;
};

// A chart's frame: an <svg>, its plot area and linear scales; yFormat labels the y ticks.
mslsim.chart.frame = function ({ width = 640, height = 260, left = 56, right = 16, top = 14, bottom = 44, yMin = 0, yMax = 1, yFormat = (v) => v, yLabel = "", xLabel = "" }) {
  const svg = mslsim.svg("svg", { width, height, viewBox: "0 0 " + width + " " + height, class: "chart" });
  const plot = { x0: left, x1: width - right, y0: height - bottom, y1: top };
  const y = (v) => plot.y0 - ((v - yMin) / (yMax - yMin || 1)) * (plot.y0 - plot.y1);
  for (const t of mslsim.chart.ticks(yMin, yMax)) {
    svg.append(mslsim.svg("line", { x1: plot.x0, x2: plot.x1, y1: y(t), y2: y(t), stroke: "#e3e7eb" }));
    svg.append(mslsim.svg("text", { x: plot.x0 - 6, y: y(t) + 4, "text-anchor": "end", "font-size": 11, fill: "#444" }, yFormat(t)));
  }
  svg.append(mslsim.svg("line", { x1: plot.x0, x2: plot.x1, y1: plot.y0, y2: plot.y0, stroke: "#555" }));
  svg.append(mslsim.svg("line", { x1: plot.x0, x2: plot.x0, y1: plot.y0, y2: plot.y1, stroke: "#555" }));
  if (yLabel) svg.append(mslsim.svg("text", { x: 12, y: (plot.y0 + plot.y1) / 2, transform: "rotate(-90 12 " + (plot.y0 + plot.y1) / 2 + ")", "text-anchor": "middle", "font-size": 12 }, yLabel));
  if (xLabel) svg.append(mslsim.svg("text", { x: (plot.x0 + plot.x1) / 2, y: height - 6, "text-anchor": "middle", "font-size": 12 }, xLabel));
  return { svg, plot, y };
};

// Bars with error bars: items [{label, value, lo, hi, colour}] on a 0..1 (percent) axis.
mslsim.chart.intervalBars = function (items, { yLabel = "success rate", title = "" } = {}) {
  const top = Math.min(1, Math.max(0.05, ...items.map((i) => (isFinite(i.hi) ? i.hi : i.value))) * 1.15);
  const f = mslsim.chart.frame({ yMax: top, yFormat: (v) => Math.round(100 * v) + "%", yLabel, width: Math.max(320, 120 + 110 * items.length) });
  const band = (f.plot.x1 - f.plot.x0) / Math.max(1, items.length);
  items.forEach((it, k) => {
    const cx = f.plot.x0 + band * (k + 0.5), w = Math.min(60, band * 0.5);
    f.svg.append(mslsim.svg("rect", { x: cx - w / 2, y: f.y(it.value), width: w, height: f.plot.y0 - f.y(it.value), fill: it.colour || mslsim.palette[k % 10], "data-value": it.value },
      mslsim.svg("title", {}, it.label + ": " + mslsim.percent(it.value) + " [" + mslsim.percent(it.lo) + ", " + mslsim.percent(it.hi) + "]")));
    if (isFinite(it.lo) && isFinite(it.hi)) {
      const g = mslsim.svg("g", { stroke: "#111", "stroke-width": 1.5, class: "error-bar", "data-lo": it.lo, "data-hi": it.hi });
      g.append(mslsim.svg("line", { x1: cx, x2: cx, y1: f.y(it.lo), y2: f.y(it.hi) }));
      g.append(mslsim.svg("line", { x1: cx - 8, x2: cx + 8, y1: f.y(it.lo), y2: f.y(it.lo) }));
      g.append(mslsim.svg("line", { x1: cx - 8, x2: cx + 8, y1: f.y(it.hi), y2: f.y(it.hi) }));
      f.svg.append(g);
    }
    f.svg.append(mslsim.svg("text", { x: cx, y: f.plot.y0 + 16, "text-anchor": "middle", "font-size": 12 }, it.label));
    f.svg.append(mslsim.svg("text", { x: cx + w / 2 + 3, y: f.y(it.value) + 4, "font-size": 11, fill: "#333" }, mslsim.percent(it.value)));
  });
  return f.svg;
};

// Horizontal stacked bars of counts: rows [{label, parts: {name: count}}], order the parts' names.
mslsim.chart.stacked = function (rows, order, colours) {
  const width = 680, rowH = 26, left = 90, top = 8, legendH = 26;
  const height = top + rows.length * rowH + legendH + 10;
  const svg = mslsim.svg("svg", { width, height, viewBox: "0 0 " + width + " " + height, class: "chart" });
  const x1 = width - 20;
  rows.forEach((r, k) => {
    const total = order.reduce((s, n) => s + (r.parts[n] || 0), 0) || 1;
    let x = left;
    const y = top + k * rowH;
    svg.append(mslsim.svg("text", { x: left - 8, y: y + rowH / 2 + 2, "text-anchor": "end", "font-size": 12 }, r.label));
    for (const n of order) {
      const c = r.parts[n] || 0;
      if (!c) continue;
      const w = ((x1 - left) * c) / total;
      svg.append(mslsim.svg("rect", { x, y: y + 3, width: w, height: rowH - 8, fill: colours[n] || "#999" }, mslsim.svg("title", {}, r.label + " " + n + ": " + c + " (" + mslsim.percent(c / total) + ")")));
      if (w > 26) svg.append(mslsim.svg("text", { x: x + w / 2, y: y + rowH / 2 + 2, "text-anchor": "middle", "font-size": 10, fill: "white" }, c));
      x += w;
    }
  });
  let lx = left;
  const ly = top + rows.length * rowH + 10;
  for (const n of order) {
    svg.append(mslsim.svg("rect", { x: lx, y: ly, width: 11, height: 11, fill: colours[n] || "#999" }));
    svg.append(mslsim.svg("text", { x: lx + 15, y: ly + 10, "font-size": 11 }, n));
    lx += 26 + 7 * n.length;
  }
  return svg;
};

// Histograms of several samples on one shared axis: series [{label, values, colour}].
mslsim.chart.histograms = function (series, { xLabel = "", bins = 20 } = {}) {
  const all = series.flatMap((s) => s.values);
  const lo = 0, hi = Math.max(1e-9, ...all) * 1.0001;
  const step = mslsim.chart.ticks(lo, hi, bins)[1] || hi / bins;
  const n = Math.max(1, Math.ceil(hi / step));
  const counts = series.map((s) => {
    const c = new Array(n).fill(0);
    for (const v of s.values) c[Math.min(n - 1, Math.floor(v / step))]++;
    return c;
  });
  const yMax = Math.max(1, ...counts.flat());
  const wrap = mslsim.el("div", { class: "small-multiples" });
  series.forEach((s, k) => {
    const f = mslsim.chart.frame({ width: 320, height: 190, yMax, yFormat: (v) => (Number.isInteger(v) ? v : ""), yLabel: "episodes", xLabel });
    const x = (v) => f.plot.x0 + (v / (n * step)) * (f.plot.x1 - f.plot.x0);
    counts[k].forEach((c, b) => {
      if (c) f.svg.append(mslsim.svg("rect", { x: x(b * step) + 0.5, y: f.y(c), width: Math.max(1, x(step) - x(0) - 1), height: f.plot.y0 - f.y(c), fill: s.colour }, mslsim.svg("title", {}, (b * step).toFixed(2) + "–" + ((b + 1) * step).toFixed(2) + " s: " + c)));
    });
    for (const t of mslsim.chart.ticks(0, n * step, 6))
      f.svg.append(mslsim.svg("text", { x: x(t), y: f.plot.y0 + 14, "text-anchor": "middle", "font-size": 10 }, +t.toFixed(2)));
    f.svg.append(mslsim.svg("text", { x: f.plot.x1, y: f.plot.y1 + 10, "text-anchor": "end", "font-size": 12, "font-weight": "bold" }, s.label + " (" + s.values.length + ")"));
    wrap.append(f.svg);
  });
  return wrap;
};

// Lines with interval bands: series [{label, colour, points: [{x, value, lo, hi}]}]; xs the
// x values in order (numbers are spaced to scale, anything else evenly).
mslsim.chart.bands = function (series, xs, { xLabel = "", yLabel = "success rate" } = {}) {
  const numeric = xs.every((v) => typeof v === "number");
  const top = Math.min(1, Math.max(0.05, ...series.flatMap((s) => s.points.map((p) => (isFinite(p.hi) ? p.hi : p.value)))) * 1.15);
  const f = mslsim.chart.frame({ yMax: top, yFormat: (v) => Math.round(100 * v) + "%", yLabel, xLabel, width: 660, height: 270 });
  const lo = numeric ? Math.min(...xs) : 0, hi = numeric ? Math.max(...xs) : xs.length - 1;
  const pad = 24;
  const x = (v) => {
    const k = numeric ? v : xs.findIndex((w) => JSON.stringify(w) === JSON.stringify(v));
    return f.plot.x0 + pad + ((k - lo) / (hi - lo || 1)) * (f.plot.x1 - f.plot.x0 - 2 * pad);
  };
  for (const v of xs) f.svg.append(mslsim.svg("text", { x: x(v), y: f.plot.y0 + 15, "text-anchor": "middle", "font-size": 11 }, typeof v === "number" ? +v.toPrecision(4) : String(v)));
  series.forEach((s) => {
    const pts = s.points.filter((p) => isFinite(p.value));
    if (pts.every((p) => isFinite(p.lo) && isFinite(p.hi)) && pts.length) {
      const upper = pts.map((p) => x(p.x) + "," + f.y(p.hi)), lower = pts.slice().reverse().map((p) => x(p.x) + "," + f.y(p.lo));
      f.svg.append(mslsim.svg("polygon", { points: upper.concat(lower).join(" "), fill: s.colour, "fill-opacity": 0.15, stroke: "none", class: "band" }));
    }
    f.svg.append(mslsim.svg("polyline", { points: pts.map((p) => x(p.x) + "," + f.y(p.value)).join(" "), fill: "none", stroke: s.colour, "stroke-width": 2 }));
    for (const p of pts) f.svg.append(mslsim.svg("circle", { cx: x(p.x), cy: f.y(p.value), r: 3.5, fill: s.colour }, mslsim.svg("title", {}, s.label + " at " + JSON.stringify(p.x) + ": " + mslsim.percent(p.value) + " [" + mslsim.percent(p.lo) + ", " + mslsim.percent(p.hi) + "]")));
  });
  return mslsim.el("div", {}, f.svg, mslsim.chart.legend(series));
};

mslsim.chart.legend = (series) => mslsim.el("div", { class: "legend" }, series.map((s) => mslsim.el("span", { class: "legend-item" }, mslsim.el("span", { class: "swatch", style: "background:" + s.colour }), s.label)));

// A heat map of values in [0, 1]: xs and ys the keys' values, value(x, y) a number or undefined.
mslsim.chart.heat = function (xs, ys, value, { xLabel = "", yLabel = "" } = {}) {
  const cell = 64, left = 110, top = 10, bottom = 46;
  const width = left + cell * xs.length + 20, height = top + cell * ys.length + bottom;
  const svg = mslsim.svg("svg", { width, height, viewBox: "0 0 " + width + " " + height, class: "chart heat" });
  const vals = [];
  for (const x of xs) for (const y of ys) if (isFinite(value(x, y))) vals.push(value(x, y));
  const lo = Math.min(...vals), hi = Math.max(...vals);
  const colour = (v) => {
    const k = hi > lo ? (v - lo) / (hi - lo) : 0.5;  // light yellow to dark green
    const c = [[255, 247, 188], [65, 171, 93], [0, 68, 27]];
    const [a, b, t] = k < 0.5 ? [c[0], c[1], k * 2] : [c[1], c[2], (k - 0.5) * 2];
    return "rgb(" + a.map((ch, i) => Math.round(ch + (b[i] - ch) * t)).join(",") + ")";
  };
  ys.forEach((y, j) => {
    svg.append(mslsim.svg("text", { x: left - 6, y: top + cell * (j + 0.5) + 4, "text-anchor": "end", "font-size": 11 }, String(y)));
    xs.forEach((x, i) => {
      const v = value(x, y);
      const r = mslsim.svg("rect", { x: left + cell * i, y: top + cell * j, width: cell - 2, height: cell - 2, fill: isFinite(v) ? colour(v) : "#eee", "data-value": isFinite(v) ? v : "" }, mslsim.svg("title", {}, xLabel + "=" + x + ", " + yLabel + "=" + y + ": " + mslsim.percent(v)));
      svg.append(r);
      if (isFinite(v)) svg.append(mslsim.svg("text", { x: left + cell * (i + 0.5) - 1, y: top + cell * (j + 0.5) + 4, "text-anchor": "middle", "font-size": 12, fill: hi > lo && (v - lo) / (hi - lo) > 0.6 ? "white" : "#111" }, mslsim.percent(v)));
    });
  });
  xs.forEach((x, i) => svg.append(mslsim.svg("text", { x: left + cell * (i + 0.5), y: top + cell * ys.length + 14, "text-anchor": "middle", "font-size": 11 }, String(x))));
  svg.append(mslsim.svg("text", { x: left + (cell * xs.length) / 2, y: height - 8, "text-anchor": "middle", "font-size": 12 }, xLabel));
  svg.append(mslsim.svg("text", { x: 10, y: top + (cell * ys.length) / 2, "font-size": 12, transform: "rotate(-90 10 " + (top + (cell * ys.length) / 2) + ")", "text-anchor": "middle" }, yLabel));
  return svg;
};

// Points with intervals, one row each: rows [{label, value, lo, hi}] (a rating scale of any range).
mslsim.chart.intervalRows = function (rows, { xLabel = "" } = {}) {
  const rowH = 24, left = 190, width = 700, top = 10, bottom = 40;
  const height = top + rowH * rows.length + bottom;
  const svg = mslsim.svg("svg", { width, height, viewBox: "0 0 " + width + " " + height, class: "chart" });
  const values = rows.flatMap((r) => [r.value, r.lo, r.hi]).filter((v) => isFinite(v));
  let lo = Math.min(...values), hi = Math.max(...values);
  if (!(hi > lo)) [lo, hi] = [lo - 1, hi + 1];
  const padV = 0.05 * (hi - lo);
  [lo, hi] = [lo - padV, hi + padV];
  const x = (v) => left + ((v - lo) / (hi - lo)) * (width - left - 20);
  for (const t of mslsim.chart.ticks(lo, hi, 6)) {
    svg.append(mslsim.svg("line", { x1: x(t), x2: x(t), y1: top, y2: top + rowH * rows.length, stroke: "#e3e7eb" }));
    svg.append(mslsim.svg("text", { x: x(t), y: top + rowH * rows.length + 14, "text-anchor": "middle", "font-size": 11 }, +t.toPrecision(3)));
  }
  rows.forEach((r, k) => {
    const y = top + rowH * (k + 0.5);
    const short = r.label.length > 26 ? r.label.slice(0, 25) + "…" : r.label;
    svg.append(mslsim.svg("text", { x: left - 8, y: y + 4, "text-anchor": "end", "font-size": 12 }, short, mslsim.svg("title", {}, r.label)));
    if (isFinite(r.lo) && isFinite(r.hi)) svg.append(mslsim.svg("line", { x1: x(r.lo), x2: x(r.hi), y1: y, y2: y, stroke: "#333", "stroke-width": 2, class: "error-bar", "data-lo": r.lo, "data-hi": r.hi }));
    if (isFinite(r.value)) svg.append(mslsim.svg("circle", { cx: x(r.value), cy: y, r: 5, fill: mslsim.palette[k % 10] }, mslsim.svg("title", {}, r.label + ": " + r.value)));
  });
  svg.append(mslsim.svg("text", { x: (left + width) / 2, y: height - 6, "text-anchor": "middle", "font-size": 12 }, xLabel));
  return svg;
};

// A field map in SVG through the view `mslsim` computed (tools/field_view.h), limited to the
// world box {xMin, xMax, yMin, yMax}; returns {svg, u, v} to add marks with.
mslsim.chart.field = function (d, box, widthPx = 420) {
  const axes = d.view.axes;
  const corners = [[box.xMin, box.yMin], [box.xMin, box.yMax], [box.xMax, box.yMin], [box.xMax, box.yMax]];
  const us = corners.map(([x, y]) => axes.u[0] * x + axes.u[1] * y), vs = corners.map(([x, y]) => axes.v[0] * x + axes.v[1] * y);
  const view = { axes, u_min: Math.min(...us), u_max: Math.max(...us), v_min: Math.min(...vs), v_max: Math.max(...vs) };
  const heightPx = (widthPx * (view.v_max - view.v_min)) / (view.u_max - view.u_min);
  const v = new mslsim.View(view, widthPx, heightPx, 0);
  const svg = mslsim.svg("svg", { width: widthPx, height: heightPx, viewBox: "0 0 " + widthPx + " " + heightPx, class: "chart field-map" });
  const pts = (points) => points.map((p) => v.u(p[0], p[1]).toFixed(1) + "," + v.v(p[0], p[1]).toFixed(1)).join(" ");
  const fills = { border: "#2f7a35", field: "#3a9142" };
  for (const s of d.shapes) {
    if (s.kind === "surface") svg.append(mslsim.svg("polygon", { points: pts(s.points), fill: fills[s.name] || "rgba(240,240,240,0.6)" }));
    else if (s.kind === "line") svg.append(mslsim.svg(s.closed ? "polygon" : "polyline", { points: pts(s.points), fill: "none", stroke: "white", "stroke-width": Math.max(1, d.line_width * v.ppm) }));
    else if (s.kind === "dot") svg.append(mslsim.svg("circle", { cx: v.u(s.points[0][0], s.points[0][1]), cy: v.v(s.points[0][0], s.points[0][1]), r: Math.max(1.5, s.radius * v.ppm), fill: "white" }));
  }
  return { svg, u: (x, y) => v.u(x, y), v: (x, y) => v.v(x, y), ppm: v.ppm };
};

// Tables. rows: arrays of cells (a cell a string, number or element); head: the column names.
mslsim.table = function (head, rows, { nameColumns = 1, rowClass } = {}) {
  const t = mslsim.el("table", {});
  t.append(mslsim.el("tr", {}, head.map((h, k) => mslsim.el("th", { class: k < nameColumns ? "name" : null }, h))));
  rows.forEach((r, j) => t.append(mslsim.el("tr", { class: rowClass ? rowClass(j) : null }, r.map((c, k) => mslsim.el("td", { class: k < nameColumns ? "name" : null }, c)))));
  return t;
};

mslsim.cell = function (v) {
  if (typeof v === "number") return Number.isInteger(v) ? String(v) : +v.toPrecision(5) + "";
  if (v === null || v === undefined) return "–";
  if (typeof v === "object") return JSON.stringify(v).slice(0, 120);
  return String(v);
};

// Any JSON value as a table: an array of objects (columns: the union of their keys), an object
// of objects (a row per key), an object of scalars (key, value); else its JSON text.
mslsim.genericTable = function (value, limit = 200) {
  const isObj = (o) => o && typeof o === "object" && !Array.isArray(o);
  if (Array.isArray(value) && value.length && value.every(isObj)) {
    const cols = [...new Set(value.flatMap((o) => Object.keys(o)))];
    const rows = value.slice(0, limit).map((o) => cols.map((c) => mslsim.cell(o[c])));
    const t = mslsim.table(cols, rows, { nameColumns: 0 });
    return value.length > limit ? mslsim.el("div", {}, t, mslsim.el("p", { class: "hint" }, "first " + limit + " of " + value.length)) : t;
  }
  if (isObj(value) && Object.values(value).length && Object.values(value).every(isObj)) {
    const cols = [...new Set(Object.values(value).flatMap((o) => Object.keys(o)))];
    return mslsim.table([""].concat(cols), Object.entries(value).slice(0, limit).map(([k, o]) => [k].concat(cols.map((c) => mslsim.cell(o[c])))));
  }
  if (isObj(value)) return mslsim.table(["key", "value"], Object.entries(value).map(([k, v]) => [k, mslsim.cell(v)]));
  return mslsim.el("pre", {}, JSON.stringify(value, null, 1).slice(0, 4000));
};

// The two sides of a corners or sweep result (`teams`: {home, away}, docs/teams.md): each team's
// name, origin, extends chain and hash of its resolved agents.*.
mslsim.sidesTable = function (teams) {
  const sides = ["home", "away"].filter((k) => teams && teams[k]);
  return mslsim.table(["side", "team", "origin", "extends", "hash of agents.*"], sides.map((k) => [k, teams[k].name, teams[k].origin,
    (teams[k].extends || []).join(" ← ") || "–", teams[k].config_hash]));
};
