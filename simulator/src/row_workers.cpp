#include "poleguard/simulator/row_workers.hpp"

namespace poleguard {

RowWorkers::~RowWorkers() {
  if (!shared_) return;
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    shared_->stop = true;
  }
  shared_->start.notify_all();
  for (auto& t : helpers_) t.join();
}

void RowWorkers::helper(int part) {
  std::uint64_t seen = 0;
  for (;;) {
    const std::function<void(int, int)>* job;
    int rows, parts;
    {
      std::unique_lock<std::mutex> lock(shared_->mutex);
      shared_->start.wait(lock, [&] { return shared_->stop || shared_->generation != seen; });
      if (shared_->stop) return;
      seen = shared_->generation;
      job = shared_->job;
      rows = shared_->rows;
      parts = shared_->parts;
    }
    if (part < parts) (*job)(rows * part / parts, rows * (part + 1) / parts);
    {
      std::lock_guard<std::mutex> lock(shared_->mutex);
      if (--shared_->pending == 0) shared_->done.notify_one();
    }
  }
}

void RowWorkers::run(int threads, int rows, const std::function<void(int, int)>& job) {
  if (threads <= 1) {
    job(0, rows);
    return;
  }
  if (!shared_) shared_ = std::make_unique<Shared>();
  while (static_cast<int>(helpers_.size()) < threads - 1) {
    const int part = static_cast<int>(helpers_.size()) + 1;
    helpers_.emplace_back([this, part] { helper(part); });
  }
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    shared_->job = &job;
    shared_->rows = rows;
    shared_->parts = threads;
    shared_->pending = static_cast<int>(helpers_.size());
    ++shared_->generation;
  }
  shared_->start.notify_all();
  job(0, rows / threads);
  std::unique_lock<std::mutex> lock(shared_->mutex);
  shared_->done.wait(lock, [&] { return shared_->pending == 0; });
}

}  // namespace poleguard
