#pragma once
// A TUM RGB-D folder as an hw::FrameSource: the associated frames in order (a corrupt or
// missing image is a bad frame, and the source goes on), skip() without decoding. The
// folder's groundtruth.txt, when there is one, is the reader's (groundtruth()).
#include <filesystem>

#include "activemap/hw/frame_source.hpp"
#include "activemap/hw/replay/tum_folder_reader.hpp"
#include "activemap/slam/status.hpp"

namespace activemap::hw::replay {

class TumFrameSource final : public FrameSource {
 public:
  // A bad-input error when the folder cannot be used (TumFolderReader::open's reasons).
  static Result<TumFrameSource> open(const std::filesystem::path& dir, const TumReaderOptions& options);
  explicit TumFrameSource(TumFolderReader reader, std::filesystem::path dir);

  std::string name() const override { return "tum:" + dir_.string(); }
  slam::PinholeCamera intrinsics() const override { return reader_.intrinsics().K; }
  FrameRead next() override;
  bool skip() override;
  std::optional<size_t> size() const override { return reader_.size(); }

  const TumFolderReader& reader() const { return reader_; }

 private:
  TumFolderReader reader_;
  std::filesystem::path dir_;
  size_t cursor_ = 0;
};

}  // namespace activemap::hw::replay
