// libFuzzer target: the bytes as a case.toml, loaded as `slosh check` loads it. Seed corpus: the
// shipped cases/*/case.toml. A crash, a sanitizer report or an exception other than InputError
// (which escapes and aborts) is a defect.
#include "fuzz_inputs.hpp"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path directory = [] {
    const std::filesystem::path d = std::filesystem::temp_directory_path() /
                                    ("sloshkit-fuzz-case-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  sloshkit::fuzz::feed_case_text(directory, std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
