// The scenes and plans of assets/ compiled into the program (cmake/embed_files.cmake), so a
// bundled one is found by its name from any folder: `--scene default`, `sweep fig8_Teff`, and
// the clone's own paths (`--scene assets/scenes/default.toml`) from elsewhere.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace vp::cli {

struct EmbeddedFile {
  const char* name;  // "scenes/default.toml", "plans/fig8_Teff.toml"
  std::string_view contents;
};
extern const EmbeddedFile kEmbeddedFiles[];
extern const int kEmbeddedFileCount;

// What a --scene (folder "scenes") or a plan argument (folder "plans") names: an existing
// file is read as it is (nullopt); otherwise a bundled one of that name, given as NAME,
// NAME.toml or a path ending in FOLDER/NAME.toml. InputError naming the bundled ones if
// neither exists.
struct Bundled {
  std::string name;  // "default"
  std::string_view contents;
};
std::optional<Bundled> bundled(const std::string& argument, const std::string& folder);
// The bundled names of a folder, comma-separated.
std::string bundled_names(const std::string& folder);

}  // namespace vp::cli
