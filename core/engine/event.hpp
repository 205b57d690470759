// The closed set of event kinds and the small plain record the queue holds per body.
#pragma once

#include <cstdint>

namespace vp {

enum class EventKind : std::uint8_t {
  none,           // nothing predicted (time = never)
  disk_disk,      // disk `body` meets disk `partner`
  disk_wall,      // disk reaches the bottom wall (sawtooth or thermal)
  disk_piston,    // disk reaches the piston face
  cell_crossing,  // disk leaves its cell through side `side`
  piston_row,     // the piston's reach (Z - d/2) crosses a row boundary (side 2 = up, 3 = down)
};

// Cell sides, for crossings.
enum Side : std::uint8_t { side_right = 0, side_left = 1, side_up = 2, side_down = 3 };

struct Event {
  double time = 0;  // absolute time in the current clock epoch
  EventKind kind = EventKind::none;
  std::uint8_t side = 0;            // for crossings
  std::uint8_t unused[2] = {0, 0};  // (the padding, named so that checkpoints write zeros, not stack bytes)
  std::int32_t partner = -1;        // disk index for disk_disk
  std::uint64_t partner_count = 0;  // partner's (or the piston's) collision count at prediction
};

}  // namespace vp
