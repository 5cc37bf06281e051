#include "core/common/object_class.h"

#include <gtest/gtest.h>

namespace roomslam {
namespace {

TEST(ObjectClass, SpellingsOfOneClassShareAKey) {
  EXPECT_EQ(ObjectClassKey("dining table"), ObjectClassKey("diningtable"));
  EXPECT_EQ(ObjectClassKey("dining_table"), ObjectClassKey("Dining Table"));
  EXPECT_EQ(ObjectClassKey("tv"), ObjectClassKey("tvmonitor"));
  EXPECT_EQ(ObjectClassKey("pottedplane"), ObjectClassKey("potted plant"));  // the paper's typo
  EXPECT_NE(ObjectClassKey("chair"), ObjectClassKey("sofa"));
}

TEST(ObjectClass, KnowsCocoNamesAndRejectsOthers) {
  for (const char* name : {"chair", "dining table", "tvmonitor", "cellphone", "teddy bear", "sofa",
                           "couch", "refrigerator", "sports ball"}) {
    EXPECT_TRUE(IsKnownObjectClass(name)) << name;
  }
  EXPECT_FALSE(IsKnownObjectClass("wall"));
  EXPECT_FALSE(IsKnownObjectClass(""));
}

TEST(ObjectClass, ColourIsStablePerClass) {
  const Rgb a = ObjectClassColor("chair"), b = ObjectClassColor("Chair");
  EXPECT_EQ(a.r, b.r);
  EXPECT_EQ(a.g, b.g);
  EXPECT_EQ(a.b, b.b);
  const Rgb c = ObjectClassColor("refrigerator");
  EXPECT_TRUE(a.r != c.r || a.g != c.g || a.b != c.b);
}

}  // namespace
}  // namespace roomslam
