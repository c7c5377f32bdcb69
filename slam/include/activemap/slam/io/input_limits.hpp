#pragma once
// Limits on what a user's file may ask for (docs/formats.md "Limits"). Every count read
// from a file is checked against these and against the file's size before anything is
// allocated; a file over a limit is refused with a message naming the file, the field and
// the limit.
#include <cstddef>
#include <cstdint>

namespace activemap::slam::io {

constexpr uint64_t kMiB = 1024ull * 1024ull;

// Largest file sizes per kind (bytes).
constexpr uint64_t kMaxTextFileBytes = 64 * kMiB;      // map.json, scene YAML, detections, TUM lists, URDF, shapes
constexpr uint64_t kMaxImageFileBytes = 64 * kMiB;     // one PNG / JPEG frame
constexpr uint64_t kMaxPointCloudFileBytes = 1024 * kMiB;  // one PCD
constexpr uint64_t kMaxModelFileBytes = 512 * kMiB;    // one glTF / GLB / OBJ / STL with its buffers

// Counts.
constexpr size_t kMaxMapObjects = 10'000;       // objects in one map.json
constexpr size_t kMaxSceneObjects = 1'000;      // objects in one scene file
constexpr size_t kMaxSequenceFrames = 1'000'000;  // lines of one TUM list / frames of one bag
constexpr size_t kMaxDetectionsPerFile = 10'000;  // detections in one detection file
constexpr size_t kMaxWarningsPerFile = 100;     // warnings kept per file (the rest are counted)
constexpr size_t kMaxModelVertices = 20'000'000;  // vertices of one glTF model, all primitives
constexpr size_t kMaxModelPrimitives = 100'000;   // primitives (mesh instances) of one glTF model
constexpr int kMaxImageSide = 16'384;           // px, either side of an image

// Ranges of geometry read from files (metres): anything beyond is not a desk scene.
constexpr double kMaxWorldCoordinate_m = 100.0;  // |x|, |y|, |z| of positions and centres
constexpr double kMaxObjectSize_m = 10.0;        // extents of an object
constexpr double kMaxDeskSize_m = 100.0;         // extents of the desk

}  // namespace activemap::slam::io
