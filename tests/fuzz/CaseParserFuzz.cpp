// libFuzzer target of the case parser: any bytes given as a case file must either read as a Case or
// be refused with a CaseError, never crash, hang or touch memory it does not own (built with
// -fsanitize=fuzzer,address,undefined: tests/fuzz/CMakeLists.txt; run by .ci/run for a bounded time
// from the seed corpus cases/ + tests/data/bad/cases).
#include <cstddef>
#include <cstdint>
#include <string>

#include "case/CaseReader.h"
#include "common/Error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // base_dir: material files resolve against the shipped cases, as for a case file in cases/.
    (void)splat::readCaseString(text, "fuzz.toml", {}, SPLAT_SOURCE_DIR "/cases");
  } catch (const splat::CaseError&) {
    // refused with a message: the expected outcome for most inputs
  }
  return 0;
}
