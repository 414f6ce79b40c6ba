// Angles: one pi (std::numbers) and one pair of converters for the whole code base. Degrees
// are for people and protocols (pan, bearings, parameters); radians for the maths.
#pragma once

#include <numbers>

namespace lintel {

inline constexpr double kPi = std::numbers::pi;

constexpr double DegToRad(double deg) { return deg * kPi / 180; }
constexpr double RadToDeg(double rad) { return rad * 180 / kPi; }

}  // namespace lintel
