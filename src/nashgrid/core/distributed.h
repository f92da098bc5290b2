// Many processes on one job (issue 9 part 3): a communicator over the ranks of an MPI run
// (`mpirun -np K nashgrid ...`), with the few collectives the analysis and the batches need:
// rank, size, allgather of a range of values, broadcast, barrier. Every collective is called by
// every rank of the communicator, in the same order, from one thread of each rank.
//
// Three implementations: one process (rank 0 of 1: every collective is a copy or nothing), K
// ranks as K threads of one process (ThreadGroup, for tests of a partitioned computation), and
// Open MPI (distributed_mpi.h, only in the command `nashgrid-mpi` built with NASHGRID_MPI).
//
// Which communicator a computation shares its work over: current_communicator(), set per
// thread (ScopedCommunicator). It is one process on every thread that did not set it, so a
// worker thread, or a computation that a rank runs alone (a sweep point, a seed), never calls
// a collective by accident. world() is the whole run's communicator: only its rank 0 writes
// files (write_file_atomically) and standard output.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace nashgrid {

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  virtual void barrier() = 0;

  // Every rank gives `mine`; every rank receives all ranks' ranges, concatenated in rank
  // order, into `all`. counts[r] is the number of values rank r gives (the same on every rank).
  template <class T>
  void allgatherv(std::span<const T> mine, std::span<const std::size_t> counts, std::span<T> all) {
    static_assert(std::is_trivially_copyable_v<T>);
    std::vector<std::size_t> bytes(counts.begin(), counts.end());
    for (auto& b : bytes) b *= sizeof(T);
    gather_bytes(mine.data(), mine.size() * sizeof(T), bytes, all.data());
  }
  // The same when the ranks do not know each other's counts (one more collective first).
  template <class T>
  std::vector<T> allgather(std::span<const T> mine) {
    const std::vector<std::size_t> counts = allgather_counts(mine.size());
    std::size_t total = 0;
    for (std::size_t c : counts) total += c;
    std::vector<T> all(total);
    allgatherv(mine, std::span<const std::size_t>(counts), std::span<T>(all));
    return all;
  }
  std::vector<std::size_t> allgather_counts(std::size_t mine);
  // One string from every rank, in rank order.
  std::vector<std::string> allgather_strings(const std::string& mine);
  // Rank `root`'s bytes to every rank (`data` is resized on the others).
  void broadcast(std::string& data, int root = 0);

  // Bytes this rank received from the others in collectives so far (docs/scaling.md).
  std::uint64_t bytes_received() const { return received_; }

 protected:
  // counts[r]: bytes from rank r; out: the concatenation, sum(counts) bytes.
  virtual void do_allgatherv(const void* mine, std::size_t bytes, std::span<const std::size_t> counts,
                             void* out) = 0;
  virtual void do_broadcast(void* data, std::size_t bytes, int root) = 0;

 private:
  void gather_bytes(const void* mine, std::size_t bytes, std::span<const std::size_t> counts, void* out);
  std::uint64_t received_ = 0;
};

// Rank 0 of 1.
class SingleProcess final : public Communicator {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void barrier() override {}

 protected:
  void do_allgatherv(const void* mine, std::size_t bytes, std::span<const std::size_t>, void* out) override {
    if (bytes > 0) std::memcpy(out, mine, bytes);
  }
  void do_broadcast(void*, std::size_t, int) override {}
};

// K ranks as K threads of one process: rank(r) is the communicator thread r uses. For tests
// that a partitioned computation gives the same result as one process, without MPI.
class ThreadGroup {
 public:
  explicit ThreadGroup(int size);
  ~ThreadGroup();
  ThreadGroup(const ThreadGroup&) = delete;
  ThreadGroup& operator=(const ThreadGroup&) = delete;
  Communicator& rank(int r);
  int size() const;

 private:
  struct Shared;
  class Member;
  std::unique_ptr<Shared> shared_;
  std::vector<std::unique_ptr<Member>> members_;
};

// The part of [0, count) that `rank` of `size` works on: contiguous blocks in rank order,
// sizes differing by at most one.
std::pair<std::size_t, std::size_t> block_of(std::size_t count, int rank, int size);
// Every rank's block size, for allgatherv.
std::vector<std::size_t> block_counts(std::size_t count, int size);

// v holds `count` values of which this rank computed its block_of(count): afterwards every rank
// holds every rank's block (one process: nothing to do).
template <class T>
void share_blocks(Communicator& c, std::vector<T>& v) {
  if (c.size() == 1) return;
  const auto [lo, hi] = block_of(v.size(), c.rank(), c.size());
  const std::vector<T> mine(v.begin() + static_cast<std::ptrdiff_t>(lo),
                            v.begin() + static_cast<std::ptrdiff_t>(hi));
  const std::vector<std::size_t> counts = block_counts(v.size(), c.size());
  c.allgatherv(std::span<const T>(mine), std::span<const std::size_t>(counts), std::span<T>(v));
}

// Runs item(i) for every i of [0, count): this rank its block_of(count), each item alone (with
// a one-process communicator on this thread), and returns every item's bytes in item order on
// every rank. An error an item throws is rethrown on every rank after the exchange, the first
// in item order, as one process running the items in order would throw it (an InputError with
// its location, ModelError, SolverError, IoError, Interrupted, Error; anything else as
// std::runtime_error). On one process: item(i) in order, nothing caught.
std::vector<std::string> share_items(Communicator& c, std::size_t count,
                                     const std::function<std::string(std::size_t)>& item);

// The same for a rank that computes its block [lo, hi) in one go (on its threads, say): block
// returns the block's items in order.
std::vector<std::string> share_item_blocks(
    Communicator& c, std::size_t count,
    const std::function<std::vector<std::string>(std::size_t lo, std::size_t hi)>& block);

// The communicator this thread's computations share their work over (one process unless set).
Communicator& current_communicator();
// Sets this thread's communicator for the scope; restores the previous one on exit.
class ScopedCommunicator {
 public:
  explicit ScopedCommunicator(Communicator& c);
  ~ScopedCommunicator();
  ScopedCommunicator(const ScopedCommunicator&) = delete;
  ScopedCommunicator& operator=(const ScopedCommunicator&) = delete;

 private:
  Communicator* previous_;
};

// The whole run: one process unless the command set its MPI world at start-up (not owned).
Communicator& world();
void set_world(Communicator* c);

// Whether this process was started by an MPI launcher (mpirun / mpiexec of Open MPI, a PMI or
// PMIx launcher such as SLURM's srun --mpi=pmix): the environment they set. 0 when not; else
// the number of ranks where the launcher says it (Open MPI, PMI), or -1 when unknown.
int mpi_launch_size();

}  // namespace nashgrid
