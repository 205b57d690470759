// The height the whole-column view shows, steady from frame to frame: it zooms out at once
// when the piston (or its running mean plus six sigma) needs more room, and in the live front
// ends (the viewer, the page) it comes down slowly after a piston that sank, so a heavier
// piston is not left as a sliver at the bottom. Movies only ever zoom out.
#pragma once

#include "core/measure/frame.hpp"

namespace vp::render {

class ColumnTop {
 public:
  // The top for this frame. `follow_down`: let it come down 0.1% a frame (not while paused).
  double update(const Snapshot& snap, bool follow_down);
  double top() const { return top_; }
  void reset() { top_ = 0; }

 private:
  double top_ = 0;
};

}  // namespace vp::render
