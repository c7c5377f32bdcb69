// pipeline::object_history: the rows of a scored map (keyframes of the matched estimate,
// 0 when missed) and the degraded rule (final 3D IoU more than 0.05 below the best).
#include <gtest/gtest.h>

#include "activemap/pipeline/object_history.hpp"

namespace {
using activemap::pipeline::ObjectHistoryRow;

ObjectHistoryRow row(int view, const std::string& object, double iou3d, int keyframes = 1) {
  ObjectHistoryRow r;
  r.view = view;
  r.step = view < 4 ? 0 : view - 3;
  r.object = object;
  r.class_name = "box";
  r.iou3d = iou3d;
  r.iou2d = iou3d;
  r.keyframes = keyframes;
  return r;
}
}  // namespace

TEST(ObjectHistory, RowsTakeTheMatchedEstimatesObservationsAndZeroForAMissedObject) {
  activemap::slam::ObjectMap map;
  activemap::slam::MapObject a;
  a.id = 3;
  a.class_name = "cup";
  a.observations = 7;
  activemap::slam::MapObject b;
  b.id = 5;
  b.class_name = "cup";
  b.observations = 2;
  map.objects = {a, b};
  activemap::slam::eval::SceneObjectMetrics m;
  activemap::slam::eval::ObjectMetricRow hit;
  hit.name = "cup_left";
  hit.class_name = "cup";
  hit.matched = true;
  hit.estimated_name = "cup_5";
  hit.iou3d = 0.8;
  hit.iou2d = 0.9;
  activemap::slam::eval::ObjectMetricRow miss;
  miss.name = "book";
  miss.class_name = "book";
  m.rows = {hit, miss};
  const auto rows = activemap::pipeline::object_history_rows(2, 6, m, map);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].object, "cup_left");
  EXPECT_EQ(rows[0].keyframes, 2);  // cup_5's, not cup_3's
  EXPECT_EQ(rows[0].step, 2);
  EXPECT_EQ(rows[0].view, 6);
  EXPECT_DOUBLE_EQ(rows[0].iou3d, 0.8);
  EXPECT_DOUBLE_EQ(rows[0].iou2d, 0.9);
  EXPECT_EQ(rows[1].object, "book");
  EXPECT_EQ(rows[1].keyframes, 0);
  EXPECT_EQ(rows[1].iou3d, 0.0);
  EXPECT_EQ(activemap::pipeline::object_history_csv(rows),
            "step,view,object,class,keyframes,iou3d,iou2d\n2,6,cup_left,cup,2,0.8000,0.9000\n"
            "2,6,book,book,0,0.0000,0.0000\n");
}

TEST(ObjectHistory, AnObjectIsDegradedWhenItsFinalIoUIsMoreThanTheMarginBelowItsBest) {
  const std::vector<ObjectHistoryRow> rows = {
      row(0, "a", 0.50), row(0, "b", 0.90), row(0, "c", 0.00), row(0, "d", 0.70),
      row(1, "a", 0.90), row(1, "b", 0.86), row(1, "c", 0.60), row(1, "d", 0.80),
      row(2, "a", 0.80), row(2, "b", 0.86), row(2, "c", 0.00), row(2, "d", 0.76),
  };
  // a: best 0.90 (view 1), final 0.80: 0.10 below -> degraded. b: 0.04 below -> not.
  // c: found then lost (0.60 -> 0) -> degraded. d: 0.80 -> 0.76, within the margin.
  const auto trends = activemap::pipeline::object_trends(rows);
  ASSERT_EQ(trends.size(), 4u);
  EXPECT_EQ(trends[0].object, "a");
  EXPECT_DOUBLE_EQ(trends[0].best_iou3d, 0.90);
  EXPECT_EQ(trends[0].best_view, 1);
  EXPECT_DOUBLE_EQ(trends[0].final_iou3d, 0.80);
  EXPECT_TRUE(trends[0].degraded);
  EXPECT_FALSE(trends[1].degraded);
  EXPECT_TRUE(trends[2].degraded);
  EXPECT_FALSE(trends[3].degraded);
  const auto degraded = activemap::pipeline::degraded_objects(rows);
  ASSERT_EQ(degraded.size(), 2u);
  EXPECT_EQ(degraded[0].object, "a");
  EXPECT_EQ(degraded[1].object, "c");
  // A wider margin forgives a; a margin of 0 catches b and d as well.
  EXPECT_EQ(activemap::pipeline::degraded_objects(rows, 0.2).size(), 1u);
  EXPECT_EQ(activemap::pipeline::degraded_objects(rows, 0.0).size(), 4u);
  EXPECT_TRUE(activemap::pipeline::degraded_objects({}).empty());
}
