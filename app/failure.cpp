#include "app/failure.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>

#include "core/engine/archive.hpp"
#include "core/engine/engine.hpp"
#include "core/engine/scene.hpp"
#include "core/measure/atomic_file.hpp"
#ifdef VIBROPISTON_HAVE_RENDER
#include "render/gl.hpp"
#endif

namespace vp::cli {

namespace {
int say(bool progress_shown, const char* kind, const std::exception& e, int code) {
  std::fprintf(stderr, "%svibropiston: %s: %s\n", progress_shown ? "\n" : "", kind, e.what());
  return code;
}
}  // namespace

int report_failure(bool progress_shown) {
  try {
    throw;
  } catch (const CheckpointError& e) {
    return say(progress_shown, "error", e, 2);
  } catch (const InputError& e) {
    return say(progress_shown, "error", e, 2);
  } catch (const OutputError& e) {
    return say(progress_shown, "error", e, 2);
  } catch (const std::filesystem::filesystem_error& e) {  // (a directory that cannot be read or made)
    return say(progress_shown, "error", e, 2);
  } catch (const EngineError& e) {
    return say(progress_shown, "engine error", e, 3);
#ifdef VIBROPISTON_HAVE_RENDER
  } catch (const render::RenderError& e) {
    return say(progress_shown, "render error", e, 4);
#endif
  }
}

int missing_from_build(const char* what, const char* remedy) {
  std::fprintf(stderr, "vibropiston: error: this build has no %s (%s)\n", what, remedy);
  return 2;
}

}  // namespace vp::cli
