#include "core/slam/slam_options.h"

#include <gtest/gtest.h>

#include "core/common/assets.h"
#include "core/common/error.h"

namespace roomslam {
namespace {

std::string ErrorOf(const std::string& json) {
  try {
    SlamOptions::FromJson(json, "c.json");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(SlamOptions, TheBundledDefaultsAreTheCodeDefaults) {
  const SlamOptions bundled =
      SlamOptions::FromJson(std::string(BundledAsset("config/default.json")), "default.json");
  EXPECT_EQ(bundled.ToJson(), SlamOptions().ToJson());
  EXPECT_EQ(std::string(BundledAsset("config/default.json")), SlamOptions().ToJson());
}

TEST(SlamOptions, OmittedKeysKeepTheirDefaults) {
  const SlamOptions o = SlamOptions::FromJson(R"({"walls": {"rows_sampled": 12}})", "c.json");
  EXPECT_EQ(o.walls.rows_sampled, 12);
  EXPECT_DOUBLE_EQ(o.walls.min_line_length_m, WallDetectorOptions{}.min_line_length_m);
}

TEST(SlamOptions, MistakesNameTheKey) {
  EXPECT_NE(ErrorOf(R"({"walls": {"rows_sampeld": 12}})").find("key 'walls.rows_sampeld': unknown key"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"wals": {}})").find("key 'wals': unknown section"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"association": {"wall_rho_m": -1}})").find("key 'association.wall_rho_m': must lie in"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"backend": {"background": 1}})").find("key 'backend.background': expected true or false"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"detector": {"type": "magic"}})").find("'magic' is not one of file, yolo, none"),
            std::string::npos);
  EXPECT_NE(ErrorOf(R"({"detector": {"type": "yolo"}})").find("detector.model"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"cloud": {"min_depth_m": 6}})").find("cloud.min_depth_m"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"walls": {"rows_sampled": 2.5}})").find("an integer"), std::string::npos);
  EXPECT_NE(ErrorOf(R"({"objects": {"footprints": "bed:2x1.4,sofa 2x0.9"}})")
                .find("key 'objects.footprints': 'sofa 2x0.9': no ':'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("[1, 2]").find("expected a JSON object"), std::string::npos);
}

}  // namespace
}  // namespace roomslam
