#include "matches/batch/ledger_digest.h"

#include <cstdio>

#include "messages/seed_mix.h"

namespace mslsim {
namespace {

// FNV-1a 64's offset basis and prime (Fowler, Noll, Vo; IETF draft-eastlake-fnv).
constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ULL;
constexpr std::uint64_t kFnvPrime = 0x100000001b3ULL;

std::string hex16(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = kFnvOffset;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= kFnvPrime;
  }
  return h;
}

std::string identity_digest(std::string_view identity_text) {
  return hex16(mix64(fnv1a64(identity_text)));
}

std::string content_digest(std::string_view identity_text, std::int64_t piece,
                           std::string_view text) {
  const std::uint64_t key =
      mix64(fnv1a64(identity_text) + kGoldenGamma * static_cast<std::uint64_t>(piece + 2));
  return hex16(mix64(key ^ fnv1a64(text)));
}

}  // namespace mslsim
