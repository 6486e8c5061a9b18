#pragma once
// 64-bit FNV-1a (Fowler, Noll & Vo): a fast hash to detect change in inputs and checkpoints, not a
// defence against a deliberate forgery.

#include <cstdint>
#include <cstdio>
#include <string>

namespace sloshkit::cli {

struct Fnv1a64 {
  std::uint64_t state = 14695981039346656037ull;

  void add(const std::string& bytes) {
    for (const char c : bytes) {
      state ^= static_cast<unsigned char>(c);
      state *= 1099511628211ull;
    }
  }

  /// 16 lower-case hex digits.
  std::string hex() const {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(state));
    return text;
  }
};

} // namespace sloshkit::cli
