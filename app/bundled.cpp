#include "app/bundled.hpp"

#include <filesystem>

#include "core/engine/scene.hpp"

namespace vp::cli {

namespace fs = std::filesystem;

std::string bundled_names(const std::string& folder) {
  std::string names;
  const std::string prefix = folder + "/";
  for (int k = 0; k < kEmbeddedFileCount; ++k) {
    const std::string name = kEmbeddedFiles[k].name;
    if (name.rfind(prefix, 0) == 0)
      names += (names.empty() ? "" : ", ") + fs::path(name.substr(prefix.size())).stem().string();
  }
  return names;
}

std::optional<Bundled> bundled(const std::string& argument, const std::string& folder) {
  std::error_code ec;
  if (fs::exists(argument, ec)) return std::nullopt;
  const fs::path path(argument);
  const fs::path parent = path.parent_path();
  const bool by_name = parent.empty() || parent.filename() == folder;  // NAME, or .../FOLDER/NAME.toml
  const std::string stem = path.extension() == ".toml" ? path.stem().string() : path.filename().string();
  if (by_name)
    for (int k = 0; k < kEmbeddedFileCount; ++k)
      if (kEmbeddedFiles[k].name == folder + "/" + stem + ".toml") return Bundled{stem, kEmbeddedFiles[k].contents};
  const std::string what = folder == "scenes" ? "scene file" : "plan";
  throw InputError(what + " '" + argument + "': no such file, nor a bundled " + folder.substr(0, folder.size() - 1) +
                   " of that name (bundled: " + bundled_names(folder) + ")");
}

}  // namespace vp::cli
