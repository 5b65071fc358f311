// The optional modules orogen loads on first use (liborogen_oiio.so, liborogen_gdal.so): libraries with many
// dependencies of their own that would cost every start of orogen if they were linked in (internal).
#pragma once

#include <string>

namespace orogen::io {

// A loaded module's API table (its first member is an int version), or why there is none.
struct LoadedModule {
  const void* api = nullptr;
  std::string error;
};

// dlopen()s `fileName` from next to the executable, from <exe>/../lib/orogen or from `buildPath` (the build
// tree; may be null), calls its `entry` function and checks the table's version. `what` names the module in
// errors ("OpenImageIO", "GDAL").
LoadedModule loadModule(const char* fileName, const char* entry, int version, const char* buildPath,
                        const std::string& what);

}  // namespace orogen::io
