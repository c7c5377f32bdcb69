#pragma once
// Standard normal draws, bit for bit those of cv::RNG(seed).fill(mat, cv::RNG::NORMAL, 0, 1)
// (OpenCV's Marsaglia-Tsang ziggurat on its 64-bit multiply-with-carry generator), drawn in
// order one row at a time instead of into a whole-image matrix, and faster: the generator's
// states are produced in 8 independent lanes (an MWC step is a multiplication modulo
// m = A 2^32 - 1, so a lane can start k steps ahead with one multiplication by A^k mod m),
// which removes the one-step-after-another latency of the serial generator.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace activemap::hw::sim {

class NormalStream {
 public:
  explicit NormalStream(uint64_t seed);  // the state of cv::RNG(seed)

  // The next n draws of N(0, 1), in the order cv::RNG::fill writes them.
  void fill(float* out, int n);

 private:
  uint32_t next_bits() {
    if (pos_ == bits_.size()) refill();
    return bits_[pos_++];
  }
  float slow_sample(int hz);  // the ziggurat's rejection paths, for a rejected first draw
  void refill();              // the generator's next low 32 bits, a chunk of them

  uint64_t state_;           // the generator state after the last draw in bits_
  std::vector<uint32_t> bits_;
  std::size_t pos_ = 0;
};

}  // namespace activemap::hw::sim
