// A fixture for the layer check (tests/CMakeLists.txt, test layer_check): an engine file that
// includes the measure layer above it, which cmake/check_layers.cmake must refuse. Never built.
#include "core/measure/run.hpp"
