// A seeded mutation loop over the readers of user files, for machines without libFuzzer.
//
//   mutation_fuzz --count N [--seed S] SEED_FILE...
//
// Each seed ending in .toml is a case file (its directory's other files are copied beside the
// mutants, so that references to model and table files resolve); any other seed is a CSV. Input i
// is seed i mod (number of seeds) with 1 to 4 mutations drawn from a generator seeded by (S, i), so
// any input can be replayed from its index. The mutations are the ones hand probes make: a flipped
// bit, an inserted byte or TOML/CSV token, a deleted range, a duplicated, deleted or swapped line,
// a number replaced by a huge, tiny, negative, NaN or infinite value, a repeated chunk, a
// truncation. Every input must be accepted or refused with the reader's documented error within 1
// s: another exception or a slow input writes the input to mutation_fuzz-failure.txt and exits 1; a
// hang past 10 s aborts (a watchdog thread) naming the file that holds the input. Exit 0 prints the
// count, wall time and slowest input.

#include "fuzz_inputs.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kMaxInputBytes = 1 << 16;
constexpr double kInputTimeLimitSeconds = 1.0;

struct Seed {
  fs::path file;
  std::string text;
  bool is_case = false;
  fs::path case_directory; ///< the scratch directory its mutants are loaded from
};

const std::array<const char*, 16> kValues = {"1e308",
                                             "-1e308",
                                             "1e400",
                                             "nan",
                                             "-nan",
                                             "inf",
                                             "-inf",
                                             "0",
                                             "-0",
                                             "-1",
                                             "4.9e-324",
                                             "1e-300",
                                             "99999999999999999999999999",
                                             "0x1p+1024",
                                             "+",
                                             "1e"};

const std::array<const char*, 22> kTokens = {
    "=",        "[",      "]",       "\"",      "'",        ",",
    ",,",       "\n",     "\r\n",    "#",       "[tank]\n", "[[pads.layout]]\n",
    "'''",      "\"\"\"", "\\u0000", "{",       "}",        "a.b.c = 1\n",
    "time [s]", "[ms]",   "\t",      "\xff\xfe"};

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : random_(seed) {}

  std::string mutate(std::string text) {
    const int count = 1 + below(4);
    for (int m = 0; m < count; ++m) {
      apply(text, below(10));
      if (text.size() > kMaxInputBytes) {
        text.resize(kMaxInputBytes);
      }
    }
    return text;
  }

 private:
  int below(std::size_t n) {
    return n == 0 ? 0 : static_cast<int>(random_() % static_cast<std::uint64_t>(n));
  }
  std::size_t position(const std::string& text) { return below(text.size() + 1); }

  /// [begin, end) of the line holding a random position (end past the newline).
  std::pair<std::size_t, std::size_t> line(const std::string& text) {
    const std::size_t at = text.empty() ? 0 : static_cast<std::size_t>(below(text.size()));
    const std::size_t newline = at == 0 ? std::string::npos : text.rfind('\n', at - 1);
    const std::size_t begin = newline == std::string::npos ? 0 : newline + 1;
    const std::size_t next = text.find('\n', at);
    return {begin, next == std::string::npos ? text.size() : next + 1};
  }

  void apply(std::string& text, int kind) {
    switch (kind) {
    case 0: // flip a bit
      if (!text.empty()) {
        text[below(text.size())] ^= static_cast<char>(1 << below(8));
      }
      break;
    case 1: // insert a byte
      text.insert(position(text), 1, static_cast<char>(below(256)));
      break;
    case 2: { // delete a range of up to 16 bytes
      const std::size_t at = position(text);
      text.erase(at, 1 + below(16));
      break;
    }
    case 3: { // duplicate a line
      const auto [begin, end] = line(text);
      text.insert(begin, text.substr(begin, end - begin));
      break;
    }
    case 4: { // delete a line
      const auto [begin, end] = line(text);
      text.erase(begin, end - begin);
      break;
    }
    case 5: { // swap two lines
      auto a = line(text);
      auto b = line(text);
      if (a.first > b.first) {
        std::swap(a, b);
      }
      if (a.second <= b.first) {
        const std::string second = text.substr(b.first, b.second - b.first);
        const std::string first = text.substr(a.first, a.second - a.first);
        text.replace(b.first, b.second - b.first, first);
        text.replace(a.first, a.second - a.first, second);
      }
      break;
    }
    case 6: { // replace a number by an extreme or non-finite value
      std::vector<std::size_t> starts;
      for (std::size_t i = 0; i < text.size(); ++i) {
        const bool digit = text[i] >= '0' && text[i] <= '9';
        const bool after_digit = i > 0 && ((text[i - 1] >= '0' && text[i - 1] <= '9') ||
                                           text[i - 1] == '.' || text[i - 1] == '-');
        if (digit && !after_digit) {
          starts.push_back(i);
        }
      }
      if (!starts.empty()) {
        const std::size_t begin = starts[below(starts.size())];
        std::size_t end = begin;
        while (end < text.size() &&
               std::string("0123456789.eE+-xp").find(text[end]) != std::string::npos) {
          ++end;
        }
        text.replace(begin, end - begin, kValues[below(kValues.size())]);
      }
      break;
    }
    case 7: // insert a token
      text.insert(position(text), kTokens[below(kTokens.size())]);
      break;
    case 8: { // repeat a chunk of up to 4 kB up to 8 times
      const std::size_t begin = position(text);
      const std::string chunk = text.substr(begin, 1 + below(4096));
      const std::size_t at = position(text);
      for (int r = below(8); r >= 0; --r) {
        text.insert(at, chunk);
      }
      break;
    }
    default: // truncate
      text.resize(position(text));
      break;
    }
  }

  std::mt19937_64 random_;
};

std::string read_all(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int usage() {
  std::cerr << "usage: mutation_fuzz --count N [--seed S] SEED_FILE...\n";
  return 2;
}

} // namespace

int main(int argc, char** argv) {
  long long count = 0;
  std::uint64_t base_seed = 1;
  std::vector<Seed> seeds;
  for (int a = 1; a < argc; ++a) {
    const std::string argument = argv[a];
    if (argument == "--count" && a + 1 < argc) {
      count = std::atoll(argv[++a]);
    } else if (argument == "--seed" && a + 1 < argc) {
      base_seed = std::strtoull(argv[++a], nullptr, 10);
    } else if (fs::is_regular_file(argument)) {
      seeds.push_back(
          {argument, read_all(argument), fs::path(argument).extension() == ".toml", {}});
    } else {
      std::cerr << "mutation_fuzz: " << argument << ": not an option or a seed file\n";
      return usage();
    }
  }
  if (count <= 0 || seeds.empty()) {
    return usage();
  }
  const fs::path scratch = sloshkit::fuzz::scratch_root() /
                           ("sloshkit-mutation-fuzz-" + std::to_string(std::random_device{}()));
  const fs::path current_input = scratch / "input.txt";
  fs::create_directories(scratch);
  for (std::size_t s = 0; s < seeds.size(); ++s) {
    if (!seeds[s].is_case) {
      continue;
    }
    seeds[s].case_directory = scratch / ("case" + std::to_string(s));
    fs::create_directories(seeds[s].case_directory);
    for (const auto& entry : fs::directory_iterator(seeds[s].file.parent_path())) {
      if (entry.is_regular_file() && entry.path().filename() != "case.toml") {
        fs::copy_file(entry.path(), seeds[s].case_directory / entry.path().filename());
      }
    }
  }

  // The watchdog: an input still running after 10 s is a hang the loop cannot report itself.
  std::atomic<long long> input_started_ns{0};
  std::atomic<bool> done{false};
  std::thread watchdog([&] {
    while (!done) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      const long long started = input_started_ns;
      const long long now = Clock::now().time_since_epoch().count();
      if (started != 0 && now - started > 10'000'000'000LL) {
        std::cerr << "mutation_fuzz: an input has run for 10 s (it is " << current_input.string()
                  << ")\n";
        std::abort();
      }
    }
  });

  const auto began = Clock::now();
  double slowest = 0.0;
  long long slowest_index = 0;
  long long case_inputs = 0;
  long long fed = 0;
  int status = 0;
  for (long long i = 0; i < count && status == 0; ++i) {
    const Seed& seed = seeds[static_cast<std::size_t>(i % static_cast<long long>(seeds.size()))];
    Mutator mutator(base_seed * 0x9e3779b97f4a7c15ull + static_cast<std::uint64_t>(i));
    const std::string input = mutator.mutate(seed.text);
    std::ofstream(current_input, std::ios::binary | std::ios::trunc) << input;
    const auto start = Clock::now();
    input_started_ns = start.time_since_epoch().count();
    std::string failure;
    try {
      if (seed.is_case) {
        ++case_inputs;
        sloshkit::fuzz::feed_case_text(seed.case_directory, input);
      } else {
        sloshkit::fuzz::feed_csv_text(input);
      }
    } catch (const std::exception& e) {
      failure = std::string("an undocumented exception: ") + e.what();
    }
    input_started_ns = 0;
    ++fed;
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (seconds > slowest) {
      slowest = seconds;
      slowest_index = i;
    }
    if (failure.empty() && seconds > kInputTimeLimitSeconds) {
      failure = "took " + std::to_string(seconds) + " s";
    }
    if (!failure.empty()) {
      std::ofstream("mutation_fuzz-failure.txt", std::ios::binary) << input;
      std::cerr << "mutation_fuzz: input " << i << " (seed " << seed.file.string() << ", --seed "
                << base_seed << "): " << failure << "; the input is in mutation_fuzz-failure.txt\n";
      status = 1;
    }
  }
  done = true;
  watchdog.join();
  fs::remove_all(scratch);
  const double wall = std::chrono::duration<double>(Clock::now() - began).count();
  std::printf(
      "mutation_fuzz: %lld inputs (%lld case files, %lld CSV) in %.1f s; slowest input %lld "
      "took %.4f s\n",
      count, case_inputs, count - case_inputs, wall, slowest_index, slowest);
  return status;
}
