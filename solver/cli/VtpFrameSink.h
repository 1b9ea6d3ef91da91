#pragma once
// Writes each frame as a .vtp, indexes it in the .pvd and logs its diagnostics row.
#include "PvdIndex.h"
#include "RunFolder.h"
#include "RunLoop.h"

namespace splat::cli {

class VtpFrameSink : public FrameSink {
 public:
  explicit VtpFrameSink(RunFolder& folder) : folder_(folder), pvd_(folder.pvdPath()) {}
  /// A restarted run: the .pvd keeps its first `frames` entries and the next frame is number `frames`.
  VtpFrameSink(RunFolder& folder, long frames) : folder_(folder), pvd_(folder.pvdPath()), count_(frames) {
    pvd_.resume(static_cast<std::size_t>(frames));
  }
  void write(const Frame& frame, const Diagnostics& diagnostics) override;
  long frames() const { return count_; }

 private:
  RunFolder& folder_;
  PvdIndex pvd_;
  long count_ = 0;
};

}  // namespace splat::cli
