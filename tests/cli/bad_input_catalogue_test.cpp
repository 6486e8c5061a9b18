// The bad-input and fault catalogue of `slosh`: one probe per kind of defect, each run through the
// binary and held to its exit status (2 bad input, 3 failed computation, 130 stopped by a signal)
// and to the words of its one-line message. Registered with a time limit: a probe that hangs (an
// unbounded quadrature did) fails on the limit instead of stalling the suite.

#include "case_test_support.hpp"
#include "support/run_slosh.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace {

using namespace sloshkit::cli::testing;
using sloshkit::test_support::CommandResult;
using sloshkit::test_support::read_file;
using sloshkit::test_support::run_slosh;
using sloshkit::test_support::source_path;
using sloshkit::test_support::start_slosh;
using sloshkit::test_support::wait_exit_code;
using sloshkit::test_support::write_file;
namespace fs = std::filesystem;

/// The SPICEsat EMM-plant case (a second per 100 s run) with `edits`, shortened to 2 s.
fs::path emm_case(const fs::path& directory, Edits edits) {
  edits.emplace_back("duration = 100.0", "duration = 2.0");
  write_file(directory / "case.toml",
             edited_text(read_file(source_path("cases/spicesat-emm-x/case.toml")), edits));
  write_file(directory / "emm.toml", read_file(source_path("cases/spicesat-emm-x/emm.toml")));
  return directory;
}

/// A probe's preparation: `slosh run --quiet` of the EMM case with `edits`.
std::function<std::vector<std::string>(const fs::path&)> emm_run(const Edits& edits) {
  return [edits](const fs::path& d) {
    return std::vector<std::string>{"run", emm_case(d, edits), "--quiet"};
  };
}

/// The EMM case driven by the torque table `table` (written as torque.csv), or with
/// `rate_table` by the prescribed rate of that table (rate.csv).
fs::path table_case(const fs::path& directory, const std::string& table, bool rate_table = false) {
  const std::string file = rate_table ? "rate.csv" : "torque.csv";
  emm_case(directory, {{"kind = \"bang_stop_bang\"",
                        std::string("kind = \"") + (rate_table ? "prescribed_rate" : "table") +
                            "\"\ntable_file = \"" + file + "\""}});
  write_file(directory / file, table);
  return directory;
}

const std::string kTorqueHeader = "time [s],torque_x [N m],torque_y [N m],torque_z [N m]\n";

/// `slosh identify` of a 5-sample history whose header is `header` (time, omega_x, gamma_s_x),
/// with `options` after the training file.
std::vector<std::string> identify_history(const fs::path& directory, const std::string& header,
                                          std::vector<std::string> options) {
  write_file(directory / "h.csv",
             header + "\n0,0,0\n0.5,0.01,1e-4\n1,0.02,0\n1.5,0.01,-1e-4\n2,0,0\n");
  std::vector<std::string> arguments{"identify", "--train", (directory / "h.csv").string(), "-o",
                                     (directory / "identify").string()};
  arguments.insert(arguments.end(), options.begin(), options.end());
  return arguments;
}

const std::string kHistoryHeader = "time [s],omega_x [rad/s],gamma_s_x [N m]";

/// The minimal SPICEsat-tank case on a 6 mm grid with its heads replaced by `heads`.
fs::path mesh_case(const fs::path& directory, const std::string& heads) {
  write_file(directory / "case.toml",
             edited_text(minimal_case_toml(), {{"straight_length = 0.1295\n",
                                                "straight_length = 0.1295\n" + heads + "\n"},
                                               {"cell_size = 0.003", "cell_size = 0.006"}}));
  return directory;
}

/// 64-bit FNV-1a, written out here independently of slosh's to reseal edited checkpoints.
std::string fnv1a64(const std::string& bytes) {
  unsigned long long state = 14695981039346656037ull;
  for (const char c : bytes) {
    state = (state ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", state);
  return text;
}

/// Runs the EMM case in `d` for 2 s with a checkpoint every 0.5 s (the last one at 1.5 s), then
/// applies `edit` to the checkpoint's state; `reseal`: with a matching size and checksum, so
/// that only the range checks can refuse it.
fs::path checkpointed_case(const fs::path& d, const Edits& state_edits, bool reseal) {
  emm_case(d, {{"duration = 100.0", "duration = 100.0\ncheckpoint_interval = 0.5"}});
  if (run_slosh({"run", d.string(), "--quiet"}).exit_code != 0) {
    throw std::runtime_error("the checkpointed run failed");
  }
  const fs::path file = d / "out" / "checkpoint.txt";
  const std::string text = read_file(file);
  const std::size_t body = text.find('\n') + 1;
  const std::string state = edited_text(text.substr(body), state_edits);
  std::string seal = text.substr(0, body);
  if (reseal) {
    seal = edited_text(
        seal, {{seal.substr(seal.find(" bytes ")),
                " bytes " + std::to_string(state.size()) + " fnv1a64 " + fnv1a64(state) + "\n"}});
  }
  write_file(file, seal + state);
  return d;
}

/// The checkpoint's time token: the first after the state's header.
const std::string kTimeAt1_5 = "sloshkit-coupling-checkpoint-5 0x1.8p+0 ";

struct Probe {
  std::string kind;
  /// Prepares the probe in its own directory and returns the slosh arguments.
  std::function<std::vector<std::string>(const fs::path&)> prepare;
  int exit_code;
  std::string message; ///< expected in stderr
  /// `slosh check` of the probe's case ends with the same status and message as its `run`.
  bool check_agrees = false;
};

std::vector<Probe> probes() {
  return {
      {"head too shallow to mesh",
       [](const fs::path& d) {
         return std::vector<std::string>{
             "mesh", mesh_case(d, "head = \"ellipsoidal\"\nellipsoidal_depth_ratio = 1e-4")};
       },
       2, "[tank] cannot be meshed with grid.cell_size = 0.006 m"},
      {"crown too flat to mesh",
       [](const fs::path& d) {
         return std::vector<std::string>{"mesh", mesh_case(d, "dish_factor = 1e6")};
       },
       2, "[tank] cannot be meshed with grid.cell_size = 0.006 m"},
      {"initial rate out of range",
       emm_run({{"mass = 6.84", "initial_rate = [1e155, 0.0, 0.0]\nmass = 6.84"}}), 2,
       "spacecraft.initial_rate = [1e+155, 0.0, 0.0] rad/s lets the spacecraft turn by up to"},
      {"wheel torque out of range",
       emm_run({{"wheel_torque_limit = 0.006", "wheel_torque_limit = 1e308"},
                {"torque = 0.006", "torque = 1e308"}}),
       2, "spacecraft.wheel_torque_limit = 1e+308 N m lets the spacecraft turn by up to"},
      {"non-finite state in the run",
       [](const fs::path& d) {
         write_file(d / "rate.csv", "time [s],omega_x [rad/s],omega_y [rad/s],omega_z [rad/s]\n"
                                    "0,0,0,0\n1,1e308,0,0\n100,1e308,0,0\n");
         return std::vector<std::string>{
             "run",
             emm_case(d, {{"kind = \"bang_stop_bang\"",
                           "kind = \"prescribed_rate\"\ntable_file = \"rate.csv\""}}),
             "--quiet"};
       },
       3,
       "slosh: failed: coupled simulation: at t = 0.01 s the attitude quaternion (x, y, z, w) "
       "is not finite"},
      {"non-finite frame in the CFD plant",
       [](const fs::path& d) {
         // The interpolated rate -1e308 + f (1e308 - -1e308) overflows: an infinite rate reaches
         // the flow solver's body force on the 6 mm grid (under 2 s).
         write_file(d / "rate.csv", "time [s],omega_x [rad/s],omega_y [rad/s],omega_z [rad/s]\n"
                                    "0,-1e308,0,0\n1,1e308,0,0\n");
         write_file(d / "case.toml",
                    edited_text(minimal_case_toml(),
                                {{"cell_size = 0.003", "cell_size = 0.006"},
                                 {"[run]\n", "[excitation]\nkind = \"prescribed_rate\"\n"
                                             "table_file = \"rate.csv\"\n\n[run]\n"}}));
         return std::vector<std::string>{"run", d.string(), "--quiet"};
       },
       3, "slosh: failed: pressure solve failed: PressurePoissonSolver::solve: rhs must be finite"},
      {"case directory is a symlink loop",
       [](const fs::path& d) {
         fs::create_directories(d);
         fs::create_symlink(d / "b", d / "a");
         fs::create_symlink(d / "a", d / "b");
         return std::vector<std::string>{"check", (d / "a").string()};
       },
       2, "a: a loop of symbolic links"},
      {"table file is a symlink loop",
       [](const fs::path& d) {
         emm_case(d, {{"kind = \"bang_stop_bang\"",
                       "kind = \"prescribed_rate\"\ntable_file = \"rate.csv\""}});
         fs::create_symlink("rate.csv", d / "rate.csv");
         return std::vector<std::string>{"run", d.string(), "--quiet"};
       },
       2, "rate.csv: a loop of symbolic links", true},
      {"Courant number above the split sweeps' bound",
       [](const fs::path& d) {
         write_file(d / "case.toml",
                    edited_text(minimal_case_toml(), {{"[run]\n", "[run]\ncfl = 0.7\n"}}));
         return std::vector<std::string>{"check", d.string()};
       },
       2, "run.cfl = 0.7"},
      {"pad strip off the cylinder, found by check",
       [](const fs::path& d) {
         write_file(d / "case.toml",
                    edited_text(minimal_case_toml(),
                                {{"[run]\n", "[pads]\nwall_pitch = 0.02\n\n[run]\n"}}));
         return std::vector<std::string>{"check", d.string()};
       },
       2, "[pads]: "},
      {"a value 100 kB long",
       [](const fs::path& d) {
         write_file(d / "case.toml",
                    edited_text(minimal_case_toml(),
                                {{"fill_ratio = 0.7",
                                  "fill_ratio = \"" + std::string(100000, '7') + "\""}}));
         return std::vector<std::string>{"check", d.string()};
       },
       2, " characters left out ...] "},
      {"run of 2e7 s: 2e9 coupling steps", emm_run({{"duration = 100.0", "duration = 100.0e7"}}), 2,
       "case.toml:62:10: run.duration = 2e+07 s / run.dt_max = 0.01 s = 2e+09 coupling steps, "
       "with a history of ~2e+09 rows x 41 columns and 4e+09 gyro and accelerometer samples, "
       "~1.09e+03 GB of records to write; allowed: at most 1e9 steps and 2 GB of records",
       true},
      {"coupling step of 1e-300 s", emm_run({{"dt_max = 0.01 ", "dt_max = 1e-300 "}}), 2,
       "case.toml:62:10: run.duration = 2.0 s / run.dt_max = 1e-300 s = 2e+300 coupling steps",
       true},
      {"gyro sampled at 1e15 Hz",
       emm_run({{"[output]", "[sensors]\ngyro_rate = 1e15\n\n[output]"}}), 2,
       "case.toml:66:13: sensors.gyro_rate = 1e+15 Hz over run.duration = 2.0 s is 2e+15 sample "
       "instants; allowed: at most 1e9",
       true},
      {"history of 2e7 rows to write", emm_run({{"duration = 100.0", "duration = 100.0e5"}}), 2,
       "case.toml:67:20: output.history_interval = 0.01 s with run.duration = 2e+05 s and "
       "run.dt_max = 0.01 s gives a history of ~2e+07 rows x 41 columns and 4e+07 gyro and "
       "accelerometer samples, ~10.9 GB of records to write; allowed: at most 2 GB",
       true},
      {"history interval of 1e300 s",
       emm_run({{"history_interval = 0.01", "history_interval = 1e300"}}), 2,
       "case.toml:67:20: output.history_interval = 1e+300 s is 1e+302 coupling steps of "
       "run.dt_max = 0.01 s between history rows; allowed: at most 2147483647",
       true},
      {"I_sat less J_l0 not positive definite",
       emm_run({{"[[0.058, 0.0, 0.0], [0.0, 0.058, 0.0], [0.0, 0.0, 0.058]]",
                 "[[0.01, 0.0, 0.0], [0.0, 0.01, 0.0], [0.0, 0.0, 0.01]]"}}),
       2,
       "case.toml:38:11: spacecraft.inertia (I_sat, with spacecraft.inertia_includes_liquid = "
       "true) minus the frozen liquid's inertia J_l0 about O (0.658 kg, diagonal [0.01545, "
       "0.002004, 0.01681] kg m^2) leaves principal moments [-0.006809, -0.005446, 0.007996] kg "
       "m^2 for the dry structure; allowed: I_sat - J_l0 positive definite",
       true},
      {"torque table without a header",
       [](const fs::path& d) {
         return std::vector<std::string>{"run", table_case(d, "0,0,0,0\n1,0.006,0,0\n2,0,0,0\n"),
                                         "--quiet"};
       },
       2, "torque.csv:1: no header: the first line is numbers, not column names", true},
      {"torque table time in hours",
       [](const fs::path& d) {
         return std::vector<std::string>{
             "run",
             table_case(d, "time [h],torque_x [N m],torque_y [N m],torque_z [N m]\n0,0,0,0\n"
                           "1,0,0,0\n"),
             "--quiet"};
       },
       2,
       "torque.csv: column 'time' has the unit 'h', not a unit of a time that sloshkit knows; "
       "allowed for a time: s, ms, min",
       true},
      {"rate columns in a torque table",
       [](const fs::path& d) {
         return std::vector<std::string>{
             "run",
             table_case(d, "time [s],omega_x [rad/s],omega_y [rad/s],omega_z [rad/s]\n0,0,0,0\n"
                           "1,0,0,0\n"),
             "--quiet"};
       },
       2,
       "torque.csv: no column 'torque_x'; columns present: time, omega_x, omega_y, omega_z "
       "(excitation.table_file, a torque table: time, torque_x, torque_y, torque_z)",
       true},
      {"torque column in rad/s",
       [](const fs::path& d) {
         return std::vector<std::string>{
             "run",
             table_case(d, "time [s],torque_x [rad/s],torque_y [N m],torque_z [N m]\n0,0,0,0\n"
                           "1,0,0,0\n"),
             "--quiet"};
       },
       2,
       "torque.csv: column 'torque_x' is in rad/s, a rate, but a torque is expected here; "
       "allowed for a torque: N m, mN m, uN m",
       true},
      {"torque table time not finite",
       [](const fs::path& d) {
         return std::vector<std::string>{
             "run", table_case(d, kTorqueHeader + "0,0,0,0\nnan,0,0,0\n"), "--quiet"};
       },
       2, "torque.csv:3: column 'time' is nan; every sample must be finite", true},
      {"rate table time not increasing",
       [](const fs::path& d) {
         return std::vector<std::string>{
             "run",
             table_case(d,
                        "time [s],omega_x [rad/s],omega_y [rad/s],omega_z [rad/s]\n0,0,0,0\n"
                        "1,0,0,0\n1,0,0,0\n",
                        true),
             "--quiet"};
       },
       2, "rate.csv:4: column 'time' must increase strictly from row to row, but is 1 after 1",
       true},
      {"identify torque in kg",
       [](const fs::path& d) {
         return identify_history(d, "time [s],omega_x [rad/s],gamma_s_x [kg]", {});
       },
       2,
       "h.csv: column 'gamma_s_x' has the unit 'kg', not a unit of a torque that sloshkit "
       "knows; allowed for a torque: N m, mN m, uN m"},
      {"identify history without a header",
       [](const fs::path& d) { return identify_history(d, "0,0,0", {}); }, 2, "h.csv:1: no header"},
      {"identify --split-time nan",
       [](const fs::path& d) {
         return identify_history(d, kHistoryHeader, {"--split-time", "nan"});
       },
       2, "--split-time nan: the split time must be a finite number of seconds"},
      {"identify --split-time after the end",
       [](const fs::path& d) {
         return identify_history(d, kHistoryHeader, {"--split-time", "50"});
       },
       2, "--split-time 50 s lies outside "},
      {"sizing torque in rad/s",
       [](const fs::path& d) {
         emm_case(d, {});
         write_file(d / "h.csv", "time [s],gamma_s_x [rad/s],gamma_s_y [N m],gamma_s_z [N m]\n"
                                 "0,0,0,0\n1,0,0,0\n");
         return std::vector<std::string>{"sizing", d.string(), "--history", (d / "h.csv").string()};
       },
       2, "h.csv: column 'gamma_s_x' is in rad/s, a rate, but a torque is expected here"},
      {"restart without a checkpoint",
       [](const fs::path& d) {
         return std::vector<std::string>{"run", emm_case(d, {}), "--restart", "--quiet"};
       },
       2, "--restart: no checkpoint"},
      {"restart of a changed case",
       [](const fs::path& d) {
         checkpointed_case(d, {}, false);
         write_file(d / "case.toml", edited_text(read_file(d / "case.toml"),
                                                 {{"torque = 0.006", "torque = 0.005"}}));
         return std::vector<std::string>{"run", d.string(), "--restart", "--quiet"};
       },
       2, "checkpoint.txt: written by another case (resolved case hash "},
      {"restart from an edited checkpoint",
       [](const fs::path& d) {
         return std::vector<std::string>{
             "run", checkpointed_case(d, {{"history.csv rows ", "history.csv rows 1"}}, false),
             "--restart", "--quiet"};
       },
       2, "checkpoint.txt: damaged: "},
      {"restart from a truncated checkpoint",
       [](const fs::path& d) {
         checkpointed_case(d, {}, false);
         const fs::path file = d / "out" / "checkpoint.txt";
         const std::string text = read_file(file);
         write_file(file, text.substr(0, text.size() / 2));
         return std::vector<std::string>{"run", d.string(), "--restart", "--quiet"};
       },
       2, "checkpoint.txt: damaged: "},
      {"restart with the streamed history cut short",
       [](const fs::path& d) {
         checkpointed_case(d, {}, false);
         const fs::path history = d / "out" / "history.csv";
         write_file(history, read_file(history).substr(0, 1000));
         return std::vector<std::string>{"run", d.string(), "--restart", "--quiet"};
       },
       2, "history.csv holds 1000 bytes, fewer than the "},
      {"restart with an edited streamed gyro file",
       [](const fs::path& d) {
         checkpointed_case(d, {}, false);
         const fs::path gyro = d / "out" / "sensors" / "gyro.csv";
         write_file(gyro, edited_text(read_file(gyro), {{"\n0,", "\n0.0,"}}));
         return std::vector<std::string>{"run", d.string(), "--restart", "--quiet"};
       },
       2, "gyro.csv: its first "},
      {"restart without the streamed files",
       [](const fs::path& d) {
         checkpointed_case(d, {}, false);
         fs::remove(d / "out" / "sensors" / "accelerometer.csv");
         return std::vector<std::string>{"run", d.string(), "--restart", "--quiet"};
       },
       2, "accelerometer.csv exists (the records up to the checkpoint)"},
      {"restart from a checkpoint at 640 s",
       [](const fs::path& d) {
         return std::vector<std::string>{
             "run",
             checkpointed_case(d, {{kTimeAt1_5, "sloshkit-coupling-checkpoint-5 0x1.4p+9 "}}, true),
             "--restart", "--quiet"};
       },
       2, "the checkpoint's time 640 s lies outside the run [0, 2) s"},
      {"restart from a checkpoint at -1 s",
       [](const fs::path& d) {
         return std::vector<std::string>{
             "run",
             checkpointed_case(d, {{kTimeAt1_5, "sloshkit-coupling-checkpoint-5 -0x1p+0 "}}, true),
             "--restart", "--quiet"};
       },
       2, "the checkpoint's time -1 s lies outside the run [0, 2) s"},
      {"restart from a checkpoint off the step grid",
       [](const fs::path& d) {
         return std::vector<std::string>{
             "run",
             checkpointed_case(d, {{kTimeAt1_5, "sloshkit-coupling-checkpoint-5 0x1.9p+0 "}}, true),
             "--restart", "--quiet"};
       },
       2, "the checkpoint's time 1.5625 s is not step 150 of 0.01 s"},
  };
}

TEST(CliBadInputCatalogue, EachProbeEndsWithItsStatusAndOneMessage) {
  const ScratchDirectory scratch;
  int index = 0;
  for (const Probe& probe : probes()) {
    const fs::path directory = scratch.path() / ("probe" + std::to_string(index++));
    const CommandResult result = run_slosh(probe.prepare(directory));
    std::printf("%-34s exit %d | %s", probe.kind.c_str(), result.exit_code, result.err.c_str());
    EXPECT_EQ(result.exit_code, probe.exit_code) << probe.kind << ": " << result.err;
    EXPECT_NE(result.err.find(probe.message), std::string::npos)
        << probe.kind << ": " << result.err;
    EXPECT_EQ(result.err.find('\n'), result.err.size() - 1) << probe.kind << ": not one line";
    EXPECT_LT(result.err.size(), 1100u) << probe.kind << ": a message of a kilobyte or more";
    if (probe.check_agrees) {
      const CommandResult check = run_slosh({"check", probe.prepare(directory / "check")[1]});
      EXPECT_EQ(check.exit_code, result.exit_code) << probe.kind << ": check: " << check.err;
      EXPECT_EQ(check.err,
                edited_text(result.err, {{directory.string(), (directory / "check").string()}}))
          << probe.kind << ": check and run differ";
    }
    if (probe.kind.rfind("restart", 0) != 0) { // the restart probes ran once before
      EXPECT_FALSE(fs::exists(directory / "out" / "history.csv")) << probe.kind << ": wrote output";
    }
  }
  std::printf("%d probes\n", index);
}

// A torque table in ms and mN m is the table in s and N m: its history is byte for byte that of
// the SI table (the conversion divides by exact powers of ten: 500 ms -> 0.5 s, 6 mN m -> 0.006
// N m, both correctly rounded as the SI text is), and the run says which columns it converted.
TEST(CliBadInputCatalogue, ATorqueTableInMillisecondsAndMilliNewtonMetresRunsAsInSi) {
  const ScratchDirectory scratch;
  const fs::path si =
      table_case(scratch.path() / "si", kTorqueHeader + "0,0,0,0\n0.5,0.006,0,-0.003\n1.5,0,0,0\n");
  const fs::path milli = table_case(
      scratch.path() / "milli",
      "time [ms],torque_x [mN m],torque_y [mN m],torque_z [mN m]\n0,0,0,0\n500,6,0,-3\n1500,0,0,"
      "0\n");
  ASSERT_EQ(run_slosh({"run", si.string(), "--quiet"}).exit_code, 0);
  const CommandResult run = run_slosh({"run", milli.string(), "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("torque.csv: time [ms] -> s (x 0.001), torque_x [mN m] -> N m (x 0.001), "
                         "torque_y [mN m] -> N m (x 0.001), torque_z [mN m] -> N m (x 0.001)"),
            std::string::npos)
      << run.out;
  EXPECT_TRUE(read_file(milli / "out" / "history.csv") == read_file(si / "out" / "history.csv"))
      << "the histories differ";
}

/// Waits up to 60 s until `file` holds `text`.
bool wait_for_text(const fs::path& file, const std::string& text) {
  for (int poll = 0; poll < 6000; ++poll) {
    if (read_file(file).find(text) != std::string::npos) {
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// SIGINT and SIGTERM in the stepping loop: a checkpoint of the step reached, exit 130 with a
// message naming it, and --restart from it reproduces the uninterrupted run's history and gyro
// samples byte for byte (the restart guarantee, here from an arbitrary step rather than a
// checkpoint_interval instant).
// While the run is going, a second run of the same case is refused (exit 3): the output directory
// is locked.
TEST(CliBadInputCatalogue, StopSignalWritesACheckpointAndTheRestartMatches) {
  const ScratchDirectory scratch;
  // 1000 s of EMM plant, 1e5 steps: about 1 s, long enough to be signalled mid-run.
  const Edits long_run = {{"duration = 2.0", "duration = 1000.0"},
                          {"history_interval = 0.01", "history_interval = 1.0"}};
  const fs::path whole = scratch.path() / "whole";
  write_file(whole / "case.toml",
             edited_text(read_file(emm_case(whole, {}) / "case.toml"), long_run));
  ASSERT_EQ(run_slosh({"run", whole.string(), "--quiet"}).exit_code, 0);
  for (const int signal : {SIGINT, SIGTERM}) {
    const fs::path stopped = scratch.path() / ("stopped" + std::to_string(signal));
    write_file(stopped / "case.toml",
               edited_text(read_file(emm_case(stopped, {}) / "case.toml"), long_run));
    const fs::path log = scratch.path() / "log.txt";
    const pid_t pid = start_slosh({"run", stopped.string()}, log);
    ASSERT_TRUE(wait_for_text(log, "slosh run: t = ")) << read_file(log); // the loop has begun
    // A second run of the same case meanwhile finds its output directory locked.
    const CommandResult second = run_slosh({"run", stopped.string(), "--quiet"});
    EXPECT_EQ(second.exit_code, 3) << second.err;
    EXPECT_NE(second.err.find("out is in use by another slosh command"), std::string::npos)
        << second.err;
    ::kill(pid, signal);
    const int exit_code = wait_exit_code(pid);
    const std::string message = read_file(log);
    const std::size_t last_line = message.rfind("\nslosh run: stopped");
    std::printf("signal %d: exit %d |%s", signal, exit_code,
                last_line == std::string::npos ? "\n" : message.substr(last_line).c_str());
    EXPECT_EQ(exit_code, 130);
    const fs::path checkpoint = stopped / "out" / "checkpoint.txt";
    EXPECT_NE(message.find(std::string(signal == SIGINT ? "SIGINT" : "SIGTERM") + " at t = "),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("the state is in " + checkpoint.string() + " (continue with --restart)"),
              std::string::npos)
        << message;
    ASSERT_TRUE(fs::exists(checkpoint));
    EXPECT_FALSE(fs::exists(stopped / "out" / "history.csv"));
    const CommandResult restarted = run_slosh({"run", stopped.string(), "--restart", "--quiet"});
    ASSERT_EQ(restarted.exit_code, 0) << restarted.err;
    for (const char* file : {"history.csv", "sensors/gyro.csv"}) {
      EXPECT_EQ(read_file(stopped / "out" / file), read_file(whole / "out" / file)) << file;
    }
  }
}

// out/ holds one run's outputs: a pads.csv left by an earlier (CFD) run in the same case is gone
// after an EMM run, while the run's checkpoint stays.
TEST(CliBadInputCatalogue, ARunReplacesTheWholeOutputDirectory) {
  const ScratchDirectory scratch;
  const fs::path d = checkpointed_case(scratch.path() / "case", {}, false);
  write_file(d / "out" / "pads.csv", "time [s],pad [Pa]\n0,1\n");
  write_file(d / "out" / "sensors" / "pads.csv", "time [s],pad [Pa]\n0,1\n");
  ASSERT_EQ(run_slosh({"run", d.string(), "--quiet"}).exit_code, 0);
  EXPECT_FALSE(fs::exists(d / "out" / "pads.csv"));
  EXPECT_FALSE(fs::exists(d / "out" / "sensors" / "pads.csv"));
  EXPECT_TRUE(fs::exists(d / "out" / "history.csv"));
  EXPECT_TRUE(fs::exists(d / "out" / "sensors" / "gyro.csv"));
  EXPECT_TRUE(fs::exists(d / "out" / "checkpoint.txt"));
}

// A restart may extend the run: run.duration is not part of the case hash, and a 2 s run
// checkpointed at 1.5 s and continued to 3 s writes the history of an uninterrupted 3 s run.
TEST(CliBadInputCatalogue, RestartMayExtendTheRun) {
  const ScratchDirectory scratch;
  const fs::path whole = emm_case(scratch.path() / "whole", {});
  write_file(whole / "case.toml",
             edited_text(read_file(whole / "case.toml"), {{"duration = 2.0", "duration = 3.0"}}));
  ASSERT_EQ(run_slosh({"run", whole.string(), "--quiet"}).exit_code, 0);
  const fs::path extended = checkpointed_case(scratch.path() / "extended", {}, false);
  write_file(extended / "case.toml", edited_text(read_file(extended / "case.toml"),
                                                 {{"duration = 2.0", "duration = 3.0"}}));
  const CommandResult restarted = run_slosh({"run", extended.string(), "--restart", "--quiet"});
  ASSERT_EQ(restarted.exit_code, 0) << restarted.err;
  EXPECT_EQ(read_file(extended / "out" / "history.csv"), read_file(whole / "out" / "history.csv"));
}

// A run killed after a checkpoint leaves in out/.partial/ the rows it streamed past the checkpoint,
// the last maybe cut in half: --restart cuts each streamed file back to the checkpoint's mark
// before it continues, so the outputs are the uninterrupted run's byte for byte. A partial file
// shorter than the mark (a later run of the case killed early) gives way to the published one.
TEST(CliBadInputCatalogue, RestartCutsTheStreamedFilesBackToTheCheckpoint) {
  const ScratchDirectory scratch;
  const fs::path whole = emm_case(scratch.path() / "whole", {});
  ASSERT_EQ(run_slosh({"run", whole.string(), "--quiet"}).exit_code, 0);
  const fs::path cut = checkpointed_case(scratch.path() / "cut", {}, false); // checkpoint at 1.5 s
  const std::vector<std::string> files = {"history.csv", "sensors/gyro.csv",
                                          "sensors/accelerometer.csv"};
  for (const std::string& file : {files[0], files[1]}) {
    // The rows up to 2 s (the checkpoint holds those up to 1.5 s) and half a row of a later step.
    write_file(cut / "out" / ".partial" / file, read_file(cut / "out" / file) + "2.01,0.5");
  }
  write_file(cut / "out" / ".partial" / files[2], read_file(cut / "out" / files[2]).substr(0, 100));
  const CommandResult restarted = run_slosh({"run", cut.string(), "--restart", "--quiet"});
  ASSERT_EQ(restarted.exit_code, 0) << restarted.err;
  for (const std::string& file : files) {
    EXPECT_TRUE(read_file(cut / "out" / file) == read_file(whole / "out" / file)) << file;
  }
  EXPECT_FALSE(fs::exists(cut / "out" / ".partial")) << "published with the outputs";
}

} // namespace
