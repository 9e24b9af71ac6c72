// The report page's entry: the section for the result's schema, then every other field of the
// result the sections do not draw (so a newer result's extra fields still show), then timing.
"use strict";

mslsim.reportSections = {
  "mslsim.corners/1": { draw: (d, root) => mslsim.cornersReport(d, root), uses: ["schema", "version", "configuration", "seed", "episodes", "config_hash", "home", "away", "teams", "strategy_order", "shard", "strategies", "paired", "decide", "selection", "episode_results", "timing"] },
  "mslsim.sweep/1": { draw: (d, root) => mslsim.sweepReport(d, root), uses: ["schema", "version", "configuration", "seed", "episodes", "config_hash", "teams", "judged_by", "rows", "best", "timing"] },
  "mslsim.tune/1": { draw: (d, root) => mslsim.tuneReport(d, root), uses: ["schema", "version", "configuration", "seed", "validate_seed", "episodes", "strategy", "config_hash", "home", "away", "teams", "algorithm", "params", "start", "best", "evaluations", "timing"] },
  "mslsim.tournament/1": { draw: (d, root) => mslsim.tournamentReport(d, root), uses: mslsim.tournamentUses },
};

window.addEventListener("DOMContentLoaded", () => {
  try {
    const d = mslsim.data(), r = d.result, root = document.getElementById("report");
    const section = mslsim.reportSections[r.schema];
    document.getElementById("source").textContent = d.source + " · " + r.schema + (r.version ? " · mslsim " + r.version : "");
    section.draw(d, root);
    const rest = Object.keys(r).filter((k) => !section.uses.includes(k));
    if (rest.length) {
      root.append(mslsim.el("h2", {}, "Other fields"));
      for (const k of rest) root.append(mslsim.el("h3", {}, k), mslsim.genericTable(r[k]));
    }
    if (r.timing) root.append(mslsim.el("h2", {}, "Timing"), mslsim.genericTable(r.timing));
    mslsim.ready();
  } catch (e) {
    mslsim.fail(e && e.stack ? e.stack : String(e));
  }
});
