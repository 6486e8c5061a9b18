// Sweep generation (see sweep.hpp). Grid: the Cartesian product of every parameter's values, first
// parameter slowest, times the repeats. Random: `count` independent draws (SplitMix64 from the
// seed, so the same sweep file always gives the same cases on every platform).
#include "batch/sweep.hpp"

#include "batch/file_text.hpp"
#include "sloshkit/cli/case_schema.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace sloshkit::cli::batch {
namespace fs = std::filesystem;

namespace {

struct Parameter {
  std::string key; ///< dotted case.toml key
  std::vector<std::unique_ptr<toml::node>>
      grid; ///< values in grid mode, or the list in random mode
  bool is_range = false;
  double from = 0.0;
  double to = 0.0;
};

[[noreturn]] void fail(const fs::path& file, const std::string& key, const std::string& what) {
  throw std::invalid_argument(file.string() + ": key '" + key + "': " + what);
}

std::string value_text(const toml::node& node) {
  if (node.is_string()) {
    return node.value_or(std::string{});
  }
  std::ostringstream text;
  text.precision(6);
  if (const auto number = node.value<double>(); number && !node.is_boolean()) {
    text << *number;
  } else if (node.is_boolean()) {
    text << (node.value_or(false) ? "true" : "false");
  } else {
    text << "value";
  }
  return text.str();
}

/// Sets table[a][b]...[z] = value for the dotted key, creating tables on the way.
void set_dotted(toml::table& table, const std::string& key, const toml::node& value,
                const fs::path& file) {
  toml::table* current = &table;
  std::size_t begin = 0;
  while (true) {
    const std::size_t dot = key.find('.', begin);
    const std::string part = key.substr(begin, dot == std::string::npos ? dot : dot - begin);
    if (part.empty()) {
      fail(file, key, "empty component in the dotted key");
    }
    if (dot == std::string::npos) {
      current->insert_or_assign(part, value);
      return;
    }
    toml::node* next = current->get(part);
    if (next == nullptr) {
      current->insert_or_assign(part, toml::table{});
      next = current->get(part);
    }
    if (!next->is_table()) {
      fail(file, key, "'" + part + "' is not a table in the base case");
    }
    current = next->as_table();
    begin = dot + 1;
  }
}

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

double uniform01(std::uint64_t& state) {
  return static_cast<double>(splitmix64(state) >> 11) * (1.0 / 9007199254740992.0);
}

std::string safe_name(std::string name) {
  for (char& c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) {
      c = '_';
    }
  }
  return name;
}

std::string render_name(const std::string& pattern, const std::vector<Parameter>& parameters,
                        const std::vector<const toml::node*>& values, int repeat, int repeats,
                        std::size_t index) {
  std::string name;
  if (pattern.empty()) {
    char text[16];
    std::snprintf(text, sizeof text, "case-%03zu", index);
    name = text;
    for (std::size_t p = 0; p < parameters.size(); ++p) {
      name += "-" + value_text(*values[p]);
    }
    if (repeats > 1) {
      name += "-r" + std::to_string(repeat);
    }
    return safe_name(name);
  }
  name = pattern;
  const auto replace_all = [&name](const std::string& token, const std::string& text) {
    for (std::size_t at = name.find(token); at != std::string::npos;
         at = name.find(token, at + text.size())) {
      name.replace(at, token.size(), text);
    }
  };
  for (std::size_t p = 0; p < parameters.size(); ++p) {
    replace_all("{" + parameters[p].key + "}", value_text(*values[p]));
  }
  replace_all("{repeat}", std::to_string(repeat));
  char text[16];
  std::snprintf(text, sizeof text, "%03zu", index);
  replace_all("{index}", text);
  return safe_name(name);
}

void write_if_changed(const fs::path& path, const std::string& content, bool& written) {
  std::error_code error;
  if (fs::is_regular_file(path, error) && read_file(path) == content) {
    return;
  }
  write_text_atomically(path, content);
  written = true;
}

} // namespace

std::vector<GeneratedCase> generate_sweep(const fs::path& sweep_file) {
  toml::table sweep;
  try {
    sweep = toml::parse_file(sweep_file.string());
  } catch (const toml::parse_error& error) {
    std::ostringstream message;
    message << sweep_file.string() << ":" << error.source().begin.line
            << ": malformed TOML: " << error.description();
    throw std::invalid_argument(message.str());
  } catch (const std::exception& error) {
    throw std::invalid_argument(sweep_file.string() + ": " + error.what());
  }
  for (const auto& [key, value] : sweep) {
    const std::string k(key.str());
    if (k != "base" && k != "output" && k != "name" && k != "repeats" && k != "mode" &&
        k != "count" && k != "seed" && k != "parameters") {
      fail(sweep_file, k,
           "unknown; allowed: base, output, name, repeats, mode, count, seed, "
           "[parameters]");
    }
  }
  const fs::path here = sweep_file.parent_path();
  const auto base_text = sweep["base"].value<std::string>();
  if (!base_text) {
    fail(sweep_file, "base", "required: the base case directory (a string)");
  }
  const fs::path base = here / *base_text;
  if (!fs::is_regular_file(base / "case.toml")) {
    fail(sweep_file, "base", "'" + *base_text + "' has no case.toml");
  }
  const fs::path output = here / sweep["output"].value_or(std::string("sweep"));
  const std::string pattern = sweep["name"].value_or(std::string{});
  const std::int64_t repeats = sweep["repeats"].value_or(std::int64_t{1});
  if (repeats < 1 || repeats > 1000) {
    fail(sweep_file, "repeats", std::to_string(repeats) + " is not in [1, 1000]");
  }
  const std::string mode = sweep["mode"].value_or(std::string("grid"));
  if (mode != "grid" && mode != "random") {
    fail(sweep_file, "mode", "'" + mode + "' is not \"grid\" or \"random\"");
  }
  const std::int64_t count = sweep["count"].value_or(std::int64_t{0});
  if (mode == "random" && (count < 1 || count > 100000)) {
    fail(sweep_file, "count", "random mode needs count in [1, 100000]");
  }
  std::uint64_t random_state = static_cast<std::uint64_t>(sweep["seed"].value_or(std::int64_t{1}));

  std::vector<Parameter> parameters;
  if (const toml::table* table = sweep["parameters"].as_table()) {
    for (const auto& [key, node] : *table) {
      Parameter parameter;
      parameter.key = std::string(key.str());
      const std::string name = "parameters." + parameter.key;
      if (find_parameter(parameter.key) == nullptr) {
        fail(sweep_file, name,
             "'" + parameter.key + "' is not a case.toml parameter (see `slosh schema`)");
      }
      if (const toml::array* list = node.as_array()) {
        if (list->empty()) {
          fail(sweep_file, name, "an empty list");
        }
        for (const auto& value : *list) {
          value.visit([&parameter](auto&& v) {
            parameter.grid.push_back(std::unique_ptr<toml::node>(new std::decay_t<decltype(v)>(v)));
          });
        }
      } else if (const toml::table* range = node.as_table()) {
        const auto from = (*range)["from"].value<double>();
        const auto to = (*range)["to"].value<double>();
        const std::int64_t steps = (*range)["count"].value_or(std::int64_t{0});
        if (!from || !to) {
          fail(sweep_file, name, "a range needs numbers from and to");
        }
        parameter.is_range = true;
        parameter.from = *from;
        parameter.to = *to;
        if (mode == "grid") {
          if (steps < 1 || steps > 10000) {
            fail(sweep_file, name, "a grid range needs count in [1, 10000]");
          }
          for (std::int64_t i = 0; i < steps; ++i) {
            // (1 - f) from + f to hits both ends exactly.
            const double f =
                steps == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(steps - 1);
            const double value = (1.0 - f) * *from + f * *to;
            parameter.grid.push_back(std::unique_ptr<toml::node>(new toml::value<double>(value)));
          }
        }
      } else {
        fail(sweep_file, name, "must be a list of values or a range {from, to, count}");
      }
      parameters.push_back(std::move(parameter));
    }
  }

  // Every combination (grid) or draw (random) as one value per parameter.
  std::vector<std::vector<const toml::node*>> combinations;
  std::vector<std::unique_ptr<toml::node>> drawn; // owns the random draws
  if (mode == "grid") {
    combinations.emplace_back();
    for (const Parameter& parameter : parameters) {
      std::vector<std::vector<const toml::node*>> next;
      for (const auto& combination : combinations) {
        for (const auto& value : parameter.grid) {
          next.push_back(combination);
          next.back().push_back(value.get());
        }
      }
      combinations = std::move(next);
    }
  } else {
    for (std::int64_t i = 0; i < count; ++i) {
      std::vector<const toml::node*> combination;
      for (const Parameter& parameter : parameters) {
        const double u = uniform01(random_state);
        if (parameter.is_range) {
          drawn.push_back(std::make_unique<toml::value<double>>(
              parameter.from + u * (parameter.to - parameter.from)));
          combination.push_back(drawn.back().get());
        } else {
          const auto pick =
              std::min(parameter.grid.size() - 1,
                       static_cast<std::size_t>(u * static_cast<double>(parameter.grid.size())));
          combination.push_back(parameter.grid[pick].get());
        }
      }
      combinations.push_back(combination);
    }
  }
  if (combinations.size() * static_cast<std::size_t>(repeats) > 100000) {
    fail(sweep_file, "parameters", "more than 100000 cases");
  }

  std::vector<CaseSpec> specs;
  std::size_t index = 0;
  for (const auto& combination : combinations) {
    for (int repeat = 1; repeat <= repeats; ++repeat, ++index) {
      CaseSpec spec;
      spec.name =
          render_name(pattern, parameters, combination, repeat, static_cast<int>(repeats), index);
      for (std::size_t p = 0; p < parameters.size(); ++p) {
        spec.values.insert_or_assign(parameters[p].key, *combination[p]);
      }
      specs.push_back(std::move(spec));
    }
  }
  return write_cases(base, output, specs,
                     "Generated by `slosh sweep " + sweep_file.filename().string() + "` from " +
                         *base_text + "; edit the sweep file, not this.",
                     sweep_file);
}

std::vector<GeneratedCase> write_cases(const fs::path& base, const fs::path& output,
                                       const std::vector<CaseSpec>& specs,
                                       const std::string& header, const fs::path& source_file) {
  const toml::table base_case = toml::parse_file((base / "case.toml").string());
  std::vector<std::pair<fs::path, std::string>> planned;
  for (const CaseSpec& spec : specs) {
    toml::table case_table = base_case;
    for (const auto& [key, value] : spec.values) {
      set_dotted(case_table, std::string(key.str()), value, source_file);
    }
    std::ostringstream text;
    text << "# " << header << "\n" << case_table << "\n";
    planned.emplace_back(output / safe_name(spec.name), text.str());
  }
  for (std::size_t i = 0; i < planned.size(); ++i) {
    for (std::size_t j = i + 1; j < planned.size(); ++j) {
      if (planned[i].first == planned[j].first) {
        fail(source_file, "name",
             "two cases get the same directory '" + planned[i].first.filename().string() +
                 "': give every case its own name (in a sweep: put every swept key and "
                 "{repeat} in the name)");
      }
    }
  }
  std::vector<GeneratedCase> generated;
  for (const auto& [directory, case_text] : planned) {
    GeneratedCase result{directory, false};
    fs::create_directories(directory);
    for (const auto& entry : fs::directory_iterator(base)) {
      const std::string name = entry.path().filename().string();
      if (name == "out" || name == "case.toml" || !entry.is_regular_file()) {
        continue;
      }
      write_if_changed(directory / name, read_file(entry.path()), result.written);
    }
    write_if_changed(directory / "case.toml", case_text, result.written);
    generated.push_back(result);
  }
  return generated;
}

} // namespace sloshkit::cli::batch
