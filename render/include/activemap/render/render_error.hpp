#pragma once
#include <stdexcept>
#include <string>

namespace activemap::render {
// Any failure of the GL/EGL stack or of a render resource (bad texture, bad mesh).
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
}  // namespace activemap::render
