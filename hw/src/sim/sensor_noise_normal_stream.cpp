#include "activemap/hw/sim/sensor_noise_normal_stream.hpp"

#include <cfloat>
#include <cmath>

namespace activemap::hw::sim {

namespace {
constexpr uint64_t kCoeff = 4164903690U;                     // CV_RNG_COEFF
constexpr uint64_t kModulus = (kCoeff << 32) - 1;            // m: next(x) = A x mod m
constexpr int kLanes = 8, kLaneLength = 512, kChunk = kLanes * kLaneLength;

inline uint64_t mwc_next(uint64_t x) { return static_cast<uint64_t>(static_cast<uint32_t>(x)) * kCoeff + (x >> 32); }

uint64_t mul_mod(uint64_t a, uint64_t b) {
  return static_cast<uint64_t>(static_cast<unsigned __int128>(a) * b % kModulus);
}

uint64_t pow_mod(uint64_t base, uint64_t e) {
  uint64_t r = 1;
  for (; e; e >>= 1, base = mul_mod(base, base))
    if (e & 1) r = mul_mod(r, base);
  return r;
}

// A state x = c 2^32 + s with carry c < A, other than 0 and m (both fixed points), stays so
// and equals A^k x0 mod m after k steps: then lanes may jump ahead.
bool jumpable(uint64_t x) { return x != 0 && x < kModulus; }

// The ziggurat tables, computed exactly as OpenCV's randn_0_1_32f computes them.
struct Tables {
  unsigned kn[128];
  float wn[128], fn[128];
  uint64_t lane_jump[kLanes];  // A^(j kLaneLength) mod m
  uint64_t chunk_jump;         // A^kChunk mod m
  Tables() {
    const double m1 = 2147483648.0;
    double dn = 3.442619855899, tn = dn, vn = 9.91256303526217e-3;
    double q = vn / std::exp(-.5 * dn * dn);
    kn[0] = (unsigned)((dn / q) * m1);
    kn[1] = 0;
    wn[0] = (float)(q / m1);
    wn[127] = (float)(dn / m1);
    fn[0] = 1.f;
    fn[127] = (float)std::exp(-.5 * dn * dn);
    for (int i = 126; i >= 1; i--) {
      dn = std::sqrt(-2. * std::log(vn / dn + std::exp(-.5 * dn * dn)));
      kn[i + 1] = (unsigned)((dn / tn) * m1);
      tn = dn;
      fn[i] = (float)std::exp(-.5 * dn * dn);
      wn[i] = (float)(dn / m1);
    }
    for (int j = 0; j < kLanes; ++j) lane_jump[j] = pow_mod(kCoeff, static_cast<uint64_t>(j) * kLaneLength);
    chunk_jump = pow_mod(kCoeff, kChunk);
  }
};

const Tables& tables() {
  static const Tables t;
  return t;
}
}  // namespace

NormalStream::NormalStream(uint64_t seed) : state_(seed ? seed : 0xffffffffULL) {
  bits_.reserve(kChunk);
  tables();
}

void NormalStream::refill() {
  bits_.resize(kChunk);
  pos_ = 0;
  uint32_t* out = bits_.data();
  uint64_t x = state_;
  if (!jumpable(x)) {  // a seed with a carry >= A: one step at a time until it is not
    for (int i = 0; i < kChunk; ++i, x = mwc_next(x)) out[i] = static_cast<uint32_t>(x);
    state_ = x;
    return;
  }
  const Tables& t = tables();
  uint64_t lane[kLanes];
  for (int j = 0; j < kLanes; ++j) lane[j] = mul_mod(x, t.lane_jump[j]);
  for (int i = 0; i < kLaneLength; ++i)
    for (int j = 0; j < kLanes; ++j) {
      out[j * kLaneLength + i] = static_cast<uint32_t>(lane[j]);
      lane[j] = mwc_next(lane[j]);
    }
  state_ = lane[kLanes - 1];  // the state after kChunk steps
}

float NormalStream::slow_sample(int hz) {
  // OpenCV's randn_0_1_32f after `if ((unsigned)std::abs(hz) < kn[iz]) break;` failed.
  const Tables& t = tables();
  const float r = 3.442620f;
  const float rng_flt = 2.3283064365386962890625e-10f;
  for (;;) {
    const int iz = hz & 127;
    float x = hz * t.wn[iz];
    const unsigned abs_hz = hz < 0 ? 0u - static_cast<unsigned>(hz) : static_cast<unsigned>(hz);
    if (abs_hz < t.kn[iz]) return x;
    if (iz == 0) {
      float y;
      do {
        x = next_bits() * rng_flt;
        y = next_bits() * rng_flt;
        x = (float)(-std::log(x + FLT_MIN) * 0.2904764);
        y = (float)-std::log(y + FLT_MIN);
      } while (y + y < x * x);
      return hz > 0 ? r + x : -r - x;
    }
    const float y = next_bits() * rng_flt;
    if (t.fn[iz] + y * (t.fn[iz - 1] - t.fn[iz]) < std::exp(-.5 * x * x)) return x;
    hz = static_cast<int>(next_bits());
  }
}

void NormalStream::fill(float* out, int n) {
  const Tables& t = tables();
  int i = 0;
  while (i < n) {
    if (pos_ == bits_.size()) refill();
    // The fast path, while this chunk lasts: one draw, accepted ~99% of the time.
    const uint32_t* b = bits_.data();
    size_t p = pos_;
    const size_t end = bits_.size();
    bool rejected = false;
    for (; i < n && p < end; ++i) {
      const int hz = static_cast<int>(b[p++]);
      const int iz = hz & 127;
      const unsigned abs_hz = hz < 0 ? 0u - static_cast<unsigned>(hz) : static_cast<unsigned>(hz);
      if (abs_hz >= t.kn[iz]) {
        rejected = true;
        break;
      }
      out[i] = hz * t.wn[iz];
    }
    pos_ = p;
    if (rejected) out[i++] = slow_sample(static_cast<int>(b[p - 1]));  // may refill bits_
  }
}

}  // namespace activemap::hw::sim
