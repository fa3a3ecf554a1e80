#pragma once
// Splits an image into square tiles and renders them on worker threads. Tiles
// are handed out through an atomic counter; each pixel belongs to exactly one
// tile, so the result does not depend on the thread count or the order.
#include <cstdint>
#include <functional>

namespace spec::reference {

struct Tile {
  uint32_t x0, y0, x1, y1;  // pixels [x0, x1) x [y0, y1)
};

// Calls renderTile once per tile on `threads` (>= 1) threads and returns when
// all are done. With `progress`, draws a bar on stderr once the work has taken
// longer than a second. The first exception thrown by renderTile stops the
// remaining tiles and is rethrown here.
void forEachTile(uint32_t width, uint32_t height, uint32_t tileSize, int threads, bool progress,
                 const std::function<void(const Tile&)>& renderTile);

}  // namespace spec::reference
