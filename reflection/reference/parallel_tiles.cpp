#include "reflection/reference/parallel_tiles.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace spec::reference {
namespace {

void drawProgress(size_t done, size_t total) {
  constexpr int kWidth = 40;
  const int filled = int(kWidth * done / total);
  std::fprintf(stderr, "\rreference [%.*s%*s] %3d%%", filled, "========================================",
               kWidth - filled, "", int(100 * done / total));
  std::fflush(stderr);
}

}  // namespace

void forEachTile(uint32_t width, uint32_t height, uint32_t tileSize, int threads, bool progress,
                 const std::function<void(const Tile&)>& renderTile) {
  const uint32_t tilesX = (width + tileSize - 1) / tileSize;
  const uint32_t tilesY = (height + tileSize - 1) / tileSize;
  const size_t total = size_t(tilesX) * tilesY;
  if (total == 0) return;

  std::atomic<size_t> next{0};
  std::atomic<size_t> finished{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;  // guards firstError and the wake-up of the watcher
  std::condition_variable allDone;
  std::exception_ptr firstError;

  auto worker = [&] {
    for (size_t index = next++; index < total && !stop; index = next++) {
      const uint32_t tx = uint32_t(index % tilesX), ty = uint32_t(index / tilesX);
      const Tile tile{tx * tileSize, ty * tileSize, std::min(width, (tx + 1) * tileSize),
                      std::min(height, (ty + 1) * tileSize)};
      try {
        renderTile(tile);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!firstError) firstError = std::current_exception();
        stop = true;
      }
      if (++finished == total) {
        std::lock_guard<std::mutex> lock(mutex);
        allDone.notify_all();
      }
    }
  };

  const size_t workerCount = std::min(size_t(std::max(threads, 1)), total);  // no idle threads
  std::vector<std::thread> workers;
  workers.reserve(workerCount);
  for (size_t i = 0; i < workerCount; ++i) workers.emplace_back(worker);

  // This thread only watches: the bar appears once a second has passed.
  const auto start = std::chrono::steady_clock::now();
  bool drawn = false;
  {
    std::unique_lock<std::mutex> lock(mutex);
    while (finished < total && !stop) {
      allDone.wait_for(lock, std::chrono::milliseconds(100));
      if (progress && std::chrono::steady_clock::now() - start > std::chrono::seconds(1)) {
        drawProgress(finished, total);
        drawn = true;
      }
    }
  }
  for (std::thread& t : workers) t.join();
  if (drawn) {
    drawProgress(finished, total);
    std::fputc('\n', stderr);
  }
  if (firstError) std::rethrow_exception(firstError);
}

}  // namespace spec::reference
