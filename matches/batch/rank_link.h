// Messages between the ranks of one job (docs/design.md §5c): the transport a batch shares its
// pieces over. MPI's is matches/batch/mpi_ranks.cpp; tests use one made of threads in one process.
// Every call returns at once: a rank that waits sleeps between polls of its own choosing, because
// OpenMPI's blocking calls spin a core.
#pragma once

#include <optional>
#include <string>

namespace mslsim {

inline constexpr int kAnyRank = -1;

struct RankDelivery {
  int from = 0;
  std::string bytes;
};

class RankLink {
 public:
  virtual ~RankLink() = default;
  virtual int rank() const = 0;  // 0 .. ranks() - 1
  virtual int ranks() const = 0;
  virtual std::string host() const = 0;  // this rank's host name, for messages
  // Queues `bytes` for rank `to`; the link keeps them until they are delivered. Two messages from
  // one rank to another arrive in the order they were sent.
  virtual void send(int to, std::string bytes) = 0;
  // The next message from rank `from` (or from any rank: kAnyRank), if one has arrived.
  virtual std::optional<RankDelivery> receive(int from) = 0;
};

}  // namespace mslsim
