// libFuzzer target: the bytes as a CSV, read by the history readers of identify and sizing and by
// the table reader of `slosh run`. Seed corpus: fuzz/seeds/*.csv. A crash, a sanitizer report or
// an exception other than std::invalid_argument (which escapes and aborts) is a defect.
#include "fuzz_inputs.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sloshkit::fuzz::feed_csv_text(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
