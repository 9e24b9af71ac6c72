// The sweep report (mslsim.sweep/1): a table of the grid, success against each parameter with
// interval bands, and a heat map when the grid has two keys.
"use strict";

mslsim.sweepReport = function (d, root) {
  const r = d.result, el = mslsim.el, rows = Array.isArray(r.rows) ? r.rows : [];
  const keys = [...new Set(rows.flatMap((row) => Object.keys(row.params || {})))];
  const names = [...new Set(rows.flatMap((row) => mslsim.strategyNames(row)))];
  const judged = r.judged_by || names[0];
  const bestRow = r.best && Number.isInteger(r.best.row) ? r.best.row : -1;
  const tied = r.best && Array.isArray(r.best.tied_rows) ? r.best.tied_rows : [bestRow];  // rows of the best rate
  const paired = rows.some((row) => row.against_best);  // each row against the best (McNemar)
  const colourOf = (n) => mslsim.strategyColour(n, names.indexOf(n));
  const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);
  const valuesOf = (k) => {
    const out = [];
    for (const row of rows) if (row.params && k in row.params && !out.some((v) => same(v, row.params[k]))) out.push(row.params[k]);
    return out.every((v) => typeof v === "number") ? out.sort((a, b) => a - b) : out;
  };

  root.append(el("h1", {}, "Parameter sweep"));
  root.append(el("p", {}, rows.length + " grid points over " + keys.join(", ") + "; " + (r.episodes ?? "?") + " paired episodes each, seed " + r.seed +
    "; judged by " + judged + (r.best ? ", best: " + JSON.stringify(r.best.params) + " at " + mslsim.percent(r.best.success_rate) : "") + "."));
  if (r.teams) root.append(mslsim.sidesTable(r.teams), el("p", { class: "hint" }, "The teams before the grid's values (a home.agents.* key moves the home team only)."));

  root.append(el("h2", {}, "Grid"));
  // Auto's choices (push / pass counts) show what moved when the rates do not.
  const choosers = names.filter((n) => rows.some((row) => row.strategies && row.strategies[n] && row.strategies[n].chosen));
  const choices = (s) => (s && s.chosen ? Object.entries(s.chosen).map(([k, v]) => k + " " + v).join(" / ") : "–");
  const marked = rows.some((row) => Array.isArray(row.choices_differ_from) && row.choices_differ_from.length);
  const head = keys.concat(names.flatMap((n) => [n + " goals (success)", n + " 95% interval"]), choosers.map((n) => n + " chose"))
    .concat(paired ? ["McNemar p vs best"] : [], marked ? ["note"] : []);
  root.append(mslsim.table(head, rows.map((row) => keys.map((k) => mslsim.cell((row.params || {})[k])).concat(names.flatMap((n) => {
    const s = (row.strategies || {})[n];
    if (!s) return ["–", "–"];
    return [s.goals + "/" + s.episodes + " (" + mslsim.percent(s.success_rate) + ")", "[" + mslsim.percent((s.ci95 || [])[0]) + ", " + mslsim.percent((s.ci95 || [])[1]) + "]"];
  }), choosers.map((n) => choices((row.strategies || {})[n])))
    .concat(paired ? [row.against_best ? mslsim.pValue(row.against_best.mcnemar_p) : "–"] : [],
      marked ? [Array.isArray(row.choices_differ_from) && row.choices_differ_from.length ? "tie, choices differ" : ""] : [])),
  { nameColumns: keys.length, rowClass: (j) => (tied.includes(j) ? "best" : null) }));
  if (marked) root.append(el("p", { class: "hint" }, "tie, choices differ: the same goal counts on the same episodes as another grid point, but " +
    choosers.join(", ") + " chose differently."));
  if (bestRow >= 0)
    root.append(el("p", { class: "hint" }, tied.length > 1
      ? "Highlighted: a tie of " + tied.length + " grid points for the best " + judged + " success rate."
      : "Highlighted: the best grid point by " + judged + "'s success rate."));

  // Success against each key: with other keys, one line per combination of their values.
  for (const k of keys) {
    root.append(el("h2", {}, "Success against " + k));
    const xs = valuesOf(k), others = keys.filter((o) => o !== k);
    const groups = [];
    for (const row of rows) {
      const rest = Object.fromEntries(others.map((o) => [o, (row.params || {})[o]]));
      let g = groups.find((x) => same(x.rest, rest));
      if (!g) groups.push((g = { rest, rows: [] }));
      g.rows.push(row);
    }
    const series = [];
    const multi = groups.length > 1;
    groups.forEach((g, gi) => {
      for (const n of multi ? [judged] : names) {
        const label = (multi ? Object.entries(g.rest).map(([a, b]) => a + "=" + b).join(", ") + " (" + n + ")" : n);
        series.push({ label, colour: multi ? mslsim.palette[gi % 10] : colourOf(n),
          points: g.rows.filter((row) => row.strategies && row.strategies[n]).map((row) => ({ x: row.params[k], value: row.strategies[n].success_rate, lo: (row.strategies[n].ci95 || [])[0], hi: (row.strategies[n].ci95 || [])[1] }))
            .sort((a, b) => xs.findIndex((v) => same(v, a.x)) - xs.findIndex((v) => same(v, b.x))) });
      }
    });
    root.append(mslsim.chart.bands(series, xs, { xLabel: k }));
    root.append(el("p", { class: "hint" }, "Lines: success rate; bands: the 95% Wilson interval" + (multi ? "; one line per value of the other keys (" + judged + ")." : ".")));
  }

  if (keys.length === 2) {
    const [kx, ky] = keys, xs = valuesOf(kx), ys = valuesOf(ky);
    root.append(el("h2", {}, "Heat map: " + judged + " success over " + kx + " and " + ky));
    const value = (x, y) => {
      const row = rows.find((rw) => same(rw.params[kx], x) && same(rw.params[ky], y));
      return row && row.strategies && row.strategies[judged] ? row.strategies[judged].success_rate : undefined;
    };
    root.append(mslsim.chart.heat(xs, ys, value, { xLabel: kx, yLabel: ky }));
  } else if (keys.length > 2) {
    root.append(el("p", { class: "note" }, "A heat map is drawn for grids of two keys; this one has " + keys.length + "."));
  }
};
