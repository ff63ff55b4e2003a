#pragma once
// Training past one machine (`mpirun -n N train-controller ...`): each generation's
// evaluations spread over the MPI ranks, each rank's share on its own threads. Rank 0 runs the
// evolution and writes every file; the other ranks read the same inputs, build the same
// problem, and evaluate what rank 0 sends them. An evaluation depends only on its chromosome,
// so the result is the single-process run's, byte for byte, at any rank and thread count.
//
// MPI starts only when the process was launched by mpirun (Open MPI's OMPI_COMM_WORLD_SIZE in
// the environment): run alone, the tool works as without MPI. A build without Open MPI has
// only that (MpiSession::active() is false). A rank that dies ends the run (Open MPI's
// errors are fatal): the population file, rewritten whole each generation, keeps the last
// generation written.

#include <memory>
#include <vector>

#include "app/train.h"
#include "lib/evolution/evolution.h"
#include "lib/evolution/parallel_evaluation.h"

namespace sinew {

// Rank 0's wall time per part of the exchanges, printed at the end when SINEW_MPI_TIMING is set.
struct MpiTiming {
  long generations = 0;
  double broadcast = 0, evaluation = 0, gather = 0;  // s
};

class MpiSession {
 public:
  // MPI_Init when launched by mpirun; else nothing.
  MpiSession(int& argc, char**& argv);
  // MPI_Finalize, after telling the workers to stop if rank 0 has not yet.
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  bool active() const { return size_ > 1; }
  int rank() const { return rank_; }
  int size() const { return size_; }

  // Rank 0: evaluates every individual of `population` not yet evaluated, spread over the
  // ranks, `threads` threads each; returns how many. Alone: evaluate_population.
  int evaluate(std::vector<Individual>& population, const Evaluator& evaluate, int threads);
  // The other ranks: evaluate what rank 0 sends until it says stop. An error here is fatal
  // to the whole run (MPI_Abort) after its message: rank 0 would wait for it for ever.
  void serve(const Evaluator& evaluate, int threads);
  // Rank 0: tells the workers to stop (once; also from the destructor, on any exit).
  void stop();

 private:
  int rank_ = 0, size_ = 1;
  bool initialized_ = false, stopped_ = false;
  MpiTiming timing_;
};

// `request`'s evaluations spread over `mpi`'s ranks, where it is active: rank 0 evaluates each
// generation over them, the others serve it. Returns whether this process is such another rank
// (a worker: it shows no progress and writes nothing).
bool spread_over_ranks(MpiSession& mpi, TrainRequest& request);

}  // namespace sinew
