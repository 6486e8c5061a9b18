// History datasets: rows are time samples, columns are named features with units.
//
// A history CSV (written by coupling, read by table::read_numeric_csv) has a header line of
// `name [unit]` columns, e.g. `time [s],omega_x [rad/s],gamma_s_x [N m]`, then one comma-separated
// row per sample. Names travel with the data; every column access is by name, so a missing signal
// is reported by name.
#pragma once

#include "sloshkit/table/numeric_csv.hpp"

#include <Eigen/Dense>

#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace sloshkit::identify {

struct Dataset {
  std::string source;             // where it came from (file name), used in error messages
  std::vector<std::string> names; // column names without the unit
  std::vector<std::string> units; // unit text between the brackets, "" when the header has none
  Eigen::MatrixXd values;         // rows = samples, columns = features

  Eigen::Index samples() const { return values.rows(); }
  bool has_column(const std::string& name) const;
  // Index of `name`; throws std::invalid_argument listing the available columns when absent.
  Eigen::Index column_index(const std::string& name) const;
  Eigen::VectorXd column(const std::string& name) const;
  std::string unit(const std::string& name) const;
};

// The table as a dataset (same names, units and values).
Dataset dataset_of(const table::NumericTable& table);
// dataset_of(table::read_numeric_csv(in, source)): throws std::invalid_argument as that reader.
Dataset read_history_csv(std::istream& in, const std::string& source);
// Writes `name [unit]` headers and every value with 17 significant digits.
void write_history_csv(std::ostream& out, const Dataset& data);

// Keeps the named columns in the given order.
Dataset select_columns(const Dataset& data, const std::vector<std::string>& names);
// Throws if any value is NaN or infinite (names the column and the row).
void require_finite(const Dataset& data);
// Checks that `time_column` is strictly increasing.
void require_increasing_time(const Dataset& data, const std::string& time_column);

// Linear interpolation of every column onto `new_time` (which must lie inside the recorded range).
Dataset resample(const Dataset& data, const std::string& time_column,
                 const Eigen::VectorXd& new_time);
// Uniform grid t0, t0 + dt, ... <= t_end over the recorded range.
Dataset resample_uniform(const Dataset& data, const std::string& time_column, double dt);
// The median step of the time column (at least 2 samples).
double median_step(const Dataset& data, const std::string& time_column);
// The history unchanged when its steps are uniform (within 1e-6 of the median), else resampled at
// its median step, which keeps every sample of a uniform part (e.g. a run whose last step was
// shortened to land on its end time). `resampled` (optional) says which.
Dataset uniform_history(const Dataset& data, const std::string& time_column,
                        bool* resampled = nullptr);
// Several histories of one run recorded on different clocks (e.g. sensors and loads) merged on the
// overlap of their time ranges at uniform step dt; the time column is taken once, others are
// concatenated (duplicate names get rejected).
Dataset align(const std::vector<Dataset>& parts, const std::string& time_column, double dt);

// Samples with t_begin <= t <= t_end.
Dataset time_window(const Dataset& data, const std::string& time_column, double t_begin,
                    double t_end);
// Training part t < t_split and test part t >= t_split (a time-window split of one history).
std::pair<Dataset, Dataset> split_at_time(const Dataset& data, const std::string& time_column,
                                          double t_split);

} // namespace sloshkit::identify
