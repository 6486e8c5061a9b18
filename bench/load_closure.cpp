// How far the two load estimates of a CFD run agree: `slosh run` writes the momentum-balance
// loads in out/history.csv and the wall integral of pressure, viscous stress and contact-line
// force in out/wall_loads.csv, at the same instants (docs/coupling.md, "The two load estimates in
// a run"). Printed per load (F, M_O, F_s, Gamma_s), over the rows in [--from, --to]:
//   RMS_t |wall - balance| / RMS_t |balance|,
// |.| the Euclidean norm of the three components; and the same for the histories low-passed at
// --below Hz (zero-phase Butterworth, identify/low_pass.hpp) when it is given.
//
//   load_closure CASE/out [--from S] [--to S] [--below HZ]

#include "sloshkit/identify/dataset.hpp"
#include "sloshkit/identify/low_pass.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
namespace identify = sloshkit::identify;

identify::Dataset read(const fs::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::invalid_argument("cannot open " + path.string());
  }
  return identify::read_history_csv(in, path.string());
}

// The rows of `data` with time in [from, to], column `name`, low-passed if `below` is given.
Eigen::VectorXd samples(const identify::Dataset& data, const std::string& name, double from,
                        double to, std::optional<double> below) {
  const Eigen::VectorXd t = data.column("time");
  Eigen::VectorXd x = data.column(name);
  if (below) {
    x = identify::zero_phase_low_pass(x, identify::median_step(data, "time"), *below);
  }
  std::vector<double> kept;
  for (Eigen::Index i = 0; i < t.size(); ++i) {
    if (t(i) >= from && t(i) <= to) {
      kept.push_back(x(i));
    }
  }
  return Eigen::Map<const Eigen::VectorXd>(kept.data(), static_cast<Eigen::Index>(kept.size()));
}

double relative_rms_difference(const identify::Dataset& wall, const identify::Dataset& balance,
                               const std::string& stem, double from, double to,
                               std::optional<double> below) {
  double difference = 0.0, reference = 0.0;
  for (const char* axis : {"_x", "_y", "_z"}) {
    const Eigen::VectorXd a = samples(wall, stem + axis, from, to, below);
    const Eigen::VectorXd b = samples(balance, stem + axis, from, to, below);
    if (a.size() != b.size() || a.size() == 0) {
      throw std::invalid_argument("the two files have different rows in the window");
    }
    difference += (a - b).squaredNorm();
    reference += b.squaredNorm();
  }
  return std::sqrt(difference / reference);
}

} // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) {
      throw std::invalid_argument("usage: load_closure CASE/out [--from S] [--to S] [--below HZ]");
    }
    const fs::path out = argv[1];
    double from = -std::numeric_limits<double>::infinity();
    double to = std::numeric_limits<double>::infinity();
    std::optional<double> below;
    for (int i = 2; i + 1 < argc; i += 2) {
      const std::string option = argv[i];
      const double value = std::stod(argv[i + 1]);
      if (option == "--from") {
        from = value;
      } else if (option == "--to") {
        to = value;
      } else if (option == "--below") {
        below = value;
      } else {
        throw std::invalid_argument("unknown option " + option);
      }
    }
    if ((argc - 2) % 2 != 0) {
      throw std::invalid_argument("an option without its value");
    }
    const identify::Dataset balance = read(out / "history.csv");
    const identify::Dataset wall = read(out / "wall_loads.csv");
    if (below) {
      std::printf("RMS |wall - balance| / RMS |balance| below %g Hz\n", *below);
    } else {
      std::printf("RMS |wall - balance| / RMS |balance|\n");
    }
    for (const char* stem : {"force", "moment", "force_s", "gamma_s"}) {
      std::printf("%-8s %.4f\n", stem,
                  relative_rms_difference(wall, balance, stem, from, to, below));
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "load_closure: %s\n", e.what());
    return 2;
  }
}
