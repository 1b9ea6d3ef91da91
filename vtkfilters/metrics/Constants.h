#pragma once
// Numerical constants shared by the metric algorithms (and their tests).
namespace splat::metrics {

constexpr double kPi = 3.14159265358979323846;

}  // namespace splat::metrics
