#pragma once
// The next frame of a source, with a frame the sessions cannot use (hw::check_frame) turned
// into a bad frame that says why.
#include "activemap/hw/frame_source.hpp"

namespace activemap::pipeline {

inline hw::FrameRead checked_next(hw::FrameSource& source) {
  hw::FrameRead read = source.next();
  if (read.ok())
    if (const Status st = hw::check_frame(read.frame); !st.ok()) {
      read.kind = hw::FrameRead::Kind::kBad;
      read.why = st.why();
    }
  return read;
}

}  // namespace activemap::pipeline
