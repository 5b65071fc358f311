// What `orogen render` (cmd_render.cpp) and the Python module's orogen.render() (src/python) draw: the ports
// the evaluation must hand back (lakes and rivers, the material layers' masks) and the render request built
// from the evaluated terrain (sea, water, the layers' albedo, a given camera orbiting the terrain's centre).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/document.hpp"
#include "core/error.hpp"
#include "core/evaluator.hpp"
#include "core/view_settings.hpp"
#include "render/headless.hpp"

namespace orogen::tasks {

// --camera YAW,PITCH,DISTANCE (degrees, degrees, metres; 0 = fit) into `camera`: usage errors as `orogen render`
// words them. setCamera takes the numbers themselves (three, or the same error; `text`: how they read, for the
// message).
Status parseCamera(const std::string& text, OrbitCamera& camera);
Status setCamera(std::span<const float> values, const std::string& text, OrbitCamera& camera);

// The ports to append to EvalOptions::outputs for rendering: Document::waterSources(), then the material
// layers' masks (materialMaskOutputs()).
std::vector<PortRef> renderOutputs(const Document& document);

// The request for the evaluated `result` of `document`, whose outputs from index `first` on are
// renderOutputs(document). cameraGiven: the view's camera came from the caller (--camera); with a distance
// it then orbits the terrain's centre (a fitted camera finds its own target).
render::RenderRequest renderRequest(const Document& document, const EvalResult& result, std::size_t first,
                                    ViewSettings view, bool cameraGiven, int width, int height, int threads);

}  // namespace orogen::tasks
