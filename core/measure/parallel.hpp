// Work over independent items on a pool of threads.
#pragma once

#include <functional>

namespace vp {

// Runs fn(k) for k in [0, count) on `threads` threads (0: all cores); results must not
// depend on which thread runs which k. `poll`, if given, is called about ten times a second
// from the calling thread while the work runs. The first exception thrown by fn stops the
// handing out of work and is rethrown here.
void parallel_for(int count, int threads, const std::function<void(int)>& fn, const std::function<void()>& poll = {});

}  // namespace vp
