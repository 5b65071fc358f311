// Refusing a document the machine cannot hold (issue 16: big worlds fail cleanly; the CLI and the Python module). Before evaluating, every
// command that evaluates (generate, render, analyze, compare) adds what the evaluation holds at its worst moment (estimateMemory(): maps alive at once plus a
// node's scratch) and what its exports hold afterwards (the result's maps plus each file's encoding
// buffers), and stops with one line if that exceeds what this process may use (availableMemory()).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string_view>

#include "core/document.hpp"
#include "core/error.hpp"
#include "core/evaluator.hpp"

namespace orogen::tasks {

// Bytes per sample a file of this kind holds while it is encoded (its samples in the file's type plus the
// encoder's output buffer; a mesh its vertices and indices at full resolution). By extension.
double exportBytesPerSample(const std::filesystem::path& file);

// What the work needs: the larger of the evaluation's peak and the result (the terrain and eo.outputs)
// plus the exports' `exportBytesPerSample` (a sum of exportBytesPerSample() and the like) per sample.
struct MemoryNeed {
  MemoryEstimate evaluation;
  std::uint64_t exportBytes = 0;
  std::uint64_t bytes = 0;
};
Result<MemoryNeed> memoryNeed(const Document& doc, const EvalOptions& eo, double exportBytesPerSample);

// Ok, or a runtime error (exit 1) naming what is needed, where, and what is available, e.g.
// "16385x16385 needs about 3.1 GiB (2 maps of 1.0 GiB at node 'foothills'), but only 1.2 GiB is available
// (MemAvailable): try a smaller --size".
Status checkMemory(const Document& doc, const EvalOptions& eo, double exportBytesPerSample);

}  // namespace orogen::tasks
