// The NARX model file (narx_model_file.hpp).
#include "sloshkit/identify/narx_model_file.hpp"

#include "sloshkit/table/numeric_csv.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sloshkit::identify {
namespace {

[[noreturn]] void fail(int line, const std::string& what) {
  throw std::invalid_argument("line " + std::to_string(line) + ": " + what);
}

// The number after `key` on the structure line.
double structure_value(const std::string& line, const std::string& key) {
  const std::size_t at = line.find(key + " ");
  if (at == std::string::npos) {
    fail(1, "no '" + key +
                "' in the structure line (expected '# polynomial NARX: ...; output "
                "lags N, input lags N, input degree N, sample step T s')");
  }
  std::istringstream in(line.substr(at + key.size()));
  double value = std::numeric_limits<double>::quiet_NaN();
  in >> value;
  if (!in || !std::isfinite(value)) {
    fail(1, "'" + key + "' is not followed by a number");
  }
  return value;
}

int structure_count(const std::string& line, const std::string& key) {
  const double value = structure_value(line, key);
  if (value < 1.0 || value != std::floor(value) || value > 100.0) {
    fail(1, "'" + key + "' must be a whole number from 1 to 100");
  }
  return static_cast<int>(value);
}

} // namespace

void write_narx_model_file(std::ostream& out, const NarxModelFile& file) {
  const NarxModel& narx = file.model;
  out << "# polynomial NARX: y[k] = sum of coefficient x regressor (narx.hpp); output lags "
      << narx.output_lags << ", input lags " << narx.input_lags << ", input degree "
      << narx.input_degree << ", sample step " << std::setprecision(10) << file.sample_step
      << " s\nregressor";
  for (const std::string& output : narx.output_names) {
    out << "," << output;
  }
  out << "\n" << std::setprecision(17);
  for (Eigen::Index j = 0; j < narx.coefficients.rows(); ++j) {
    out << narx.regressor_names[static_cast<std::size_t>(j)];
    for (Eigen::Index c = 0; c < narx.coefficients.cols(); ++c) {
      out << "," << narx.coefficients(j, c);
    }
    out << "\n";
  }
}

NarxModelFile read_narx_model_file(std::istream& in) {
  std::string line;
  if (!std::getline(in, line) || line.rfind("# polynomial NARX", 0) != 0) {
    fail(1, "expected the structure line '# polynomial NARX: ...'");
  }
  NarxModelFile file;
  NarxModel& model = file.model;
  model.output_lags = structure_count(line, "output lags");
  model.input_lags = structure_count(line, "input lags");
  model.input_degree = structure_count(line, "input degree");
  file.sample_step = structure_value(line, "sample step");
  if (!(file.sample_step > 0.0)) {
    fail(1, "'sample step' must be > 0 s");
  }
  if (!std::getline(in, line)) {
    fail(2, "expected the header 'regressor,<output>,...'");
  }
  std::vector<std::string> header = table::split_csv_fields(line);
  if (header.size() < 2 || header.front() != "regressor") {
    fail(2, "expected the header 'regressor,<output>,...', found '" + line + "'");
  }
  model.output_names.assign(header.begin() + 1, header.end());
  const auto outputs = static_cast<Eigen::Index>(model.output_names.size());

  std::vector<std::vector<double>> rows;
  std::vector<int> row_lines;
  int number = 2;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) {
      continue;
    }
    const std::vector<std::string> fields = table::split_csv_fields(line);
    if (static_cast<Eigen::Index>(fields.size()) != outputs + 1) {
      fail(number, std::to_string(fields.size()) + " fields; expected the regressor and " +
                       std::to_string(outputs) + " coefficients");
    }
    model.regressor_names.push_back(fields.front());
    row_lines.push_back(number);
    std::vector<double> values;
    for (std::size_t c = 1; c < fields.size(); ++c) {
      double value = 0.0;
      if (!table::parse_csv_number(fields[c], value) || !std::isfinite(value)) {
        fail(number,
             "coefficient '" + fields[c] + "' of " + fields.front() + " is not a finite number");
      }
      values.push_back(value);
    }
    rows.push_back(values);
  }

  // The inputs are the degree-1 monomials at lag 0: plain names (no product, no power).
  const std::size_t first_input =
      static_cast<std::size_t>(model.output_lags) * model.output_names.size();
  for (std::size_t j = first_input; j < model.regressor_names.size(); ++j) {
    const std::string& name = model.regressor_names[j];
    const std::size_t suffix = name.size() >= 3 ? name.size() - 3 : 0;
    if (name.compare(suffix, std::string::npos, "[k]") != 0) {
      break;
    }
    const std::string input = name.substr(0, suffix);
    if (input.find_first_of(" ^") == std::string::npos) {
      model.input_names.push_back(input);
    }
  }
  const std::vector<std::string> expected =
      narx_regressor_names(model.output_names, model.input_names, model.output_lags,
                           model.input_lags, model.input_degree);
  for (std::size_t j = 0; j < std::max(expected.size(), model.regressor_names.size()); ++j) {
    const std::string found = j < model.regressor_names.size() ? model.regressor_names[j] : "";
    const std::string wanted = j < expected.size() ? expected[j] : "";
    if (found != wanted) {
      fail(j < row_lines.size() ? row_lines[j] : number,
           "regressor '" + found + "' where the structure line implies '" + wanted + "'");
    }
  }
  model.coefficients.resize(static_cast<Eigen::Index>(rows.size()), outputs);
  for (std::size_t j = 0; j < rows.size(); ++j) {
    for (Eigen::Index c = 0; c < outputs; ++c) {
      model.coefficients(static_cast<Eigen::Index>(j), c) = rows[j][static_cast<std::size_t>(c)];
    }
  }
  model.spectral_radius = narx_spectral_radius(model.coefficients, model.output_lags);
  return file;
}

} // namespace sloshkit::identify
