#pragma once
// Typed errors of the physics core. Libraries throw, the CLI and VTK filters catch; nothing calls exit().
#include <stdexcept>
#include <string>

namespace splat {

/// Bad input in a case or material file: names the file, the line, the key and what is allowed.
class CaseError : public std::runtime_error {
 public:
  CaseError(std::string file, int line, std::string key, const std::string& what)
      : std::runtime_error(format(file, line, key, what)),
        file_(std::move(file)),
        line_(line),
        key_(std::move(key)) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& key,
                            const std::string& what) {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line);
    if (!s.empty()) s += ": ";
    if (!key.empty()) s += "key '" + key + "': ";
    return s + what;
  }
  std::string file_;
  int line_;
  std::string key_;
};

/// A run that went unstable: names the step, the particle and the quantity.
class InstabilityError : public std::runtime_error {
 public:
  InstabilityError(long step, long particle, const std::string& quantity, const std::string& what)
      : std::runtime_error("unstable at step " + std::to_string(step) + ", particle " +
                           std::to_string(particle) + ", " + quantity + ": " + what),
        step_(step),
        particle_(particle),
        quantity_(quantity) {}
  long step() const { return step_; }
  long particle() const { return particle_; }
  const std::string& quantity() const { return quantity_; }

 private:
  long step_;
  long particle_;
  std::string quantity_;
};

/// Output that cannot be written (existing folder without --force, disk errors).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace splat
