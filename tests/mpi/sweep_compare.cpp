// sweep_compare A B: exit 0 if the sweep directories hold the same finished points with the
// same summaries (perf fields aside), 1 otherwise (with the first difference on stderr).
// sweep_compare --finished A: prints how many points of A are finished.
#include <cstdio>
#include <string>

#include "core/research/analysis.hpp"

int main(int argc, char** argv) {
  try {
    if (argc == 3 && std::string(argv[1]) == "--finished") {
      std::printf("%zu\n", vp::load_sweeps({argv[2]}).at(0).points.size());
      return 0;
    }
    if (argc != 3) {
      std::fprintf(stderr, "usage: sweep_compare A B | --finished A\n");
      return 2;
    }
    const auto a = vp::load_sweeps({argv[1]}).at(0), b = vp::load_sweeps({argv[2]}).at(0);
    if (a.points.size() != b.points.size() || !a.missing.empty() || !b.missing.empty()) {
      std::fprintf(stderr, "finished points differ: %zu (%zu missing) vs %zu (%zu missing)\n", a.points.size(),
                   a.missing.size(), b.points.size(), b.missing.size());
      return 1;
    }
    for (std::size_t k = 0; k < a.points.size(); ++k)
      if (a.points[k].name != b.points[k].name ||
          vp::without_perf(a.points[k].summary) != vp::without_perf(b.points[k].summary)) {
        std::fprintf(stderr, "point %s differs\n", a.points[k].name.c_str());
        return 1;
      }
    std::printf("%zu points identical\n", a.points.size());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sweep_compare: %s\n", e.what());
    return 2;
  }
}
