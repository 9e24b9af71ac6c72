// What the ranks of a batch say to each other (docs/design.md §5c; the protocol is in
// matches/batch/batch_ranks.h). A worker rank reports to rank 0 (its finished records, how many
// pieces it wants, at its start who it is, at its end goodbye, or why it failed); rank 0 answers
// every report with pieces to play. After its goodbye a worker waits for rank 0 to close the batch
// (keeping it told that rank 0 is alive meanwhile), so that its next batch's messages never meet
// this one's. On the wire each is CBOR (nlohmann-json): a record travels as the JSON value it is,
// doubles bit for bit; a report of one corner record is about a hundred bytes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace mslsim {

struct WorkerHello {
  std::string host;
  std::int64_t pieces = 0;  // the batch's piece count as this rank sees it: every rank's must agree
  int threads = 1;
};

struct WorkerFailure {
  std::string what;
  bool input = false;  // bad input (exit 2) rather than an internal failure (exit 1)
};

struct WorkerReport {
  std::optional<WorkerHello> hello;  // the first report only
  std::vector<std::pair<std::int64_t, nlohmann::json>>
      records;            // pieces finished since the last report
  std::int64_t want = 0;  // more pieces it can take now
  bool bye = false;       // the last report: nothing queued, running or unsent
  std::optional<WorkerFailure> failure;
};

struct RootReply {
  std::vector<std::int64_t> pieces;  // to play, in this order
  bool more = true;      // false: no piece will be handed out any more; finish and say bye
  bool abandon = false;  // the batch failed elsewhere: stop taking pieces, send nothing more
  bool closed = false;   // after goodbye: every rank said goodbye, the batch is over
};

std::string encode(const WorkerReport& report);
std::string encode(const RootReply& reply);
// std::runtime_error naming `from` when the bytes are not such a message.
WorkerReport decode_report(std::string_view bytes, int from);
RootReply decode_reply(std::string_view bytes, int from);

}  // namespace mslsim
