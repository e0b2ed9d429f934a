#pragma once
// How the renderer spreads work over threads: the work is cut into fixed chunks (rows or tiles)
// whose results depend only on the chunk, handed out to std::threads in turn, so an image never
// depends on the number of threads or on which thread did what.
#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace stria::sim {

// The thread count the renderer uses for `requested` (0: OpenCV's setting, cv::getNumThreads(),
// so cv::setNumThreads(1) still makes it single-threaded).
int renderThreads(int requested);

// Runs f(begin, end) over [0, n) in chunks of `chunk`, on `threads` threads (the caller's among
// them). `side` (optional) runs once, on one of the threads, alongside the chunks: sequential
// work that the chunks do not need (e.g. drawing the noise while the image is rendered).
// Exceptions from f or side are rethrown in the caller after every thread has finished.
template <class F>
void parallelChunks(int n, int chunk, int threads, F&& f, const std::function<void()>& side = {}) {
  chunk = std::max(chunk, 1);
  const int chunks = n > 0 ? (n + chunk - 1) / chunk : 0;
  threads = std::clamp(threads, 1, std::max(1, chunks + (side ? 1 : 0)));
  std::atomic<int> next{side ? -1 : 0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    try {
      for (int c; (c = next.fetch_add(1)) < chunks;) {
        if (c < 0) {
          side();
          continue;
        }
        f(c * chunk, std::min(n, (c + 1) * chunk));
      }
    } catch (...) {
      std::lock_guard lock(error_mutex);
      if (!error) error = std::current_exception();
      next = chunks;  // the others stop at their next chunk
    }
  };
  if (threads == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    pool.reserve(static_cast<size_t>(threads - 1));
    for (int t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace stria::sim
