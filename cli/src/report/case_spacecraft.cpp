// The sensor suite and I_sat from case.toml for the sizing checks (see case_spacecraft.hpp).
#include "report/case_spacecraft.hpp"

#include <CLI/CLI.hpp>
#include <Eigen/Eigenvalues>
#include <toml++/toml.h>

#include <fstream>
#include <stdexcept>
#include <vector>

namespace sloshkit::cli::report {

sizing::SensorSuite sensor_suite_of_option(const std::string& path, const std::string& command) {
  if (path.empty()) {
    return sizing::spicesat_sensor_suite();
  }
  std::ifstream in(path);
  if (!in) {
    throw CLI::RuntimeError("slosh " + command + ": cannot read " + path, 2);
  }
  try {
    return sizing::read_sensor_suite(in, path);
  } catch (const std::invalid_argument& error) {
    throw CLI::RuntimeError("slosh " + command + ": " + error.what(), 2);
  }
}

std::string apply_case_spacecraft(const std::filesystem::path& case_dir,
                                  sizing::SensorSuite& suite) {
  toml::table table;
  try {
    table = toml::parse_file((case_dir / "case.toml").string());
  } catch (const std::exception&) {
    return "";
  }
  const toml::array* inertia = table["spacecraft"]["inertia"].as_array();
  if (inertia == nullptr || !table["spacecraft"]["inertia_includes_liquid"].value_or(true)) {
    return "";
  }
  std::vector<double> values;
  bool numbers = true;
  const auto take = [&values, &numbers](const toml::node& entry) {
    const auto v = entry.value<double>();
    numbers = numbers && v.has_value() && !entry.is_boolean();
    values.push_back(v.value_or(0.0));
  };
  for (const toml::node& element : *inertia) {
    if (const toml::array* row = element.as_array()) {
      for (const toml::node& entry : *row) {
        take(entry);
      }
    } else {
      take(element);
    }
  }
  Eigen::Matrix3d matrix = Eigen::Matrix3d::Zero();
  if (numbers && values.size() == 9) {
    for (int i = 0; i < 9; ++i) {
      matrix(i / 3, i % 3) = values[static_cast<std::size_t>(i)];
    }
  } else if (numbers && values.size() == 3) {
    matrix.diagonal() = Eigen::Vector3d(values[0], values[1], values[2]);
  } else {
    return "case.toml spacecraft.inertia is not 3 or 9 numbers: sensors.toml I_sat used";
  }
  if (!matrix.isApprox(matrix.transpose(), 1e-12) ||
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(matrix).eigenvalues().minCoeff() <= 0.0) {
    return "case.toml spacecraft.inertia is not symmetric positive definite: sensors.toml I_sat "
           "used";
  }
  suite.spacecraft.inertia = matrix;
  return "I_sat from case.toml spacecraft.inertia";
}

} // namespace sloshkit::cli::report
