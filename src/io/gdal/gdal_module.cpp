// liborogen_gdal.so: the only code that links GDAL (see io/gdal_plugin.hpp for why it is a module).
#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_string.h>
#include <cpl_vsi.h>
#include <gdal.h>
#include <gdal_utils.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "io/gdal_plugin.hpp"

namespace {

using orogen::io::GdalProgress;
using orogen::io::GdalRaster;
using orogen::io::GdalRasterInfo;
using orogen::io::GdalWriteSpec;

// GDAL's messages go to the last error of the calling thread, never to stderr.
thread_local std::string tLastError;

void CPL_STDCALL collectError(CPLErr level, CPLErrorNum, const char* msg) {
  if (level >= CE_Failure && msg) tLastError = msg;
}

void init() {
  static std::once_flag once;
  std::call_once(once, [] {
    CPLSetErrorHandler(collectError);
    GDALAllRegister();
  });
  tLastError.clear();
}

bool fail(std::string* error, const std::string& what) {
  *error = tLastError.empty() ? what : what + ": " + tLastError;
  for (char& c : *error)
    if (c == '\n' || c == '\r') c = ' ';
  return false;
}

struct DatasetCloser {
  void operator()(void* ds) const {
    if (ds) GDALClose(ds);
  }
};
using Dataset = std::unique_ptr<void, DatasetCloser>;

// Closes a dataset that was written (GDAL 3.6's GDALClose returns nothing: a failed flush is an error message).
bool closeWritten(Dataset& ds) {
  tLastError.clear();
  GDALClose(ds.release());
  return tLastError.empty();
}

// A string list for GDAL's options (CSL), freed at scope end.
class Options {
 public:
  ~Options() { CSLDestroy(list_); }
  Options& add(const char* s) {
    list_ = CSLAddString(list_, s);
    return *this;
  }
  Options& add(const std::string& s) { return add(s.c_str()); }
  char** get() const { return list_; }

 private:
  char** list_ = nullptr;
};

struct ProgressThunk {
  GdalProgress fn;
  void* user;
};
int CPL_STDCALL progressThunk(double fraction, const char*, void* arg) {
  auto* t = static_cast<ProgressThunk*>(arg);
  if (t && t->fn) t->fn(fraction, t->user);
  return TRUE;
}

bool parseCrs(OGRSpatialReference& srs, const char* text) {
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  return srs.SetFromUserInput(text, OGRSpatialReference::SET_FROM_USER_INPUT_LIMITATIONS) == OGRERR_NONE;
}

bool crs(const char* text, std::string* wkt, std::string* name, bool* geographic, double* unitMetres,
         std::string* error) {
  try {
    init();
    OGRSpatialReference srs;
    if (!parseCrs(srs, text)) return fail(error, "unknown CRS");
    char* w = nullptr;
    if (srs.exportToWkt(&w) != OGRERR_NONE || !w) {
      CPLFree(w);
      return fail(error, "cannot describe the CRS");
    }
    *wkt = w;
    CPLFree(w);
    const char* n = srs.GetName();
    *name = n ? n : "";
    *geographic = srs.IsGeographic() != 0;
    *unitMetres = srs.IsProjected() ? srs.GetLinearUnits() : 1.0;
    return true;
  } catch (const std::exception& e) {
    return fail(error, e.what());
  }
}

bool writeGeoTiff(const char* path, const GdalWriteSpec* spec, std::string* error) {
  try {
    init();
    const int w = spec->width, h = spec->height;
    OGRSpatialReference srs;
    if (spec->crs && *spec->crs && !parseCrs(srs, spec->crs)) return fail(error, std::string("unknown CRS ") + spec->crs);
    const std::string threads = "NUM_THREADS=" + std::to_string(spec->threads > 0 ? spec->threads : 1);
    // GTiff: the file is written directly. COG: the COG driver only copies, so the samples go to an in-memory
    // dataset over the caller's buffer first (no copy), which the driver tiles and gives overviews.
    GDALDriverH driver = GDALGetDriverByName(spec->cog ? "MEM" : "GTiff");
    if (!driver) return fail(error, spec->cog ? "GDAL has no MEM driver" : "GDAL has no GTiff driver");
    Options create;
    if (!spec->cog) create.add("COMPRESS=DEFLATE").add("PREDICTOR=3").add("TILED=YES").add("BIGTIFF=IF_SAFER").add(threads);
    Dataset ds(GDALCreate(driver, spec->cog ? "" : path, w, h, spec->cog ? 0 : 1, GDT_Float32, create.get()));
    if (!ds) return fail(error, "cannot create the GeoTIFF");
    if (spec->cog) {
      char pointer[64];
      CPLPrintPointer(pointer, const_cast<float*>(spec->samples), sizeof pointer);
      Options band;
      band.add(std::string("DATAPOINTER=") + pointer);
      if (GDALAddBand(ds.get(), GDT_Float32, band.get()) != CE_None) return fail(error, "cannot wrap the samples");
    }
    double gt[6];
    for (int i = 0; i < 6; ++i) gt[i] = spec->geoTransform[std::size_t(i)];
    if (GDALSetGeoTransform(ds.get(), gt) != CE_None) return fail(error, "cannot set the geotransform");
    if (spec->crs && *spec->crs && GDALSetSpatialRef(ds.get(), OGRSpatialReference::ToHandle(&srs)) != CE_None)
      return fail(error, "cannot set the CRS");
    // Each pixel is the area around its sample (the geotransform is centred on the samples).
    GDALSetMetadataItem(ds.get(), "AREA_OR_POINT", "Area", nullptr);
    GDALRasterBandH band = GDALGetRasterBand(ds.get(), 1);
    if (spec->hasNodata && GDALSetRasterNoDataValue(band, spec->nodata) != CE_None) return fail(error, "cannot set nodata");
    GDALSetRasterUnitType(band, "m");
    if (!spec->cog) {
      if (GDALRasterIO(band, GF_Write, 0, 0, w, h, const_cast<float*>(spec->samples), w, h, GDT_Float32, 0, 0) != CE_None)
        return fail(error, "cannot write the samples");
      GDALFlushCache(ds.get());
      if (!closeWritten(ds)) return fail(error, "cannot finish the GeoTIFF");
      return true;
    }
    GDALDriverH cog = GDALGetDriverByName("COG");
    if (!cog) return fail(error, "GDAL has no COG driver");
    Options copy;
    copy.add("COMPRESS=DEFLATE").add("PREDICTOR=YES").add("BIGTIFF=IF_SAFER").add(threads);
    Dataset out(GDALCreateCopy(cog, path, ds.get(), FALSE, copy.get(), nullptr, nullptr));
    if (!out) return fail(error, "cannot write the Cloud-Optimised GeoTIFF");
    if (!closeWritten(out)) return fail(error, "cannot finish the Cloud-Optimised GeoTIFF");
    return true;
  } catch (const std::exception& e) {
    return fail(error, e.what());
  }
}

bool describe(GDALDatasetH ds, GdalRasterInfo* info) {
  info->width = GDALGetRasterXSize(ds);
  info->height = GDALGetRasterYSize(ds);
  info->bands = GDALGetRasterCount(ds);
  if (GDALDriverH d = GDALGetDatasetDriver(ds)) info->driver = GDALGetDriverShortName(d);
  if (info->bands < 1) return false;
  double gt[6];
  info->hasGeoTransform = GDALGetGeoTransform(ds, gt) == CE_None;
  if (info->hasGeoTransform)
    for (int i = 0; i < 6; ++i) info->geoTransform[std::size_t(i)] = gt[i];
  if (OGRSpatialReferenceH h = GDALGetSpatialRef(ds)) {
    const OGRSpatialReference* srs = OGRSpatialReference::FromHandle(h);
    char* w = nullptr;
    if (srs->exportToWkt(&w) == OGRERR_NONE && w) info->crsWkt = w;
    CPLFree(w);
    const char* n = srs->GetName();
    info->crsName = n ? n : "";
    info->geographic = srs->IsGeographic() != 0;
    info->linearUnitMetres = srs->IsProjected() ? srs->GetLinearUnits() : 1.0;
  }
  GDALRasterBandH band = GDALGetRasterBand(ds, 1);
  const GDALDataType t = GDALGetRasterDataType(band);
  info->dataType = GDALGetDataTypeName(t);
  info->isInteger = !GDALDataTypeIsFloating(t) && !GDALDataTypeIsComplex(t);
  info->isSigned = GDALDataTypeIsSigned(t) != 0;
  int has = 0;
  const double nd = GDALGetRasterNoDataValue(band, &has);
  info->hasNodata = has != 0;
  info->nodata = nd;
  int hasScale = 0, hasOffset = 0;
  const double s = GDALGetRasterScale(band, &hasScale), o = GDALGetRasterOffset(band, &hasOffset);
  info->scale = hasScale ? s : 1.0;
  info->offset = hasOffset ? o : 0.0;
  const char* u = GDALGetRasterUnitType(band);
  info->unit = u ? u : "";
  return true;
}

bool info(const char* path, GdalRasterInfo* out, std::string* error) {
  try {
    init();
    Dataset ds(GDALOpenEx(path, GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
    if (!ds) return fail(error, "GDAL cannot open it as a raster");
    if (!describe(ds.get(), out)) return fail(error, "the raster has no bands");
    return true;
  } catch (const std::exception& e) {
    return fail(error, e.what());
  }
}

bool read(const char* path, int maxSize, GdalRaster* out, std::string* error) {
  try {
    init();
    Dataset ds(GDALOpenEx(path, GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
    if (!ds) return fail(error, "GDAL cannot open it as a raster");
    if (!describe(ds.get(), &out->info)) return fail(error, "the raster has no bands");
    const int w = out->info.width, h = out->info.height;
    if (w < 1 || h < 1 || w > maxSize || h > maxSize) {
      *error = "raster is " + std::to_string(w) + "x" + std::to_string(h);
      return false;
    }
    // Doubles first: a 32-bit integer band, its nodata value and its scale keep their precision until the end.
    std::vector<double> raw(std::size_t(w) * std::size_t(h));
    GDALRasterBandH band = GDALGetRasterBand(ds.get(), 1);
    if (GDALRasterIO(band, GF_Read, 0, 0, w, h, raw.data(), w, h, GDT_Float64, 0, 0) != CE_None)
      return fail(error, "cannot decode the raster");
    const GdalRasterInfo& i = out->info;
    out->samples.resize(raw.size());
    for (std::size_t k = 0; k < raw.size(); ++k) {
      const double v = raw[k];
      const bool missing = !std::isfinite(v) || (i.hasNodata && (v == i.nodata || (std::isnan(i.nodata) && std::isnan(v))));
      out->samples[k] = missing ? NAN : float(v * i.scale + i.offset);
    }
    return true;
  } catch (const std::exception& e) {
    return fail(error, e.what());
  }
}

bool buildVrt(const char* vrt, const char* const* inputs, int n, GdalProgress progress, void* user, std::string* error) {
  try {
    init();
    Options args;
    args.add("-resolution").add("highest");
    GDALBuildVRTOptions* opts = GDALBuildVRTOptionsNew(args.get(), nullptr);
    if (!opts) return fail(error, "bad VRT options");
    ProgressThunk thunk{progress, user};
    if (progress) GDALBuildVRTOptionsSetProgress(opts, progressThunk, &thunk);
    int usageError = 0;
    Dataset ds(GDALBuildVRT(vrt, n, nullptr, inputs, opts, &usageError));
    GDALBuildVRTOptionsFree(opts);
    if (!ds) return fail(error, "cannot build the VRT mosaic");
    if (!closeWritten(ds)) return fail(error, "cannot write the VRT mosaic");
    return true;
  } catch (const std::exception& e) {
    return fail(error, e.what());
  }
}

bool translateToGeoTiff(const char* source, const char* path, int threads, GdalProgress progress, void* user,
                        std::string* error) {
  try {
    init();
    Dataset src(GDALOpenEx(source, GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
    if (!src) return fail(error, "GDAL cannot open the mosaic");
    Options args;
    args.add("-of").add("GTiff").add("-ot").add("Float32");
    for (const char* co : {"COMPRESS=DEFLATE", "PREDICTOR=3", "TILED=YES", "BIGTIFF=IF_SAFER"}) args.add("-co").add(co);
    args.add("-co").add("NUM_THREADS=" + std::to_string(threads > 0 ? threads : 1));
    GDALTranslateOptions* opts = GDALTranslateOptionsNew(args.get(), nullptr);
    if (!opts) return fail(error, "bad translate options");
    ProgressThunk thunk{progress, user};
    if (progress) GDALTranslateOptionsSetProgress(opts, progressThunk, &thunk);
    int usageError = 0;
    Dataset out(GDALTranslate(path, src.get(), opts, &usageError));
    GDALTranslateOptionsFree(opts);
    if (!out) return fail(error, "cannot write the GeoTIFF");
    if (!closeWritten(out)) return fail(error, "cannot finish the GeoTIFF");
    return true;
  } catch (const std::exception& e) {
    return fail(error, e.what());
  }
}

const orogen::io::GdalModuleApi kApi = {orogen::io::kGdalModuleVersion, crs, writeGeoTiff, info, read, buildVrt,
                                        translateToGeoTiff};

}  // namespace

extern "C" __attribute__((visibility("default"))) const orogen::io::GdalModuleApi* orogen_gdal_module() {
  return &kApi;
}
