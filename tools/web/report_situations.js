// The corners report's per-situation section (docs/corners.md "Per-situation analysis"): push
// and handle by the main decision-time features, each bin with Wilson intervals and the paired
// difference with Newcombe's interval, and a field map of the spot coloured by push - handle.
"use strict";

mslsim.situationsSection = function (d, root) {
  const el = mslsim.el, a = d.analysis;
  if (!a || !Array.isArray(a.features) || !a.features.length) return;
  const range = (ci) => "[" + mslsim.percent((ci || [])[0]) + ", " + mslsim.percent((ci || [])[1]) + "]";
  const binLabel = (k) => ("value" in k ? k.value : "[" + mslsim.fixed(k.lo, 2) + ", " + mslsim.fixed(k.hi, 2) + ")");
  root.append(el("h2", {}, "Per situation: when to push"));
  root.append(el("p", {}, "What the deciding robots knew at the decision (their world model), in quantile bins over " +
    mslsim.cell(a.features[0].episodes) + " paired episodes (situations x " + mslsim.cell(a.features[0].draws) + " draws). '*': the 95% interval of push - handle excludes 0."));
  for (const f of a.features) {
    root.append(el("h3", {}, f.by.join(" x ")));
    root.append(mslsim.table([f.by.join(", "), "episodes", "push", "95%", "handle", "95%", "push − handle", "95% (Newcombe)", "auto", "auto pushed"],
      f.bins.map((b) => [b.key.map(binLabel).join(" x "), mslsim.cell(b.episodes), mslsim.percent(b.push.rate), range(b.push.ci95),
        mslsim.percent(b.handle.rate), range(b.handle.ci95), mslsim.percent(b.difference) + (b.significant ? " *" : ""), range(b.difference_ci95),
        b.auto ? mslsim.percent(b.auto.rate) : "–", b.auto ? b.auto.push_chosen + " of " + b.auto.episodes : "–"])));
  }
  if (a.map) mslsim.situationMap(d, a.map, root);
};

// The spot (the receiver's lateral offset towards the corner, its distance from the goal line)
// in bins on the field, the corner marked by the ball: blue where the push scored more, orange where
// handling did, grey where the difference is not significant; auto's choices as dots.
mslsim.situationMap = function (d, map, root) {
  const el = mslsim.el, f = d.field, hl = f.length / 2, hw = f.width / 2;
  const box = { xMin: -hw - 0.5, xMax: hw + 0.5, yMin: hl - 8, yMax: hl + 1.2 };
  const m = mslsim.chart.field(d, box, 560);
  const extent = Math.max(0.05, ...map.bins.map((b) => Math.abs(b.difference)));
  const colour = (b) => {
    if (!b.significant) return "rgb(200,200,200)";
    const k = Math.min(1, Math.abs(b.difference) / extent);
    const to = b.difference > 0 ? [33, 102, 172] : [214, 96, 39];  // blue: push, orange: handle
    return "rgb(" + [247, 247, 247].map((c, i) => Math.round(c + (to[i] - c) * k)).join(",") + ")";
  };
  const pt = (x, y) => m.u(x, y).toFixed(1) + "," + m.v(x, y).toFixed(1);
  for (const b of map.bins) {
    const lat = b.key.find((k) => k.feature === "receiver_lateral"), line = b.key.find((k) => k.feature === "receiver_line_dist");
    if (!lat || !line) continue;
    const y0 = hl - line.hi, y1 = hl - line.lo;
    const poly = [pt(lat.lo, y0), pt(lat.hi, y0), pt(lat.hi, y1), pt(lat.lo, y1)].join(" ");
    m.svg.append(mslsim.svg("polygon", { points: poly, fill: colour(b), "fill-opacity": 0.85, stroke: "white", "stroke-width": 1, class: "situation-bin", "data-difference": b.difference, "data-significant": b.significant ? 1 : 0 },
      mslsim.svg("title", {}, "lateral " + mslsim.fixed(lat.lo, 2) + "–" + mslsim.fixed(lat.hi, 2) + " m, " + mslsim.fixed(line.lo, 2) + "–" + mslsim.fixed(line.hi, 2) +
        " m from the line: push " + mslsim.percent(b.push.rate) + ", handle " + mslsim.percent(b.handle.rate) + ", difference " + mslsim.percent(b.difference) +
        (b.auto ? ", auto pushed " + b.auto.push_chosen + " of " + b.auto.episodes : ""))));
  }
  // The corner the ball is taken from: lateral offsets are positive towards it.
  m.svg.append(mslsim.svg("circle", { cx: m.u(hw - 0.25, hl - 0.25), cy: m.v(hw - 0.25, hl - 0.25), r: 6, fill: "white", stroke: "#111", "stroke-width": 1.5, class: "corner-ball" },
    mslsim.svg("title", {}, "the corner (the ball)")));
  for (const c of map.auto_choices || []) {
    const x = c[0], y = hl - c[1];
    m.svg.append(mslsim.svg("circle", { cx: m.u(x, y), cy: m.v(x, y), r: 2.2, fill: c[2] === "push" ? "#08306b" : "#7f2704", "fill-opacity": 0.7, class: "auto-choice" }));
  }
  root.append(el("h3", {}, "Where the push is better: the spot, push − handle"));
  root.append(m.svg);
  root.append(el("div", { class: "legend" }, [["rgb(33,102,172)", "push scored more (significant)"], ["rgb(214,96,39)", "handling scored more (significant)"],
    ["rgb(200,200,200)", "no significant difference"], ["#08306b", "auto pushed (dot)"], ["#7f2704", "auto passed (dot)"]].map(([c, t]) =>
    el("span", { class: "legend-item" }, el("span", { class: "swatch", style: "background:" + c }), t))));
  root.append(el("p", { class: "hint" }, "Bins: quantiles of the receiver's offset towards the corner (the white ball: every corner drawn as this one) and of its distance from the goal line, as the taker saw them; the colour's strength is the difference's size. Dots: auto's choice in each episode (first draw)."));
};
