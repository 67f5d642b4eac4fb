#pragma once
// Runs a fixed list of independent work items ("groups" of blocks) on a few threads (internal to
// magav_analysis). The decomposition into groups never depends on the thread count; each item
// writes only its own output, so the results do not either.

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

namespace magav::analysis::detail {

class GroupRunner {
 public:
  explicit GroupRunner(unsigned threads) : threads_(std::max(1u, threads)) {}
  unsigned threads() const { return threads_; }

  // Calls work(g) once for every g in [0, groups), on up to threads() threads (the calling thread
  // is one of them). Returns when all are done.
  template <typename Work>
  void Run(uint64_t groups, const Work& work) const {
    const unsigned helpers =
        static_cast<unsigned>(std::min<uint64_t>(threads_, std::max<uint64_t>(groups, 1))) - 1;
    std::atomic<uint64_t> next{0};
    const auto drain = [&] {
      for (uint64_t g = next.fetch_add(1); g < groups; g = next.fetch_add(1)) work(g);
    };
    std::vector<std::thread> pool;
    pool.reserve(helpers);
    for (unsigned t = 0; t < helpers; ++t) pool.emplace_back(drain);
    drain();
    for (std::thread& thread : pool) thread.join();
  }

 private:
  unsigned threads_ = 1;
};

// Blocks per group for a series of `blocks` blocks: at least 8, at most about 512 groups.
inline uint64_t BlocksPerGroup(uint64_t blocks) { return std::max<uint64_t>(8, (blocks + 511) / 512); }

}  // namespace magav::analysis::detail
