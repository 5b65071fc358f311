// GeoTIFF export and DEM import through the GDAL module (io/gdal_plugin.hpp, docs/gis.md).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "io/export.hpp"
#include "io/gdal_plugin.hpp"
#include "io/image_import.hpp"
#include "io_test_util.hpp"

namespace orogen::io {
namespace {
namespace fs = std::filesystem;

struct Gdal : test::TempDirTest {};

Heightmap ramp(int w, int h, WorldExtent e) {
  Heightmap m(w, h, e);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) m.at(x, y) = 0.1f + 0.01f * float(x) + 0.003f * float(y * y % 17);
  return m;
}

TEST_F(Gdal, GeoTiffRoundTripsMetresExactly) {
  WorldExtent e;
  e.sizeMetres = 640.0;
  e.maxHeightMetres = 1500.0;
  const Heightmap map = ramp(65, 33, e);
  HeightExportOptions opt;
  opt.geo = GeoTiffOptions{};
  opt.geo->crs = "EPSG:32633";
  opt.geo->originX = 500000.0;
  opt.geo->originY = 4600000.0;
  opt.geo->nodata = -9999.0;
  const fs::path path = dir / "a.tif";
  ASSERT_TRUE(exportHeightmap(map, path, opt));
  auto info = gdalInfo(path);
  ASSERT_TRUE(info) << info.error().describe();
  EXPECT_EQ(info->dataType, "Float32");
  EXPECT_TRUE(info->hasNodata);
  EXPECT_EQ(info->nodata, -9999.0);
  EXPECT_EQ(info->crsName, "WGS 84 / UTM zone 33N");
  const std::array<double, 6> gt{500000.0 - 5.0, 10.0, 0.0, 4600000.0 + 5.0, 0.0, -10.0};
  EXPECT_EQ(info->geoTransform, gt);
  auto back = importHeightmap({path.string()});
  ASSERT_TRUE(back) << back.error().describe();
  EXPECT_EQ(back->extent().maxHeightMetres, 1.0);  // metres
  EXPECT_DOUBLE_EQ(back->extent().sizeMetres, 640.0);
  ASSERT_EQ(back->width(), 65);
  ASSERT_EQ(back->height(), 33);
  for (int y = 0; y < 33; ++y)
    for (int x = 0; x < 65; ++x) ASSERT_EQ(back->at(x, y), float(double(map.at(x, y)) * 1500.0)) << x << "," << y;
}

// A tile (a window of a larger world) lands where the world's samples are: tiles that share their edge samples
// overlap by exactly one pixel.
TEST_F(Gdal, WindowsShareTheirEdgePixel) {
  WorldExtent e;
  e.sizeMetres = 1280.0;  // 129 samples: 10 m
  e.worldWidth = 129;
  e.worldHeight = 129;
  GeoTiffOptions geo;
  geo.originX = 1000.0;
  geo.originY = 2000.0;
  e.originX = 64;
  e.originY = 32;
  const Heightmap tile(65, 33, e);
  const auto gt = geoTransformOf(tile, geo);
  EXPECT_DOUBLE_EQ(gt[0], 1000.0 + 63.5 * 10.0);
  EXPECT_DOUBLE_EQ(gt[3], 2000.0 - 31.5 * 10.0);
  EXPECT_DOUBLE_EQ(gt[1], 10.0);
  EXPECT_DOUBLE_EQ(gt[5], -10.0);
  e.originX = 0;
  const Heightmap left(65, 33, e);
  const auto gl = geoTransformOf(left, geo);
  EXPECT_DOUBLE_EQ(gl[0] + 64.0 * gl[1], gt[0]);  // left's last column is the tile's first
}

TEST_F(Gdal, NodataBecomesTheLowestHeight) {
  std::vector<float> s(16 * 8);
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = 100.0f + float(i);
  s[3] = -9999.0f;
  s[40] = NAN;
  GdalWriteSpec spec;
  spec.width = 16;
  spec.height = 8;
  spec.samples = s.data();
  spec.geoTransform = {0, 30, 0, 0, 0, -30};
  spec.hasNodata = true;
  spec.nodata = -9999.0;
  const fs::path path = dir / "dem.tif";
  ASSERT_TRUE(gdalWriteGeoTiff(path, spec));
  auto back = importHeightmap({path.string()});
  ASSERT_TRUE(back) << back.error().describe();
  EXPECT_EQ(back->at(3, 0), 100.0f);   // the lowest valid sample (index 0)
  EXPECT_EQ(back->at(8, 2), 100.0f);   // NaN
  EXPECT_EQ(back->at(4, 0), 104.0f);
  EXPECT_DOUBLE_EQ(back->extent().sizeMetres, 30.0 * 15.0);
}

TEST_F(Gdal, CrsIsValidated) {
  auto utm = gdalParseCrs("EPSG:32633");
  ASSERT_TRUE(utm) << utm.error().describe();
  EXPECT_FALSE(utm->geographic);
  EXPECT_EQ(utm->linearUnitMetres, 1.0);
  auto wgs = gdalParseCrs("EPSG:4326");
  ASSERT_TRUE(wgs);
  EXPECT_TRUE(wgs->geographic);
  auto bad = gdalParseCrs("EPSG:999999");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().kind(), Error::Kind::Usage);
  EXPECT_EQ(bad.error().describe().find('\n'), std::string::npos);
}

TEST_F(Gdal, GeoTiffRefusesIntegerBitsAndFlips) {
  const Heightmap map(9, 9, {});
  HeightExportOptions opt;
  opt.geo = GeoTiffOptions{};
  opt.bits = 16;
  auto r = exportHeightmap(map, dir / "a.tif", opt);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().kind(), Error::Kind::Usage);
  opt.bits = 0;
  opt.flipY = true;
  EXPECT_FALSE(exportHeightmap(map, dir / "a.tif", opt));
  EXPECT_FALSE(fs::exists(dir / "a.tif"));
}

}  // namespace
}  // namespace orogen::io
