#pragma once
// Joint vectors, joint descriptions and the error type of the arm model.
#include <Eigen/Core>
#include <stdexcept>
#include <string>

namespace activemap::hw::arm {

// One value per actuated joint of the chain, root to tip; rad.
using JointVector = Eigen::VectorXd;

enum class JointType { kRevolute, kContinuous };

struct JointInfo {
  std::string name;
  JointType type = JointType::kRevolute;
  double lower = 0.0;           // rad; only meaningful for kRevolute
  double upper = 0.0;           // rad; only meaningful for kRevolute
  double velocity_limit = 1.0;  // rad/s (from the URDF <limit velocity>)

  bool continuous() const { return type == JointType::kContinuous; }
};

// Bad URDF, missing link or mesh, wrong joint-vector size: a clear message, never a crash.
class ArmError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace activemap::hw::arm
