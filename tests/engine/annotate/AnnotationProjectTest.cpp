// The annotation project file: round trip, edits that apply from their first frame on,
// relative sources, and errors naming the file and field.

#include "hf/annotate/AnnotationProject.h"

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "hf/core/Error.h"

namespace hf::annotate {
namespace {

WorldBox box(int id, float x) { return WorldBox{id, 2, "", poseFromTum(x, 0.0f, 0.0f, 0, 0, 0, 1), {0.5f, 0.5f, 0.9f}}; }

TEST(AnnotationProject, EditsApplyFromTheirFirstFrameOn) {
  AnnotationProject p;
  p.setBox(0, box(1, 0.0f));
  p.setBox(10, box(2, 1.0f));
  p.setBox(20, box(1, 0.5f));  // box 1 moved at frame 20
  p.removeBox(30, 2);
  EXPECT_EQ(p.boxesAt(0).size(), 1u);
  EXPECT_EQ(p.boxesAt(9).size(), 1u);
  ASSERT_EQ(p.boxesAt(10).size(), 2u);
  EXPECT_FLOAT_EQ(p.boxesAt(19)[0].worldFromObject.translation().x(), 0.0f);
  EXPECT_FLOAT_EQ(p.boxesAt(20)[0].worldFromObject.translation().x(), 0.5f);
  ASSERT_EQ(p.boxesAt(30).size(), 1u);
  EXPECT_EQ(p.boxesAt(30)[0].id, 1);
}

// A box dragged at one frame leaves one edit there, not one per move; edits at other
// frames and of other boxes stay.
TEST(AnnotationProject, AnEditOfTheSameBoxAtTheSameFrameReplacesTheEarlierOne) {
  AnnotationProject p;
  p.setBox(0, box(1, 0.0f));
  p.setBox(0, box(2, 1.0f));
  p.setBox(5, box(1, 0.1f));
  p.setBox(5, box(1, 0.2f));
  p.setBox(5, box(1, 0.3f));
  ASSERT_EQ(p.edits.size(), 3u);
  EXPECT_FLOAT_EQ(p.boxesAt(5)[0].worldFromObject.translation().x(), 0.3f);
  EXPECT_FLOAT_EQ(p.boxesAt(4)[0].worldFromObject.translation().x(), 0.0f);
  p.removeBox(5, 1);  // the move at frame 5 is undone by the removal there
  ASSERT_EQ(p.edits.size(), 3u);
  EXPECT_EQ(p.edits.back().kind, BoxEdit::Kind::Remove);
  ASSERT_EQ(p.boxesAt(5).size(), 1u);
  EXPECT_EQ(p.boxesAt(5)[0].id, 2);
  EXPECT_EQ(p.boxesAt(4).size(), 2u);
}

TEST(AnnotationProject, NextFreeIdIsAboveEveryIdAnEditNames) {
  AnnotationProject p;
  EXPECT_EQ(p.nextFreeId(), 1);
  p.setBox(0, box(3, 0.0f));
  p.removeBox(4, 7);
  EXPECT_EQ(p.nextFreeId(), 8);
}

TEST(AnnotationProject, WriteThenReadGivesTheSameProject) {
  const auto folder = hf::test::freshTempDir("project");
  AnnotationProject p;
  p.source = "/data/tum/seq";
  Intrinsics k;
  k.width = 320;
  k.height = 240;
  p.intrinsics = k;
  p.volume.size = 3.0f;
  p.volume.voxels = 512;
  p.volume.pose = poseFromTum(-1.5f, -1.5f, 0.0f, 0, 0, 0, 1);
  p.useGroundTruthPoses = true;
  p.mask.depthTolerance = 0.03f;
  p.mask.minVisibleFraction = 0.25f;
  p.mask.labelLivePoints = false;  // both default to true
  p.mask.fillGaps = false;
  p.mask.gapNeighbours = 6;  // default 3
  p.mask.liveSupport = false;  // default true
  p.tracking.photometricWeight = 0.0f;  // default 0.01
  p.every = 3;
  p.setBox(0, box(1, 0.0f));
  p.removeBox(7, 1);
  writeProjectFile(folder / "p.json", p);
  const AnnotationProject q = readProjectFile(folder / "p.json");
  EXPECT_EQ(q.source, p.source);
  ASSERT_TRUE(q.intrinsics.has_value());
  EXPECT_EQ(*q.intrinsics, k);
  EXPECT_EQ(q.volume.size, 3.0f);
  EXPECT_EQ(q.volume.voxels, 512);
  ASSERT_TRUE(q.volume.pose.has_value());
  EXPECT_TRUE(q.volume.pose->isApprox(*p.volume.pose));
  EXPECT_TRUE(q.useGroundTruthPoses);
  EXPECT_EQ(q.mask.depthTolerance, 0.03f);
  EXPECT_EQ(q.mask.minVisibleFraction, 0.25f);
  EXPECT_FALSE(q.mask.labelLivePoints);
  EXPECT_FALSE(q.mask.fillGaps);
  EXPECT_EQ(q.mask.gapNeighbours, 6);
  EXPECT_FALSE(q.mask.liveSupport);
  EXPECT_EQ(q.tracking.photometricWeight, 0.0f);
  EXPECT_EQ(q.every, 3);
  ASSERT_EQ(q.edits.size(), 2u);
  EXPECT_EQ(q.edits[1].kind, BoxEdit::Kind::Remove);
  EXPECT_EQ(q.edits[1].firstFrame, 7);
  EXPECT_EQ(q.boxesAt(6).size(), 1u);
  EXPECT_TRUE(q.boxesAt(7).empty());
}

TEST(AnnotationProject, RelativeSourceIsResolvedAgainstTheProjectFolder) {
  const auto folder = hf::test::freshTempDir("relative");
  AnnotationProject p;
  p.source = "tum/seq";
  writeProjectFile(folder / "p.json", p);
  EXPECT_EQ(readProjectFile(folder / "p.json").source, (folder / "tum/seq").lexically_normal().string());
}

TEST(AnnotationProject, BadInputNamesTheFileAndTheField) {
  const auto errorOf = [](const std::string& text) -> std::string {
    try {
      parseProjectJson(text, "p.json");
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(errorOf(R"({"version":1,"source":"x"})"), "");
  EXPECT_NE(errorOf(R"({"version":1,"source":"x","colour":1})").find("colour"), std::string::npos);
  EXPECT_NE(errorOf(R"({"version":2,"source":"x"})").find("version"), std::string::npos);
  EXPECT_NE(errorOf(R"({"version":1,"source":"x","poses":"guessed"})").find("poses"), std::string::npos);
  EXPECT_NE(errorOf(R"({"version":1,"source":"x","volume":{"voxels":3}})").find("voxels"), std::string::npos);
  EXPECT_NE(errorOf(R"({"version":1,"source":"x","mask":{"min_visible_fraction":2}})").find("min_visible_fraction"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"version":1,"source":"x","mask":{"gap_neighbours":9}})").find("gap_neighbours"), std::string::npos);
  EXPECT_NE(errorOf(R"({"version":1,"source":"x","mask":{"gap_neighbours":0}})").find("gap_neighbours"), std::string::npos);
  EXPECT_NE(errorOf(R"({"version":1,"source":"x","mask":{"live_support":1}})").find("live_support"), std::string::npos);
  EXPECT_NE(errorOf(R"({"version":1,"source":"x","tracking":{"photometric":-1}})").find("photometric"), std::string::npos);
  EXPECT_NE(errorOf(R"({"version":1,"source":"x","tracking":{"icp":1}})").find("icp"), std::string::npos);
  EXPECT_EQ(parseProjectJson(R"({"version":1,"source":"x"})", "p.json").tracking.photometricWeight, 0.01f);
  EXPECT_EQ(parseProjectJson(R"({"version":1,"source":"x","tracking":{"photometric":0.5}})", "p.json")
                .tracking.photometricWeight,
            0.5f);
  EXPECT_NE(errorOf(R"({"version":1,"source":"x","edits":[{"first_frame":0}]})").find("exactly one"), std::string::npos);
  const std::string badBox =
      errorOf(R"({"version":1,"source":"x","edits":[{"first_frame":0,"box":{"id":1,"class":0,"pose":[0,0,0,0,0,0,1],"size":[1,1,1]}}]})");
  EXPECT_NE(badBox.find("p.json"), std::string::npos) << badBox;
  EXPECT_NE(badBox.find("class"), std::string::npos) << badBox;
}

}  // namespace
}  // namespace hf::annotate
