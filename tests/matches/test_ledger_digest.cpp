// The ledger's digests (matches/batch/ledger_digest.h): FNV-1a 64 against its published test
// vectors, and the properties docs/ledger.md claims: an edit, a move to another piece, or a copy
// under another identity changes the digest.
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "matches/batch/ledger_digest.h"

namespace mslsim {
namespace {

TEST(LedgerDigest, Fnv1a64MatchesThePublishedVectors) {
  // Fowler-Noll-Vo test vectors (draft-eastlake-fnv, FNV-1a 64).
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

TEST(LedgerDigest, IsSixteenHexDigits) {
  const std::string d = content_digest("{}", 0, "{}");
  ASSERT_EQ(d.size(), 16U);
  EXPECT_EQ(d.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_EQ(identity_digest("{}").size(), 16U);
}

TEST(LedgerDigest, AnEditAMoveOrAnotherIdentityChangesIt) {
  const std::string id = R"({"command":"corners","seed":5})",
                    other = R"({"command":"corners","seed":6})";
  const std::string record = R"({"episode":3,"outcome":"goal"})";
  const std::string d = content_digest(id, 7, record);
  EXPECT_EQ(content_digest(id, 7, record), d) << "a function of its inputs only";
  EXPECT_NE(content_digest(id, 7, R"({"episode":3,"outcome":"saved"})"), d);
  EXPECT_NE(content_digest(id, 8, record), d);
  EXPECT_NE(content_digest(other, 7, record), d);
  EXPECT_NE(content_digest(id, kResultPiece, record), d);
  // Every single-bit flip of the record is seen (the property the digest is for).
  std::set<std::string> seen{d};
  for (std::size_t i = 0; i < record.size(); ++i)
    for (int bit = 0; bit < 8; ++bit) {
      std::string flipped = record;
      flipped[i] = static_cast<char>(flipped[i] ^ (1 << bit));
      EXPECT_TRUE(seen.insert(content_digest(id, 7, flipped)).second)
          << "byte " << i << " bit " << bit;
    }
}

}  // namespace
}  // namespace mslsim
