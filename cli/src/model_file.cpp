// The plant model files of `slosh run` (model_file.hpp): the four-coefficient EMM file and the
// spring-mass files, the pendulum plant's own and the one `slosh identify --model spring_mass`
// writes (Abramson, NASA SP-106 (1966) ch. 6: one slosh mode as a spring-mass analogue), and the
// nonlinear EMM file `slosh campaign` writes.
#include "model_file.hpp"

#include "sloshkit/cli/input_error.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <optional>
#include <set>
#include <sstream>
#include <string>

namespace sloshkit::cli {
namespace {

namespace fs = std::filesystem;

toml::table parse_model_file(const fs::path& file) {
  try {
    return toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream message;
    message << file.string() << ":" << e.source().begin.line << ":" << e.source().begin.column
            << ": " << e.description();
    throw InputError(message.str());
  }
}

void reject_unknown_keys(const toml::table& table, const std::set<std::string>& allowed,
                         const fs::path& file, const std::string& prefix) {
  for (const auto& [key, node] : table) {
    const std::string name(key.str());
    if (allowed.count(name) == 0) {
      std::string list;
      for (const std::string& a : allowed) {
        list += (list.empty() ? "" : ", ") + a;
      }
      throw InputError(file.string() + ": unknown key '" + prefix + name + "' (allowed: " + list +
                       ")");
    }
  }
}

double required_number(const toml::table& table, const std::string& key, const fs::path& file,
                       const std::string& prefix) {
  const std::optional<double> value = table[key].value<double>();
  if (!value) {
    throw InputError(file.string() + ": missing or non-numeric key '" + prefix + key + "'");
  }
  return *value;
}

Eigen::Vector3d required_vector(const toml::table& table, const std::string& key,
                                const fs::path& file) {
  const toml::array* array = table[key].as_array();
  if (array == nullptr || array->size() != 3) {
    throw InputError(file.string() + ": key '" + key + "' must be an array of three numbers");
  }
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::optional<double> x = (*array)[i].value<double>();
    if (!x) {
      throw InputError(file.string() + ": key '" + key + "' must be an array of three numbers");
    }
    v(static_cast<Eigen::Index>(i)) = *x;
  }
  return v;
}

void require_model(const toml::table& table, const std::string& expected, const fs::path& file) {
  const std::optional<std::string> model = table["model"].value<std::string>();
  if (!model || *model != expected) {
    throw InputError(file.string() + ": key 'model' must be \"" + expected + "\", got " +
                     (model ? "\"" + *model + "\"" : std::string("nothing")));
  }
}

} // namespace

coupling::EmmModel read_emm_model(const fs::path& file) {
  const toml::table table = parse_model_file(file);
  if (table["model"].value<std::string>() == std::optional<std::string>("spring_mass")) {
    throw InputError(file.string() +
                     ": a model = \"spring_mass\" file is for plant.kind = "
                     "\"pendulum\"; plant.kind = \"emm\" needs model = \"four_coefficient\"");
  }
  reject_unknown_keys(table, {"model", "x", "y", "z"}, file, "");
  require_model(table, "four_coefficient", file);
  coupling::EmmModel model;
  const char* axes[] = {"x", "y", "z"};
  for (std::size_t i = 0; i < 3; ++i) {
    const toml::table* axis = table[axes[i]].as_table();
    if (table.contains(axes[i]) && axis == nullptr) {
      throw InputError(file.string() + ": '" + axes[i] + "' must be a table [" + axes[i] + "]");
    }
    if (axis == nullptr) {
      continue;
    }
    const std::string prefix = std::string(axes[i]) + ".";
    reject_unknown_keys(*axis, {"A_s", "B_s", "C_s", "K_s"}, file, prefix);
    model.axes[i] = coupling::EmmAxisCoefficients{
        required_number(*axis, "A_s", file, prefix), required_number(*axis, "B_s", file, prefix),
        required_number(*axis, "C_s", file, prefix), required_number(*axis, "K_s", file, prefix)};
  }
  try {
    coupling::validate(model);
  } catch (const std::invalid_argument& e) {
    throw InputError(file.string() + ": " + e.what());
  }
  return model;
}

namespace {

// The file `slosh identify --model spring_mass` writes (see model_file.hpp).
coupling::SpringMassParams read_identified_spring_mass(const toml::table& table,
                                                       const fs::path& file,
                                                       const Eigen::Vector3d& tank_centre) {
  reject_unknown_keys(table, {"model", "x", "y", "z"}, file, "");
  const char* names[] = {"x", "y", "z"};
  int fitted = -1;
  for (int i = 0; i < 3; ++i) {
    if (!table.contains(names[i])) {
      continue;
    }
    if (table[names[i]].as_table() == nullptr) {
      throw InputError(file.string() + ": '" + names[i] + "' must be a table [" + names[i] + "]");
    }
    if (fitted >= 0) {
      throw InputError(file.string() + ": tables [" + names[fitted] + "] and [" + names[i] +
                       "]: the pendulum plant is one slosh mass; keep the table of one axis");
    }
    fitted = i;
  }
  const toml::table& axis_table = *table[names[fitted]].as_table();
  const std::string prefix = std::string(names[fitted]) + ".";
  reject_unknown_keys(axis_table, {"slosh_mass", "natural_frequency", "damping_ratio", "lever_arm"},
                      file, prefix);
  coupling::SpringMassParams p;
  p.mass = required_number(axis_table, "slosh_mass", file, prefix);
  p.natural_frequency = required_number(axis_table, "natural_frequency", file, prefix);
  p.damping_ratio = required_number(axis_table, "damping_ratio", file, prefix);
  const double lever_arm = required_number(axis_table, "lever_arm", file, prefix);
  p.normal_axis = Eigen::Vector3d::Unit(fitted);
  p.attachment_point = tank_centre;
  const Eigen::Vector3d radial = tank_centre - tank_centre(fitted) * p.normal_axis;
  if (!(std::abs(radial.norm() - lever_arm) <= 1e-3 * lever_arm)) {
    std::ostringstream message;
    message << file.string() << ": " << prefix << "lever_arm = " << lever_arm
            << " m, but the tank centre (tank.centre_from_cog) is " << radial.norm()
            << " m from the " << names[fitted] << " axis; refit with slosh identify --lever-arm "
            << radial.norm();
    throw InputError(message.str());
  }
  return p;
}

} // namespace

coupling::SpringMassParams read_pendulum_model(const fs::path& file,
                                               const Eigen::Vector3d& tank_centre) {
  const toml::table table = parse_model_file(file);
  require_model(table, "spring_mass", file);
  if (table.contains("x") || table.contains("y") || table.contains("z")) {
    return read_identified_spring_mass(table, file, tank_centre);
  }
  reject_unknown_keys(
      table,
      {"model", "mass", "natural_frequency", "damping_ratio", "attachment_point", "normal_axis"},
      file, "");
  coupling::SpringMassParams p;
  p.mass = required_number(table, "mass", file, "");
  p.natural_frequency = required_number(table, "natural_frequency", file, "");
  p.damping_ratio = required_number(table, "damping_ratio", file, "");
  p.attachment_point = required_vector(table, "attachment_point", file);
  p.normal_axis = required_vector(table, "normal_axis", file);
  return p;
}

coupling::NonlinearEmmParams read_nonlinear_emm_model(const fs::path& file) {
  const toml::table table = parse_model_file(file);
  require_model(table, "nonlinear_emm", file);
  reject_unknown_keys(table,
                      {"model", "total_mass", "slosh_mass", "natural_frequency", "damping_ratio",
                       "rest_position", "non_rotating_inertia"},
                      file, "");
  coupling::NonlinearEmmParams p;
  required_number(table, "total_mass", file, ""); // the fit's; the loop takes the case's masses
  p.slosh_mass = required_number(table, "slosh_mass", file, "");
  p.natural_frequency = required_vector(table, "natural_frequency", file);
  p.damping_ratio = required_vector(table, "damping_ratio", file);
  p.rest_position = required_vector(table, "rest_position", file);
  p.non_rotating_inertia = required_vector(table, "non_rotating_inertia", file);
  return p;
}

} // namespace sloshkit::cli
