// Deals a study's runs to the ranks of `mpirun -n N diagram_study_mpi` as they ask, not in a
// fixed split: rank 0 holds the runs not yet done (every rank's journal's runs left out) and a
// thread that answers each worker thread of every rank with the next run's number. A rank that
// drew long runs (wet, flooded) so asks less often, and the ranks finish together. Each ask
// carries the rows the asking rank finished since its last, for rank 0's progress.
//
// MPI is called by one thread of a rank at a time (the workers' asks are serialized by
// Study::RunAll; on rank 0 only the dealer thread calls MPI while the runs go), so
// MPI_THREAD_SERIALIZED is enough. Rank 0's dealer polls (MPI_Iprobe, then a millisecond's
// sleep) rather than block in a receive, which in OpenMPI spins a core the runs need.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <vector>

namespace skidflow {

class MpiRunDealer {
 public:
  // Collective (every rank calls it): each rank gives the runs its journal holds; rank 0 deals
  // the others, in run order, at most `max_runs` of them (< 0: all). Once `stop` holds, rank 0
  // deals no more. `progress` (rank 0) is called, one call at a time, with other ranks'
  // finished and failed rows as their asks bring them.
  MpiRunDealer(std::size_t runs, const std::set<std::size_t>& done, long max_runs, const std::atomic<bool>& stop,
               std::function<void(std::size_t finished, std::size_t failed)> progress);
  ~MpiRunDealer();
  MpiRunDealer(const MpiRunDealer&) = delete;
  MpiRunDealer& operator=(const MpiRunDealer&) = delete;

  std::size_t dealt_total() const { return total_; }  // the runs to deal, on every rank
  // The next run for a worker thread of this rank, or none (Study::RunAll's `next`).
  std::optional<std::size_t> Next();
  // A row of this rank finished (its `done`), counted into the next ask.
  void Finished(bool failed);
  // This rank's workers are done: it tells rank 0; rank 0 waits for every rank's word.
  void Close();

 private:
  std::optional<std::size_t> Take();  // rank 0: the next undealt run
  void Deal();                        // rank 0's dealer thread

  int rank_ = 0, ranks_ = 1;
  const std::atomic<bool>& stop_;
  std::function<void(std::size_t, std::size_t)> progress_;
  std::vector<std::size_t> todo_;  // rank 0
  std::size_t cursor_ = 0, total_ = 0;
  std::mutex taking_, counting_;
  std::size_t finished_ = 0, failed_ = 0;  // this rank's rows not yet told
  std::thread dealer_;
  bool closed_ = false;
};

}  // namespace skidflow
