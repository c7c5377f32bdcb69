#pragma once
// The object inside a detection box without a mask (a real detector's boxes, FastestDet):
// the box's depth samples split into depth-connected regions (4-neighbours on the sample
// grid whose depths differ by less than max(jump_m, jump_rel * z)); the object is the
// region that fills the box best — the largest IoU of the region's pixel rectangle with
// the box, times the square root of its share of the samples — so a neighbour that
// reaches into the box from one side, or the desk between two objects, is left out.
// Beyond SPEC 2.2 (the paper segments by the box and a box-plot depth rule only).
#include <cstdint>
#include <vector>

namespace activemap::slam {

struct BoxSample {
  int u = 0, v = 0;  // pixel
  double z = 0.0;    // depth, m
};

struct BoxSegmentationOptions {
  double jump_m = 0.012;    // neighbouring samples closer than this in depth join ...
  double jump_rel = 0.02;   // ... or than this fraction of their depth
  int min_region = 8;       // smaller regions are never chosen
};

// The chosen region's samples: keep[i] = 1 for sample i of `samples`, which lie on a grid
// of spacing `stride` px starting at (u0, v0). Box corners in pixels (inclusive). All kept
// when no region has min_region samples.
std::vector<char> segment_box(const std::vector<BoxSample>& samples, int u0, int v0, int u1, int v1, int stride,
                              const BoxSegmentationOptions& options = {});

}  // namespace activemap::slam
