#include "render/overlay.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/engine/constants.hpp"
#include "core/measure/readouts.hpp"
#include "render/panel_layout.hpp"

namespace vp::render {

namespace {

constexpr float kMinChartHeight = 40;  // pixels of the histogram and of the strip chart, at the least

ImU32 colour_at(double t) {
  const auto& map = speed_colour_map();
  const int k = std::clamp(static_cast<int>(t * 255 + 0.5), 0, 255);
  return IM_COL32(static_cast<int>(map[3 * k] * 255), static_cast<int>(map[3 * k + 1] * 255),
                  static_cast<int>(map[3 * k + 2] * 255), 255);
}

std::string number(double v, const char* format = "%.4g") {
  return number_text(v, format);
}

// A "nice" length (1, 2 or 5 times a power of ten) close to `target`.
double nice(double target) {
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= target * 0.7) return m * p;
  return 10 * p;
}

// Fields laid out in lines that fit the panel (panel_layout.hpp's flow_lines): three panels
// at 1280x720 leave about 200 pixels each.
void flow(const std::vector<std::string>& fields) {
  const float gap = ImGui::CalcTextSize("  ").x;
  const auto measure = [](const std::string& t) { return ImGui::CalcTextSize(t.c_str()).x; };
  for (const auto& line : flow_lines(fields, ImGui::GetContentRegionAvail().x, gap, measure))
    for (std::size_t k = 0; k < line.size(); ++k) {
      if (k > 0) ImGui::SameLine(0, gap);
      ImGui::TextUnformatted(line[k].c_str());
    }
}

// The readouts table's rows of one kind, a group of fields per overlay line, "LABEL VALUE"
// each (the overlay's font is ASCII); a movie's snapshot has no live-only estimates.
void add_readout_groups(std::vector<std::vector<std::string>>& groups, const Snapshot& s, ReadoutShown shown) {
  const std::vector<ReadoutValue> values = readouts_of(s);
  const auto& table = readout_table();
  int last_line = 0;
  for (const ReadoutRow& row : table) last_line = std::max(last_line, row.overlay_line);
  for (int line = 1; line <= last_line; ++line) {
    std::vector<std::string> fields;
    for (std::size_t k = 0; k < table.size(); ++k) {
      const ReadoutRow& row = table[k];
      if (row.overlay_line != line || row.shown != shown || (row.live_only && !s.live)) continue;
      fields.push_back(std::string(row.ascii_label) + " " + readout_text(row, values[k], " +- "));
    }
    if (!fields.empty()) groups.push_back(fields);
  }
}

// How many lines the groups take at the window's current font, `width` wide.
int text_lines(const std::vector<std::vector<std::string>>& groups, float width) {
  const float gap = ImGui::CalcTextSize("  ").x;
  const auto measure = [](const std::string& t) { return ImGui::CalcTextSize(t.c_str()).x; };
  int lines = 0;
  for (const auto& g : groups) lines += static_cast<int>(flow_lines(g, width, gap, measure).size());
  return lines;
}

// A horizontal scale bar at the view's bottom left, its label above it; the label's rectangle.
PixelRect scale_bar(ImDrawList* dl, const ViewPlacement& v, double length, const std::string& label) {
  const float px = static_cast<float>(length * v.pixels_per_unit);
  const float x0 = static_cast<float>(v.rect.x + 6), y = static_cast<float>(v.rect.y + v.rect.h - 16);
  dl->AddRectFilled(ImVec2(x0, y), ImVec2(x0 + px, y + 3), IM_COL32(255, 255, 255, 230));
  const ImVec2 at(x0, y - ImGui::GetFontSize() - 1), size = ImGui::CalcTextSize(label.c_str());
  dl->AddText(at, IM_COL32(255, 255, 255, 230), label.c_str());
  return {static_cast<int>(at.x), static_cast<int>(at.y), static_cast<int>(std::ceil(size.x)),
          static_cast<int>(std::ceil(size.y))};
}

}  // namespace

void PanelHistory::add(const Snapshot& s) {
  tau.push_back(static_cast<float>(s.tau));
  z_star.push_back(static_cast<float>(s.piston_z / s.unit_length));
}

Overlay::Overlay(int width, int height, const OverlayOptions& options)
    : width_(width), height_(height), options_(options) {
  IMGUI_CHECKVERSION();
  context_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.LogFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
  ImFontConfig font;
  font.SizePixels = std::round(13.0f * static_cast<float>(options.font_scale));
  io.Fonts->AddFontDefault(&font);
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 4;
  style.WindowBorderSize = 0;
  style.Colors[ImGuiCol_WindowBg] = ImVec4(0.10f, 0.11f, 0.14f, 0.88f);
  renderer_ = std::make_unique<ImGuiRenderer>();
}

Overlay::~Overlay() {
  renderer_.reset();
  ImGui::DestroyContext(context_);
}

void Overlay::panel(int index, const PanelOverlay& p) {
  const Snapshot& s = *p.snapshot;
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                 ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoInputs;
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(p.info.x), static_cast<float>(p.info.y)));
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(p.info.w), static_cast<float>(p.info.h)));
  char name[32];
  std::snprintf(name, sizeof name, "##panel%d", index);
  ImGui::Begin(name, nullptr, flags);
  // the text: the scene, then the readouts (or the settling notice), then the rate
  std::vector<std::vector<std::string>> scene_groups = {
      {"alpha " + number(s.scene.alpha), "alpha_P " + number(s.scene.alpha_p), "M/m " + number(s.scene.mass_ratio)},
      {"N " + std::to_string(s.scene.n), "W " + number(s.scene.width) + " d",
       s.scene.wall == WallKind::thermal ? std::string("thermal wall") : "v_W " + number(s.scene.v_wall)},
      {"packing fraction", number(s.packing_fraction, "%.2e")}};
  std::vector<std::vector<std::string>> groups;
  add_readout_groups(groups, s, ReadoutShown::always);
  if (s.settling) {
    // statistics of the transient after a change would mislead: say so instead
    groups.push_back({"settling:", number(s.settling_left, "%.0f"), "collisions per particle to go"});
    groups.push_back({"(statistics start after", "the scene's transient)"});
  } else {
    add_readout_groups(groups, s, ReadoutShown::measuring);
  }
  groups.push_back({p.rate_label, number(p.collisions_per_second, "%.3g")});
  // The largest font (down to 0.6 of the overlay's) at which the text and the charts fit the
  // panel; below that, the text alone (issue 41: at 320x180 the text was cut after <ell^4>).
  const float avail = ImGui::GetContentRegionAvail().y, text_width = ImGui::GetContentRegionAvail().x;
  const auto text_height = [&](float scale) {
    ImGui::SetWindowFontScale(scale);
    const float h = (text_lines(scene_groups, text_width) + text_lines(groups, text_width) + 0.5f) *
                    ImGui::GetTextLineHeightWithSpacing();
    ImGui::SetWindowFontScale(1);
    return h;
  };
  const float charts_height = 4.6f * ImGui::GetTextLineHeightWithSpacing() + 2 * kMinChartHeight;
  float scale = 0;
  bool charts = true;
  for (float f : {1.0f, 0.9f, 0.8f, 0.7f})
    if (scale == 0 && text_height(f) + charts_height * f <= avail) scale = f;
  if (scale == 0) {
    charts = false;
    scale = 0.6f;
    for (float f : {1.0f, 0.9f, 0.8f, 0.7f})
      if (scale == 0.6f && text_height(f) <= avail) scale = f;
  }
  ImGui::SetWindowFontScale(scale);
  for (const auto& g : scene_groups) flow(g);
  ImGui::Separator();
  for (const auto& g : groups) flow(g);
  PanelOverlayLayout placed;
  placed.font_scale = scale;
  placed.charts = charts;
  placed.text_bottom = ImGui::GetCursorScreenPos().y;
  placed.panel_bottom = static_cast<float>(p.info.y + p.info.h);
  if (!charts) {
    ImGui::End();
    view_labels(p, placed);
    layouts_.push_back(placed);
    return;
  }
  const float line = ImGui::GetTextLineHeightWithSpacing();

  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float width = ImGui::GetContentRegionAvail().x;
  const float remaining = ImGui::GetContentRegionAvail().y;
  const float chart_h = std::max(kMinChartHeight * scale, (remaining - 3 * line) / 2 - line);

  // histogram of ell, time-weighted, with the unit Gaussian
  ImGui::Text(options_.log_histogram ? "P(ell), log scale" : "P(ell)");
  ImVec2 a = ImGui::GetCursorScreenPos();
  ImVec2 b(a.x + width, a.y + chart_h);
  dl->AddRectFilled(a, b, IM_COL32(20, 22, 28, 255));
  const double lo = options_.log_histogram ? -4 : 0, hi = options_.log_histogram ? 0 : 0.55;
  auto y_of = [&](double pv) {
    double t = options_.log_histogram ? (pv > 0 ? (std::log10(pv) - lo) / (hi - lo) : -1) : (pv - lo) / (hi - lo);
    t = std::clamp(t, 0.0, 1.0);
    return b.y - static_cast<float>(t) * (b.y - a.y);
  };
  const int bins = static_cast<int>(s.hist_ell.size());
  const float bw = width / std::max(bins, 1);
  for (int k = 0; k < bins; ++k)
    if (s.hist_ell[k] > 0)
      dl->AddRectFilled(ImVec2(a.x + k * bw, y_of(s.hist_ell[k])), ImVec2(a.x + (k + 1) * bw - 1, b.y),
                        IM_COL32(90, 150, 230, 255));
  std::vector<ImVec2> curve;
  for (int k = 0; k <= 120; ++k) {
    const double ell = -s.hist_range + 2 * s.hist_range * k / 120.0;
    curve.emplace_back(a.x + width * k / 120.0f,
                       y_of(std::exp(-0.5 * ell * ell) / std::sqrt(2 * static_cast<float>(kPi))));
  }
  dl->AddPolyline(curve.data(), static_cast<int>(curve.size()), IM_COL32(255, 200, 80, 255), 0, 1.5f);
  dl->AddText(ImVec2(a.x + 2, b.y - line), IM_COL32(200, 200, 200, 255), "-5");
  dl->AddText(ImVec2(b.x - 2 * ImGui::CalcTextSize("5").x - 2, b.y - line), IM_COL32(200, 200, 200, 255), "5");
  dl->AddText(ImVec2(a.x + width / 2 - 4, b.y - line), IM_COL32(200, 200, 200, 255), "0");
  ImGui::Dummy(ImVec2(width, chart_h));

  // Z*(tau) strip chart
  ImGui::Text("Z*(tau)");
  a = ImGui::GetCursorScreenPos();
  b = ImVec2(a.x + width, a.y + chart_h);
  dl->AddRectFilled(a, b, IM_COL32(20, 22, 28, 255));
  if (p.history && p.history->tau.size() >= 2) {
    const auto& h = *p.history;
    const auto [zmin, zmax] = std::minmax_element(h.z_star.begin(), h.z_star.end());
    const float span = std::max(*zmax - *zmin, 1e-6f);
    const float t0 = h.tau.front(), t1 = std::max(h.tau.back(), t0 + 1e-6f);
    std::vector<ImVec2> pts;
    const std::size_t step = std::max<std::size_t>(1, h.tau.size() / static_cast<std::size_t>(width * 2));
    for (std::size_t k = 0; k < h.tau.size(); k += step)
      pts.emplace_back(a.x + (h.tau[k] - t0) / (t1 - t0) * width,
                       b.y - 2 - (h.z_star[k] - *zmin) / span * (chart_h - 4));
    dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), IM_COL32(230, 230, 230, 255), 0, 1.2f);
    if (h.restart_tau >= t0) {
      const float x = a.x + static_cast<float>((h.restart_tau - t0) / (t1 - t0)) * width;
      dl->AddLine(ImVec2(x, a.y), ImVec2(x, b.y), IM_COL32(255, 120, 80, 255), 1.5f);
    }
    dl->AddText(ImVec2(a.x + 2, a.y + 1), IM_COL32(200, 200, 200, 255), number(*zmax, "%.3f").c_str());
    dl->AddText(ImVec2(a.x + 2, b.y - line), IM_COL32(200, 200, 200, 255), number(*zmin, "%.3f").c_str());
  }
  ImGui::Dummy(ImVec2(width, chart_h));

  // speed legend
  ImGui::Text("speed |v| / %s", s.speed_unit_name.c_str());
  a = ImGui::GetCursorScreenPos();
  const float bar_h = line * 0.6f;
  for (int k = 0; k < 64; ++k)
    dl->AddRectFilled(ImVec2(a.x + width * k / 64, a.y), ImVec2(a.x + width * (k + 1) / 64 + 1, a.y + bar_h),
                      colour_at(k / 63.0));
  const double top = p.layout.speed_top / (s.speed_unit > 0 ? s.speed_unit : 1);
  dl->AddText(ImVec2(a.x, a.y + bar_h), IM_COL32(200, 200, 200, 255), "0");
  const std::string top_text = number(top, "%.3g");
  dl->AddText(ImVec2(a.x + width - ImGui::CalcTextSize(top_text.c_str()).x, a.y + bar_h), IM_COL32(200, 200, 200, 255),
              top_text.c_str());
  ImGui::Dummy(ImVec2(width, bar_h + line));
  ImGui::End();
  view_labels(p, placed);
  layouts_.push_back(placed);
}

// The labels in the views: the piston's M/m and the scale bars (each kept off the other views).
void Overlay::view_labels(const PanelOverlay& p, PanelOverlayLayout& placed) {
  const Snapshot& s = *p.snapshot;

  ImDrawList* fg = ImGui::GetForegroundDrawList();
  char label[48];
  std::snprintf(label, sizeof label, "M/m = %.4g", s.scene.mass_ratio);
  if (p.layout.closeup.shown) {
    const ViewPlacement& v = p.layout.closeup;
    const float y = static_cast<float>(v.to_px_y(s.piston_z)) - ImGui::GetFontSize() - 10;
    fg->AddText(ImVec2(static_cast<float>(v.rect.x + 6), std::max(y, static_cast<float>(v.rect.y))),
                IM_COL32(240, 240, 240, 255), label);
    const double d10 = nice(0.25 * (v.x1 - v.x0));
    placed.labels.push_back({scale_bar(fg, v, d10, number(d10, "%g") + " d"), true});
  }
  if (p.layout.column.shown) {
    const ViewPlacement& v = p.layout.column;
    const double unit = nice(0.25 * (v.z1 - v.z0) / s.unit_length);
    // a vertical bar of `unit` v_W^2/g0 along the profile strip's right edge
    const ViewPlacement& pr = p.layout.profile;
    const float x = static_cast<float>(pr.rect.x + pr.rect.w + 4);
    const float y1 = static_cast<float>(v.to_px_y(0)), y0 = static_cast<float>(v.to_px_y(unit * s.unit_length));
    fg->AddRectFilled(ImVec2(x, y0), ImVec2(x + 3, y1), IM_COL32(255, 255, 255, 230));
    const std::string text = number(unit, "%g") + (s.scene.wall == WallKind::thermal ? " T_w/mg" : " v_W^2/g0");
    // beside the bar where it fits before the next view; else above the bar, ending at it,
    // its font shrunk to the room between the column's left edge and the next view (to 60%), and
    // at a tighter squeeze the number alone
    const float next_view = p.layout.closeup.shown ? static_cast<float>(p.layout.closeup.rect.x) : 1e9f;
    std::string shown = text;
    float font = ImGui::GetFontSize();
    ImVec2 size = ImGui::CalcTextSize(shown.c_str());
    ImVec2 at(x + 6, y0);
    if (at.x + size.x > next_view - 2) {
      const float room = std::max(1.0f, next_view - 2 - static_cast<float>(v.rect.x));
      if (size.x * 0.6f > room) shown = number(unit, "%g");
      const ImVec2 full = ImGui::CalcTextSize(shown.c_str());
      const float shrink = std::clamp(room / full.x, 0.6f, 1.0f);
      font *= shrink;
      size = ImVec2(full.x * shrink, full.y * shrink);
      at = ImVec2(std::max(static_cast<float>(v.rect.x), std::min(x + 3, next_view - 2) - size.x),
                  std::max(static_cast<float>(v.rect.y), y0 - size.y - 2));
    }
    fg->AddText(ImGui::GetFont(), font, at, IM_COL32(255, 255, 255, 230), shown.c_str());
    placed.labels.push_back({{static_cast<int>(at.x), static_cast<int>(at.y), static_cast<int>(std::ceil(size.x)),
                              static_cast<int>(std::ceil(size.y))},
                             false});
    if (!p.layout.closeup.shown)
      fg->AddText(ImVec2(x + 6, static_cast<float>(v.to_px_y(s.piston_z)) - ImGui::GetFontSize() / 2),
                  IM_COL32(240, 240, 240, 255), label);
  }
  if (p.layout.stretched.shown) {
    // the piston's M/m, its running mean, and how much x is stretched
    const ViewPlacement& v = p.layout.stretched;
    const float x = static_cast<float>(v.rect.x + 6);
    fg->AddText(ImVec2(x, std::max(static_cast<float>(v.to_px_y(s.piston_z)) - ImGui::GetFontSize() - 8,
                                   static_cast<float>(v.rect.y))),
                IM_COL32(240, 240, 240, 255), label);
    if (std::isfinite(s.L) && std::isfinite(s.sigma))
      fg->AddText(ImVec2(static_cast<float>(v.rect.x + v.rect.w) - ImGui::CalcTextSize("L +- sigma_Z").x - 6,
                         static_cast<float>(v.to_px_y(s.L)) + 2),
                  IM_COL32(255, 180, 70, 255), "L +- sigma_Z");
    const double stretch = (v.rect.w / (v.x1 - v.x0)) / v.pixels_per_unit;
    const std::string text = "x stretched " + number(stretch, "%.3g") + "x";
    fg->AddText(ImVec2(x, static_cast<float>(v.rect.y + v.rect.h) - ImGui::GetFontSize() - 14),
                IM_COL32(200, 200, 200, 220), text.c_str());
  }
}

void Overlay::mouse(float x, float y, bool left, bool right, float wheel) {
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = ImVec2(x, y);
  io.MouseDown[0] = left;
  io.MouseDown[1] = right;
  io.MouseWheel = wheel;
}

bool Overlay::wants_mouse() const {
  ImGui::SetCurrentContext(context_);
  return ImGui::GetIO().WantCaptureMouse;
}

void Overlay::resize(int width, int height) {
  width_ = width;
  height_ = height;
}

void Overlay::draw(const std::vector<PanelOverlay>& panels, double frame_seconds,
                   const std::function<void()>& controls) {
  ImGui::SetCurrentContext(context_);
  layouts_.clear();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(width_), static_cast<float>(height_));
  io.DeltaTime = static_cast<float>(frame_seconds > 0 ? frame_seconds : 1.0 / 60);
  ImGui::NewFrame();
  for (std::size_t k = 0; k < panels.size(); ++k) panel(static_cast<int>(k), panels[k]);
  if (controls) controls();
  ImGui::Render();
  renderer_->render(ImGui::GetDrawData(), width_, height_);
}

}  // namespace vp::render
