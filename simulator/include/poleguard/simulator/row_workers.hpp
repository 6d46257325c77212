#pragma once
// Helper threads that share a frame's rows with the caller, started once and kept (starting threads
// every frame cost the renderer what a second thread gained). A copy starts helpers of its own when
// it first needs them; one object is used from one thread at a time.
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace poleguard {

class RowWorkers {
 public:
  RowWorkers() = default;
  RowWorkers(const RowWorkers&) {}
  RowWorkers& operator=(const RowWorkers&) { return *this; }
  ~RowWorkers();

  // job(v0, v1) over [0, rows) in `threads` parts, the first on the calling thread; returns when all
  // are done.
  void run(int threads, int rows, const std::function<void(int, int)>& job);

 private:
  struct Shared {
    std::mutex mutex;
    std::condition_variable start, done;
    const std::function<void(int, int)>* job = nullptr;
    int rows = 0, parts = 0, pending = 0;
    std::uint64_t generation = 0;
    bool stop = false;
  };
  void helper(int part);

  std::unique_ptr<Shared> shared_;
  std::vector<std::thread> helpers_;
};

}  // namespace poleguard
