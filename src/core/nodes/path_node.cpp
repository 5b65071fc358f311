// Path: a road, ski run or trail carved into the input along a spline (core/paths/path.hpp, docs/paths.md).
#include <string>
#include <vector>

#include "core/node.hpp"
#include "core/node_builder.hpp"
#include "core/nodes/all_nodes.hpp"
#include "core/nodes/node_util.hpp"
#include "core/paths/path.hpp"

namespace orogen::nodes {

const NodeType& pathNode() {
  static const auto type = [] {
    NodeTypeBuilder b("path", "Path", NodeCategory::Filter,
                      "A road, ski run or trail along a spline: a bed of limited grade cut and filled into the input, with banks");
    const auto points = b.textParam(
        "points", "Points",
        "Control points in metres from the north-west corner, 'X Y' pairs separated by commas: \"1200 3400, 2500 3900\"");
    const auto interpolation =
        b.enumParam<paths::Interpolation>("interpolation", "Interpolation", {"polyline", "catmull-rom"}, 1,
                                          "polyline: straight segments; catmull-rom: a smooth (centripetal) curve through every point");
    const auto width = b.param("width", "Width", 0.5, 1000.0, 8.0, "m", "Width of the flat bed");
    const auto bank = b.param("bank", "Bank", 0.0, 2000.0, 15.0, "m", "Width of the banks on each side, blending the bed back into the terrain");
    const auto profile = b.enumParam<paths::Profile>("profile", "Cross-section", {"flat", "u", "v"}, 0,
                                                     "flat: a level bed; u: rounded, deeper in the middle; v: a V, deepest in the middle");
    const auto profileDepth = b.param("profile_depth", "Profile depth", 0.0, 100.0, 1.0, "m", "u and v: how much deeper the middle is than the edges");
    const auto maxGrade = b.param("max_grade", "Maximum grade", 0.0, 100.0, 12.0, "%", "Steepest slope along the bed (rise over run)");
    const auto descendOnly = b.boolParam("descend_only", "Descend only", false,
                                         "The bed never climbs from the first point to the last (ski runs, water channels)");
    const auto smoothing = b.param("smoothing", "Smoothing", 0.0, 10000.0, 50.0, "m", "Length over which the terrain under the path is averaged before grading");
    const PortHandle pathPort = b.port("path", "Path", "0..1: the bed (1 within width/2 of the centre line, 0 beyond, a one-sample soft edge at width/2)");
    const PortHandle banksPort = b.port("banks", "Banks", "0..1: the bed's weight in the bank blend (1 at the bed's edge, 0 at the banks' outer edge and on the bed)");
    b.notes("The curve is sampled every min(1 m, size/4096) of arc length and the terrain under it is smoothed over "
            "`smoothing` metres; the bed is the profile nearest that terrain (least largest cut or fill) whose grade "
            "never exceeds `max_grade`, and with `descend_only` never climbs from the first point to the last. "
            "Samples within width/2 of the curve take the bed (with the U or V cross-section), the banks blend back "
            "to the input with a smoothstep, and samples further away are the input, bit for bit. All lengths are in "
            "metres, so a 513² preview and a 2049² final carve the same path. Fewer than two distinct points pass "
            "the input through. `orogen generate --export-paths` writes the bed as GeoJSON or CSV. See docs/paths.md.");
    b.reach(Reach::Global);
    b.scratch(4.0);  // bench/node_memory.sh: 3-3.5
    b.run([=](const NodeRun& r) -> Status {
      // The bed's parameters as paths::pathBedParamsFrom() reads them (generate --export-paths uses that).
      paths::PathBedParams bp;
      auto pts = paths::parsePathPoints(r[points]);
      if (!pts) return std::move(pts).error().forParameter("points");
      bp.points = std::move(pts).value();
      bp.interpolation = r[interpolation];
      bp.maxGradePercent = r[maxGrade];
      bp.descendOnly = r[descendOnly];
      bp.smoothingMetres = r[smoothing];
      const paths::PathBed bed = paths::computePathBed(bp, r.input());
      paths::CarveParams c;
      c.widthMetres = r[width];
      c.bankMetres = r[bank];
      c.profile = r[profile];
      c.profileDepthMetres = r[profileDepth];
      zeroFill(r.port(pathPort), r.rows());  // the path and banks masks are drawn near the curve only
      zeroFill(r.port(banksPort), r.rows());
      if (!paths::carvePath(bed, c, r.input(), r.height(), r.port(pathPort), r.port(banksPort), r.rows()))
        return Error::cancelled();
      return {};
    });
    return b.build();
  }();
  return *type;
}

}  // namespace orogen::nodes
