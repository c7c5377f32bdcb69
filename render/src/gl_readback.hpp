#pragma once
// Reading a framebuffer attachment into an image, top row first. Mesa (llvmpipe too) has
// GL_MESA_pack_invert: glReadPixels then writes the rows in image order, so no flip is
// needed; elsewhere the rows are flipped after the readback. The image's buffer is the
// caller's (e.g. recycled_image), written in full.
#include <GL/glcorearb.h>

#include <opencv2/core.hpp>

namespace activemap::render {

// Whether the current context has GL_MESA_pack_invert.
bool gl_has_pack_invert();

// Reads `attachment` of the bound read framebuffer into `image` (its size: the region
// read from (0, 0); format/type as glReadPixels takes them, matching the image's type).
void read_attachment_top_first(GLenum attachment, GLenum format, GLenum type, bool pack_invert, cv::Mat* image);

}  // namespace activemap::render
