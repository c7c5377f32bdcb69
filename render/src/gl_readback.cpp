#include "gl_readback.hpp"

#include <cstring>

namespace activemap::render {

namespace {
constexpr GLenum kPackInvertMesa = 0x8758;  // GL_PACK_INVERT_MESA
}

bool gl_has_pack_invert() {
  GLint n = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint i = 0; i < n; ++i) {
    const auto* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (e && std::strcmp(e, "GL_MESA_pack_invert") == 0) return true;
  }
  return false;
}

void read_attachment_top_first(GLenum attachment, GLenum format, GLenum type, bool pack_invert, cv::Mat* image) {
  CV_Assert(image->isContinuous());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (pack_invert) glPixelStorei(kPackInvertMesa, GL_TRUE);
  glReadBuffer(attachment);
  glReadPixels(0, 0, image->cols, image->rows, format, type, image->data);
  if (pack_invert) {
    glPixelStorei(kPackInvertMesa, GL_FALSE);
  } else {
    cv::flip(*image, *image, 0);  // GL rows start at the bottom
  }
}

}  // namespace activemap::render
