// libFuzzer target of the checkpoint reader (common/StateArchive.h): any bytes given as checkpoint.bin
// must either read as a state, every entry then readable as what it holds, or be refused with a
// StateError -- never crash, hang, allocate without bound or touch memory it does not own. Every input
// passes the checksum here (the fuzzer cannot forge FNV-1a), so the entry parser is what is exercised;
// run by .ci/run for a bounded time.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/StateArchive.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  // Make the trailing checksum right, so that the parse goes past it.
  if (bytes.size() >= 8) {
    const std::uint64_t sum = splat::fnv1a64(bytes.substr(0, bytes.size() - 8));
    bytes.replace(bytes.size() - 8, 8, reinterpret_cast<const char*>(&sum), 8);
  }
  try {
    const splat::StateArchive a = splat::StateArchive::parse(bytes, "fuzz.bin");
    // Every entry read as each type: the right one returns it, the others refuse with a StateError.
    auto attempt = [](auto&& read) {
      try {
        (void)read();
      } catch (const splat::StateError&) {
      }
    };
    for (const auto& key : a.keys()) {
      attempt([&] { return a.doubles(key); });
      attempt([&] { return a.ints(key); });
      attempt([&] { return a.getDouble(key); });
      attempt([&] { return a.text(key); });
    }
  } catch (const splat::StateError&) {
    // refused with a message: the expected outcome for most inputs
  }
  return 0;
}
