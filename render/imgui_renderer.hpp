// Draws Dear ImGui's ImDrawData with OpenGL 3.3 core: ImGui's documented extension point for
// renderers, written for this program (the prebuilt backend in Debian's libimgui loads libGL,
// which does nothing under OSMesa). Off screen, the platform side is only io.DisplaySize and
// io.DeltaTime, set by the overlay.
#pragma once

#include <imgui.h>

#include "render/gl.hpp"
#include "render/shader.hpp"

namespace vp::render {

class ImGuiRenderer {
 public:
  ImGuiRenderer();  // needs a current context and ImGui's font atlas built or buildable
  ~ImGuiRenderer();
  ImGuiRenderer(const ImGuiRenderer&) = delete;
  ImGuiRenderer& operator=(const ImGuiRenderer&) = delete;
  void render(const ImDrawData* data, int frame_width, int frame_height);

 private:
  Program program_{"imgui.vert", "imgui.frag"};
  GLuint vao_ = 0, vbo_ = 0, ebo_ = 0, font_texture_ = 0;
};

}  // namespace vp::render
