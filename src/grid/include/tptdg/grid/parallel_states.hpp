#pragma once
/// \file
// Runs f(i) for i in [0, n) on `threads` threads, in blocks taken in increasing order. Each f(i)
// writes only its own result, so the output does not depend on the thread count. An exception
// stops the handing out of blocks; the one of the lowest index is rethrown (so the same input
// always gives the same error).

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace tptdg::grid {

template <class F>
void for_each_state(std::size_t n, int threads, const F& f) {
  constexpr std::size_t k_block = 256;
  std::atomic<std::size_t> next_block{0};
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  std::size_t error_index = n;
  std::exception_ptr error;
  auto work = [&] {
    while (!failed) {
      const std::size_t begin = next_block++ * k_block;
      if (begin >= n) return;
      const std::size_t end = std::min(n, begin + k_block);
      for (std::size_t i = begin; i < end; ++i) {
        try {
          f(i);
        } catch (...) {
          std::lock_guard<std::mutex> lock(error_mutex);
          if (i < error_index) {
            error_index = i;
            error = std::current_exception();
          }
          failed = true;
          break;
        }
      }
    }
  };
  const std::size_t blocks = (n + k_block - 1) / k_block;
  const auto count = static_cast<std::size_t>(std::max(1, threads));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < std::min(count, blocks); ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace tptdg::grid
