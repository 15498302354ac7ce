#include "reasoning/scenario.h"

#include <algorithm>

namespace pegaso {

double PayloadSpec::halfHeight() const {
  switch (shape) {
    case Shape::kBox:
    case Shape::kEllipsoid:
      return size[2];
    case Shape::kCylinder:
      return size[1];
    case Shape::kSphere:
      return size[0];
  }
  return size[0];
}

std::array<double, 2> PayloadSpec::halfFootprint() const {
  switch (shape) {
    case Shape::kBox:
    case Shape::kEllipsoid:
      return {size[0], size[1]};
    case Shape::kCylinder:
    case Shape::kSphere:
      return {size[0], size[0]};
  }
  return {size[0], size[0]};
}

const PayloadSpec* Scenario::payload(const std::string& n) const {
  auto it = std::find_if(payloads.begin(), payloads.end(), [&](auto& p) { return p.name == n; });
  return it == payloads.end() ? nullptr : &*it;
}

const LandmarkSpec* Scenario::landmark(const std::string& n) const {
  auto it = std::find_if(landmarks.begin(), landmarks.end(), [&](auto& l) { return l.name == n; });
  return it == landmarks.end() ? nullptr : &*it;
}

const char* shapeName(Shape s) {
  switch (s) {
    case Shape::kBox:
      return "box";
    case Shape::kCylinder:
      return "cylinder";
    case Shape::kSphere:
      return "sphere";
    case Shape::kEllipsoid:
      return "ellipsoid";
  }
  return "box";
}

}  // namespace pegaso
