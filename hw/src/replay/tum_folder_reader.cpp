#include "activemap/hw/replay/tum_folder_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <optional>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "activemap/hw/replay/image_file.hpp"
#include "activemap/hw/replay/timestamp_association.hpp"
#include "activemap/slam/io/input_limits.hpp"
#include "activemap/slam/io/regular_file.hpp"

namespace activemap::hw::replay {

namespace fs = std::filesystem;

std::optional<TumIntrinsics> intrinsics_from_option(const std::string& text, std::string* error) {
  TumIntrinsics in;
  in.name = text;
  // TUM's published calibrations of the Kinect colour cameras.
  if (text == "fr1") {
    in.K = {640, 480, 517.3, 516.5, 318.6, 255.3};
    in.distortion = {0.2624, -0.9531, -0.0054, 0.0026, 1.1633};
    return in;
  }
  if (text == "fr2") {
    in.K = {640, 480, 520.9, 521.0, 325.1, 249.7};
    in.distortion = {0.2312, -0.7849, -0.0033, -0.0001, 0.9172};
    return in;
  }
  if (text == "fr3") {
    in.K = {640, 480, 535.4, 539.2, 320.1, 247.6};
    return in;
  }
  std::string s = text;
  std::replace(s.begin(), s.end(), ',', ' ');
  std::istringstream is(s);
  double v[4];
  int n = 0;
  while (n < 4 && is >> v[n]) ++n;
  std::string rest;
  if (n != 4 || (is >> rest) || !std::isfinite(v[0] + v[1] + v[2] + v[3]) || v[0] <= 0 || v[1] <= 0) {
    if (error) *error = "intrinsics must be fr1, fr2, fr3 or \"fx,fy,cx,cy\" (px, fx and fy > 0), got \"" + text + "\"";
    return std::nullopt;
  }
  in.name = "custom";
  in.K = {640, 480, v[0], v[1], v[2], v[3]};
  return in;
}

std::optional<TumIntrinsics> load_intrinsics_yaml(const fs::path& file, std::string* error) {
  auto fail = [&](const std::string& m, int line) -> std::optional<TumIntrinsics> {
    if (error) *error = line > 0 ? file.string() + ":" + std::to_string(line) + ": " + m : m;
    return std::nullopt;
  };
  YAML::Node root;
  try {
    root = YAML::Load(slam::io::read_regular_file(file, slam::io::kMaxTextFileBytes, "an intrinsics file"));
  } catch (const slam::io::FileInputError& e) {
    return fail(e.what(), 0);
  } catch (const YAML::Exception& e) {
    return fail(e.msg, e.mark.line + 1);
  }
  if (!root.IsMap()) return fail("expected a map with fx, fy, cx, cy", 1);
  TumIntrinsics in;
  in.name = "yaml";
  const char* known[] = {"fx", "fy", "cx", "cy", "width", "height", "distortion", "depth_factor"};
  try {
    for (const auto& kv : root) {
      const std::string key = kv.first.as<std::string>();
      if (std::find(std::begin(known), std::end(known), key) == std::end(known))
        return fail("unknown key '" + key + "' (known: fx fy cx cy width height distortion depth_factor)",
                    kv.first.Mark().line + 1);
    }
    for (const char* k : {"fx", "fy", "cx", "cy"})
      if (!root[k]) return fail(std::string("missing '") + k + "'", 1);
    in.K.fx = root["fx"].as<double>();
    in.K.fy = root["fy"].as<double>();
    in.K.cx = root["cx"].as<double>();
    in.K.cy = root["cy"].as<double>();
    if (root["width"]) in.K.width = root["width"].as<int>();
    if (root["height"]) in.K.height = root["height"].as<int>();
    if (root["depth_factor"]) in.depth_factor = root["depth_factor"].as<double>();
    if (root["distortion"]) {
      const auto d = root["distortion"];
      if (!d.IsSequence() || d.size() > 5)
        return fail("distortion must be a list of at most 5 numbers [k1, k2, p1, p2, k3]", d.Mark().line + 1);
      for (size_t i = 0; i < d.size(); ++i) in.distortion[i] = d[i].as<double>();
    }
  } catch (const YAML::Exception& e) {
    return fail("bad value: " + e.msg, e.mark.line + 1);
  }
  if (!(in.K.fx > 0 && in.K.fy > 0) || in.K.width <= 0 || in.K.height <= 0 || !(in.depth_factor > 0))
    return fail("fx, fy, width, height and depth_factor must be positive", 1);
  bool finite = std::isfinite(in.K.fx) && std::isfinite(in.K.fy) && std::isfinite(in.K.cx) &&
                std::isfinite(in.K.cy) && std::isfinite(in.depth_factor);
  for (double d : in.distortion) finite = finite && std::isfinite(d);
  if (!finite) return fail("fx, fy, cx, cy, depth_factor and distortion must be finite numbers", 1);
  if (in.K.width > slam::io::kMaxImageSide || in.K.height > slam::io::kMaxImageSide)
    return fail("width and height must be at most " + std::to_string(slam::io::kMaxImageSide) + " px, found " +
                    std::to_string(in.K.width) + " x " + std::to_string(in.K.height),
                1);
  return in;
}

namespace {
// Calls `line_fn(line_number, fields)` for every line of a TUM text file that is neither
// empty nor a '#' comment, at most kMaxSequenceFrames data lines. False when the file
// cannot be read (missing, not a regular file, over the size limit; *problem says which).
bool for_each_data_line(const fs::path& p, const std::function<void(int, std::istringstream&)>& line_fn,
                        std::string* problem = nullptr) {
  std::string text;
  try {
    text = slam::io::read_regular_file(p, slam::io::kMaxTextFileBytes, "a TUM list");
  } catch (const slam::io::FileInputError& e) {
    if (problem) *problem = e.what();
    return false;
  }
  std::istringstream in(text);
  std::string line;
  int n = 0;
  size_t data_lines = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    if (++data_lines > slam::io::kMaxSequenceFrames) {
      if (problem) *problem = p.string() + ": more than " + std::to_string(slam::io::kMaxSequenceFrames) + " lines";
      return false;
    }
    std::istringstream is(line);
    line_fn(n, is);
  }
  return true;
}

// Keeps at most kMaxWarningsPerFile warnings of one kind; the rest are counted in the last.
void add_warning(std::vector<std::string>* warnings, size_t* count, const std::string& w) {
  ++*count;
  if (*count <= slam::io::kMaxWarningsPerFile) warnings->push_back(w);
}

struct Stamped {
  double t;
  std::string file;
};

// "timestamp file" lines; '#' comments. Returns false when the file cannot be opened.
bool read_list(const fs::path& p, std::vector<Stamped>* out, std::vector<std::string>* warnings,
               std::string* problem) {
  size_t bad = 0;
  const bool ok = for_each_data_line(
      p,
      [&](int n, std::istringstream& is) {
        Stamped s;
        if (!(is >> s.t >> s.file) || !std::isfinite(s.t)) {
          add_warning(warnings, &bad, p.filename().string() + ":" + std::to_string(n) + ": skipped unreadable line");
          return;
        }
        out->push_back(s);
      },
      problem);
  if (bad > slam::io::kMaxWarningsPerFile)
    warnings->push_back(p.filename().string() + ": " + std::to_string(bad - slam::io::kMaxWarningsPerFile) +
                        " more unreadable lines skipped");
  return ok;
}

std::optional<TumIntrinsics> guess_intrinsics(const fs::path& dir) {
  const std::string name = fs::absolute(dir).lexically_normal().string();
  for (const char* fr : {"fr1", "fr2", "fr3"}) {
    const std::string longname = std::string("freiburg") + fr[2];
    if (name.find(fr) != std::string::npos || name.find(longname) != std::string::npos)
      return intrinsics_from_option(fr, nullptr);
  }
  return std::nullopt;
}
}  // namespace

std::optional<TumFolderReader> TumFolderReader::open(const fs::path& dir, const TumReaderOptions& o, std::string* error) {
  auto fail = [&](const std::string& m) -> std::optional<TumFolderReader> {
    if (error) *error = m;
    return std::nullopt;
  };
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return fail(dir.string() + ": not a folder");
  TumFolderReader r;
  r.dir_ = dir;
  r.rolling_shutter_s_ = o.rolling_shutter_s;
  if (o.intrinsics) {
    r.intrinsics_ = *o.intrinsics;
  } else {
    std::optional<fs::path> yaml;
    for (const char* n : {"intrinsics.yaml", "camera.yaml"})
      if (fs::exists(dir / n, ec)) {
        yaml = dir / n;
        break;
      }
    if (yaml) {
      std::string e;
      auto in = load_intrinsics_yaml(*yaml, &e);
      if (!in) return fail(e);
      r.intrinsics_ = *in;
    } else if (auto g = guess_intrinsics(dir)) {
      r.intrinsics_ = *g;
      r.warnings_.push_back("no intrinsics given: using " + g->name + " from the folder name");
    } else {
      return fail(dir.string() + ": no intrinsics: give --intrinsics fr1|fr2|fr3|fx,fy,cx,cy or put an "
                                 "intrinsics.yaml in the folder");
    }
  }

  std::vector<TumEntry> all;
  const fs::path assoc = dir / "associations.txt";
  if (!fs::exists(dir / "rgb.txt", ec) && !fs::exists(assoc, ec))
    return fail(dir.string() + ": no rgb.txt (nor associations.txt): not a TUM RGB-D folder");
  // rgb.txt + depth.txt are associated here by timestamp; a precomputed associations.txt
  // is used only without them (it may have been made with another rule and drop frames).
  const bool lists = fs::exists(dir / "rgb.txt", ec) && fs::exists(dir / "depth.txt", ec);
  if (lists && fs::exists(assoc, ec))
    r.warnings_.push_back("associations.txt ignored: RGB and depth associated by timestamp from rgb.txt and "
                          "depth.txt");
  if (!lists && fs::exists(assoc, ec)) {
    size_t bad = 0;
    std::string problem;
    const bool read = for_each_data_line(
        assoc,
        [&](int n, std::istringstream& is) {
      TumEntry e;
      std::string a, b;
      if (!(is >> e.t_rgb >> a >> e.t_depth >> b) || !std::isfinite(e.t_rgb) || !std::isfinite(e.t_depth)) {
        add_warning(&r.warnings_, &bad, "associations.txt:" + std::to_string(n) + ": skipped unreadable line");
        return;
      }
      // Lines are either "t rgb t depth" or (associate.py on depth first) "t depth t rgb".
      if (a.rfind("depth", 0) == 0 && b.rfind("rgb", 0) == 0) {
        std::swap(a, b);
        std::swap(e.t_rgb, e.t_depth);
      }
      e.rgb = dir / a;
      e.depth = dir / b;
      all.push_back(e);
        },
        &problem);
    if (!read) return fail(problem);
  } else {
    std::vector<Stamped> rgb, depth;
    std::string problem;
    if (!read_list(dir / "rgb.txt", &rgb, &r.warnings_, &problem)) return fail(problem);
    if (!fs::exists(dir / "depth.txt", ec)) return fail(dir.string() + ": no depth.txt (nor associations.txt)");
    if (!read_list(dir / "depth.txt", &depth, &r.warnings_, &problem)) return fail(problem);
    std::vector<double> t_rgb, t_depth;
    for (const auto& e : rgb) t_rgb.push_back(e.t);
    for (const auto& e : depth) t_depth.push_back(e.t);
    for (const auto& [i, j] : associate_in_order(t_rgb, t_depth, o.max_dt_s))
      all.push_back({rgb[i].t, depth[j].t, dir / rgb[i].file, dir / depth[j].file});
  }
  // Time must increase: a frame out of order is skipped (logged).
  std::vector<TumEntry> ordered;
  size_t skipped = 0;
  for (const auto& e : all) {
    if (std::abs(e.t_rgb - e.t_depth) > o.max_dt_s)
      add_warning(&r.warnings_, &skipped, "skipped " + e.rgb.filename().string() + ": depth is " +
                            std::to_string(std::abs(e.t_rgb - e.t_depth) * 1e3) + " ms away");
    else if (!ordered.empty() && e.t_rgb <= ordered.back().t_rgb)
      add_warning(&r.warnings_, &skipped, "skipped " + e.rgb.filename().string() + ": timestamp out of order");
    else
      ordered.push_back(e);
  }
  if (skipped > slam::io::kMaxWarningsPerFile)
    r.warnings_.push_back("skipped " + std::to_string(skipped - slam::io::kMaxWarningsPerFile) + " more frames");
  const int stride = std::max(1, o.stride);
  for (size_t i = 0; i < ordered.size(); i += static_cast<size_t>(stride)) {
    if (o.max_frames > 0 && static_cast<int>(r.entries_.size()) >= o.max_frames) break;
    r.entries_.push_back(ordered[i]);
  }
  if (r.entries_.empty()) return fail(dir.string() + ": no RGB frame with a depth frame within " +
                                      std::to_string(o.max_dt_s * 1e3) + " ms");
  if (fs::exists(dir / "groundtruth.txt", ec)) {
    int bad = 0;
    r.groundtruth_ = read_tum_trajectory(dir / "groundtruth.txt", &bad);
    if (bad > 0) r.warnings_.push_back("groundtruth.txt: skipped " + std::to_string(bad) + " bad lines");
  }
  return r;
}

std::optional<slam::RgbdFrame> TumFolderReader::read(size_t i, std::string* why) const {
  auto fail = [&](const std::string& m) -> std::optional<slam::RgbdFrame> {
    if (why) *why = m;
    return std::nullopt;
  };
  if (i >= entries_.size()) return fail("no frame " + std::to_string(i));
  const TumEntry& e = entries_[i];
  std::string problem;
  const cv::Mat bgr = read_image_file(e.rgb, cv::IMREAD_COLOR, &problem);
  if (bgr.empty()) return fail(problem + " (colour image)");
  const cv::Mat raw = read_image_file(e.depth, cv::IMREAD_ANYDEPTH, &problem);
  if (raw.empty()) return fail(problem + " (depth image)");
  if (raw.type() != CV_16U) return fail(e.depth.string() + ": depth is not a 16-bit single-channel PNG");
  if (raw.size() != bgr.size()) return fail(e.depth.string() + ": depth and colour sizes differ");
  slam::RgbdFrame f;
  f.timestamp = e.t_rgb;
  f.depth_time_offset = e.t_depth - e.t_rgb;
  f.index = i;
  f.bgr = bgr;
  raw.convertTo(f.depth, CV_32F, 1.0 / intrinsics_.depth_factor);
  f.K = intrinsics_.K;
  f.K.width = bgr.cols;
  f.K.height = bgr.rows;
  f.distortion = intrinsics_.distortion;
  f.rolling_shutter_s = rolling_shutter_s_;
  return f;
}

std::vector<slam::eval::StampedPose> read_tum_trajectory(const fs::path& file, int* bad_lines) {
  std::vector<slam::eval::StampedPose> out;
  int bad = 0;
  for_each_data_line(file, [&](int, std::istringstream& is) {
    double v[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    int n = 0;
    while (n < 8 && is >> v[n]) ++n;
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    bool finite = true;
    for (double x : v) finite = finite && std::isfinite(x);
    if (n != 8 || !finite || !(q.norm() >= 0.5)) {
      ++bad;
      return;
    }
    slam::eval::StampedPose p;
    p.t = v[0];
    p.T.linear() = q.normalized().toRotationMatrix();
    p.T.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    out.push_back(p);
  });
  if (bad_lines) *bad_lines = bad;
  return out;
}

std::string tum_trajectory_text(const std::vector<slam::eval::StampedPose>& poses) {
  std::ostringstream os;
  os << "# timestamp tx ty tz qx qy qz qw (T_world_camera; m)\n" << std::fixed;
  for (const auto& p : poses) {
    const Eigen::Quaterniond q(p.T.rotation());
    const Eigen::Vector3d t = p.T.translation();
    os << std::setprecision(6) << p.t << ' ' << std::setprecision(6) << t.x() << ' ' << t.y() << ' ' << t.z() << ' '
       << std::setprecision(7) << q.x() << ' ' << q.y() << ' ' << q.z() << ' ' << q.w() << '\n';
  }
  return os.str();
}

}  // namespace activemap::hw::replay
