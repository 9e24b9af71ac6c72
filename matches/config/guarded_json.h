// The one JSON reader of every input (docs/design.md §5: bad input is exit 2 naming the file and
// what is wrong, never a crash): configuration and team files, log lines and headers, results for
// report and merge, ledger records. On top of nlohmann's strict grammar it refuses
//   - nesting deeper than kMaxJsonDepth containers (so that no parser, destructor or walk of ours
//     recurses without bound, and a line's memory stays a small multiple of its size),
//   - a key that appears twice in one object (nlohmann would keep the last one silently),
//   - a number that does not fit a double (1e309, -1e309).
// A UTF-8 byte order mark at the start is skipped, as nlohmann does. Every refusal is an
// InputError whose message starts with the caller's `source` ("config file 'a.json'", "log file
// 'x.jsonl' line 12") and names the line and column, or the key path, of the fault.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "matches/config/config.h"

namespace mslsim {

// Containers nested this deep are read; one more is refused.
inline constexpr std::size_t kMaxJsonDepth = 256;

struct JsonReadOptions {
  bool comments = false;  // allow // and /* */ comments (configuration and team files)
  std::size_t max_depth = kMaxJsonDepth;
};

// The parsed document, or an InputError "<source>: <what is wrong> at <line/column or key path>".
nlohmann::json read_guarded_json(std::string_view text, std::string_view source,
                                 const JsonReadOptions& options = {});

// A top-level array read element by element (a RefBox track of 100 MB): each element, once
// complete, is given to `element` with its index and dropped, so memory stays that of the largest
// element. The same refusals as read_guarded_json (depth counted from the array), and "not a JSON
// array" for another top-level value. A text cut off after at least one whole element, with
// nothing but the cut after it, is not refused: `truncated` says so, and the whole elements before
// the cut have been given.
using JsonElementFn = std::function<void(nlohmann::json&& element, std::size_t index)>;
struct JsonArrayRead {
  bool truncated = false;
  std::size_t elements = 0;
};
JsonArrayRead read_guarded_json_array(std::string_view text, std::string_view source,
                                      const JsonElementFn& element,
                                      const JsonReadOptions& options = {});

// True when `text` is one guarded JSON document (no exception, for sniffing a file's kind).
bool is_guarded_json(std::string_view text, const JsonReadOptions& options = {});

}  // namespace mslsim
