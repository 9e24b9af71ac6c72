#include "matches/batch/rank_messages.h"

#include <stdexcept>

namespace mslsim {

using nlohmann::json;

namespace {

// Short keys: they travel with every piece.
constexpr const char* kHello = "h";
constexpr const char* kRecords = "r";
constexpr const char* kWant = "w";
constexpr const char* kBye = "b";
constexpr const char* kFailure = "f";
constexpr const char* kPieces = "p";
constexpr const char* kMore = "m";
constexpr const char* kAbandon = "a";
constexpr const char* kClosed = "c";

std::string to_bytes(const json& j) {
  const std::vector<std::uint8_t> cbor = json::to_cbor(j);
  return std::string(cbor.begin(), cbor.end());
}

json from_bytes(std::string_view bytes, int from) {
  try {
    json j = json::from_cbor(bytes.begin(), bytes.end());
    if (!j.is_object()) throw std::runtime_error("not an object");
    return j;
  } catch (const std::exception& e) {
    throw std::runtime_error("rank " + std::to_string(from) +
                             " sent a message that is not a batch message (" + e.what() + ")");
  }
}

}  // namespace

std::string encode(const WorkerReport& r) {
  json j = json::object();
  if (r.hello)
    j[kHello] = {
        {"host", r.hello->host}, {"pieces", r.hello->pieces}, {"threads", r.hello->threads}};
  if (!r.records.empty()) {
    json records = json::array();
    for (const auto& [i, record] : r.records) records.push_back({i, record});
    j[kRecords] = std::move(records);
  }
  if (r.want) j[kWant] = r.want;
  if (r.bye) j[kBye] = true;
  if (r.failure) j[kFailure] = {{"what", r.failure->what}, {"input", r.failure->input}};
  return to_bytes(j);
}

std::string encode(const RootReply& r) {
  json j = json::object();
  if (!r.pieces.empty()) j[kPieces] = r.pieces;
  if (!r.more) j[kMore] = false;
  if (r.abandon) j[kAbandon] = true;
  if (r.closed) j[kClosed] = true;
  return to_bytes(j);
}

WorkerReport decode_report(std::string_view bytes, int from) {
  const json j = from_bytes(bytes, from);
  WorkerReport r;
  try {
    if (j.contains(kHello)) {
      const json& h = j.at(kHello);
      r.hello = WorkerHello{h.at("host").get<std::string>(), h.at("pieces").get<std::int64_t>(),
                            h.at("threads").get<int>()};
    }
    if (j.contains(kRecords))
      for (const json& e : j.at(kRecords))
        r.records.emplace_back(e.at(0).get<std::int64_t>(), e.at(1));
    r.want = j.value(kWant, std::int64_t{0});
    r.bye = j.value(kBye, false);
    if (j.contains(kFailure))
      r.failure = WorkerFailure{j.at(kFailure).at("what").get<std::string>(),
                                j.at(kFailure).at("input").get<bool>()};
  } catch (const json::exception& e) {
    throw std::runtime_error("rank " + std::to_string(from) + " sent a malformed report (" +
                             e.what() + ")");
  }
  return r;
}

RootReply decode_reply(std::string_view bytes, int from) {
  const json j = from_bytes(bytes, from);
  RootReply r;
  try {
    if (j.contains(kPieces)) r.pieces = j.at(kPieces).get<std::vector<std::int64_t>>();
    r.more = j.value(kMore, true);
    r.abandon = j.value(kAbandon, false);
    r.closed = j.value(kClosed, false);
  } catch (const json::exception& e) {
    throw std::runtime_error("rank " + std::to_string(from) + " sent a malformed reply (" +
                             e.what() + ")");
  }
  return r;
}

}  // namespace mslsim
