#pragma once
// An RGB texture on the GPU (mipmapped, repeat wrap).
#include <GL/glcorearb.h>

#include <opencv2/core.hpp>

namespace activemap::render {

class GlTexture {
 public:
  explicit GlTexture(const cv::Mat& bgr8);  // CV_8UC3 (BGR) or CV_8UC4 (BGRA); throws RenderError
  ~GlTexture();
  GlTexture(const GlTexture&) = delete;
  GlTexture& operator=(const GlTexture&) = delete;
  void bind(GLenum unit) const;

 private:
  GLuint id_ = 0;
};

}  // namespace activemap::render
