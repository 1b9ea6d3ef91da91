#pragma once
// Writes a file whole or not at all: the content goes to `path.tmp`, every write and the close are
// checked, and only then is it renamed over `path`. A full disk (ENOSPC, EDQUOT) is named as such, the
// temporary file is removed and `path` keeps its previous content, so an index never names a
// truncated frame and a truncated index never replaces a good one.
#include <string>
#include <string_view>

namespace splat {

/// Throws OutputError naming the file and the reason (for a full disk: "the disk is full").
void writeFileAtomically(const std::string& path, std::string_view content);

/// "No space left on device: the disk is full" for ENOSPC / EDQUOT, else strerror(err).
std::string describeWriteError(int err);

}  // namespace splat
