#include "activemap/hw/replay/tum_frame_source.hpp"

namespace activemap::hw::replay {

Result<TumFrameSource> TumFrameSource::open(const std::filesystem::path& dir, const TumReaderOptions& options) {
  std::string error;
  auto reader = TumFolderReader::open(dir, options, &error);
  if (!reader) return Status::bad_input(error);
  return TumFrameSource(std::move(*reader), dir);
}

TumFrameSource::TumFrameSource(TumFolderReader reader, std::filesystem::path dir)
    : reader_(std::move(reader)), dir_(std::move(dir)) {}

bool TumFrameSource::skip() {
  if (cursor_ >= reader_.size()) return false;
  ++cursor_;
  return true;
}

FrameRead TumFrameSource::next() {
  FrameRead r;
  if (cursor_ >= reader_.size()) {
    r.why = "end of " + dir_.string() + " (" + std::to_string(reader_.size()) + " frames)";
    return r;
  }
  const size_t i = cursor_++;
  r.index = i;
  std::string why;
  auto frame = reader_.read(i, &why);
  if (!frame) {
    r.kind = FrameRead::Kind::kBad;
    r.why = why;
    return r;
  }
  r.kind = FrameRead::Kind::kFrame;
  r.frame = std::move(*frame);
  return r;
}

}  // namespace activemap::hw::replay
