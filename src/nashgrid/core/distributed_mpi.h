// The Open MPI communicator of a run under mpirun / srun (docs/scaling.md). Built only with
// NASHGRID_MPI, into the command nashgrid-mpi (which the plain, statically linked nashgrid
// starts in its place when an MPI launcher started it: the plain command's start-up does not
// load the MPI libraries).
#pragma once

#include <memory>

#include "nashgrid/core/distributed.h"

namespace nashgrid {

// MPI_Init (thread level "funneled": collectives from the main thread only) when an MPI
// launcher started this process (mpi_launch_size() != 0), else nullptr: a plain run never
// initializes MPI. Destroying the communicator calls MPI_Finalize.
std::unique_ptr<Communicator> start_mpi(int* argc, char*** argv);

// Ends every rank of the run with `code` (MPI_Abort): for a failure on one rank while the
// others may wait in a collective.
[[noreturn]] void abort_mpi(int code);

}  // namespace nashgrid
