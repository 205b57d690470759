// `vibropiston --version`: the version, the commit the program was built from and the build
// type (generated at every build by cmake/version.cmake).
#pragma once

namespace vp::cli {

const char* version_text();

}  // namespace vp::cli
