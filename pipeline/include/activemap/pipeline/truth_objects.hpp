#pragma once
// The true objects of a recording (`activemap map --truth FILE`, docs/formats.md "Truth
// objects"): a small YAML file, written by hand or measured, of every object's class,
// shape (cuboid | cylinder), centre (m), yaw (deg or rad) and full size, in the frame of
// the recording's ground-truth trajectory (a TUM folder's groundtruth.txt).
//
//   objects:
//     - name: keyboard            # optional (default: <class>_<index>), unique
//       class: keyboard           # the detector's class name (matching is within a class)
//       shape: cuboid
//       centre: [x, y, z]         # the solid's centre, m
//       yaw_deg: 12.5             # or yaw_rad; cuboids only (a cylinder has none)
//       size: [sx, sy, sz]        # full extents along the object's x, y, z, m
//     - class: cup
//       shape: cylinder
//       centre: [x, y, z]
//       size: [d, h]              # diameter and height, m (or [d, d, h] as in scene files)
//
// The solids stand upright in that frame (roll = pitch = 0; a cylinder's axis is its z).
#include <filesystem>
#include <vector>

#include "activemap/slam/eval/object_solid.hpp"
#include "activemap/slam/status.hpp"

namespace activemap::pipeline {

struct TruthObjects {
  std::filesystem::path file;
  std::vector<slam::eval::ObjectSolid> solids;  // in the order of the file
};

// Reads and checks a truth file. Bad input (with the file, the line and the object: "f.yaml:7:
// objects[1] (mug): size: ...") when it cannot be read, is not YAML, has an unknown key, a
// missing field, an unknown shape, a size that is not positive, a non-finite number, or
// duplicate names.
Result<TruthObjects> read_truth_objects(const std::filesystem::path& file);

// The same from YAML text (`file` names it in messages).
Result<TruthObjects> parse_truth_objects(const std::string& yaml_text,
                                         const std::filesystem::path& file);

}  // namespace activemap::pipeline
