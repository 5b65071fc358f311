// The memory check lives in src/tasks (the Python module calls it too); the commands use it from here.
#pragma once

#include "tasks/memory_check.hpp"

namespace orogen::app {
using tasks::checkMemory;
using tasks::exportBytesPerSample;
using tasks::MemoryNeed;
using tasks::memoryNeed;
}  // namespace orogen::app
