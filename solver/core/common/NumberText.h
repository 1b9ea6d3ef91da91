#pragma once
// Numbers in messages: `precision` significant digits, as an ostream prints them ("1e-07", "2949").
#include <sstream>
#include <string>

namespace splat {

inline std::string numberText(double v, int precision = 6) {
  std::ostringstream o;
  o.precision(precision);
  o << v;
  return o.str();
}

}  // namespace splat
