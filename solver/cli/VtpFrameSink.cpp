#include "VtpFrameSink.h"

#include "FrameWriter.h"

namespace splat::cli {

void VtpFrameSink::write(const Frame& frame, const Diagnostics& diagnostics) {
  const std::string rel = folder_.frameFile(count_);
  writeFrameVtp(frame, folder_.dir() + "/" + rel);  // the frame first, then the index that names it
  pvd_.add(frame.time, rel);
  folder_.appendDiagnostics(diagnostics);
  ++count_;
}

}  // namespace splat::cli
