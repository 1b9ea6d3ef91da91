#include "VtpFrameSink.h"

#include <cstdio>

#include "FrameWriter.h"
#include "common/Error.h"

namespace splat::cli {

void VtpFrameSink::write(const Frame& frame, const Diagnostics& diagnostics) {
  const std::string rel = folder_.frameFile(count_);
  const std::string path = folder_.dir() + "/" + rel;
  writeFrameVtp(frame, path);  // the frame first, then the index that names it
  try {
    pvd_.add(frame.time, rel);
  } catch (const OutputError&) {
    std::remove(path.c_str());  // not indexed: the folder holds only frames the index names
    throw;
  }
  folder_.appendDiagnostics(diagnostics);
  ++count_;
}

}  // namespace splat::cli
