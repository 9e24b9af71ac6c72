// An mslsim match log (docs/logs.md) as a KPI source (match_kpis.h): the robots' truth from its
// frames, the RefBox commands from its refbox events, and the tournament's KPIs
// (docs/tournament.md) recomputed from its touch, action, goal, out, foul and refbox events
// with the definitions of matches/match/kpi.h.
#pragma once

#include "matches/match/match_log.h"
#include "matches/refbox/match_kpis.h"

namespace mslsim::refbox {

KpiSource kpi_source(MatchLogReader& log);

}  // namespace mslsim::refbox
