#include "pole_shape.h"

#include <cmath>

namespace cartpole {

PoleShape rigid_pole(double theta, double pole_length) {
  PoleShape shape;
  shape.segment_length = pole_length;
  shape.angle[0] = theta;
  return shape;
}

PoleShape pole_shape(const RunPose& pose, double pole_length) {
  PoleShape shape;
  shape.segments = pose.bends + 1;
  shape.segment_length = pole_length / static_cast<double>(shape.segments);
  shape.angle[0] = pose.theta;
  for (std::size_t k = 1; k < shape.segments; ++k) shape.angle[k] = shape.angle[k - 1] + pose.bend[k - 1];
  return shape;
}

double PoleShape::joint_x(std::size_t k) const {
  double x = 0.0;
  for (std::size_t i = 0; i < k; ++i) x -= segment_length * std::sin(angle[i]);
  return x;
}

double PoleShape::joint_y(std::size_t k) const {
  double y = 0.0;
  for (std::size_t i = 0; i < k; ++i) y += segment_length * std::cos(angle[i]);
  return y;
}

}  // namespace cartpole
