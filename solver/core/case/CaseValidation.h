#pragma once
// Checks that involve several keys (ranges of single keys are checked by the schema).
#include <functional>
#include <string>
#include <utility>

#include "case/Case.h"

namespace splat {

/// Maps a key to (file, line) for messages.
using KeyLocator = std::function<std::pair<std::string, int>(const std::string&)>;

/// Throws CaseError naming the offending key when the case is inconsistent.
void validateCase(const Case& c, const KeyLocator& where);

}  // namespace splat
