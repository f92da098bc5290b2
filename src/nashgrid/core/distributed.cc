#include "nashgrid/core/distributed.h"

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <stdexcept>

#include "nashgrid/core/byte_pack.h"
#include "nashgrid/core/error.h"
#include "nashgrid/core/interrupt.h"

namespace nashgrid {

void Communicator::gather_bytes(const void* mine, std::size_t bytes, std::span<const std::size_t> counts,
                                void* out) {
  do_allgatherv(mine, bytes, counts, out);
  for (std::size_t c : counts) received_ += c;
  received_ -= bytes;
}

std::vector<std::size_t> Communicator::allgather_counts(std::size_t mine) {
  const std::uint64_t m = mine;
  std::vector<std::uint64_t> all(static_cast<std::size_t>(size()));
  const std::vector<std::size_t> counts(all.size(), 1);
  allgatherv(std::span<const std::uint64_t>(&m, 1), std::span<const std::size_t>(counts),
             std::span<std::uint64_t>(all));
  return {all.begin(), all.end()};
}

std::vector<std::string> Communicator::allgather_strings(const std::string& mine) {
  const std::vector<std::size_t> counts = allgather_counts(mine.size());
  std::size_t total = 0;
  for (std::size_t c : counts) total += c;
  std::string all(total, '\0');
  allgatherv(std::span<const char>(mine.data(), mine.size()), std::span<const std::size_t>(counts),
             std::span<char>(all.data(), all.size()));
  std::vector<std::string> out;
  std::size_t at = 0;
  for (std::size_t c : counts) {
    out.push_back(all.substr(at, c));
    at += c;
  }
  return out;
}

void Communicator::broadcast(std::string& data, int root) {
  std::uint64_t n = data.size();
  do_broadcast(&n, sizeof n, root);
  if (rank() != root) data.assign(n, '\0');
  if (n > 0) do_broadcast(data.data(), n, root);
  if (rank() != root) received_ += sizeof n + n;
}

// ---- ThreadGroup ----
// A barrier that gives up: ranks whose computations diverged (one stops, another waits in a
// collective) would otherwise wait forever; a test then ends with this message instead.
struct ThreadGroup::Shared {
  explicit Shared(int n) : size(n), data(n), bytes(n) {}
  void arrive_and_wait() {
    std::unique_lock lock(mutex);
    const std::uint64_t gen = generation;
    if (++arrived == size) {
      arrived = 0;
      ++generation;
      wake.notify_all();
      return;
    }
    if (!wake.wait_for(lock, std::chrono::seconds(120), [&] { return generation != gen; })) {
      std::fprintf(stderr,
                   "ThreadGroup: the ranks did not all reach a collective within 120 s (they diverged)\n");
      std::abort();
    }
  }
  int size;
  std::mutex mutex;
  std::condition_variable wake;
  int arrived = 0;
  std::uint64_t generation = 0;
  std::vector<const void*> data;
  std::vector<std::size_t> bytes;
};

class ThreadGroup::Member final : public Communicator {
 public:
  Member(Shared& shared, int rank) : shared_(shared), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override { return static_cast<int>(shared_.data.size()); }
  void barrier() override { shared_.arrive_and_wait(); }

 protected:
  void do_allgatherv(const void* mine, std::size_t bytes, std::span<const std::size_t> counts,
                     void* out) override {
    shared_.data[rank_] = mine;
    shared_.bytes[rank_] = bytes;
    shared_.arrive_and_wait();
    auto* o = static_cast<char*>(out);
    for (std::size_t r = 0; r < counts.size(); ++r) {
      // A rank giving another count than the others expect is a bug in the caller.
      if (shared_.bytes[r] != counts[r]) std::abort();
      if (counts[r] > 0) std::memcpy(o, shared_.data[r], counts[r]);
      o += counts[r];
    }
    shared_.arrive_and_wait();
  }
  void do_broadcast(void* data, std::size_t bytes, int root) override {
    if (rank_ == root) shared_.data[root] = data;
    shared_.arrive_and_wait();
    if (rank_ != root && bytes > 0) std::memcpy(data, shared_.data[root], bytes);
    shared_.arrive_and_wait();
  }

 private:
  Shared& shared_;
  int rank_;
};

ThreadGroup::ThreadGroup(int size) : shared_(std::make_unique<Shared>(size)) {
  for (int r = 0; r < size; ++r) members_.push_back(std::make_unique<Member>(*shared_, r));
}
ThreadGroup::~ThreadGroup() = default;
Communicator& ThreadGroup::rank(int r) { return *members_.at(static_cast<std::size_t>(r)); }
int ThreadGroup::size() const { return static_cast<int>(members_.size()); }

// ---- partitions ----
std::pair<std::size_t, std::size_t> block_of(std::size_t count, int rank, int size) {
  const auto k = static_cast<std::size_t>(size), r = static_cast<std::size_t>(rank);
  const std::size_t base = count / k, extra = count % k;
  const std::size_t lo = r * base + std::min(r, extra);
  return {lo, lo + base + (r < extra ? 1 : 0)};
}

std::vector<std::size_t> block_counts(std::size_t count, int size) {
  std::vector<std::size_t> c(static_cast<std::size_t>(size));
  for (int r = 0; r < size; ++r) {
    auto [lo, hi] = block_of(count, r, size);
    c[r] = hi - lo;
  }
  return c;
}

// ---- which communicator ----
namespace {
SingleProcess& one_process() {
  static SingleProcess p;
  return p;
}
thread_local Communicator* current = nullptr;
Communicator* the_world = nullptr;
}  // namespace

Communicator& current_communicator() { return current ? *current : one_process(); }

ScopedCommunicator::ScopedCommunicator(Communicator& c) : previous_(current) { current = &c; }
ScopedCommunicator::~ScopedCommunicator() { current = previous_; }

Communicator& world() { return the_world ? *the_world : one_process(); }
void set_world(Communicator* c) { the_world = c; }

// ---- items shared out ----
namespace {
enum class Kind : char { kResult, kInput, kModel, kSolver, kIo, kInterrupted, kError, kOther };

std::string packed_error(const std::exception& e) {
  BytePacker p;
  Kind k = Kind::kOther;
  int signal = 0;
  if (const auto* x = dynamic_cast<const InputError*>(&e)) {
    p.put(Kind::kInput);
    p.put(x->where().file);
    p.put(x->where().line);
    p.put(x->where().column);
    p.put(x->where().field);
    p.put(x->what_only());
    return p.take();
  }
  if (dynamic_cast<const ModelError*>(&e))
    k = Kind::kModel;
  else if (dynamic_cast<const SolverError*>(&e))
    k = Kind::kSolver;
  else if (dynamic_cast<const IoError*>(&e))
    k = Kind::kIo;
  else if (const auto* x = dynamic_cast<const Interrupted*>(&e))
    k = Kind::kInterrupted, signal = x->signal();
  else if (dynamic_cast<const Error*>(&e))
    k = Kind::kError;
  p.put(k);
  p.put(signal);
  p.put(std::string(e.what()));
  return p.take();
}

[[noreturn]] void rethrow_packed(ByteReader& r, Kind k) {
  if (k == Kind::kInput) {
    SourceLocation where;
    r.get(where.file);
    r.get(where.line);
    r.get(where.column);
    r.get(where.field);
    throw InputError(where, r.get<std::string>());
  }
  const int signal = r.get<int>();
  const std::string what = r.get<std::string>();
  switch (k) {
    case Kind::kModel:
      throw ModelError(what);
    case Kind::kSolver:
      throw SolverError(what);
    case Kind::kIo:
      throw IoError(what);
    case Kind::kInterrupted:
      throw Interrupted(signal, what);
    case Kind::kError:
      throw Error(what);
    default:
      throw std::runtime_error(what);
  }
}
}  // namespace

std::vector<std::string> share_item_blocks(
    Communicator& c, std::size_t count,
    const std::function<std::vector<std::string>(std::size_t, std::size_t)>& block) {
  if (c.size() == 1) return block(0, count);
  // This rank's items, or the error its block threw.
  BytePacker mine;
  try {
    ScopedCommunicator alone(one_process());
    const auto [lo, hi] = block_of(count, c.rank(), c.size());
    const std::vector<std::string> items = block(lo, hi);
    if (items.size() != hi - lo)
      throw std::logic_error("share_item_blocks: a block gave another number of items");
    for (const std::string& bytes : items) {
      mine.put(Kind::kResult);
      mine.put(bytes);
    }
  } catch (const std::exception& e) {
    mine = BytePacker();
    mine.put(Kind::kOther);  // an error follows
    mine.put(packed_error(e));
  }
  std::vector<std::string> out;
  for (const std::string& share : c.allgather_strings(mine.take())) {
    ByteReader r(share);
    while (!r.done()) {
      const Kind k = r.get<Kind>();
      std::string bytes = r.get<std::string>();
      if (k == Kind::kResult) {
        out.push_back(std::move(bytes));
        continue;
      }
      ByteReader e(bytes);
      rethrow_packed(e, e.get<Kind>());
    }
  }
  return out;
}

std::vector<std::string> share_items(Communicator& c, std::size_t count,
                                     const std::function<std::string(std::size_t)>& item) {
  return share_item_blocks(c, count, [&](std::size_t lo, std::size_t hi) {
    std::vector<std::string> items;
    for (std::size_t i = lo; i < hi; ++i) items.push_back(item(i));
    return items;
  });
}

int mpi_launch_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name)) {
      const int k = std::atoi(v);
      return k > 0 ? k : -1;
    }
  for (const char* name : {"PMIX_RANK", "PMI_RANK"})
    if (std::getenv(name)) return -1;
  return 0;
}

}  // namespace nashgrid
