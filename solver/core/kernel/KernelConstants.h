#pragma once
// Small compile-time helpers shared by the kernels.
namespace splat {

constexpr double kPi = 3.14159265358979323846;

/// x^N for a small compile-time N.
template <int N>
constexpr double ipow(double x) {
  double r = 1.0;
  for (int i = 0; i < N; ++i) r *= x;
  return r;
}

}  // namespace splat
