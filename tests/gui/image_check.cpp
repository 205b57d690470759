// Checks on the viewer's screenshots for tests/gui/viewer_test.sh:
//   image_check same A.png B.png X0 Y0 X1 Y1     exit 0 if the rectangle is identical
//   image_check differ A.png B.png X0 Y0 X1 Y1   exit 0 if it differs
//   image_check piston-row A.png X0 X1           prints the first row (from the top) where a
//                                                 pixel in [X0, X1) has the piston's colour
#include <cstdio>
#include <cstdlib>
#include <string>

#include "render/png_writer.hpp"

using vp::render::Image;

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  const std::string mode = argv[1];
  try {
    if ((mode == "same" || mode == "differ") && argc == 8) {
      const Image a = vp::render::read_png(argv[2]), b = vp::render::read_png(argv[3]);
      const int x0 = std::atoi(argv[4]), y0 = std::atoi(argv[5]), x1 = std::atoi(argv[6]), y1 = std::atoi(argv[7]);
      long long differing = 0;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
          for (int c = 0; c < 3; ++c) differing += a.pixel(x, y)[c] != b.pixel(x, y)[c];
      std::printf("%lld differing channel values\n", differing);
      return (mode == "same") == (differing == 0) ? 0 : 1;
    }
    if (mode == "piston-row" && argc == 5) {
      const Image a = vp::render::read_png(argv[2]);
      const int x0 = std::atoi(argv[3]), x1 = std::atoi(argv[4]);
      for (int y = 0; y < a.height; ++y)
        for (int x = x0; x < x1; ++x) {
          const auto* p = a.pixel(x, y);
          // the piston bar: (0.82, 0.83, 0.88)
          if (std::abs(p[0] - 209) <= 6 && std::abs(p[1] - 212) <= 6 && std::abs(p[2] - 224) <= 6) {
            std::printf("%d\n", y);
            return 0;
          }
        }
      std::printf("none\n");
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "image_check: %s\n", e.what());
    return 2;
  }
  std::fprintf(stderr, "usage: image_check same|differ A B X0 Y0 X1 Y1 | piston-row A X0 X1\n");
  return 2;
}
