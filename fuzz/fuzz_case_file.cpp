// libFuzzer target: the bytes as a case.toml, loaded as `slosh check` loads it. Seed corpus: the
// shipped cases/*/case.toml. A crash, a sanitizer report or an exception other than InputError
// (which escapes and aborts) is a defect.
#include "fuzz_inputs.hpp"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Removed at exit; never destroyed, so that the exit handler may use it.
  static const std::filesystem::path* const directory = [] {
    auto* d = new std::filesystem::path(sloshkit::fuzz::scratch_root() /
                                        ("sloshkit-fuzz-case-" + std::to_string(::getpid())));
    std::filesystem::create_directories(*d);
    return d;
  }();
  static const int cleanup_registered = std::atexit([] {
    std::error_code ignored;
    std::filesystem::remove_all(*directory, ignored);
  });
  (void)cleanup_registered;
  sloshkit::fuzz::feed_case_text(*directory,
                                 std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
