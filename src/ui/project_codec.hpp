// The editor's ProjectCodec backed by io/project.hpp (the XML project format).
#pragma once

#include "ui/editor_model.hpp"

namespace orogen::ui {

ProjectCodec projectCodecFromIo();

}  // namespace orogen::ui
