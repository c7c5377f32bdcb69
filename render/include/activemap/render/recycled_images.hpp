#pragma once
// Images whose memory is recycled: a cv::MatAllocator that keeps the buffers of released
// images (by byte size, up to a cap) and hands them out again, so a camera that makes new
// frame images every frame does not pay for fresh pages each time (on a VM a first touch of
// a page costs ~8 us: ~2.5 ms for one 640x480 float image, measured; glibc returns large
// freed blocks to the system, so a plain cv::Mat pays that on every frame). The contents of
// a recycled image are whatever was there: write every pixel, as a renderer's readback and
// a noise model do. Thread-safe; the allocator lives until the process ends.
#include <cstddef>
#include <opencv2/core.hpp>

namespace activemap::render {

// The process's recycling allocator (never destroyed, so images may outlive everything).
cv::MatAllocator* recycled_image_allocator();

// An uninitialised rows x cols image of `type` whose buffer comes from (and returns to) the
// recycling allocator.
cv::Mat recycled_image(int rows, int cols, int type);

// Bytes the allocator holds now for reuse (for tests and figures).
std::size_t recycled_image_bytes_held();

}  // namespace activemap::render
