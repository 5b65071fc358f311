// What `orogen render` (cmd_render.cpp) and the Python module's orogen.render() (src/python) draw: the ports
// the evaluation must hand back (lakes and rivers, the material layers' masks) and the render request built
// from the evaluated terrain (sea, water, the layers' albedo, a given camera orbiting the terrain's centre).
#pragma once

#include <cstddef>
#include <vector>

#include "core/document.hpp"
#include "core/evaluator.hpp"
#include "core/view_settings.hpp"
#include "render/headless.hpp"

namespace orogen::tasks {

// The ports to append to EvalOptions::outputs for rendering: Document::waterSources(), then the material
// layers' masks (materialMaskOutputs()).
std::vector<PortRef> renderOutputs(const Document& document);

// The request for the evaluated `result` of `document`, whose outputs from index `first` on are
// renderOutputs(document). cameraGiven: the view's camera came from the caller (--camera); with a distance
// it then orbits the terrain's centre (a fitted camera finds its own target).
render::RenderRequest renderRequest(const Document& document, const EvalResult& result, std::size_t first,
                                    ViewSettings view, bool cameraGiven, int width, int height, int threads);

}  // namespace orogen::tasks
