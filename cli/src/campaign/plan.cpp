// Reading a campaign plan (plan.hpp). Every key is checked against the short list the plan allows,
// so a misspelt key is an error rather than silently ignored.
#include "campaign/plan.hpp"

#include "campaign/number_text.hpp"

#include "sloshkit/cli/input_error.hpp"

#include <toml++/toml.h>

#include <cctype>
#include <cmath>
#include <set>
#include <sstream>

namespace sloshkit::cli::campaign {
namespace fs = std::filesystem;

namespace {

std::string where(const fs::path& file, const toml::node* node) {
  std::ostringstream text;
  text << file.string();
  if (node != nullptr && node->source().begin.line > 0) {
    text << ":" << node->source().begin.line << ":" << node->source().begin.column;
  }
  return text.str();
}

[[noreturn]] void fail(const fs::path& file, const toml::node* node, const std::string& key,
                       const std::string& what) {
  throw InputError(where(file, node) + ": " + key + ": " + what);
}

void check_keys(const fs::path& file, const toml::table& table, const std::string& prefix,
                const std::set<std::string>& allowed) {
  for (const auto& [key, value] : table) {
    const std::string name(key.str());
    if (allowed.count(name) == 0) {
      std::string list;
      for (const std::string& a : allowed) {
        list += (list.empty() ? "" : ", ") + a;
      }
      fail(file, &value, prefix + name, "unknown key; allowed: " + list);
    }
  }
}

std::string text_value(const fs::path& file, const toml::table& table, const std::string& key,
                       const std::string& prefix, const std::optional<std::string>& fallback) {
  const toml::node* node = table.get(key);
  if (node == nullptr) {
    if (!fallback) {
      fail(file, &table, prefix + key, "required (a string)");
    }
    return *fallback;
  }
  const auto value = node->value<std::string>();
  if (!node->is_string() || !value || value->empty()) {
    fail(file, node, prefix + key, "must be a non-empty string");
  }
  return *value;
}

/// A number in [minimum, maximum] (strictly above minimum when `open_minimum`).
std::optional<double> number_value(const fs::path& file, const toml::table& table,
                                   const std::string& key, const std::string& prefix, bool required,
                                   double minimum, bool open_minimum, double maximum,
                                   const std::string& unit) {
  const toml::node* node = table.get(key);
  if (node == nullptr) {
    if (required) {
      fail(file, &table, prefix + key, "required (a number in " + unit + ")");
    }
    return std::nullopt;
  }
  const auto value = node->value<double>();
  if (!(node->is_integer() || node->is_floating_point()) || !value || !std::isfinite(*value)) {
    fail(file, node, prefix + key, "must be a finite number in " + unit);
  }
  if (*value < minimum || (open_minimum && *value == minimum) || *value > maximum) {
    std::ostringstream allowed;
    allowed << *value << " " << unit << " is out of range; allowed: " << minimum
            << (open_minimum ? " < " : " <= ") << key << " <= " << maximum;
    fail(file, node, prefix + key, allowed.str());
  }
  return value;
}

Manoeuvre read_manoeuvre(const fs::path& file, const toml::table& table, std::size_t index) {
  const std::string prefix = "manoeuvre[" + std::to_string(index) + "].";
  check_keys(file, table, prefix, {"name", "axis", "torque", "t_dur", "t_dwell", "role"});
  Manoeuvre m;
  m.axes = text_value(file, table, "axis", prefix, std::nullopt);
  if (m.axes != "x" && m.axes != "y" && m.axes != "z" && m.axes != "xyz") {
    fail(file, table.get("axis"), prefix + "axis",
         "'" + m.axes + "' is not allowed; allowed: x, y, z, xyz");
  }
  // Torque within the wheels' reach of small spacecraft; times from a fraction of a second to an
  // hour. The case loader checks the generated cases against the spacecraft's own limits.
  m.torque = *number_value(file, table, "torque", prefix, true, 0.0, true, 10.0, "N m");
  m.t_dur = *number_value(file, table, "t_dur", prefix, true, 0.0, true, 3600.0, "s");
  m.t_dwell = *number_value(file, table, "t_dwell", prefix, true, 0.0, false, 3600.0, "s");
  const std::string role = text_value(file, table, "role", prefix, std::nullopt);
  if (role == "training") {
    m.role = Role::training;
  } else if (role == "held_out") {
    m.role = Role::held_out;
  } else {
    fail(file, table.get("role"), prefix + "role",
         "'" + role + "' is not allowed; allowed: training, held_out");
  }
  m.name = text_value(file, table, "name", prefix,
                      (m.role == Role::training ? std::string("train-") : std::string("held-")) +
                          m.axes + "-" + number_text(m.torque) + "Nm-" + number_text(m.t_dur) +
                          "s-" + number_text(m.t_dwell) + "s");
  for (const char c : m.name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) {
      fail(file, table.get("name"), prefix + "name",
           "'" + m.name + "' is not a directory name; allowed: letters, digits, '-', '_', '.'");
    }
  }
  return m;
}

} // namespace

const std::vector<std::string>& known_models() {
  static const std::vector<std::string> models{
      "four_coefficient", "spring_mass",          "narx", "sindy",
      "nonlinear_emm",    "two_mode_spring_mass", "dmdc", "neural_narx"};
  return models;
}

Plan read_plan(const fs::path& file) {
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& error) {
    std::ostringstream message;
    message << file.string() << ":" << error.source().begin.line << ":"
            << error.source().begin.column << ": malformed TOML: " << error.description();
    throw InputError(message.str());
  }
  check_keys(file, root, "",
             {"base", "cases", "report", "cell_size", "start", "settle", "models", "manoeuvre"});
  Plan plan;
  plan.file = file;
  const fs::path here = file.parent_path();
  plan.base = here / text_value(file, root, "base", "", std::nullopt);
  if (!fs::is_regular_file(plan.base / "case.toml")) {
    fail(file, root.get("base"), "base", "'" + plan.base.string() + "' holds no case.toml");
  }
  plan.cases_directory = here / text_value(file, root, "cases", "", std::string("cases"));
  plan.report_directory = here / text_value(file, root, "report", "", std::string("report"));
  plan.cell_size = number_value(file, root, "cell_size", "", false, 0.0, true, 1.0, "m");
  plan.start = number_value(file, root, "start", "", false, 0.0, false, 3600.0, "s");
  plan.settle = number_value(file, root, "settle", "", false, 0.0, false, 3600.0, "s");

  const toml::node* models = root.get("models");
  if (models == nullptr || !models->is_array() || models->as_array()->empty()) {
    fail(file, models == nullptr ? &root : models, "models",
         "required: a non-empty list of model names");
  }
  std::string allowed;
  for (const std::string& model : known_models()) {
    allowed += (allowed.empty() ? "" : ", ") + model;
  }
  for (const toml::node& entry : *models->as_array()) {
    const auto name = entry.value<std::string>();
    bool known = false;
    for (const std::string& model : known_models()) {
      known = known || (name && *name == model);
    }
    if (!entry.is_string() || !known) {
      fail(file, &entry, "models",
           "'" + name.value_or(std::string("(not a string)")) +
               "' is not a model; allowed: " + allowed);
    }
    for (const std::string& earlier : plan.models) {
      if (earlier == *name) {
        fail(file, &entry, "models", "'" + *name + "' is listed twice");
      }
    }
    plan.models.push_back(*name);
  }

  const toml::node* list = root.get("manoeuvre");
  if (list == nullptr || !list->is_array_of_tables() || list->as_array()->empty()) {
    fail(file, list == nullptr ? &root : list, "manoeuvre",
         "required: one [[manoeuvre]] table per manoeuvre");
  }
  std::size_t index = 0;
  for (const toml::node& entry : *list->as_array()) {
    Manoeuvre m = read_manoeuvre(file, *entry.as_table(), index);
    for (const Manoeuvre& earlier : plan.manoeuvres) {
      if (earlier.name == m.name) {
        fail(file, &entry, "manoeuvre[" + std::to_string(index) + "].name",
             "'" + m.name + "' is used twice; every manoeuvre needs its own name");
      }
    }
    plan.manoeuvres.push_back(m);
    ++index;
  }
  std::string trained_axes;
  bool any_held_out = false;
  for (const Manoeuvre& m : plan.manoeuvres) {
    if (m.role == Role::training) {
      trained_axes += m.axes;
    } else {
      any_held_out = true;
    }
  }
  if (trained_axes.empty() || !any_held_out) {
    fail(file, list, "manoeuvre",
         "a campaign needs at least one training and one held_out manoeuvre");
  }
  index = 0;
  for (const Manoeuvre& m : plan.manoeuvres) {
    for (const char axis : m.axes) {
      if (m.role == Role::held_out && trained_axes.find(axis) == std::string::npos) {
        fail(file, list->as_array()->get(index), "manoeuvre[" + std::to_string(index) + "].axis",
             "held-out axis " + std::string(1, axis) +
                 " is excited by no training manoeuvre, so no model of it can be fitted");
      }
    }
    ++index;
  }
  return plan;
}

fs::path case_directory(const Plan& plan, const Manoeuvre& manoeuvre) {
  return plan.cases_directory / manoeuvre.name;
}

std::optional<double> run_duration(const Plan& plan, const Manoeuvre& manoeuvre) {
  if (!plan.settle) {
    return std::nullopt;
  }
  return plan.start.value_or(0.0) + 2.0 * manoeuvre.t_dur + manoeuvre.t_dwell + *plan.settle;
}

std::vector<batch::CaseSpec> case_specs(const Plan& plan) {
  std::vector<batch::CaseSpec> specs;
  for (const Manoeuvre& m : plan.manoeuvres) {
    batch::CaseSpec spec;
    spec.name = m.name;
    spec.values.insert_or_assign("excitation.kind", "bang_stop_bang");
    spec.values.insert_or_assign("excitation.axes", m.axes);
    spec.values.insert_or_assign("excitation.torque", m.torque);
    spec.values.insert_or_assign("excitation.t_dur", m.t_dur);
    spec.values.insert_or_assign("excitation.t_dwell", m.t_dwell);
    if (plan.start) {
      spec.values.insert_or_assign("excitation.start", *plan.start);
    }
    if (plan.cell_size) {
      spec.values.insert_or_assign("grid.cell_size", *plan.cell_size);
    }
    if (const auto duration = run_duration(plan, m)) {
      spec.values.insert_or_assign("run.duration", *duration);
    }
    specs.push_back(std::move(spec));
  }
  return specs;
}

} // namespace sloshkit::cli::campaign
