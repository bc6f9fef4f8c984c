#pragma once
// The processes of an MPI job (`mpirun -np N navtune ...`, `srun navtune ...`), or this process
// alone. MPI is initialised only when an MPI launcher started the process (its environment says
// so); otherwise navtune runs exactly as a single process, without MPI. No MPI header here: the
// MPI library stays inside this module.
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace navtune::parallel {

/// A message from another rank.
struct Message {
  int source = 0;
  int tag = 0;
  std::string bytes;
};

class Cluster {
 public:
  /// The job of this process; the first call initialises MPI when launched by an MPI launcher
  /// (throws IoError when MPI fails to start or sees fewer processes than the launcher started).
  static Cluster& world();
  /// A cluster of this process alone, never MPI (tests, and work a rank does by itself).
  static Cluster& single();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }
  bool distributed() const { return size_ > 1; }
  /// Ranks of this job on this machine (they share its cores).
  int local_size() const { return local_size_; }

  /// Blocking send of `bytes` to rank `to`.
  void send(int to, int tag, const std::string& bytes) const;
  /// The next message from any rank, if one has arrived (never blocks).
  std::optional<Message> poll() const;
  /// Waits for the next message from rank `from` (any rank: -1), sleeping between polls: Open
  /// MPI's blocking receive spins, which would take a core from the ranks doing the work.
  Message receive(int from = -1) const;
  /// Root's bytes, on every rank.
  std::string broadcast(const std::string& bytes) const;
  /// Every rank's bytes, by rank, on every rank.
  std::vector<std::string> all_gather(const std::string& bytes) const;

  /// Ends every process of the job with `code` (MPI_Abort): the way out of a failure that the
  /// other ranks may not know about, which would leave them waiting for this one.
  [[noreturn]] void abort(int code) const;

  ~Cluster();
  Cluster(const Cluster&) = delete;
  Cluster& operator=(const Cluster&) = delete;

 private:
  Cluster() = default;
  void start_mpi();
  int rank_ = 0, size_ = 1, local_size_ = 1;
  bool mpi_ = false;
};

/// Runs `work` on every rank and gathers what it returns, by rank. When `work` throws on some
/// rank, every rank throws (after the gather, so none is left waiting): the error of the lowest
/// failing rank, of the same type (ConfigError, DataError, IoError, InvalidArgument, or a plain
/// navtune::Error), its message prefixed with "rank R failed". In one process: work().
std::vector<std::string> gather_checked(const Cluster& cluster, const std::function<std::string()>& work);
/// Runs `work` on the root and gives what it returns to every rank; when it throws, every rank
/// throws it (as gather_checked). In one process: work().
std::string broadcast_checked(const Cluster& cluster, const std::function<std::string()>& work);

/// Whether a failure was raised on every rank at once (by gather_checked or broadcast_checked):
/// the ranks then all end with it, and none needs MPI_Abort to stop waiting.
bool failure_was_collective();

/// The bytes of a failure, for a message: its type and text (see rethrow_failure).
std::string encode_failure(const std::exception_ptr& failure);
/// Throws the failure `encode_failure` wrote, as an error of the same type whose message says
/// which rank failed (`context`, e.g. "rank 2 failed on suite X").
[[noreturn]] void rethrow_failure(const std::string& bytes, const std::string& context);

}  // namespace navtune::parallel
