// Info: timings, mesh statistics, height range, histogram and a 2D preview of the heightmap.
#include "ui/panels_internal.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace orogen::ui::panels {

namespace {

// The heightmap in grey, or with the material layers' colours as the 3D view paints them (`albedo`: the
// view's albedo texture, the same weights; null: grey).
void drawHeightPreview(const TerrainResult& r, const render::TerrainAlbedo* albedo, float side) {
  static std::uint64_t cachedSerial = 0;
  static const render::TerrainAlbedo* cachedAlbedo = nullptr;
  static std::vector<ImU32> colours;
  constexpr int N = 64;
  if (!r.shown) return;
  if (albedo && (albedo->width < 2 || albedo->height < 2)) albedo = nullptr;
  if (colours.empty() || cachedSerial != r.serial || cachedAlbedo != albedo) {
    cachedSerial = r.serial;
    cachedAlbedo = albedo;
    colours.assign(N * N, 0);
    const Heightmap& h = *r.shown;
    // The final terrain from its lowest to its highest sample; a port (a 0..1 mask) from 0 to 1.
    const bool mask = !r.shownOutput.port.empty();
    const float lo = mask ? 0.0f : r.stats.min, span = mask ? kShownMaskRelief : std::max(r.stats.max - r.stats.min, 1e-6f);
    for (int y = 0; y < N; ++y)
      for (int x = 0; x < N; ++x) {
        ImU32& c = colours[std::size_t(y * N + x)];
        if (albedo) {  // level 0 of the albedo texture at the preview's point
          const std::size_t i = (std::size_t(y * (albedo->height - 1) / (N - 1)) * std::size_t(albedo->width) +
                                 std::size_t(x * (albedo->width - 1) / (N - 1))) * 4;
          c = IM_COL32(albedo->texels[i], albedo->texels[i + 1], albedo->texels[i + 2], 255);
          continue;
        }
        const float v = h.sampleBilinear(double(x) * (h.width() - 1) / (N - 1), double(y) * (h.height() - 1) / (N - 1));
        const int g = std::clamp(int((v - lo) / span * 255.0f), 0, 255);
        c = IM_COL32(g, g, g, 255);
      }
  }
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float c = side / N;
  for (int y = 0; y < N; ++y)
    for (int x = 0; x < N; ++x)
      dl->AddRectFilled(ImVec2(p.x + x * c, p.y + y * c), ImVec2(p.x + (x + 1) * c + 0.5f, p.y + (y + 1) * c + 0.5f),
                        colours[std::size_t(y * N + x)]);
  ImGui::Dummy(ImVec2(side, side));
  helpTooltip(albedo ? "The material layers (north up), in the colours the 3D view paints them (the same weights)"
              : r.shownOutput.port.empty() ? "Heightmap (north up), black = lowest, white = highest"
                                           : "The shown port (north up), black = 0, white = 1");
}

}  // namespace

void drawInfo(EditorModel& m, UiState& ui, const Viewport3D& vp) {
  const TerrainResult& r = m.terrain();
  const double H = m.document().terrain.maxHeightMetres;
  ImGui::Text("Edit to screen: %.0f ms", m.lastLatencyMilliseconds());
  ImGui::Text("Evaluation: %.1f ms (%s, %dx%d)", r.evalMilliseconds,
              r.quality == EvalQuality::Preview ? "preview" : "full", r.heightmap ? r.heightmap->width() : 0,
              r.heightmap ? r.heightmap->height() : 0);
  if (ImGui::TreeNode("Per node")) {
    for (const NodeTiming& t : r.timings)
      ImGui::Text("%-20s %7.1f ms%s", t.nodeId.c_str(), t.milliseconds, t.cached ? " (cached)" : "");
    ImGui::TreePop();
  }
  const ViewportStats& s = vp.stats();
  ImGui::Text("Mesh %.1f ms, upload %.1f ms", s.meshMs, s.uploadMs);
  ImGui::Text("Triangles: %zu (quick view %zu)", s.fineTriangles, s.coarseTriangles);
  ImGui::Text("3D picture: %.0f ms over %d frames", s.lastPictureMs, s.lastPictureFrames);
  ImGui::Text("Frame %.1f ms (UI %.1f ms, GPU wait %.1f ms)", ui.frameMs, ui.cpuFrameMs, ui.gpuWaitMs);
  if (r.heightmap) {
    ImGui::Text("Height min %.0f m, max %.0f m, mean %.0f m", double(r.stats.min) * H, double(r.stats.max) * H,
                r.stats.mean * H);
    float hist[HeightStats::kBins];
    for (int i = 0; i < HeightStats::kBins; ++i) hist[i] = float(r.stats.histogram[std::size_t(i)]);
    ImGui::PlotHistogram("##hist", hist, HeightStats::kBins, 0, "height histogram", 0.0f, FLT_MAX,
                         ImVec2(ImGui::GetContentRegionAvail().x, 60));
    drawHeightPreview(r, r.shownOutput.node.empty() ? vp.albedo() : nullptr, std::min(ImGui::GetContentRegionAvail().x, 160.0f));
  }
}

}  // namespace orogen::ui::panels
