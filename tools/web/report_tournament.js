// The tournament report (mslsim.tournament/1, DESIGN §5b): standings, Bradley-Terry ratings with
// their intervals, and the pairwise matrix. Fields the report does not know are shown as tables.
"use strict";

mslsim.standingColumns = ["team", "played", "won", "drawn", "lost", "goals_for", "goals_against", "points", "rating", "rating_ci"];

// One pairing as {a, b, games, aWins, draws, bWins, aGoals, bGoals} from the names a result may
// use (home/away, a/b, team_a/team_b, teams: [a, b]); null when it names no two teams.
mslsim.normalisePairing = function (p) {
  if (!p || typeof p !== "object") return null;
  const pick = (...keys) => keys.map((k) => p[k]).find((v) => v !== undefined);
  let a = pick("home", "a", "team_a", "first"), b = pick("away", "b", "team_b", "second");
  if (Array.isArray(p.teams) && p.teams.length === 2) [a, b] = p.teams;
  if (a && typeof a === "object") a = a.name || a.team;
  if (b && typeof b === "object") b = b.name || b.team;
  if (typeof a !== "string" || typeof b !== "string") return null;
  const num = (...keys) => {
    const v = pick(...keys);
    return typeof v === "number" ? v : undefined;
  };
  return {
    a, b,
    games: num("games", "played", "games_played", "n"),
    aWins: num("home_wins", "a_wins", "wins_a", "won", "wins"),
    draws: num("draws", "drawn"),
    bWins: num("away_wins", "b_wins", "wins_b", "lost", "losses"),
    aGoals: num("home_goals", "a_goals", "goals_a", "goals_for"),
    bGoals: num("away_goals", "b_goals", "goals_b", "goals_against"),
  };
};

mslsim.tournamentReport = function (d, root) {
  const r = d.result, el = mslsim.el;
  const standings = Array.isArray(r.standings) ? r.standings : [];
  root.append(el("h1", {}, "Tournament"));
  root.append(el("p", {}, standings.length + " teams; " + (r.games_played ?? "?") + " of " + (r.games_total ?? "?") + " games played" +
    (r.seed !== undefined ? ", seed " + r.seed : "") + (r.games_per_pairing ? ", " + r.games_per_pairing + " games per ordered pair" : "") + "."));

  root.append(el("h2", {}, "Standings"));
  const extra = [...new Set(standings.flatMap((s) => Object.keys(s)))].filter((k) => !mslsim.standingColumns.includes(k));
  const cols = mslsim.standingColumns.filter((c) => standings.some((s) => c in s)).concat(extra);
  root.append(mslsim.table(["#"].concat(cols.map((c) => c.replace(/_/g, " "))), standings.map((s, k) => [String(k + 1)].concat(cols.map((c) =>
    c === "rating_ci" && Array.isArray(s[c]) ? "[" + mslsim.fixed(s[c][0], 3) + ", " + mslsim.fixed(s[c][1], 3) + "]" : c === "rating" ? mslsim.fixed(s[c], 3) : mslsim.cell(s[c])))), { nameColumns: 2 }));

  if (standings.some((s) => isFinite(s.rating))) {
    root.append(el("h2", {}, "Ratings"));
    root.append(mslsim.chart.intervalRows(standings.map((s) => ({ label: String(s.team), value: s.rating, lo: (s.rating_ci || [])[0], hi: (s.rating_ci || [])[1] })), { xLabel: "Bradley-Terry rating with its 95% interval" }));
  }

  root.append(el("h2", {}, "Pairwise"));
  const raw = Array.isArray(r.pairings) ? r.pairings : r.pairings && typeof r.pairings === "object" ? Object.values(r.pairings) : [];
  const pairs = raw.map(mslsim.normalisePairing).filter((p) => p);
  if (!pairs.length) {
    root.append(el("p", { class: "note" }, raw.length ? "The pairings name no two teams the report can read; they are listed below." : "The result has no pairings."));
    if (raw.length) root.append(mslsim.genericTable(raw));
    return;
  }
  // Row team against column team, both orders of play together: wins-draws-losses and goals.
  const teams = standings.length ? standings.map((s) => String(s.team)) : [...new Set(pairs.flatMap((p) => [p.a, p.b]))];
  for (const p of pairs) for (const t of [p.a, p.b]) if (!teams.includes(t)) teams.push(t);
  const cell = {};
  const add = (row, col, w, dr, l, gf, ga) => {
    const c = (cell[row + "\u0000" + col] = cell[row + "\u0000" + col] || { w: 0, d: 0, l: 0, gf: 0, ga: 0, known: false });
    c.w += w || 0; c.d += dr || 0; c.l += l || 0; c.gf += gf || 0; c.ga += ga || 0;
    c.known = c.known || [w, dr, l].some((v) => v !== undefined);
  };
  for (const p of pairs) {
    add(p.a, p.b, p.aWins, p.draws, p.bWins, p.aGoals, p.bGoals);
    add(p.b, p.a, p.bWins, p.draws, p.aWins, p.bGoals, p.aGoals);
  }
  const t = el("table", { class: "matrix" }, el("tr", {}, el("th", { class: "name" }, "row against column"), teams.map((c) => el("th", {}, c))));
  for (const row of teams) {
    t.append(el("tr", {}, el("th", { class: "name" }, row), teams.map((col) => {
      const c = cell[row + "\u0000" + col];
      if (row === col || !c) return el("td", { class: "empty" }, row === col ? "" : "–");
      const games = c.w + c.d + c.l, share = games ? (c.w + c.d / 2) / games : 0.5;
      const colour = "hsl(" + Math.round(120 * share) + ", 60%, " + (88 - 10 * Math.abs(share - 0.5)) + "%)";
      return el("td", { style: "background:" + colour, title: row + " against " + col + ": " + c.w + " won, " + c.d + " drawn, " + c.l + " lost; goals " + c.gf + ":" + c.ga },
        c.known ? c.w + "–" + c.d + "–" + c.l : "", el("br"), el("span", { class: "hint" }, c.gf + ":" + c.ga));
    })));
  }
  root.append(t);
  root.append(el("p", { class: "hint" }, "Cell: the row team's won–drawn–lost against the column team over both orders of play, and its goals for:against; green where it took more than half the points."));
};
