// How far the two load estimates of a CFD run agree: `slosh run` writes the momentum-balance
// loads in out/history.csv and the wall integral of pressure, viscous stress and contact-line
// force in out/wall_loads.csv, at the same instants (docs/coupling.md, "The two load estimates in
// a run"). Printed per load (F, M_O, F_s, Gamma_s), over the rows in [--from, --to]:
//   RMS_t |wall - balance| / RMS_t |balance|,
// |.| the Euclidean norm of the three components; and the same for the histories low-passed at
// --below Hz (zero-phase Butterworth, identify/low_pass.hpp) when it is given.
//
// With --below, a third estimate of the slosh force from the liquid's centre of mass alone (the
// `liquid_com_*` columns, which come from the volume fractions and not from the flow's momentum
// or the wall stresses): in the body frame, with r the centre low-passed and differentiated by
// central differences, dr = r - r(t_0), w and w' the body rate and its derivative,
//   F_s = -m_l [w' x dr + w x (w x dr) + 2 w x r' + r''],
// m_l the frozen liquid's mass from out/summary.json. Printed per axis: RMS of the balance's
// F_s, the least-squares ratio (a . b) / (b . b) of the wall's and of the centre's F_s to it,
// and their relative RMS differences from it.
//
//   load_closure CASE/out [--from S] [--to S] [--below HZ]

#include "sloshkit/identify/dataset.hpp"
#include "sloshkit/identify/low_pass.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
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

/// The frozen liquid's mass, kg, from the run summary's "frozen_liquid": {"mass_kg": ...}.
double frozen_liquid_mass(const fs::path& summary) {
  std::ifstream in(summary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t block = text.find("\"frozen_liquid\"");
  const std::size_t key = text.find("\"mass_kg\"", block);
  if (block == std::string::npos || key == std::string::npos) {
    throw std::invalid_argument(summary.string() + " holds no frozen_liquid mass_kg");
  }
  return std::stod(text.substr(text.find(':', key) + 1));
}

/// The rows of the three columns stem_x, stem_y, stem_z as a rows x 3 matrix.
Eigen::MatrixX3d columns(const identify::Dataset& data, const std::string& stem, double below,
                         bool filtered) {
  const double step = identify::median_step(data, "time");
  Eigen::MatrixX3d x(data.column("time").size(), 3);
  for (int a = 0; a < 3; ++a) {
    const Eigen::VectorXd column = data.column(stem + "_" + std::string(1, "xyz"[a]));
    x.col(a) = filtered ? identify::zero_phase_low_pass(column, step, below) : column;
  }
  return x;
}

/// F_s of the centre-of-mass kinematics (see the top of the file), rows x 3; the first and last
/// rows, without a central difference, are zero.
Eigen::MatrixX3d centre_of_mass_slosh_force(const identify::Dataset& history, double mass,
                                            double below) {
  const double step = identify::median_step(history, "time");
  const Eigen::MatrixX3d r = columns(history, "liquid_com", below, true);
  const Eigen::MatrixX3d w = columns(history, "omega", below, false);
  const Eigen::MatrixX3d w_dot = columns(history, "omega_dot", below, false);
  Eigen::MatrixX3d force = Eigen::MatrixX3d::Zero(r.rows(), 3);
  for (Eigen::Index i = 1; i + 1 < r.rows(); ++i) {
    const Eigen::Vector3d dr = (r.row(i) - r.row(0)).transpose();
    const Eigen::Vector3d velocity = (r.row(i + 1) - r.row(i - 1)).transpose() / (2.0 * step);
    const Eigen::Vector3d acceleration =
        (r.row(i + 1) - 2.0 * r.row(i) + r.row(i - 1)).transpose() / (step * step);
    const Eigen::Vector3d wi = w.row(i).transpose();
    const Eigen::Vector3d wdi = w_dot.row(i).transpose();
    force.row(i) =
        (-mass * (wdi.cross(dr) + wi.cross(wi.cross(dr)) + 2.0 * wi.cross(velocity) + acceleration))
            .transpose();
  }
  return force;
}

void print_three_estimates(const identify::Dataset& wall, const identify::Dataset& balance,
                           double mass, double from, double to, double below) {
  const Eigen::VectorXd t = balance.column("time");
  const Eigen::MatrixX3d b = columns(balance, "force_s", below, true);
  const Eigen::MatrixX3d a = columns(wall, "force_s", below, true);
  const Eigen::MatrixX3d c = centre_of_mass_slosh_force(balance, mass, below);
  std::printf("F_s below %g Hz: the wall's and the liquid centre's against the balance's\n", below);
  std::printf("axis  RMS balance [N]  wall/balance  centre/balance  |wall-balance|  "
              "|centre-balance|\n");
  for (int e = 0; e < 3; ++e) {
    double bb = 0.0, ab = 0.0, cb = 0.0, da = 0.0, dc = 0.0;
    long n = 0;
    // The first and last second are left out: the filter's padding and the end differences.
    for (Eigen::Index i = 1; i + 1 < t.size(); ++i) {
      if (t(i) < std::max(from, t(0) + 1.0) || t(i) > std::min(to, t(t.size() - 1) - 1.0)) {
        continue;
      }
      bb += b(i, e) * b(i, e);
      ab += a(i, e) * b(i, e);
      cb += c(i, e) * b(i, e);
      da += (a(i, e) - b(i, e)) * (a(i, e) - b(i, e));
      dc += (c(i, e) - b(i, e)) * (c(i, e) - b(i, e));
      ++n;
    }
    if (n == 0 || bb == 0.0) {
      throw std::invalid_argument("no slosh force in the window");
    }
    std::printf("%c     %.3e        %.3f         %.3f           %.3f           %.3f\n", "xyz"[e],
                std::sqrt(bb / static_cast<double>(n)), ab / bb, cb / bb, std::sqrt(da / bb),
                std::sqrt(dc / bb));
  }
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
    if (below) {
      print_three_estimates(wall, balance, frozen_liquid_mass(out / "summary.json"), from, to,
                            *below);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "load_closure: %s\n", e.what());
    return 2;
  }
}
