#include <glad/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "app/gui/panels.h"

namespace mm::app {

void plotCurve(const char* id, const std::vector<float>& xs, const std::vector<float>& ys, float markerX, float height,
               const char* overlay) {
  ImGui::PushID(id);
  const float width = ImGui::GetContentRegionAvail().x;
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const ImVec2 p1(p0.x + width, p0.y + height);
  ImGui::InvisibleButton("plot", ImVec2(width, height));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, p1, ImGui::GetColorU32(ImGuiCol_FrameBg));
  const size_t n = std::min(xs.size(), ys.size());
  if (n >= 1) {
    // Plain values, not a structured binding: clang 14 cannot capture bindings in the lambda below.
    const auto xrange = std::minmax_element(xs.begin(), xs.begin() + static_cast<long>(n));
    const float xlo = *xrange.first;
    const float xhi = *xrange.second;
    const float ylo = 0.0f;
    float yhi = *std::max_element(ys.begin(), ys.begin() + static_cast<long>(n));
    if (!(yhi > ylo)) yhi = ylo + 1.0f;
    const float xspan = std::max(1e-6f, xhi - xlo);
    const float pad = 4.0f;
    auto toScreen = [&](float x, float y) {
      return ImVec2(p0.x + pad + (x - xlo) / xspan * (width - 2 * pad),
                    p1.y - pad - (y - ylo) / (yhi - ylo) * (height - 2 * pad));
    };
    for (size_t i = 1; i < n; ++i) {
      dl->AddLine(toScreen(xs[i - 1], ys[i - 1]), toScreen(xs[i], ys[i]), IM_COL32(90, 170, 250, 255), 1.5f);
    }
    if (n == 1) dl->AddCircleFilled(toScreen(xs[0], ys[0]), 2.5f, IM_COL32(90, 170, 250, 255));
    if (std::isfinite(markerX)) {
      const ImVec2 m = toScreen(std::clamp(markerX, xlo, xhi), ylo);
      dl->AddLine(ImVec2(m.x, p0.y), ImVec2(m.x, p1.y), IM_COL32(250, 200, 40, 255), 1.5f);
    }
    char scale[32];
    std::snprintf(scale, sizeof scale, "%.3g", static_cast<double>(yhi));
    dl->AddText(ImVec2(p0.x + 3, p0.y + 1), IM_COL32(200, 200, 200, 200), scale);
  }
  if (overlay) {
    const ImVec2 ts = ImGui::CalcTextSize(overlay);
    dl->AddText(ImVec2(p1.x - ts.x - 4, p0.y + 1), IM_COL32(230, 230, 230, 255), overlay);
  }
  ImGui::PopID();
}

void uploadTexture(const Image& image, unsigned& texture) {
  if (texture == 0) {
    GLuint t = 0;
    glGenTextures(1, &t);
    texture = t;
  }
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, image.width, image.height, 0, GL_RGB, GL_UNSIGNED_BYTE, image.pixels.data());
  glBindTexture(GL_TEXTURE_2D, 0);
}

void colourSwatch(float r, float g, float b) {
  const float s = ImGui::GetTextLineHeight();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImGui::GetWindowDrawList()->AddRectFilled(p, ImVec2(p.x + s, p.y + s), ImGui::GetColorU32(ImVec4(r, g, b, 1.0f)),
                                            3.0f);
  ImGui::Dummy(ImVec2(s, s));
  ImGui::SameLine();
}

}  // namespace mm::app
