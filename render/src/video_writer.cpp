#include "activemap/render/video_writer.hpp"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "activemap/render/render_error.hpp"

namespace activemap::render {

struct VideoWriter::Impl {
  cv::VideoWriter writer;
};

namespace {
std::filesystem::path temp_name(const std::filesystem::path& final_path) {
  std::filesystem::path t = final_path;
  t.replace_filename("." + final_path.stem().string() + ".partial" + final_path.extension().string());
  return t;
}
}  // namespace

VideoWriter::VideoWriter(const std::filesystem::path& requested, cv::Size size, double fps, bool try_h264)
    : impl_(std::make_unique<Impl>()), size_(size) {
  if (size.width <= 0 || size.height <= 0 || size.width % 2 || size.height % 2)
    throw RenderError("video size must be positive and even, got " + std::to_string(size.width) + "x" +
                      std::to_string(size.height));
  if (!(fps > 0.0) || fps > 240.0) throw RenderError("video frame rate must be in (0, 240]");
  if (requested.empty()) throw RenderError("no video file name given");
  std::error_code ec;
  if (requested.has_parent_path()) std::filesystem::create_directories(requested.parent_path(), ec);
  if (try_h264) {
    std::filesystem::path mp4 = requested;
    mp4.replace_extension(".mp4");
    const std::filesystem::path tmp = temp_name(mp4);
    if (impl_->writer.open(tmp.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps, size)) {
      final_path_ = mp4;
      temp_path_ = tmp;
      codec_ = "avc1";
      return;
    }
    std::filesystem::remove(tmp, ec);
  }
  std::filesystem::path avi = requested;
  avi.replace_extension(".avi");
  const std::filesystem::path tmp = temp_name(avi);
  if (!impl_->writer.open(tmp.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, size))
    throw RenderError("cannot open a video writer for " + requested.string() +
                      " (neither H.264 in .mp4 nor MJPG in .avi; is OpenCV built with FFmpeg?)");
  final_path_ = avi;
  temp_path_ = tmp;
  codec_ = "MJPG";
}

VideoWriter::~VideoWriter() {
  try {
    close();
  } catch (...) {
  }
}

void VideoWriter::write(const cv::Mat& bgr) {
  if (!impl_->writer.isOpened()) throw RenderError("video writer for " + final_path_.string() + " is closed");
  if (bgr.type() != CV_8UC3 || bgr.size() != size_)
    throw RenderError("video frame must be 8-bit BGR of " + std::to_string(size_.width) + "x" +
                      std::to_string(size_.height));
  impl_->writer.write(bgr);
  ++frames_;
}

void VideoWriter::close() {
  if (!impl_->writer.isOpened()) return;
  impl_->writer.release();
  std::error_code ec;
  std::filesystem::rename(temp_path_, final_path_, ec);
  if (ec) throw RenderError("cannot move " + temp_path_.string() + " to " + final_path_.string() + ": " + ec.message());
}

VideoInfo read_video_info(const std::filesystem::path& file) {
  cv::VideoCapture cap(file.string());
  if (!cap.isOpened()) throw RenderError("cannot open video " + file.string());
  VideoInfo info;
  info.fps = cap.get(cv::CAP_PROP_FPS);
  cv::Mat f;
  while (cap.read(f)) {
    if (info.frames == 0) info.size = f.size();
    ++info.frames;
  }
  return info;
}

cv::Mat make_contact_sheet(const std::vector<cv::Mat>& frames, int columns, int tile_width) {
  if (frames.empty()) throw RenderError("contact sheet: no frames");
  if (columns <= 0 || tile_width <= 0) throw RenderError("contact sheet: columns and tile width must be > 0");
  for (const cv::Mat& f : frames)
    if (f.empty() || f.type() != CV_8UC3) throw RenderError("contact sheet: frames must be non-empty 8-bit BGR");
  const int tile_height =
      std::max(1, static_cast<int>(std::lround(static_cast<double>(tile_width) * frames[0].rows / frames[0].cols)));
  const int n = static_cast<int>(frames.size());
  const int cols = std::min(columns, n), rows = (n + cols - 1) / cols;
  const int gap = 4;
  cv::Mat sheet(rows * tile_height + (rows + 1) * gap, cols * tile_width + (cols + 1) * gap, CV_8UC3,
                cv::Scalar(32, 32, 32));
  for (int i = 0; i < n; ++i) {
    const int r = i / cols, c = i % cols;
    cv::Mat tile;
    cv::resize(frames[static_cast<size_t>(i)], tile, cv::Size(tile_width, tile_height), 0, 0, cv::INTER_AREA);
    tile.copyTo(sheet(cv::Rect(gap + c * (tile_width + gap), gap + r * (tile_height + gap), tile_width, tile_height)));
  }
  return sheet;
}

}  // namespace activemap::render
