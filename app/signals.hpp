// SIGINT/SIGTERM for long runs: the first signal asks the run to stop at its next slice
// boundary (after writing a checkpoint); a second one exits at once. Files are always
// written atomically, so neither leaves a half-written file under a final name.
#pragma once

#include <atomic>

namespace vp::cli {

void install_stop_handlers();
const std::atomic<int>* stop_flag();  // 0, or the signal that asked to stop

}  // namespace vp::cli
