#include "app/mpi_session.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#if SINEW_HAVE_MPI
#include <mpi.h>
#endif

namespace sinew {

#if SINEW_HAVE_MPI

namespace {

// One rank's evaluations, packed as bytes: per individual its index in the generation's list,
// fitness, failed part, terms and failure message.
class Packer {
 public:
  void put(const void* data, std::size_t size) {
    bytes_.append(static_cast<const char*>(data), size);
  }
  template <class T>
  void put(const T& value) {
    put(&value, sizeof value);
  }
  void put_evaluation(long long index, const Evaluation& e) {
    put(index);
    put(e.fitness);
    put(static_cast<long long>(e.failed_part));
    put(static_cast<long long>(e.terms.size()));
    put(e.terms.data(), e.terms.size() * sizeof(double));
    put(static_cast<long long>(e.failure.size()));
    put(e.failure.data(), e.failure.size());
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class Unpacker {
 public:
  Unpacker(const char* data, std::size_t size) : data_(data), end_(data + size) {}
  bool done() const { return data_ >= end_; }
  template <class T>
  T get() {
    T value;
    std::memcpy(&value, data_, sizeof value);
    data_ += sizeof value;
    return value;
  }
  // Into the individual at slots[k], k the index packed.
  void get_evaluation(std::vector<Individual>& population, const std::vector<std::size_t>& slots) {
    Individual& individual = population.at(slots.at(static_cast<std::size_t>(get<long long>())));
    Evaluation& e = individual.evaluation;
    e.fitness = get<double>();
    e.failed_part = static_cast<int>(get<long long>());
    e.terms.resize(static_cast<std::size_t>(get<long long>()));
    std::memcpy(e.terms.data(), data_, e.terms.size() * sizeof(double));
    data_ += e.terms.size() * sizeof(double);
    e.failure.assign(data_, static_cast<std::size_t>(get<long long>()));
    data_ += e.failure.size();
    individual.evaluated = true;
  }

 private:
  const char* data_;
  const char* end_;
};

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// One generation's work at every rank: the chromosomes from rank 0 (count, then genes), the
// share k ≡ rank (mod size) evaluated here, the results gathered at rank 0 into
// `population`'s `slots` (there only). Returns the count; −1 when rank 0 says stop. Rank 0's
// own share failing is rethrown after the gather, so that no rank is left waiting. Adds the
// wall time of each part to `timing`.
long long exchange(int rank, int size, long long count, std::vector<double>& genes, int gene_count,
                   const Evaluator& evaluate, int threads, std::vector<Individual>* population,
                   const std::vector<std::size_t>& slots, MpiTiming& timing) {
  Clock::time_point start = Clock::now();
  MPI_Bcast(&count, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  if (count < 0) return count;
  int genes_per = gene_count;
  MPI_Bcast(&genes_per, 1, MPI_INT, 0, MPI_COMM_WORLD);
  genes.resize(static_cast<std::size_t>(count) * static_cast<std::size_t>(genes_per));
  MPI_Bcast(genes.data(), static_cast<int>(genes.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  timing.broadcast += seconds_since(start);
  start = Clock::now();
  std::vector<Individual> mine;
  std::vector<long long> indices;
  for (long long k = rank; k < count; k += size) {
    Individual individual;
    individual.genes.assign(genes.begin() + k * genes_per, genes.begin() + (k + 1) * genes_per);
    mine.push_back(std::move(individual));
    indices.push_back(k);
  }
  std::exception_ptr failure;
  try {
    evaluate_population(mine, evaluate, threads);
  } catch (...) {
    if (rank != 0) throw;  // serve() ends the whole run
    failure = std::current_exception();
  }
  timing.evaluation += seconds_since(start);
  start = Clock::now();
  Packer packer;
  for (std::size_t i = 0; i < mine.size(); ++i) {
    if (mine[i].evaluated) packer.put_evaluation(indices[i], mine[i].evaluation);
  }
  int length = static_cast<int>(packer.bytes().size());
  std::vector<int> lengths(static_cast<std::size_t>(size)), offsets(static_cast<std::size_t>(size));
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::string all;
  if (rank == 0) {
    int total = 0;
    for (int r = 0; r < size; ++r) {
      offsets[static_cast<std::size_t>(r)] = total;
      total += lengths[static_cast<std::size_t>(r)];
    }
    all.resize(static_cast<std::size_t>(total));
  }
  MPI_Gatherv(packer.bytes().data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(),
              MPI_CHAR, 0, MPI_COMM_WORLD);
  if (rank == 0 && population) {
    Unpacker unpacker(all.data(), all.size());
    while (!unpacker.done()) unpacker.get_evaluation(*population, slots);
  }
  timing.gather += seconds_since(start);
  ++timing.generations;
  if (failure) std::rethrow_exception(failure);
  return count;
}

}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
  if (!std::getenv("OMPI_COMM_WORLD_SIZE")) return;  // not launched by mpirun
  MPI_Init(&argc, &argv);
  initialized_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  if (!initialized_) return;
  if (rank_ == 0) stop();
  if (rank_ == 0 && std::getenv("SINEW_MPI_TIMING")) {  // docs/decisions/mpi-training.md
    std::fprintf(stderr,
                 "train-controller: %d ranks, %ld exchanges: broadcast %.3f s, rank 0's own "
                 "evaluations %.3f s, gather (with the wait for the other ranks) %.3f s\n",
                 size_, timing_.generations, timing_.broadcast, timing_.evaluation, timing_.gather);
  }
  MPI_Finalize();
}

int MpiSession::evaluate(std::vector<Individual>& population, const Evaluator& evaluate,
                         int threads) {
  if (!active()) return evaluate_population(population, evaluate, threads);
  std::vector<std::size_t> slots;  // the population's individuals still to evaluate
  for (std::size_t i = 0; i < population.size(); ++i) {
    if (!population[i].evaluated) slots.push_back(i);
  }
  if (slots.empty()) return 0;
  std::vector<double> genes;
  const int gene_count = static_cast<int>(population[slots.front()].genes.size());
  for (std::size_t slot : slots)
    genes.insert(genes.end(), population[slot].genes.begin(), population[slot].genes.end());
  exchange(rank_, size_, static_cast<long long>(slots.size()), genes, gene_count, evaluate, threads,
           &population, slots, timing_);
  return static_cast<int>(slots.size());
}

void MpiSession::serve(const Evaluator& evaluate, int threads) {
  std::vector<double> genes;
  try {
    while (exchange(rank_, size_, 0, genes, 0, evaluate, threads, nullptr, {}, timing_) >= 0) {
    }
  } catch (const std::exception& e) {
    std::cerr << "train-controller: rank " << rank_ << ": " << e.what() << "\n";
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
}

void MpiSession::stop() {
  if (!initialized_ || stopped_ || rank_ != 0) return;
  stopped_ = true;
  long long stop = -1;
  MPI_Bcast(&stop, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
}

#else  // a build without Open MPI: one process

MpiSession::MpiSession(int&, char**&) {}
MpiSession::~MpiSession() = default;
int MpiSession::evaluate(std::vector<Individual>& population, const Evaluator& evaluate,
                         int threads) {
  return evaluate_population(population, evaluate, threads);
}
void MpiSession::serve(const Evaluator&, int) {}
void MpiSession::stop() {}

#endif

bool spread_over_ranks(MpiSession& mpi, TrainRequest& request) {
  if (!mpi.active()) return false;
  if (mpi.rank() != 0) {
    request.serve = [&mpi](const Evaluator& evaluate, int threads) {
      mpi.serve(evaluate, threads);
    };
    return true;
  }
  request.evaluate_generation = [&mpi](std::vector<Individual>& population,
                                       const Evaluator& evaluate, int threads) {
    return mpi.evaluate(population, evaluate, threads);
  };
  return false;
}

}  // namespace sinew
