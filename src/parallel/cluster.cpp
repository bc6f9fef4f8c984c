#include "navtune/parallel/cluster.hpp"

#include "navtune/core/error.hpp"
#include "navtune/parallel/bytes.hpp"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <limits>
#include <thread>

namespace navtune::parallel {
namespace {

// Set when gather_checked or broadcast_checked rethrows a failure: every rank raised it at once.
std::atomic<bool> collective_failure{false};

// Set by the launchers before the process starts: Open MPI's mpirun, and PMIx or PMI-2 (Slurm's
// srun --mpi=pmix / pmi2, other MPIs' launchers).
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

void check(int code, const char* call) {
  if (code != MPI_SUCCESS) throw IoError(std::string("MPI: ") + call + " failed (error " + std::to_string(code) + ")");
}

int message_size(std::size_t n) {
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw InvalidArgument("MPI: a message of " + std::to_string(n) + " bytes is too long");
  return static_cast<int>(n);
}

// Between polls of a waiting rank: short next to a suite's or an evaluation's work, long next to
// a poll, so that a waiting rank costs next to no CPU.
constexpr auto kPollPause = std::chrono::microseconds(200);

enum class FailureKind : int { Config, Data, Io, Invalid, Other };

}  // namespace

Cluster& Cluster::world() {
  static Cluster* world = [] {
    static Cluster c;
    if (launched_by_mpi()) c.start_mpi();
    return &c;
  }();
  return *world;
}

Cluster& Cluster::single() {
  static Cluster c;
  return c;
}

void Cluster::start_mpi() {
  int provided = 0;
  // Only the thread that initialised MPI calls it (a rank's worker threads never do).
  check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  mpi_ = true;
  check(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
  check(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
  MPI_Comm local;
  check(MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &local), "MPI_Comm_split_type");
  check(MPI_Comm_size(local, &local_size_), "MPI_Comm_size");
  MPI_Comm_free(&local);
  // Sequential MUMPS (under Ipopt) carries dummy MPI functions; had they been linked ahead of
  // Open MPI's, every rank would see a world of one and do all the work alone.
  if (const char* n = std::getenv("OMPI_COMM_WORLD_SIZE"); n && std::atoi(n) != size_)
    throw IoError("MPI: the launcher started " + std::string(n) + " processes but MPI sees " + std::to_string(size_) +
                  " (a dummy MPI library linked ahead of Open MPI?)");
}

Cluster::~Cluster() {
  int finalized = 0;
  if (mpi_ && MPI_Finalized(&finalized) == MPI_SUCCESS && !finalized) MPI_Finalize();
}

void Cluster::abort(int code) const {
  if (mpi_) MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);
}

void Cluster::send(int to, int tag, const std::string& bytes) const {
  if (!mpi_) throw InvalidArgument("MPI: send in a single-process run");
  check(MPI_Send(bytes.data(), message_size(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD), "MPI_Send");
}

std::optional<Message> Cluster::poll() const {
  if (!mpi_) return std::nullopt;
  int arrived = 0;
  MPI_Status status;
  check(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status), "MPI_Iprobe");
  if (!arrived) return std::nullopt;
  int count = 0;
  check(MPI_Get_count(&status, MPI_BYTE, &count), "MPI_Get_count");
  Message m{status.MPI_SOURCE, status.MPI_TAG, std::string(static_cast<std::size_t>(count), '\0')};
  check(MPI_Recv(m.bytes.data(), count, MPI_BYTE, m.source, m.tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
  return m;
}

Message Cluster::receive(int from) const {
  if (!mpi_) throw InvalidArgument("MPI: receive in a single-process run");
  const int source = from < 0 ? MPI_ANY_SOURCE : from;
  while (true) {
    int arrived = 0;
    MPI_Status status;
    check(MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status), "MPI_Iprobe");
    if (arrived) {
      int count = 0;
      check(MPI_Get_count(&status, MPI_BYTE, &count), "MPI_Get_count");
      Message m{status.MPI_SOURCE, status.MPI_TAG, std::string(static_cast<std::size_t>(count), '\0')};
      check(MPI_Recv(m.bytes.data(), count, MPI_BYTE, m.source, m.tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
      return m;
    }
    std::this_thread::sleep_for(kPollPause);
  }
}

std::string Cluster::broadcast(const std::string& bytes) const {
  if (!distributed()) return bytes;
  std::uint64_t n = bytes.size();
  check(MPI_Bcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD), "MPI_Bcast");
  std::string out = is_root() ? bytes : std::string(n, '\0');
  check(MPI_Bcast(out.data(), message_size(n), MPI_BYTE, 0, MPI_COMM_WORLD), "MPI_Bcast");
  return out;
}

std::vector<std::string> Cluster::all_gather(const std::string& bytes) const {
  if (!distributed()) return {bytes};
  const int mine = message_size(bytes.size());
  std::vector<int> counts(static_cast<std::size_t>(size_)), offsets(static_cast<std::size_t>(size_));
  check(MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD), "MPI_Allgather");
  std::size_t total = 0;
  for (std::size_t r = 0; r < counts.size(); ++r) {
    offsets[r] = message_size(total);
    total += static_cast<std::size_t>(counts[r]);
  }
  std::string all(total, '\0');
  check(
      MPI_Allgatherv(bytes.data(), mine, MPI_BYTE, all.data(), counts.data(), offsets.data(), MPI_BYTE, MPI_COMM_WORLD),
      "MPI_Allgatherv");
  std::vector<std::string> out;
  for (std::size_t r = 0; r < counts.size(); ++r)
    out.push_back(all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(counts[r])));
  return out;
}

std::string encode_failure(const std::exception_ptr& failure) {
  FailureKind kind = FailureKind::Other;
  std::string text;
  try {
    std::rethrow_exception(failure);
  } catch (const ConfigError& e) {
    kind = FailureKind::Config, text = e.what();
  } catch (const DataError& e) {
    kind = FailureKind::Data, text = e.what();
  } catch (const IoError& e) {
    kind = FailureKind::Io, text = e.what();
  } catch (const InvalidArgument& e) {
    kind = FailureKind::Invalid, text = e.what();
  } catch (const std::exception& e) {
    text = e.what();
  } catch (...) {
    text = "an unknown error";
  }
  return ByteWriter().put(static_cast<int>(kind)).put(text).take();
}

void rethrow_failure(const std::string& bytes, const std::string& context) {
  ByteReader in(bytes);
  const auto kind = static_cast<FailureKind>(in.get<int>());
  const std::string text = in.text();
  switch (kind) {
    case FailureKind::Config:
      throw ConfigError(context, 0, 0, "", text);
    case FailureKind::Data:
      throw DataError(context, 0, text);
    case FailureKind::Io:
      throw IoError(context + ": " + text);
    case FailureKind::Invalid:
      throw InvalidArgument(context + ": " + text);
    case FailureKind::Other:
      break;
  }
  throw Error(context + ": " + text);
}

std::vector<std::string> gather_checked(const Cluster& cluster, const std::function<std::string()>& work) {
  if (!cluster.distributed()) return {work()};
  ByteWriter mine;
  std::exception_ptr own_failure;
  try {
    const std::string result = work();
    mine.put(std::uint8_t{1}).put(result);
  } catch (...) {
    own_failure = std::current_exception();
    mine.put(std::uint8_t{0}).put(encode_failure(own_failure));
  }
  const std::vector<std::string> all = cluster.all_gather(mine.bytes());
  std::vector<std::string> out;
  for (std::size_t r = 0; r < all.size(); ++r) {
    ByteReader in(all[r]);
    const bool ok = in.get<std::uint8_t>() != 0;
    std::string payload = in.text();
    if (!ok) collective_failure = true;
    if (!ok && static_cast<int>(r) == cluster.rank()) std::rethrow_exception(own_failure);
    if (!ok) rethrow_failure(payload, "rank " + std::to_string(r) + " failed");
    out.push_back(std::move(payload));
  }
  return out;
}

bool failure_was_collective() { return collective_failure; }

std::string broadcast_checked(const Cluster& cluster, const std::function<std::string()>& work) {
  if (!cluster.distributed()) return work();
  ByteWriter mine;
  std::exception_ptr own_failure;
  if (cluster.is_root()) {
    try {
      const std::string result = work();
      mine.put(std::uint8_t{1}).put(result);
    } catch (...) {
      own_failure = std::current_exception();
      mine.put(std::uint8_t{0}).put(encode_failure(own_failure));
    }
  }
  const std::string all = cluster.broadcast(mine.bytes());
  ByteReader in(all);
  const bool ok = in.get<std::uint8_t>() != 0;
  std::string payload = in.text();
  if (!ok) collective_failure = true;
  if (!ok && own_failure) std::rethrow_exception(own_failure);
  if (!ok) rethrow_failure(payload, "rank 0 failed");
  return payload;
}

}  // namespace navtune::parallel
