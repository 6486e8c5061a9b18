// History datasets: conversion from a read table, CSV writing, column selection, resampling and
// train/test splits. Linear interpolation is used for resampling because it never overshoots (no
// new extrema in the torque), and histories are sampled far above the slosh frequency.
#include "sloshkit/identify/dataset.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace sloshkit::identify {
namespace {

std::string available_columns(const Dataset& data) {
  std::string list;
  for (const std::string& name : data.names) {
    list += (list.empty() ? "" : ", ") + name;
  }
  return list;
}

} // namespace

bool Dataset::has_column(const std::string& name) const {
  for (const std::string& n : names) {
    if (n == name) {
      return true;
    }
  }
  return false;
}

Eigen::Index Dataset::column_index(const std::string& name) const {
  for (std::size_t j = 0; j < names.size(); ++j) {
    if (names[j] == name) {
      return static_cast<Eigen::Index>(j);
    }
  }
  throw std::invalid_argument(source + ": no column '" + name +
                              "'; available columns: " + available_columns(*this));
}

Eigen::VectorXd Dataset::column(const std::string& name) const {
  return values.col(column_index(name));
}

std::string Dataset::unit(const std::string& name) const {
  return units[static_cast<std::size_t>(column_index(name))];
}

Dataset dataset_of(const table::NumericTable& table) {
  Dataset data;
  data.source = table.source;
  data.names = table.names;
  data.units = table.units;
  data.values.resize(static_cast<Eigen::Index>(table.row_count()),
                     static_cast<Eigen::Index>(table.columns.size()));
  for (std::size_t j = 0; j < table.columns.size(); ++j) {
    data.values.col(static_cast<Eigen::Index>(j)) = Eigen::Map<const Eigen::VectorXd>(
        table.columns[j].data(), static_cast<Eigen::Index>(table.row_count()));
  }
  return data;
}

Dataset read_history_csv(std::istream& in, const std::string& source) {
  return dataset_of(table::read_numeric_csv(in, source));
}

void write_history_csv(std::ostream& out, const Dataset& data) {
  for (std::size_t j = 0; j < data.names.size(); ++j) {
    out << (j == 0 ? "" : ",") << data.names[j];
    if (!data.units[j].empty()) {
      out << " [" << data.units[j] << "]";
    }
  }
  out << "\n" << std::setprecision(17);
  for (Eigen::Index i = 0; i < data.values.rows(); ++i) {
    for (Eigen::Index j = 0; j < data.values.cols(); ++j) {
      out << (j == 0 ? "" : ",") << data.values(i, j);
    }
    out << "\n";
  }
}

Dataset select_columns(const Dataset& data, const std::vector<std::string>& names) {
  Dataset selected;
  selected.source = data.source;
  selected.values.resize(data.samples(), static_cast<Eigen::Index>(names.size()));
  for (std::size_t j = 0; j < names.size(); ++j) {
    const Eigen::Index from = data.column_index(names[j]);
    selected.names.push_back(names[j]);
    selected.units.push_back(data.units[static_cast<std::size_t>(from)]);
    selected.values.col(static_cast<Eigen::Index>(j)) = data.values.col(from);
  }
  return selected;
}

void require_finite(const Dataset& data) {
  for (Eigen::Index j = 0; j < data.values.cols(); ++j) {
    for (Eigen::Index i = 0; i < data.values.rows(); ++i) {
      if (!std::isfinite(data.values(i, j))) {
        throw std::invalid_argument(
            data.source + ": column '" + data.names[static_cast<std::size_t>(j)] +
            "' is not finite at row " + std::to_string(i) + "; repair or drop the sample");
      }
    }
  }
}

void require_increasing_time(const Dataset& data, const std::string& time_column) {
  const Eigen::VectorXd t = data.column(time_column);
  for (Eigen::Index i = 1; i < t.size(); ++i) {
    if (!(t(i) > t(i - 1))) {
      throw std::invalid_argument(data.source + ": column '" + time_column +
                                  "' must increase strictly; row " + std::to_string(i) + " has " +
                                  std::to_string(t(i)) + " after " + std::to_string(t(i - 1)));
    }
  }
}

Dataset resample(const Dataset& data, const std::string& time_column,
                 const Eigen::VectorXd& new_time) {
  require_increasing_time(data, time_column);
  const Eigen::VectorXd t = data.column(time_column);
  if (t.size() < 2) {
    throw std::invalid_argument(data.source + ": resampling needs at least 2 samples");
  }
  const double tolerance = 1e-9 * (t(t.size() - 1) - t(0));
  Dataset out = data;
  out.values.resize(new_time.size(), data.values.cols());
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < new_time.size(); ++i) {
    const double ti = new_time(i);
    if (ti < t(0) - tolerance || ti > t(t.size() - 1) + tolerance) {
      throw std::invalid_argument(data.source + ": resampling time " + std::to_string(ti) +
                                  " s lies outside the recorded range [" + std::to_string(t(0)) +
                                  ", " + std::to_string(t(t.size() - 1)) + "] s");
    }
    while (k + 2 < t.size() && t(k + 1) < ti) {
      ++k;
    }
    const double weight = std::clamp((ti - t(k)) / (t(k + 1) - t(k)), 0.0, 1.0);
    out.values.row(i) = (1.0 - weight) * data.values.row(k) + weight * data.values.row(k + 1);
  }
  out.values.col(data.column_index(time_column)) = new_time;
  return out;
}

Dataset resample_uniform(const Dataset& data, const std::string& time_column, double dt) {
  if (!(dt > 0.0)) {
    throw std::invalid_argument("resampling step dt must be > 0, got " + std::to_string(dt));
  }
  const Eigen::VectorXd t = data.column(time_column);
  if (t.size() < 2) {
    throw std::invalid_argument(data.source + ": resampling needs at least 2 samples");
  }
  const double span = t(t.size() - 1) - t(0);
  const auto count = static_cast<Eigen::Index>(std::floor(span / dt * (1.0 + 1e-12))) + 1;
  Eigen::VectorXd grid(count);
  for (Eigen::Index i = 0; i < count; ++i) {
    grid(i) = t(0) + dt * static_cast<double>(i);
  }
  return resample(data, time_column, grid);
}

double median_step(const Dataset& data, const std::string& time_column) {
  const Eigen::VectorXd t = data.column(time_column);
  if (t.size() < 2) {
    throw std::invalid_argument(data.source + ": a step needs at least 2 samples");
  }
  std::vector<double> steps(static_cast<std::size_t>(t.size() - 1));
  for (Eigen::Index k = 1; k < t.size(); ++k) {
    steps[static_cast<std::size_t>(k - 1)] = t(k) - t(k - 1);
  }
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2),
                   steps.end());
  return steps[steps.size() / 2];
}

Dataset uniform_history(const Dataset& data, const std::string& time_column, bool* resampled) {
  const double median = median_step(data, time_column);
  const Eigen::VectorXd t = data.column(time_column);
  for (Eigen::Index k = 1; k < t.size(); ++k) {
    if (std::abs(t(k) - t(k - 1) - median) > 1e-6 * median) {
      if (resampled != nullptr) {
        *resampled = true;
      }
      return resample_uniform(data, time_column, median);
    }
  }
  if (resampled != nullptr) {
    *resampled = false;
  }
  return data;
}

Dataset align(const std::vector<Dataset>& parts, const std::string& time_column, double dt) {
  if (parts.empty()) {
    throw std::invalid_argument("align needs at least one dataset");
  }
  double t_begin = -std::numeric_limits<double>::infinity();
  double t_end = std::numeric_limits<double>::infinity();
  for (const Dataset& part : parts) {
    const Eigen::VectorXd t = part.column(time_column);
    t_begin = std::max(t_begin, t(0));
    t_end = std::min(t_end, t(t.size() - 1));
  }
  if (!(t_end > t_begin)) {
    throw std::invalid_argument("align: the time ranges of the datasets do not overlap");
  }
  const auto count =
      static_cast<Eigen::Index>(std::floor((t_end - t_begin) / dt * (1.0 + 1e-12))) + 1;
  Eigen::VectorXd grid(count);
  for (Eigen::Index i = 0; i < count; ++i) {
    grid(i) = t_begin + dt * static_cast<double>(i);
  }
  Dataset merged;
  merged.source = parts.front().source;
  merged.names.push_back(time_column);
  merged.units.push_back(parts.front().unit(time_column));
  std::vector<Eigen::VectorXd> columns{grid};
  for (const Dataset& part : parts) {
    const Dataset on_grid = resample(part, time_column, grid);
    for (std::size_t j = 0; j < part.names.size(); ++j) {
      if (part.names[j] == time_column) {
        continue;
      }
      if (merged.has_column(part.names[j])) {
        throw std::invalid_argument("align: column '" + part.names[j] + "' appears in " +
                                    merged.source + " and " + part.source + "; rename one");
      }
      merged.names.push_back(part.names[j]);
      merged.units.push_back(part.units[j]);
      columns.push_back(on_grid.values.col(static_cast<Eigen::Index>(j)));
    }
  }
  merged.values.resize(count, static_cast<Eigen::Index>(columns.size()));
  for (std::size_t j = 0; j < columns.size(); ++j) {
    merged.values.col(static_cast<Eigen::Index>(j)) = columns[j];
  }
  return merged;
}

Dataset time_window(const Dataset& data, const std::string& time_column, double t_begin,
                    double t_end) {
  const Eigen::VectorXd t = data.column(time_column);
  std::vector<Eigen::Index> keep;
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    if (t(i) >= t_begin && t(i) <= t_end) {
      keep.push_back(i);
    }
  }
  if (keep.empty()) {
    throw std::invalid_argument(data.source + ": no samples in the time window [" +
                                std::to_string(t_begin) + ", " + std::to_string(t_end) + "] s");
  }
  Dataset out = data;
  out.values.resize(static_cast<Eigen::Index>(keep.size()), data.values.cols());
  for (std::size_t i = 0; i < keep.size(); ++i) {
    out.values.row(static_cast<Eigen::Index>(i)) = data.values.row(keep[i]);
  }
  return out;
}

std::pair<Dataset, Dataset> split_at_time(const Dataset& data, const std::string& time_column,
                                          double t_split) {
  const Eigen::VectorXd t = data.column(time_column);
  const double before = std::nextafter(t_split, -std::numeric_limits<double>::infinity());
  return {time_window(data, time_column, t(0), before),
          time_window(data, time_column, t_split, t(t.size() - 1))};
}

} // namespace sloshkit::identify
