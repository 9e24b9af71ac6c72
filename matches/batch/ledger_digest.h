// The digests a ledger keeps beside what it stores (docs/ledger.md "Digests"): a 64-bit hash of
// the stored JSON text, keyed with the run's identity and the piece's number, so that a record
// edited in place, moved to another piece, or copied from another run's ledger no longer matches.
//
// The hash is FNV-1a 64 of the exact text (the canonical dump nlohmann writes), folded with the
// identity's and the piece's through splitmix64's finaliser (messages/seed_mix.h). It detects
// accidental damage (a flipped bit, a truncated value) and casual edits (a changed goal count, a
// row copied between ledgers); it is no signature: anyone who reads this file can recompute it,
// so it does not protect against a deliberate forger.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace mslsim {

std::uint64_t fnv1a64(std::string_view bytes);
// FNV-1a 64 continued from `h` (the hash of the bytes before): chunks give the hash of the whole.
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h);

// FNV-1a 64 of a file's bytes, as 16 lower-case hex digits (the binary of binary_identity, a
// plugin team's library); nullopt when it cannot be read.
std::optional<std::string> file_digest(const std::string& path);

// The identity's own digest (stored in run.digest): 16 lower-case hex digits.
std::string identity_digest(std::string_view identity_text);

// The digest of a stored text under an identity: piece >= 0 for a piece's record, kResultPiece for
// the run's final result.
inline constexpr std::int64_t kResultPiece = -1;
std::string content_digest(std::string_view identity_text, std::int64_t piece,
                           std::string_view text);

}  // namespace mslsim
