// The corner benchmark (docs/design.md §5 mslsim.corners/1): seeded active-corner situations
// for the home team, played from the referee's CORNER to the end of the episode (a goal, the
// ball out, lost to an opponent, or corner.duration seconds after START), for the strategies
// push (the corner play must push), handle (receive, turn, shoot) and auto (the skill selector
// decides). Paired: episode k is the same situation and noise for every strategy.
//
// Its parts, each in a file named after it:
//   corner_situation.h        the situation of (seed, episode)
//   corner_setup.h            the episode's start: robots, defence, strategy, CORNER
//   corner_fast_positioning.h the robots put at their set-play places
//   corner_outcome.h          the judge: how the episode ends
//   corner_episode.h          one episode, played through the match loop
//   corner_request.h          what a batch is asked to play
//   corner_batch.h            the batch as pieces of run_batch (batch.h)
//   corner_results.h          episode records, statistics, the merge of shards
//   corner_table.h            the terminal table
// Command-line parsing of its options lives in tools/corner_options.h.
#pragma once

#include "matches/corners/corner_batch.h"
#include "matches/corners/corner_episode.h"
#include "matches/corners/corner_outcome.h"
#include "matches/corners/corner_request.h"
#include "matches/corners/corner_results.h"
#include "matches/corners/corner_situation.h"
#include "matches/corners/corner_table.h"
