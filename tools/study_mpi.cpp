#include "tools/study_mpi.h"

#include <mpi.h>

#include <chrono>
#include <stdexcept>

namespace skidflow {

namespace {

constexpr int kAsk = 1;   // worker -> 0: {finished, failed} since its last ask
constexpr int kGive = 2;  // 0 -> worker: the run's number, or -1 for none
constexpr int kDone = 3;  // rank -> 0: {finished, failed}; its workers are done

}  // namespace

MpiRunDealer::MpiRunDealer(std::size_t runs, const std::set<std::size_t>& done, long max_runs,
                           const std::atomic<bool>& stop, std::function<void(std::size_t, std::size_t)> progress)
    : stop_(stop), progress_(std::move(progress)) {
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
  // Every rank's journal's runs to rank 0.
  std::vector<long long> mine(done.begin(), done.end());
  int count = static_cast<int>(mine.size());
  std::vector<int> counts(static_cast<std::size_t>(ranks_)), offsets(static_cast<std::size_t>(ranks_));
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<long long> all;
  if (rank_ == 0) {
    for (int r = 1; r < ranks_; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
    all.resize(static_cast<std::size_t>(offsets[ranks_ - 1] + counts[ranks_ - 1]));
  }
  MPI_Gatherv(mine.data(), count, MPI_LONG_LONG, all.data(), counts.data(), offsets.data(), MPI_LONG_LONG, 0,
              MPI_COMM_WORLD);
  unsigned long long total = 0;
  if (rank_ == 0) {
    const std::set<long long> finished(all.begin(), all.end());
    for (std::size_t i = 0; i < runs; ++i)
      if (!finished.count(static_cast<long long>(i)) && (max_runs < 0 || static_cast<long>(todo_.size()) < max_runs))
        todo_.push_back(i);
    total = todo_.size();
  }
  MPI_Bcast(&total, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  total_ = static_cast<std::size_t>(total);
  if (rank_ == 0 && ranks_ > 1) dealer_ = std::thread([this] { Deal(); });
}

MpiRunDealer::~MpiRunDealer() {
  // Left without Close (an error on the way to MPI_Abort): the dealer would wait for ranks
  // that are to be aborted.
  if (dealer_.joinable()) dealer_.detach();
}

std::optional<std::size_t> MpiRunDealer::Take() {
  std::lock_guard<std::mutex> lock(taking_);
  if (stop_.load() || cursor_ >= todo_.size()) return std::nullopt;
  return todo_[cursor_++];
}

std::optional<std::size_t> MpiRunDealer::Next() {
  if (rank_ == 0) return Take();
  unsigned long long told[2];
  {
    std::lock_guard<std::mutex> lock(counting_);
    told[0] = finished_;
    told[1] = failed_;
    finished_ = failed_ = 0;
  }
  MPI_Send(told, 2, MPI_UNSIGNED_LONG_LONG, 0, kAsk, MPI_COMM_WORLD);
  long long run = -1;
  MPI_Recv(&run, 1, MPI_LONG_LONG, 0, kGive, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  if (run < 0) return std::nullopt;
  return static_cast<std::size_t>(run);
}

void MpiRunDealer::Finished(bool failed) {
  std::lock_guard<std::mutex> lock(counting_);
  ++finished_;
  if (failed) ++failed_;
}

void MpiRunDealer::Deal() {
  int open = ranks_ - 1;  // ranks whose workers may still ask
  while (open > 0) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    unsigned long long told[2];
    MPI_Recv(told, 2, MPI_UNSIGNED_LONG_LONG, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (told[0] > 0 && progress_) progress_(static_cast<std::size_t>(told[0]), static_cast<std::size_t>(told[1]));
    if (status.MPI_TAG == kDone) {
      --open;
      continue;
    }
    const std::optional<std::size_t> run = Take();
    const long long given = run ? static_cast<long long>(*run) : -1;
    MPI_Send(&given, 1, MPI_LONG_LONG, status.MPI_SOURCE, kGive, MPI_COMM_WORLD);
  }
}

void MpiRunDealer::Close() {
  if (closed_) return;
  closed_ = true;
  if (rank_ != 0) {
    unsigned long long told[2] = {finished_, failed_};
    MPI_Send(told, 2, MPI_UNSIGNED_LONG_LONG, 0, kDone, MPI_COMM_WORLD);
  } else if (dealer_.joinable()) {
    dealer_.join();
  }
}

}  // namespace skidflow
