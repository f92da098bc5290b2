#include "nashgrid/core/distributed_mpi.h"

#include <mpi.h>

#include <climits>
#include <cstdlib>
#include <vector>

#include "nashgrid/core/error.h"

namespace nashgrid {
namespace {

void check(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int len = 0;
  MPI_Error_string(rc, text, &len);
  throw Error(std::string(what) + ": " + std::string(text, static_cast<std::size_t>(len)));
}

int as_int(std::size_t n) {
  // MPI counts are int: a single exchange of 2 GiB or more from one rank is split by the callers
  // (the level exchanges are far smaller), so it is an error here.
  if (n > static_cast<std::size_t>(INT_MAX)) throw Error("MPI exchange of more than 2 GiB from one rank");
  return static_cast<int>(n);
}

class MpiWorld final : public Communicator {
 public:
  MpiWorld() {
    check(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
    check(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
  }
  ~MpiWorld() override {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized) MPI_Finalize();
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void barrier() override { check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier"); }

 protected:
  void do_allgatherv(const void* mine, std::size_t bytes, std::span<const std::size_t> counts,
                     void* out) override {
    counts_.resize(counts.size());
    displs_.resize(counts.size());
    std::size_t at = 0;
    for (std::size_t r = 0; r < counts.size(); ++r) {
      counts_[r] = as_int(counts[r]);
      displs_[r] = as_int(at);
      at += counts[r];
    }
    check(MPI_Allgatherv(mine, as_int(bytes), MPI_BYTE, out, counts_.data(), displs_.data(), MPI_BYTE,
                         MPI_COMM_WORLD),
          "MPI_Allgatherv");
  }
  void do_broadcast(void* data, std::size_t bytes, int root) override {
    check(MPI_Bcast(data, as_int(bytes), MPI_BYTE, root, MPI_COMM_WORLD), "MPI_Bcast");
  }

 private:
  int rank_ = 0, size_ = 1;
  std::vector<int> counts_, displs_;
};

}  // namespace

std::unique_ptr<Communicator> start_mpi(int* argc, char*** argv) {
  if (mpi_launch_size() == 0) return nullptr;
  int provided = 0;
  check(MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  return std::make_unique<MpiWorld>();
}

void abort_mpi(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);
}

}  // namespace nashgrid
