#pragma once
// The viewer's frames: the first pass reads the source, poses every frame (the tracker's
// time is "track") and maps the pose source's keyframes (detections + MapBuilder: "map"),
// keeping the frames and their poses in memory; when a finite source ends, the frames loop
// from the cache with the poses they had and the map as built (nothing tracked or mapped
// again). A source without a known length (a live camera) or longer than the cache is
// not kept nor looped: its last frame is held when it ends. With a map given, nothing is
// mapped.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "activemap/hw/detection_source.hpp"
#include "activemap/hw/frame_source.hpp"
#include "activemap/pipeline/map_builder.hpp"
#include "activemap/pipeline/pose_source.hpp"
#include "activemap/slam/map/object_map.hpp"

namespace activemap::app::view {

struct ViewFrame {
  slam::RgbdFrame frame;
  std::optional<slam::Isometry3> T_world_camera;  // nullopt: no usable pose
  std::string pose_state;                          // the pose source's state for the frame
  double camera_ms = 0.0;                         // reading the frame (a simulator renders it)
  double track_ms = 0.0, map_ms = 0.0;             // 0 for a cached frame
  bool cached = false;
  bool mapped = false;  // the frame went into the map
  int loop = 1;         // pass over the source
  size_t position = 0;  // frame of the pass, 0-based
};

class ViewFrames {
 public:
  // builder: maps the keyframes (may be null: then `map` is the map, never changed).
  ViewFrames(hw::FrameSource& source, pipeline::PoseSource& poses, hw::DetectionSource* detections,
             pipeline::MapBuilder* builder, slam::ObjectMap map, size_t cache_limit);

  // The next frame; false when the source has ended and there is nothing to loop over (the
  // caller holds the last frame).
  bool next(ViewFrame* out);

  // The whole first pass now (`view --prepare`): reads, poses and maps every frame of the
  // source and keeps them, calling `progress` after each; the next() calls then loop from
  // memory (loop 2 on). False, with nothing read, when the source cannot be kept (no known
  // length, or longer than the cache).
  using Progress = std::function<void(const ViewFrame&)>;
  bool prepare(const Progress& progress);

  const slam::ObjectMap& map() const { return map_; }
  int map_revision() const { return map_revision_; }  // changes whenever the map does
  std::optional<size_t> size() const { return source_.size(); }
  bool looping() const { return looping_; }
  int bad_frames() const { return bad_frames_; }

 private:
  hw::FrameSource& source_;
  pipeline::PoseSource& poses_;
  hw::DetectionSource* detections_;
  pipeline::MapBuilder* builder_;
  bool read_source(ViewFrame* out);  // the first pass's next frame; false at the source's end

  slam::ObjectMap map_;
  int map_revision_ = 0;
  size_t cache_limit_;
  std::vector<ViewFrame> cache_;
  bool cache_full_ = false, looping_ = false, ended_ = false;
  size_t cursor_ = 0, position_ = 0;
  int loop_ = 1, bad_frames_ = 0;
};

}  // namespace activemap::app::view
