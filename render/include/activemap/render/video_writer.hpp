#pragma once
// Video files from BGR frames with OpenCV's VideoWriter: H.264 ("avc1") in .mp4 when the
// installed OpenCV/FFmpeg can write it, else Motion-JPEG in .avi beside the requested name.
// Frames go to a temporary file that is renamed into place by close(), so a reader never
// sees a half-written video.
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace activemap::render {

class VideoWriter {
 public:
  // Throws RenderError when neither codec opens, or on a bad size / frame rate.
  // try_h264 = false goes straight to the MJPG .avi fallback.
  VideoWriter(const std::filesystem::path& requested, cv::Size size, double fps, bool try_h264 = true);
  ~VideoWriter();  // closes (and renames) when close() was not called
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void write(const cv::Mat& bgr);  // CV_8UC3 of the writer's size, else RenderError
  void close();                    // finishes the file; idempotent

  const std::filesystem::path& path() const { return final_path_; }  // .mp4 or .avi
  const std::string& codec() const { return codec_; }                // "avc1" or "MJPG"
  int frames_written() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::filesystem::path final_path_, temp_path_;
  std::string codec_;
  cv::Size size_;
  int frames_ = 0;
};

// Frame count and size of a video file as OpenCV reads it back (count by decoding every
// frame, not from the container header). Throws RenderError when it cannot be opened.
struct VideoInfo {
  int frames = 0;
  cv::Size size;
  double fps = 0.0;
};
VideoInfo read_video_info(const std::filesystem::path& file);

// Evenly spaced frames tiled into one image: `columns` per row, each scaled to tile_width.
// Frames must be non-empty CV_8UC3; throws RenderError otherwise.
cv::Mat make_contact_sheet(const std::vector<cv::Mat>& frames, int columns, int tile_width);

}  // namespace activemap::render
