// libFuzzer target: the bytes as a CSV, read by the one table reader as the history readers and
// the torque and rate tables of `slosh run` use it. Seed corpus: fuzz/seeds/*.csv. A crash, a
// sanitizer report or an exception other than std::invalid_argument (which escapes and aborts) is a
// defect.
#include "fuzz_inputs.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sloshkit::fuzz::feed_csv_text(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
