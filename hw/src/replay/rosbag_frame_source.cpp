#include "activemap/hw/replay/rosbag_frame_source.hpp"

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "activemap/hw/replay/timestamp_association.hpp"
#include "activemap/slam/io/regular_file.hpp"
#include "ros_message_traits.hpp"
#include "rosbag_record_check.hpp"

namespace activemap::hw::replay {

namespace fs = std::filesystem;

// rosbag::MessageInstance refers to the Bag by pointer: the Bag lives here, on the heap, for
// as long as the source.
struct RosbagFrameSource::Bag {
  rosbag::Bag bag;
  std::vector<rosbag::MessageInstance> rgb,
      depth;  // every message of the two image topics, in bag order
};

RosbagFrameSource::RosbagFrameSource() = default;
RosbagFrameSource::RosbagFrameSource(RosbagFrameSource&&) noexcept = default;
RosbagFrameSource& RosbagFrameSource::operator=(RosbagFrameSource&&) noexcept = default;
RosbagFrameSource::~RosbagFrameSource() = default;

std::string topic_list_text(const std::vector<RosbagTopicInfo>& topics) {
  if (topics.empty()) return "none";
  std::string s;
  for (const auto& t : topics) {
    if (!s.empty()) s += ", ";
    s += t.topic + " (" + t.datatype + ", " + std::to_string(t.messages) + " messages)";
  }
  return s;
}

namespace {

// The image messages of one topic: their heads (header, size, encoding), stamps and the
// messages themselves. Throws what rosbag throws for a corrupt bag.
struct ImageTopic {
  std::vector<rosbag::MessageInstance> messages;
  std::vector<double> stamps;  // s
  std::vector<RosImageHead> heads;
  int stamps_from_bag_time = 0;
};

ImageTopic scan_images(const rosbag::Bag& bag, const std::string& topic) {
  ImageTopic out;
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  for (const rosbag::MessageInstance& m : view) {
    auto head = m.instantiate<RosImageHead>();
    if (!head)
      throw rosbag::BagException(topic + ": a message is not a sensor_msgs/Image (MD5 " +
                                 m.getMD5Sum() + ")");
    double t = head->header.stamp_s();
    if (t == 0.0) {  // no header stamp: the time the recorder received it
      t = m.getTime().toSec();
      ++out.stamps_from_bag_time;
    }
    out.messages.push_back(m);
    out.stamps.push_back(t);
    out.heads.push_back(*head);
  }
  return out;
}

std::string ms_text(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f ms", s * 1e3);
  return b;
}

}  // namespace

Result<RosbagFrameSource> RosbagFrameSource::open(const fs::path& file,
                                                  const RosbagReaderOptions& o) {
  const std::string where = file.string();
  auto bad = [&](const std::string& why) { return Status::bad_input(where + ": " + why); };
  std::error_code ec;
  if (!fs::exists(file, ec)) return bad("no such file");
  if (auto problem = slam::io::regular_file_problem(file, UINT64_MAX, "a bag")) return Status::bad_input(*problem);
  if (!(o.max_dt_s > 0.0)) return bad("the pairing tolerance must be positive");
  if (o.intrinsics && !(o.intrinsics->fx > 0.0 && o.intrinsics->fy > 0.0 &&
                        std::isfinite(o.intrinsics->cx) && std::isfinite(o.intrinsics->cy)))
    return bad("the given intrinsics need positive fx, fy and finite cx, cy");
  // rosbag allocates what a record claims: every record header is checked against the file
  // first.
  if (auto problem = rosbag_record_problem(file)) return bad("not a valid ROS 1 bag: " + *problem);
  RosbagFrameSource s;
  s.file_ = file;
  s.options_ = o;
  s.bag_ = std::make_unique<Bag>();
  try {
    s.bag_->bag.open(file.string(), rosbag::bagmode::Read);
  } catch (const std::exception& e) {
    return bad(std::string("not a ROS 1 bag, or a truncated or unindexed one (") + e.what() + ")");
  }
  const auto& t = o.topics;
  ImageTopic rgb, depth;
  rosbag::MessageInstance* info_message = nullptr;
  std::vector<rosbag::MessageInstance> info_messages;
  try {
    rosbag::View all(s.bag_->bag);
    std::map<std::string, RosbagTopicInfo> by_topic;
    for (const rosbag::ConnectionInfo* c : all.getConnections()) {
      auto& ti = by_topic[c->topic];
      ti.topic = c->topic;
      ti.datatype = c->datatype;
    }
    for (auto& [name, ti] : by_topic) {
      ti.messages = rosbag::View(s.bag_->bag, rosbag::TopicQuery(name)).size();
      s.topics_.push_back(ti);
    }
    auto check_topic = [&](const std::string& topic, const char* what, const char* type) -> Status {
      auto it = by_topic.find(topic);
      if (it == by_topic.end())
        return bad(std::string("no ") + what + " topic " + topic + "; the bag has " +
                   topic_list_text(s.topics_));
      if (it->second.datatype != type)
        return bad(std::string(what) + " topic " + topic + " holds " + it->second.datatype +
                   ", not " + type);
      if (it->second.messages == 0)
        return bad(std::string(what) + " topic " + topic + " has no messages");
      return {};
    };
    for (const Status& st :
         {check_topic(t.rgb, "colour", "sensor_msgs/Image"),
          check_topic(t.depth, "depth", "sensor_msgs/Image"),
          o.intrinsics ? Status() : check_topic(t.info, "camera info", "sensor_msgs/CameraInfo")})
      if (!st) return st;
    rgb = scan_images(s.bag_->bag, t.rgb);
    depth = scan_images(s.bag_->bag, t.depth);
    if (!o.intrinsics) {
      rosbag::View info_view(s.bag_->bag, rosbag::TopicQuery(t.info));
      for (const rosbag::MessageInstance& m : info_view) info_messages.push_back(m);
      if (!info_messages.empty()) info_message = &info_messages.front();
    }
  } catch (const std::exception& e) {
    return bad(std::string("a corrupt or truncated bag (") + e.what() + ")");
  }

  // Encodings: every image must be one that is read.
  for (size_t i = 0; i < rgb.heads.size(); ++i)
    if (!is_colour_encoding(rgb.heads[i].encoding))
      return bad("colour topic " + t.rgb + ": encoding '" + rgb.heads[i].encoding + "' (message " +
                 std::to_string(i) + ") is not one of rgb8, bgr8, mono8, rgba8, bgra8");
  for (size_t i = 0; i < depth.heads.size(); ++i)
    if (!is_depth_encoding(depth.heads[i].encoding))
      return bad("depth topic " + t.depth + ": encoding '" + depth.heads[i].encoding +
                 "' (message " + std::to_string(i) +
                 ") is not 16UC1 (millimetres) or 32FC1 (metres)");
  if (rgb.stamps_from_bag_time > 0)
    s.warnings_.push_back(t.rgb + ": " + std::to_string(rgb.stamps_from_bag_time) +
                          " images without a header stamp are timed by the bag's receive time");
  if (depth.stamps_from_bag_time > 0)
    s.warnings_.push_back(t.depth + ": " + std::to_string(depth.stamps_from_bag_time) +
                          " images without a header stamp are timed by the bag's receive time");

  // Intrinsics: the options', else the first camera info (later ones that differ are reported).
  const int width = static_cast<int>(rgb.heads.front().width),
            height = static_cast<int>(rgb.heads.front().height);
  if (o.intrinsics) {
    s.K_ = *o.intrinsics;
    s.K_.width = width;
    s.K_.height = height;
    s.distortion_ = o.distortion;
  } else if (!info_message) {
    return bad("no camera info on " + t.info);
  } else {
    try {
      auto info = info_message->instantiate<RosCameraInfo>();
      if (!info)
        return bad("camera info topic " + t.info + ": a message is not a sensor_msgs/CameraInfo");
      auto cam = camera_from_ros(*info, width, height);
      if (!cam) return bad(t.info + ": " + cam.why());
      s.K_ = cam->K;
      s.distortion_ = cam->distortion;
      for (const auto& w : cam->warnings) s.warnings_.push_back(w);
      if (info_messages.size() > 1) {
        auto last = info_messages.back().instantiate<RosCameraInfo>();
        if (last && (last->K != info->K || last->D != info->D))
          s.warnings_.push_back(
              t.info + ": the intrinsics change during the bag; the first camera info's are used");
      }
    } catch (const std::exception& e) {
      return bad(std::string("a corrupt camera info message (") + e.what() + ")");
    }
  }

  // Pairs, in colour time order; a repeated colour stamp is skipped.
  const auto matched = associate_in_order(rgb.stamps, depth.stamps, o.max_dt_s);
  std::vector<RosbagPair> all, ordered;
  for (const auto& [i, j] : matched) all.push_back({rgb.stamps[i], depth.stamps[j], i, j});
  std::stable_sort(all.begin(), all.end(),
                   [](const RosbagPair& a, const RosbagPair& b) { return a.t_rgb < b.t_rgb; });
  for (const auto& p : all) {
    if (!ordered.empty() && p.t_rgb <= ordered.back().t_rgb) {
      s.warnings_.push_back(t.rgb + ": skipped message " + std::to_string(p.rgb_message) +
                            ": the same timestamp as the one before");
      continue;
    }
    ordered.push_back(p);
  }
  const size_t unpaired = rgb.stamps.size() - matched.size();
  if (unpaired > 0)
    s.warnings_.push_back(std::to_string(unpaired) + " of " + std::to_string(rgb.stamps.size()) +
                          " colour images have no depth image within " + ms_text(o.max_dt_s) +
                          " and are skipped");
  const int stride = std::max(1, o.stride);
  for (size_t i = 0; i < ordered.size(); i += static_cast<size_t>(stride)) {
    if (o.max_frames > 0 && static_cast<int>(s.pairs_.size()) >= o.max_frames) break;
    s.pairs_.push_back(ordered[i]);
  }
  if (s.pairs_.empty())
    return bad("no colour image on " + t.rgb + " has a depth image on " + t.depth + " within " +
               ms_text(o.max_dt_s) + " (" + std::to_string(rgb.stamps.size()) + " colour, " +
               std::to_string(depth.stamps.size()) + " depth images)");
  const auto& h0 = depth.heads[s.pairs_.front().depth_message];
  if (static_cast<int>(h0.width) != width || static_cast<int>(h0.height) != height)
    return bad("depth images on " + t.depth + " are " + std::to_string(h0.width) + "x" +
               std::to_string(h0.height) + ", colour images on " + t.rgb + " " +
               std::to_string(width) + "x" + std::to_string(height) +
               ": the depth must be registered to the colour camera");
  s.bag_->rgb = std::move(rgb.messages);
  s.bag_->depth = std::move(depth.messages);
  return s;
}

bool RosbagFrameSource::skip() {
  if (cursor_ >= pairs_.size()) return false;
  ++cursor_;
  return true;
}

FrameRead RosbagFrameSource::next() {
  FrameRead r;
  if (cursor_ >= pairs_.size()) {
    r.why = "end of " + file_.string() + " (" + std::to_string(pairs_.size()) + " frames)";
    return r;
  }
  const size_t i = cursor_++;
  r.index = i;
  const RosbagPair& p = pairs_[i];
  auto fail = [&](const std::string& why) {
    char t[32];
    std::snprintf(t, sizeof t, "%.6f", p.t_rgb);
    r.kind = FrameRead::Kind::kBad;
    r.why = file_.string() + ": frame " + std::to_string(i) + " (colour at " + t + " s): " + why;
    return r;
  };
  boost::shared_ptr<RosImage> colour, depth;
  try {
    colour = bag_->rgb[p.rgb_message].instantiate<RosImage>();
    depth = bag_->depth[p.depth_message].instantiate<RosImage>();
  } catch (const std::exception& e) {
    return fail(std::string("unreadable message (") + e.what() + ")");
  }
  if (!colour || !depth) return fail("a message is not a sensor_msgs/Image");
  auto bgr = bgr_from_ros(*colour);
  if (!bgr) return fail(options_.topics.rgb + ": " + bgr.why());
  auto depth_m = depth_m_from_ros(*depth);
  if (!depth_m) return fail(options_.topics.depth + ": " + depth_m.why());
  if (bgr->size() != depth_m->size())
    return fail("depth " + std::to_string(depth_m->cols) + "x" + std::to_string(depth_m->rows) +
                " and colour " + std::to_string(bgr->cols) + "x" + std::to_string(bgr->rows) +
                " sizes differ");
  if (bgr->cols != K_.width || bgr->rows != K_.height)
    return fail("the image is " + std::to_string(bgr->cols) + "x" + std::to_string(bgr->rows) +
                ", the camera info " + std::to_string(K_.width) + "x" + std::to_string(K_.height));
  r.kind = FrameRead::Kind::kFrame;
  slam::RgbdFrame& f = r.frame;
  f.timestamp = p.t_rgb;
  f.depth_time_offset = p.t_depth - p.t_rgb;
  f.index = i;
  f.bgr = std::move(*bgr);
  f.depth = std::move(*depth_m);
  f.K = K_;
  f.distortion = distortion_;
  f.rolling_shutter_s = options_.rolling_shutter_s;
  return r;
}

}  // namespace activemap::hw::replay
