// The tournament report (mslsim.tournament/1, docs/tournament.md): the entrants, the standings,
// the Bradley-Terry ratings with their intervals, the pairwise matrix of mean goal differences,
// the teams' KPIs and the games. It reads the result as `mslsim tournament` writes it.
"use strict";

mslsim.tournamentUses = ["schema", "version", "seed", "games", "half_duration_s", "complete", "config_hash", "teams",
  "games_total", "games_played", "games_failed", "standings", "pairings", "kpis", "rating", "game_results", "timing"];

// The pairing of row team and column team, seen from the row: {games, w, d, l, gf, ga, mean, ci}
// (mean goal difference row - column per game, its interval), or null when they did not meet.
mslsim.pairingFrom = function (pairings, row, col) {
  for (const p of pairings) {
    const flip = p.a === col && p.b === row;
    if (!flip && !(p.a === row && p.b === col)) continue;
    const ci = Array.isArray(p.ci95) ? (flip ? [-p.ci95[1], -p.ci95[0]] : p.ci95) : null;
    return {
      games: p.games, d: p.draws,
      w: flip ? p.b_wins : p.a_wins, l: flip ? p.a_wins : p.b_wins,
      gf: flip ? p.b_goals : p.a_goals, ga: flip ? p.a_goals : p.b_goals,
      mean: flip ? -p.mean_goal_difference : p.mean_goal_difference, ci,
    };
  }
  return null;
};

mslsim.signed = (v, digits) => (typeof v === "number" && isFinite(v) ? (v > 0 ? "+" : v < 0 ? "−" : "") + Math.abs(v).toFixed(digits) : "–");

// Team names longer than this are shown by a short key (T1, T2, ..) in charts, the matrix and
// the tables of numbers, with the key beside them.
mslsim.longName = 24;
mslsim.teamKeys = function (names) {
  const keys = {};
  let k = 0;
  for (const n of names) if (!(n in keys)) keys[n] = n.length > mslsim.longName ? "T" + ++k : n;
  return keys;
};

mslsim.tournamentReport = function (d, root) {
  const r = d.result, el = mslsim.el, fixed = mslsim.fixed;
  const standings = Array.isArray(r.standings) ? r.standings : [];
  const entrants = Array.isArray(r.teams) ? r.teams : [];
  const pairings = Array.isArray(r.pairings) ? r.pairings : [];
  const standingsOnly = r.schema === "mslsim.standings/1";  // `mslsim standings --json`: no KPIs, no games
  const allNames = standings.map((s) => String(s.team)).concat(entrants.map((t) => String(t.name)), pairings.flatMap((p) => [p.a, p.b]));
  const key = mslsim.teamKeys(allNames);
  const short = (n) => key[n] || n;
  root.append(el("h1", {}, standingsOnly ? "Tournament standings" : "Tournament"));
  root.append(el("p", {}, standingsOnly
    ? entrants.length + " teams; " + r.games_played + " games played, read from the ledger " + r.ledger + "."
    : entrants.length + " teams; " + r.games_played + " of " + r.games_total + " games played (" +
      r.games + " per ordered pair, halves of " + r.half_duration_s + " s), seed " + r.seed + "."));
  const keyed = Object.entries(key).filter(([n, k]) => n !== k);
  if (keyed.length) {
    root.append(el("h2", {}, "Key"));
    root.append(mslsim.table(["key", "team"], keyed.map(([n, k]) => [k, n]), { nameColumns: 2 }));
    root.append(el("p", { class: "hint" }, "Names longer than " + mslsim.longName + " characters are shown by their key below."));
  }
  if (!standingsOnly && (r.complete === false || r.games_failed > 0))
    root.append(el("p", { class: "note" }, "Not complete: " + (r.games_total - r.games_played) + " games not played, " +
      (r.games_failed || 0) + " failed (see game_results). The standings count the games that finished."));

  root.append(el("h2", {}, "Teams"));
  root.append(mslsim.table(["key", "team", "origin", "extends", "varied", "hash of agents.*"], entrants.map((t) => [
    short(t.name), t.name, t.origin, (t.extends || []).join(" ← ") || "–",
    Object.entries(t.vary || {}).map(([k, v]) => k + " = " + v).join(", ") || "–", t.config_hash]), { nameColumns: 5 }));

  root.append(el("h2", {}, "Standings"));
  root.append(mslsim.table(["#", "team", "played", "won", "drawn", "lost", "goals for", "goals against", "goal difference", "points", "rating", "95% interval"],
    standings.map((s, k) => [String(k + 1), short(String(s.team)), s.played, s.won, s.drawn, s.lost, s.goals_for, s.goals_against,
      mslsim.signed(s.goal_difference, 0), s.points, mslsim.signed(s.rating, 3),
      Array.isArray(s.rating_ci) ? "[" + mslsim.signed(s.rating_ci[0], 3) + ", " + mslsim.signed(s.rating_ci[1], 3) + "]" : "–"]),
    { nameColumns: 2 }));

  if (standings.some((s) => isFinite(s.rating))) {
    root.append(el("h2", {}, "Ratings"));
    root.append(mslsim.chart.intervalRows(standings.map((s) => ({ label: short(String(s.team)), value: s.rating, lo: (s.rating_ci || [])[0], hi: (s.rating_ci || [])[1] })),
      { xLabel: "Bradley-Terry rating with its 95% interval" }));
    if (r.rating && r.rating.scale) root.append(el("p", { class: "hint" }, "Rating: " + r.rating.scale + "; a draw " + r.rating.draw + ", " +
      r.rating.prior_draws + " virtual drawn game(s) per pairing; " + r.rating.interval + "."));
  }

  root.append(el("h2", {}, "Pairwise"));
  const teams = standings.map((s) => String(s.team));
  for (const p of pairings) for (const t of [p.a, p.b]) if (!teams.includes(t)) teams.push(t);
  const m = el("table", { class: "matrix" }, el("tr", {}, el("th", { class: "name" }, "row against column"), teams.map((c) => el("th", { title: c }, short(c)))));
  for (const row of teams) {
    m.append(el("tr", {}, el("th", { class: "name", title: row }, short(row)), teams.map((col) => {
      const c = row === col ? null : mslsim.pairingFrom(pairings, row, col);
      if (!c) return el("td", { class: "empty" }, row === col ? "" : "–");
      // Coloured by the mean goal difference; pale where its interval holds 0 (or is unknown).
      const clear = c.ci && (c.ci[0] > 0 || c.ci[1] < 0);
      const hue = c.mean > 0 ? 120 : c.mean < 0 ? 0 : 60;
      const colour = "hsl(" + hue + ", " + (clear ? 60 : 35) + "%, " + (clear ? 80 : 91) + "%)";
      const interval = c.ci ? "[" + mslsim.signed(c.ci[0], 2) + ", " + mslsim.signed(c.ci[1], 2) + "]" : "no interval under two games";
      return el("td", { style: "background:" + colour, "data-mean": c.mean,
        title: row + " against " + col + ", both orders: " + c.games + " games, " + c.w + " won, " + c.d + " drawn, " + c.l + " lost; goals " + c.gf + ":" + c.ga },
        el("b", {}, mslsim.signed(c.mean, 2)), el("br"), el("span", { class: "hint" }, interval), el("br"),
        el("span", { class: "hint" }, c.w + "–" + c.d + "–" + c.l + ", " + c.gf + ":" + c.ga));
    })));
  }
  root.append(m);
  root.append(el("p", { class: "hint" }, "Cell: the row team's mean goal difference per game against the column team over both orders of play, " +
    "its 95% t interval, then won–drawn–lost and goals for:against. Green where the row team scored more, red where fewer; strong where the interval excludes 0."));

  const kpis = r.kpis && typeof r.kpis === "object" ? r.kpis : {};
  if (Object.keys(kpis).length) {
    root.append(el("h2", {}, "KPIs"));
    const setPieces = (k) => Object.entries(k.set_pieces || {}).filter(([name]) => name !== "corner").reduce((n, [, v]) => n + v, 0);
    const order = teams.filter((t) => t in kpis).concat(Object.keys(kpis).filter((t) => !teams.includes(t)));
    root.append(mslsim.table(["team", "shots", "on target", "passes", "completed", "pushes", "pushes scored", "possession", "corners", "other set pieces", "fouls", "distance driven"],
      order.map((t) => {
        const k = kpis[t];
        return [short(t), k.shots, k.shots_on_target, k.passes, k.passes_completed, k.pushes, k.pushes_scored, mslsim.percent(k.possession_share),
          (k.set_pieces || {}).corner, setPieces(k), k.fouls, fixed(k.distance_m, 0) + " m"];
      })));
    root.append(el("p", { class: "hint" }, "Summed over each team's games (docs/tournament.md, KPIs); possession: its share of both sides' possession time in its games."));
  }

  const games = Array.isArray(r.game_results) ? r.game_results : [];
  if (games.length) {
    root.append(el("h2", {}, "Games"));
    const limit = 400;
    root.append(mslsim.table(["game", "home", "score", "away", "seed", "note"], games.slice(0, limit).map((g) => [
      g.game, short(g.home), g.failure ? "–" : g.home_goals + " : " + g.away_goals, short(g.away), g.seed, g.failure || ""]), { nameColumns: 0 }));
    if (games.length > limit) root.append(el("p", { class: "hint" }, "first " + limit + " of " + games.length + " games"));
  }
};
