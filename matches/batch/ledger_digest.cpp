#include "matches/batch/ledger_digest.h"

#include <cstdio>
#include <fstream>
#include <vector>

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

std::uint64_t fnv1a64(std::string_view bytes) { return fnv1a64(bytes, kFnvOffset); }

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h) {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= kFnvPrime;
  }
  return h;
}

std::optional<std::string> file_digest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::uint64_t h = kFnvOffset;
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    h = fnv1a64(std::string_view(buf.data(), static_cast<std::size_t>(in.gcount())), h);
  }
  if (in.bad()) return std::nullopt;
  return hex16(h);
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
