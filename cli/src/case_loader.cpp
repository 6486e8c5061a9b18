// load_case: case.toml -> Case. Every key is checked against the schema (case_schema.cpp) in the
// order it appears in the file, then the rules between keys (case_checks.cpp) run; the first
// problem becomes one InputError naming the file, line and column, the key, the value and what is
// allowed. Nothing is written and no work is done before the whole case has passed.
#include "case_loading.hpp"
#include "sloshkit/cli/case_schema.hpp"
#include "sloshkit/cli/input_error.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>

namespace sloshkit::cli {
namespace {

namespace fs = std::filesystem;

SourcePosition position_of(const toml::source_region& region) {
  return {static_cast<int>(region.begin.line), static_cast<int>(region.begin.column)};
}

std::string kind_of(const toml::node& node) {
  switch (node.type()) {
  case toml::node_type::string:
    return "a string";
  case toml::node_type::integer:
    return "an integer";
  case toml::node_type::floating_point:
    return "a real number";
  case toml::node_type::boolean:
    return "a boolean";
  case toml::node_type::array:
    return "an array";
  case toml::node_type::table:
    return "a table";
  default:
    return "a date or time";
  }
}

/// The value as written, for messages.
std::string show(const toml::node& node) {
  if (const auto* s = node.as_string()) {
    return format_value(Value(s->get()));
  }
  if (const auto* x = node.as_floating_point()) {
    return format_value(Value(x->get()));
  }
  if (node.is_table()) {
    return "{...}";
  }
  if (const auto* array = node.as_array()) {
    std::string out = "[";
    for (const toml::node& element : *array) {
      out += (out.size() == 1 ? "" : ", ") + show(element);
    }
    return out + "]";
  }
  std::ostringstream out;
  node.visit([&out](const auto& leaf) { out << leaf; });
  return out.str();
}

std::string with_unit(const std::string& text, const std::string& unit) {
  return unit.empty() ? text : text + " " + unit;
}

class Loader {
 public:
  explicit Loader(const fs::path& file) : file_(file) {}

  [[noreturn]] void fail(const std::optional<SourcePosition>& where,
                         const std::string& message) const {
    throw InputError(at(file_, where) + ": " + message);
  }

  double real_of(const Parameter& p, const toml::node& node, SourcePosition where,
                 const std::string& expected) const {
    if (const auto* x = node.as_floating_point()) {
      return x->get();
    }
    if (const auto* i = node.as_integer()) {
      return static_cast<double>(i->get());
    }
    fail(where, p.name + " = " + show(node) + " has the wrong type; expected " + expected +
                    ", got " + kind_of(node));
  }

  /// The node as an array of three elements (vector components or matrix rows).
  const toml::array& three_elements(const Parameter& p, const toml::node& node,
                                    SourcePosition where, const std::string& expected) const {
    const toml::array* array = node.as_array();
    if (array == nullptr || array->size() != 3) {
      fail(where, p.name + " = " + show(node) + " has the wrong type; expected " + expected +
                      ", got " +
                      (array ? "an array of " + std::to_string(array->size()) + " elements"
                             : kind_of(node)));
    }
    return *array;
  }

  Eigen::Vector3d vector_of(const Parameter& p, const toml::node& node, SourcePosition where,
                            const std::string& expected) const {
    const toml::array& array = three_elements(p, node, where, expected);
    Eigen::Vector3d v;
    for (std::size_t k = 0; k < 3; ++k) {
      const toml::node& element = *array.get(k);
      if (!element.is_number()) {
        fail(where, p.name + " = " + show(node) + " has the wrong type; expected " + expected +
                        ", got an array holding " + kind_of(element));
      }
      v[static_cast<int>(k)] = real_of(p, element, where, expected);
    }
    return v;
  }

  /// The node as the parameter's Value, its type and range checked.
  Value convert(const Parameter& p, const toml::node& node, SourcePosition where) const {
    const std::string expected = p.describe_allowed();
    const std::string out_of_range =
        p.name + " = " + with_unit(show(node), p.unit) + " is out of range; allowed: ";
    switch (p.type) {
    case ParameterType::real: {
      const double x = real_of(p, node, where, expected);
      if (!std::isfinite(x)) {
        fail(where, out_of_range + "a finite number" +
                        (p.range.unbounded() ? "" : ", " + with_unit(p.range.describe(), p.unit)));
      }
      if (!p.range.contains(x)) {
        fail(where, out_of_range + with_unit(p.range.describe(), p.unit));
      }
      return x;
    }
    case ParameterType::integer: {
      const auto* i = node.as_integer();
      if (i == nullptr) {
        fail(where, p.name + " = " + show(node) + " has the wrong type; expected " + expected +
                        ", got " + kind_of(node));
      }
      if (!p.range.contains(static_cast<double>(i->get()))) {
        fail(where, out_of_range + with_unit(p.range.describe(), p.unit));
      }
      return i->get();
    }
    case ParameterType::boolean: {
      const auto* b = node.as_boolean();
      if (b == nullptr) {
        fail(where, p.name + " = " + show(node) + " has the wrong type; expected " + expected +
                        ", got " + kind_of(node));
      }
      return b->get();
    }
    case ParameterType::text:
    case ParameterType::choice:
    case ParameterType::file:
    case ParameterType::directory: {
      const auto* s = node.as_string();
      if (s == nullptr) {
        fail(where, p.name + " = " + show(node) + " has the wrong type; expected " + expected +
                        ", got " + kind_of(node));
      }
      const std::string& text = s->get();
      if (p.type == ParameterType::choice &&
          std::find(p.choices.begin(), p.choices.end(), text) == p.choices.end()) {
        const std::string guess = nearest_name(text, p.choices);
        fail(where, p.name + " = " + show(node) + " is not allowed; allowed: " + expected +
                        (guess.empty() ? "" : " (did you mean \"" + guess + "\"?)"));
      }
      if (p.type == ParameterType::file && !text.empty()) {
        const fs::path resolved = file_.parent_path() / text;
        if (!fs::is_regular_file(resolved)) {
          fail(where, p.name + " = " + show(node) + ": no such file (looked for " +
                          resolved.string() + "); allowed: " + expected);
        }
      }
      return text;
    }
    case ParameterType::vector3: {
      const Eigen::Vector3d v = vector_of(p, node, where, expected);
      for (int k = 0; k < 3; ++k) {
        if (!std::isfinite(v[k])) {
          fail(where, out_of_range + "finite components");
        }
        if (!p.range.contains(v[k])) {
          fail(where, out_of_range + "each component " + with_unit(p.range.describe(), p.unit));
        }
      }
      return v;
    }
    case ParameterType::matrix3: {
      const toml::array& rows = three_elements(p, node, where, expected);
      Eigen::Matrix3d m;
      for (std::size_t row = 0; row < 3; ++row) {
        const Eigen::Vector3d r = vector_of(p, *rows.get(row), where, expected);
        if (!r.allFinite()) {
          fail(where, out_of_range + "finite components");
        }
        m.row(static_cast<int>(row)) = r.transpose();
      }
      return m;
    }
    }
    fail(where, p.name + ": parameter of unknown type");
  }

  /// A key that is not in the schema: say what was probably meant.
  [[noreturn]] void unknown_key(const std::string& section, const std::string& key,
                                const toml::node& node, SourcePosition where) const {
    std::vector<std::string> same_section;
    std::vector<std::string> everywhere;
    std::string elsewhere;
    for (const Parameter& p : case_schema()) {
      everywhere.push_back(p.name);
      if (p.section() == section) {
        same_section.push_back(p.key());
      } else if (p.key() == key && elsewhere.empty()) {
        elsewhere = p.name;
      }
    }
    std::string hint;
    if (const std::string guess = nearest_name(key, same_section); !guess.empty()) {
      hint = "did you mean '" + section + "." + guess + "'?";
    } else if (!elsewhere.empty()) {
      hint = "did you mean '" + elsewhere + "' (it belongs in [" +
             elsewhere.substr(0, elsewhere.find('.')) + "])?";
    } else if (const std::string anywhere = nearest_name(section + "." + key, everywhere);
               !anywhere.empty()) {
      hint = "did you mean '" + anywhere + "'?";
    } else {
      std::string list;
      for (const std::string& k : same_section) {
        list += (list.empty() ? "" : ", ") + k;
      }
      hint = "the keys of [" + section + "] are: " + list;
    }
    fail(where, "unknown key '" + section + "." + key + "' = " + show(node) + "; " + hint +
                    " (`slosh schema` lists every key)");
  }

  [[noreturn]] void unknown_section(const std::string& name, const toml::node& node,
                                    SourcePosition where) const {
    std::vector<std::string> names;
    std::string list;
    for (const Section& s : case_sections()) {
      names.push_back(s.name);
      list += (list.empty() ? "[" : ", [") + s.name + "]";
    }
    if (const toml::array* array = node.as_array();
        array != nullptr && array->is_array_of_tables()) {
      fail(where, "[[" + name + "]] is an array of tables; allowed: one table per section, [" +
                      name + "]");
    }
    if (!node.is_table()) {
      // A key outside any section.
      std::string home;
      for (const Parameter& p : case_schema()) {
        if (p.key() == name) {
          home = p.name;
          break;
        }
      }
      fail(where, "key '" + name + "' = " + show(node) + " is outside any section; " +
                      (home.empty() ? "every key belongs in one of " + list
                                    : "did you mean '" + home + "' (under [" +
                                          home.substr(0, home.find('.')) + "])?"));
    }
    if (name == "program") {
      fail(where, "section [program] is written by slosh into out/resolved.toml and is not an "
                  "input; remove it");
    }
    const std::string guess = nearest_name(name, names);
    fail(where, "unknown section [" + name + "]; " +
                    (guess.empty() ? "" : "did you mean [" + guess + "]? ") + "allowed: " + list);
  }

 private:
  fs::path file_;
};

struct Entry {
  std::string section;
  std::string key;
  const toml::node* node;
  SourcePosition where;       ///< of the key
  SourcePosition value_where; ///< of the value
};

} // namespace

std::string at(const fs::path& file, const std::optional<SourcePosition>& position) {
  if (!position) {
    return file.string();
  }
  return file.string() + ":" + std::to_string(position->line) + ":" +
         std::to_string(position->column);
}

std::string key_location(const Case& the_case, const std::string& key) {
  const auto found = the_case.positions.find(key);
  return at(the_case.file, found == the_case.positions.end()
                               ? std::nullopt
                               : std::optional<SourcePosition>(found->second));
}

Case load_case(const fs::path& directory) {
  const std::string case_is = "a case is a directory holding case.toml";
  if (!fs::exists(directory)) {
    throw InputError(directory.string() + ": no such case directory (" + case_is + ")");
  }
  if (!fs::is_directory(directory)) {
    throw InputError(directory.string() + ": not a directory (" + case_is + ")");
  }
  const fs::path file = directory / "case.toml";
  if (!fs::is_regular_file(file)) {
    throw InputError(file.string() + ": no such file (" + case_is + ")");
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) {
    throw InputError(file.string() + ": cannot be read");
  }

  toml::table table;
  try {
    table = toml::parse(text.str(), file.string());
  } catch (const toml::parse_error& e) {
    throw InputError(at(file, position_of(e.source())) +
                     ": malformed TOML: " + std::string(e.description()));
  }

  const Loader loader(file);
  Case result;
  result.directory = directory;
  result.file = file;
  for (const Parameter& p : case_schema()) {
    if (p.presence == Presence::defaulted) {
      p.store(result, p.default_value);
    }
  }

  // Every key of every section, in the order written.
  std::vector<Entry> entries;
  for (auto&& [section_key, section_node] : table) {
    const std::string section(section_key.str());
    const SourcePosition section_at = position_of(section_key.source());
    const bool known = std::any_of(case_sections().begin(), case_sections().end(),
                                   [&](const Section& s) { return s.name == section; });
    if (!known || !section_node.is_table()) {
      loader.unknown_section(section, section_node, section_at);
    }
    for (auto&& [key, node] : *section_node.as_table()) {
      entries.push_back({section, std::string(key.str()), &node, position_of(key.source()),
                         position_of(node.source())});
    }
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.where.line != b.where.line ? a.where.line < b.where.line
                                        : a.where.column < b.where.column;
  });

  KeyPositions positions;
  for (const Entry& entry : entries) {
    const Parameter* p = find_parameter(entry.section + "." + entry.key);
    if (p == nullptr) {
      loader.unknown_key(entry.section, entry.key, *entry.node, entry.where);
    }
    p->store(result, loader.convert(*p, *entry.node, entry.value_where));
    positions[p->name] = entry.value_where;
  }
  for (const Parameter& p : case_schema()) {
    if (p.presence == Presence::required && positions.count(p.name) == 0) {
      loader.fail(std::nullopt, "missing required key '" + p.name + "' (" + p.help +
                                    "); allowed: " + p.describe_allowed());
    }
  }
  check_case_rules(result, positions);
  result.positions = std::move(positions);
  return result;
}

} // namespace sloshkit::cli
