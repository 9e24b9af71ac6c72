// The tune report (mslsim.tune/1): the start and the best (training and validation, paired), and
// the search's trace: the goals of each evaluation with the best so far, and each parameter's
// value over the evaluations.
"use strict";

// Lines over evaluations 0..n-1: series [{label, colour, values: [number|null], step, dashed}].
mslsim.chart.trace = function (series, n, { yMin = 0, yMax = 1, yFormat = (v) => v, yLabel = "", marks = [] } = {}) {
  const f = mslsim.chart.frame({ yMin, yMax, yFormat, yLabel, xLabel: "evaluation", width: 660, height: 250 });
  const x = (i) => f.plot.x0 + 12 + (n > 1 ? (i / (n - 1)) * (f.plot.x1 - f.plot.x0 - 24) : 0);
  for (const t of mslsim.chart.ticks(0, Math.max(1, n - 1), Math.min(10, Math.max(1, n - 1))).filter((t) => Number.isInteger(t) && t < n))
    f.svg.append(mslsim.svg("text", { x: x(t), y: f.plot.y0 + 15, "text-anchor": "middle", "font-size": 11 }, t));
  for (const s of series) {
    const pts = s.values.map((v, i) => [i, v]).filter(([, v]) => typeof v === "number" && isFinite(v));
    const path = s.step ? pts.flatMap(([i, v], k) => (k ? [x(i) + "," + f.y(pts[k - 1][1]), x(i) + "," + f.y(v)] : [x(i) + "," + f.y(v)])) : pts.map(([i, v]) => x(i) + "," + f.y(v));
    f.svg.append(mslsim.svg("polyline", { points: path.join(" "), fill: "none", stroke: s.colour, "stroke-width": 2, "stroke-dasharray": s.dashed ? "5 4" : "none", class: "trace-line" }));
    if (!s.step && !s.dashed)
      for (const [i, v] of pts) f.svg.append(mslsim.svg("circle", { cx: x(i), cy: f.y(v), r: 3.5, fill: s.colour, class: "trace-point", "data-series": s.label, "data-evaluation": i, "data-value": v }, mslsim.svg("title", {}, s.label + ", evaluation " + i + ": " + yFormat(v))));
  }
  for (const i of marks) f.svg.append(mslsim.svg("circle", { cx: x(i), cy: f.plot.y1 + 4, r: 4, fill: "#2e7d32", class: "best-mark" }, mslsim.svg("title", {}, "the best: evaluation " + i)));
  return mslsim.el("div", {}, f.svg, mslsim.chart.legend(series));
};

mslsim.tuneReport = function (d, root) {
  const r = d.result, el = mslsim.el;
  const evals = Array.isArray(r.evaluations) ? r.evaluations : [];
  const space = Array.isArray(r.params) ? r.params : [];
  const best = r.best || null, start = r.start || {};
  const rate = (g) => (g && g.episodes ? g.goals / g.episodes : undefined);
  const goals = (g) => (g ? g.goals + "/" + g.episodes + " (" + mslsim.percent(rate(g)) + ")" : "–");
  const paired = (p) => (p ? mslsim.fixed(100 * p.difference, 1) + "% [" + mslsim.fixed(100 * p.difference_ci95[0], 1) + ", " + mslsim.fixed(100 * p.difference_ci95[1], 1) + "], McNemar p " + mslsim.pValue(p.mcnemar_p) : "–");

  root.append(el("h1", {}, "Tune"));
  root.append(el("p", {}, evals.length + " evaluations of " + space.map((p) => p.key + " in [" + p.lo + ", " + p.hi + "]").join(", ") + " by " +
    ((r.algorithm || {}).nlopt || "?") + " (stopped by " + ((r.algorithm || {}).stopped_by || "?") + "); each plays " + (r.episodes ?? "?") +
    " paired situations of seed " + r.seed + " with the strategy " + r.strategy + (r.validate_seed != null ? "; validated on seed " + r.validate_seed : "") + "."));
  if (r.teams) root.append(mslsim.sidesTable(r.teams), el("p", { class: "hint" }, "The teams before tuning (start)."));

  root.append(el("h2", {}, "Start and best"));
  const keys = space.map((p) => p.key);
  // A column's name: the key's shortest tail of dotted parts that no other key ends with.
  const label = (k) => {
    const parts = k.split(".");
    for (let n = 2; n < parts.length; n++) {
      const tail = parts.slice(-n).join(".");
      if (keys.filter((o) => o === tail || o.endsWith("." + tail)).length === 1) return tail;
    }
    return k;
  };
  const heads = keys.map(label);
  const row = (name, x) => [name].concat(keys.map((k) => mslsim.cell(((x || {}).params || {})[k])), [goals((x || {}).train), goals((x || {}).validation)]);
  const rows = [row("start", start)];
  if (best) rows.push(row("best (evaluation " + best.evaluation + ")", best));
  root.append(el("p", { class: "hint" }, "Columns: " + keys.map((k, i) => heads[i] + " = " + k).join("; ") + "."));
  root.append(mslsim.table(["point"].concat(heads, ["train goals", "validation goals"]), rows, { rowClass: (j) => (j === 1 ? "best" : null) }));
  if (best)
    root.append(el("p", { class: "tune-paired" }, "Best minus start, paired on the same situations: training " + paired((best.train || {}).against_start) +
      (best.validation ? "; validation " + paired(best.validation.against_start) : "; no validation seed") + "."));
  else root.append(el("p", { class: "note" }, "No best: every point was refused."));

  root.append(el("h2", {}, "Search trace"));
  const values = evals.map((e) => rate(e.train) ?? null);
  let sofar = -Infinity;
  const bestSoFar = values.map((v) => (v === null ? (isFinite(sofar) ? sofar : null) : (sofar = Math.max(sofar, v))));
  const startRate = rate(start.train);
  const top = Math.min(1, Math.max(0.05, startRate || 0, ...values.filter((v) => v !== null)) * 1.15);
  const marks = best ? [best.evaluation] : [];
  root.append(mslsim.chart.trace([
    { label: r.strategy + " success per evaluation", colour: mslsim.palette[0], values },
    { label: "best so far", colour: mslsim.palette[2], values: bestSoFar, step: true },
    { label: "start", colour: mslsim.palette[7], values: evals.map(() => startRate), dashed: true },
  ], evals.length, { yMax: top, yFormat: (v) => Math.round(100 * v) + "%", yLabel: "success rate", marks }));
  root.append(el("p", { class: "hint" }, "Each point one evaluation's success on the training situations; the green dot above marks the best."));

  space.forEach((p, i) => {
    root.append(el("h2", {}, p.key + " over the evaluations"));
    root.append(mslsim.chart.trace([
      { label: p.key, colour: mslsim.palette[(i + 3) % 10], values: evals.map((e) => (e.params || {})[p.key]) },
      { label: "start", colour: mslsim.palette[7], values: evals.map(() => (start.params || {})[p.key]), dashed: true },
    ], evals.length, { yMin: p.lo, yMax: p.hi, yFormat: (v) => +v.toPrecision(3), yLabel: p.key.split(".").slice(-2).join("."), marks }));
  });

  root.append(el("h2", {}, "Evaluations"));
  root.append(mslsim.table(["evaluation"].concat(heads, ["train goals"]), evals.map((e, j) => [String(j)].concat(keys.map((k) => mslsim.cell((e.params || {})[k])),
    [e.refused ? "refused: " + e.refused : goals(e.train) + (e.repeat_of != null ? " (= " + e.repeat_of + ")" : "")])),
  { rowClass: (j) => (best && j === best.evaluation ? "best" : null) }));
};
