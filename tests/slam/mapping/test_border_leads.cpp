// Border leads (slam/mapping/border_leads.hpp): sightings join a lead of their class
// within the merge radius, and a lead is open until a map object's footprint holds it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "activemap/slam/mapping/border_leads.hpp"

using namespace activemap::slam;

namespace {
std::vector<Eigen::Vector3d> cube_points(const Eigen::Vector3d& centre, double half) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 8; ++i)
    pts.push_back(centre + half * Eigen::Vector3d((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1));
  return pts;
}

MapObject box_at(const Eigen::Vector2d& xy, const Eigen::Vector2d& half, double yaw) {
  MapObject o;
  o.id = 1;
  o.class_name = "box";
  o.centre = {xy.x(), xy.y(), 0.05};
  o.rpy = {0.0, 0.0, yaw};
  o.half_extents = {half.x(), half.y(), 0.05};
  return o;
}
}  // namespace

TEST(BorderLeads, SightingsOfAClassWithinTheRadiusJoinOneLead) {
  BorderLeads leads(0.10);
  leads.add("box", cube_points({0.50, 0.20, 0.05}, 0.02));
  leads.add("box", cube_points({0.54, 0.20, 0.05}, 0.03));  // 4 cm away: joins
  leads.add("cup", cube_points({0.52, 0.20, 0.05}, 0.02));  // another class: its own lead
  leads.add("box", cube_points({0.70, 0.20, 0.05}, 0.02));  // 16-20 cm away: its own lead
  ASSERT_EQ(leads.all().size(), 3u);
  const BorderLead& a = leads.all()[0];
  EXPECT_EQ(a.class_name, "box");
  EXPECT_EQ(a.sightings, 2);
  EXPECT_TRUE(a.centre.isApprox(Eigen::Vector3d(0.52, 0.20, 0.05), 1e-12));
  EXPECT_TRUE(a.min.isApprox(Eigen::Vector3d(0.48, 0.17, 0.02), 1e-12));  // the union of the two boxes
  EXPECT_TRUE(a.max.isApprox(Eigen::Vector3d(0.57, 0.23, 0.08), 1e-12));
  EXPECT_EQ(leads.all()[1].class_name, "cup");
  EXPECT_NE(leads.all()[0].id, leads.all()[2].id);
}

TEST(BorderLeads, EmptyOrNonFinitePointsAreIgnored) {
  BorderLeads leads;
  leads.add("box", {});
  auto pts = cube_points({0.5, 0.0, 0.05}, 0.02);
  pts[3].x() = std::numeric_limits<double>::quiet_NaN();
  leads.add("box", pts);
  EXPECT_TRUE(leads.all().empty());
  EXPECT_TRUE(leads.open(ObjectMap{}).empty());
}

TEST(BorderLeads, AnObjectWhoseFootprintHoldsTheLeadExplainsIt) {
  BorderLeads leads;
  leads.add("box", cube_points({0.50, 0.20, 0.05}, 0.02));
  ObjectMap map;
  EXPECT_EQ(leads.open(map).size(), 1u);
  map.objects.push_back(box_at({0.50, 0.32}, {0.05, 0.05}, 0.0));  // 12 cm off, 5 cm half width: 7 cm out
  EXPECT_EQ(leads.open(map).size(), 1u);
  map.objects.push_back(box_at({0.50, 0.25}, {0.05, 0.03}, 0.0));  // 5 cm off, 3 cm half + 3 cm margin
  EXPECT_TRUE(leads.open(map).empty());
}

TEST(BorderLeads, TheFootprintTurnsWithTheObjectsYaw) {
  // A 20 x 4 cm box at the origin: (0.08, 0) is inside it along its length; turned by
  // 90 deg the same point is 6 cm beyond its 2 cm half width.
  const Eigen::Vector3d p(0.08, 0.0, 0.0);
  EXPECT_TRUE(footprint_holds(box_at({0.0, 0.0}, {0.10, 0.02}, 0.0), p, 0.0));
  EXPECT_FALSE(footprint_holds(box_at({0.0, 0.0}, {0.10, 0.02}, M_PI / 2), p, 0.0));
  EXPECT_TRUE(footprint_holds(box_at({0.0, 0.0}, {0.10, 0.02}, M_PI / 2), p, 0.061));
  // 45 deg: the point (0.05, 0.05) lies on the box's long axis, 7.07 cm out.
  EXPECT_TRUE(footprint_holds(box_at({0.0, 0.0}, {0.10, 0.02}, M_PI / 4), {0.05, 0.05, 0.0}, 0.0));
  EXPECT_FALSE(footprint_holds(box_at({0.0, 0.0}, {0.10, 0.02}, -M_PI / 4), {0.05, 0.05, 0.0}, 0.0));
}
