// The corners report (mslsim.corners/1, docs/design.md §5): success with Wilson intervals, outcomes,
// the paired comparison with McNemar p, time to goal, and where the receiver or pusher stood.
"use strict";

mslsim.outcomeOrder = ["goal", "saved", "blocked", "intercepted", "out", "timeout", "failed"];

// The strategies of a corners result (or of one sweep row) in their own order.
mslsim.strategyNames = function (r) {
  const names = Array.isArray(r.strategy_order) ? r.strategy_order.filter((n) => r.strategies && r.strategies[n]) : [];
  for (const n of Object.keys(r.strategies || {})) if (!names.includes(n)) names.push(n);
  return names;
};

mslsim.successTable = function (r, names) {
  const rows = names.map((n) => {
    const s = r.strategies[n] || {};
    const ci = Array.isArray(s.ci95) ? s.ci95 : [];
    const ttg = s.time_to_goal_s || {};
    const chosen = s.chosen ? Object.entries(s.chosen).map(([k, v]) => k + " " + v).join(", ") : "";
    return [n, mslsim.cell(s.episodes), mslsim.cell(s.goals), mslsim.percent(s.success_rate), "[" + mslsim.percent(ci[0]) + ", " + mslsim.percent(ci[1]) + "]",
      mslsim.fixed(ttg.mean, 2), mslsim.fixed(ttg.median, 2), chosen];
  });
  return mslsim.table(["strategy", "episodes", "goals", "success rate", "95% interval (Wilson)", "time to goal mean (s)", "median (s)", "auto chose"], rows);
};

// The selector against the forced plays (result.selection): the per-episode best of push and
// handle, auto's regret against it, auto against the better forced play, what each play scored
// where auto chose each, and whether auto played the forced play it chose.
mslsim.selectionSection = function (r, root) {
  const el = mslsim.el, sel = r.selection, vs = sel.auto_vs_better || {}, c = sel.consistency || {};
  const range = (ci) => "[" + mslsim.percent((ci || [])[0]) + ", " + mslsim.percent((ci || [])[1]) + "]";
  root.append(el("h2", {}, "The selector against the forced plays"));
  root.append(el("p", {}, "Decided " + (r.decide === "setup" ? "before START (setup)" : "at the taker") + ". Auto played the forced play it chose in " +
    mslsim.cell(c.auto_equals_chosen) + " of " + mslsim.cell(c.episodes) + " episodes."));
  root.append(mslsim.table(["", "goals", "rate", "95% interval"], [
    ["per-episode best of push and handle", mslsim.cell(sel.oracle.goals), mslsim.percent(sel.oracle.success_rate), range(sel.oracle.ci95)],
    ["auto's regret against it", mslsim.cell((sel.regret || {}).goals), mslsim.percent((sel.regret || {}).rate), range((sel.regret || {}).ci95)],
    ["auto - " + sel.better_forced + " (the better forced play)", mslsim.cell((vs.auto_only ?? 0) - (vs.forced_only ?? 0)), mslsim.percent(vs.difference), range(vs.ci95)]]));
  root.append(el("p", { class: "hint" }, "Paired intervals of a difference: Newcombe's method 10; auto against " + sel.better_forced +
    ": auto only " + mslsim.cell(vs.auto_only) + ", " + sel.better_forced + " only " + mslsim.cell(vs.forced_only) + ", exact McNemar p " + mslsim.pValue(vs.mcnemar_p) + "."));
  const by = sel.by_choice || {};
  root.append(mslsim.table(["auto chose", "episodes", "auto scored", "push scored there", "handle scored there"],
    Object.keys(by).map((k) => [k, mslsim.cell(by[k].episodes), mslsim.cell(by[k].auto_goals), mslsim.cell(by[k].push_goals), mslsim.cell(by[k].handle_goals)])));
};

mslsim.cornersReport = function (d, root) {
  const r = d.result, names = mslsim.strategyNames(r), el = mslsim.el;
  const colourOf = (n) => mslsim.palette[names.indexOf(n) % 10];
  root.append(el("h1", {}, "Corner benchmark"));
  root.append(el("p", {}, (r.episodes ?? "?") + " paired episodes (every strategy plays the same situations), seed " + r.seed +
    ", " + (r.home || "home") + " attacking against " + (r.away || "away") + ", configuration " + (r.config_hash || "?") +
    (r.shard && r.shard.count > 1 ? ", shard " + r.shard.index + " of " + r.shard.count : "") + "."));
  if (r.teams) root.append(mslsim.sidesTable(r.teams));

  root.append(el("h2", {}, "Success"));
  root.append(mslsim.successTable(r, names));
  root.append(mslsim.chart.intervalBars(names.map((n) => ({ label: n, value: r.strategies[n].success_rate, lo: (r.strategies[n].ci95 || [])[0], hi: (r.strategies[n].ci95 || [])[1], colour: colourOf(n) }))));
  root.append(el("p", { class: "hint" }, "Bars: goals per episode; error bars: the 95% Wilson score interval."));

  root.append(el("h2", {}, "Outcomes"));
  const known = mslsim.outcomeOrder.filter((o) => names.some((n) => r.strategies[n].outcomes && o in r.strategies[n].outcomes));
  const extra = [...new Set(names.flatMap((n) => Object.keys(r.strategies[n].outcomes || {})))].filter((o) => !known.includes(o));
  const order = known.concat(extra);
  root.append(mslsim.chart.stacked(names.map((n) => ({ label: n, parts: r.strategies[n].outcomes || {} })), order, mslsim.outcomeColours));
  root.append(mslsim.table(["strategy"].concat(order), names.map((n) => [n].concat(order.map((o) => mslsim.cell((r.strategies[n].outcomes || {})[o] ?? 0))))));

  if (Array.isArray(r.paired) && r.paired.length) {
    root.append(el("h2", {}, "Paired comparison"));
    const diff = (p) => typeof p.difference === "number" ? mslsim.percent(p.difference) + (Array.isArray(p.difference_ci95) ?
      " [" + mslsim.percent(p.difference_ci95[0]) + ", " + mslsim.percent(p.difference_ci95[1]) + "]" : "") : "–";
    root.append(mslsim.table(["a", "b", "both", "a only", "b only", "neither", "a − b [95%]", "McNemar p (exact)", ""],
      r.paired.map((p) => [p.a, p.b, mslsim.cell(p.both), mslsim.cell(p.a_only), mslsim.cell(p.b_only), mslsim.cell(p.neither), diff(p), mslsim.pValue(p.mcnemar_p),
        p.mcnemar_p < 0.05 ? (p.a_only > p.b_only ? p.a : p.b) + " better (p < 0.05)" : "no clear difference"]), { nameColumns: 2 }));
    root.append(el("p", { class: "hint" }, "Each pair counts the situations both strategies scored, only one of them, or neither; a − b is the difference of the success rates with Newcombe's paired 95% interval; the exact two-sided McNemar test weighs the two 'only' counts."));
  }

  if (r.selection && r.selection.oracle) mslsim.selectionSection(r, root);

  const episodes = Array.isArray(r.episode_results) ? r.episode_results : null;
  root.append(el("h2", {}, "Time to goal"));
  if (!episodes) {
    root.append(el("p", { class: "note" }, "This result has no episode_results (a brief result): the distributions need them. Means and medians are in the table above."));
  } else {
    root.append(mslsim.chart.histograms(names.map((n) => ({ label: n, colour: colourOf(n), values: episodes.filter((e) => e.strategy === n && e.outcome === "goal" && isFinite(e.time_to_goal_s)).map((e) => e.time_to_goal_s) })), { xLabel: "seconds from START to the goal" }));
  }

  root.append(el("h2", {}, "Where the receiver or pusher stood"));
  mslsim.cornerMap(d, episodes, names, root);

  const failed = (episodes || []).filter((e) => e.outcome === "failed");
  if (failed.length) {
    root.append(el("h2", {}, "Failed episodes"));
    root.append(mslsim.genericTable(failed));
  }
};

// The spot of an episode's situation: situation.spot, .receiver, .pusher or .x/.y.
mslsim.situationSpot = function (s) {
  if (!s || typeof s !== "object") return null;
  return mslsim.point(s.spot) || mslsim.point(s.receiver) || mslsim.point(s.pusher) || mslsim.point(s);
};

mslsim.cornerMap = function (d, episodes, names, root) {
  const el = mslsim.el;
  const spots = (episodes || []).map((e) => ({ e, p: mslsim.situationSpot(e.situation) })).filter((s) => s.p);
  if (!spots.length) {
    root.append(el("p", { class: "note" }, episodes
      ? "The episodes carry no situation (episode_results[].situation with the corner side and the spot): results from this version of mslsim do not record it yet. The map is drawn when they do."
      : "No episode_results: the map needs each episode's situation."));
    return;
  }
  const f = d.field, hl = f.length / 2, hw = f.width / 2, border = 1;
  const attackPlus = spots.filter((s) => s.p[1] >= 0).length >= spots.length / 2;
  const box = { xMin: -hw - border, xMax: hw + border, yMin: attackPlus ? 0 : -hl - border - 0.6, yMax: attackPlus ? hl + border + 0.6 : 0 };
  const wrap = el("div", { class: "small-multiples" });
  for (const n of names) {
    const mine = spots.filter((s) => s.e.strategy === n);
    if (!mine.length) continue;
    const m = mslsim.chart.field(d, box, 380);
    for (const s of mine) {
      const o = s.e.outcome;
      m.svg.append(mslsim.svg("circle", { cx: m.u(s.p[0], s.p[1]), cy: m.v(s.p[0], s.p[1]), r: o === "goal" ? 4 : 3, fill: mslsim.outcomeColours[o] || "#999", stroke: o === "goal" ? "white" : "none", "fill-opacity": 0.85 },
        mslsim.svg("title", {}, "episode " + s.e.episode + ": " + o + (s.e.chosen ? " (" + s.e.chosen + ")" : ""))));
    }
    const goals = mine.filter((s) => s.e.outcome === "goal").length;
    wrap.append(el("div", {}, el("h3", {}, n + ": " + goals + " goals of " + mine.length), m.svg));
  }
  root.append(wrap);
  root.append(el("div", { class: "legend" }, mslsim.outcomeOrder.map((o) => el("span", { class: "legend-item" }, el("span", { class: "swatch", style: "background:" + mslsim.outcomeColours[o] }), o))));
  root.append(el("p", { class: "hint" }, "Each dot: the spot of one episode's receiver (handle) or pusher (push), coloured by what followed." +
    (d.field.own ? "" : " The result names no field: drawn on the " + (d.field.preset || "default") + " field.")));
};
