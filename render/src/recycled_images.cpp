#include "activemap/render/recycled_images.hpp"

#include <map>
#include <mutex>
#include <vector>

namespace activemap::render {

namespace {
// Freed buffers are kept while the pool holds less than this (several frames' images).
constexpr std::size_t kMaxHeldBytes = std::size_t{256} << 20;

// OpenCV's StdMatAllocator with a free list by byte size in place of fastFree.
class RecyclingAllocator final : public cv::MatAllocator {
 public:
  cv::UMatData* allocate(int dims, const int* sizes, int type, void* data0, size_t* step, cv::AccessFlag,
                         cv::UMatUsageFlags) const override {
    size_t total = CV_ELEM_SIZE(type);
    for (int i = dims - 1; i >= 0; i--) {
      if (step) {
        if (data0 && step[i] != cv::Mat::AUTO_STEP) {
          CV_Assert(total <= step[i]);
          total = step[i];
        } else {
          step[i] = total;
        }
      }
      total *= static_cast<size_t>(sizes[i]);
    }
    auto* data = static_cast<uchar*>(data0 ? data0 : take(total));
    auto* u = new cv::UMatData(this);
    u->data = u->origdata = data;
    u->size = total;
    if (data0) u->flags |= cv::UMatData::USER_ALLOCATED;
    return u;
  }

  bool allocate(cv::UMatData* u, cv::AccessFlag, cv::UMatUsageFlags) const override { return u != nullptr; }

  void deallocate(cv::UMatData* u) const override {
    if (!u) return;
    CV_Assert(u->urefcount == 0 && u->refcount == 0);
    if (!(u->flags & cv::UMatData::USER_ALLOCATED)) give_back(u->origdata, u->size);
    u->origdata = nullptr;
    delete u;
  }

  std::size_t held() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return held_;
  }

 private:
  void* take(size_t bytes) const {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = free_.find(bytes);
      if (it != free_.end() && !it->second.empty()) {
        void* p = it->second.back();
        it->second.pop_back();
        held_ -= bytes;
        return p;
      }
    }
    return cv::fastMalloc(bytes);
  }

  void give_back(void* p, size_t bytes) const {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (held_ + bytes <= kMaxHeldBytes) {
        free_[bytes].push_back(p);
        held_ += bytes;
        return;
      }
    }
    cv::fastFree(p);
  }

  mutable std::mutex mutex_;
  mutable std::map<size_t, std::vector<void*>> free_;
  mutable std::size_t held_ = 0;
};

RecyclingAllocator& allocator() {
  static auto* a = new RecyclingAllocator();  // leaked on purpose: images may outlive statics
  return *a;
}
}  // namespace

cv::MatAllocator* recycled_image_allocator() { return &allocator(); }

cv::Mat recycled_image(int rows, int cols, int type) {
  cv::Mat m;
  m.allocator = &allocator();
  m.create(rows, cols, type);
  return m;
}

std::size_t recycled_image_bytes_held() { return allocator().held(); }

}  // namespace activemap::render
