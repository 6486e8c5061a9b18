// load_case on good and bad case directories: every kind of bad input gets one InputError naming
// the file (with line and column where there is one), the key, the value and what is allowed.
// The schema itself is checked too: defaults inside their ranges, sections complete, and
// out/resolved.toml reading back as the same case.

#include "case_test_support.hpp"
#include "sloshkit/cli/case.hpp"
#include "sloshkit/cli/case_schema.hpp"
#include "sloshkit/cli/input_error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace sloshkit::cli;
using namespace sloshkit::cli::testing;
namespace fs = std::filesystem;

/// The message load_case throws for `toml`, or "" if it loads.
std::string error_of(const ScratchDirectory& scratch, const std::string& name,
                     const std::string& toml) {
  const auto directory = write_case(scratch.path(), name, toml);
  try {
    (void)load_case(directory);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(CliCaseLoader, MinimalCaseLoadsWithDefaults) {
  const ScratchDirectory scratch;
  const auto directory = write_case(scratch.path(), "minimal", minimal_case_toml());
  const Case c = load_case(directory);
  EXPECT_EQ(c.tank.diameter, 0.09);
  EXPECT_EQ(c.tank.straight_length, 0.1295);
  EXPECT_EQ(c.tank.head, HeadKind::torispherical);
  EXPECT_EQ(c.tank.dish_factor, 1.0);
  EXPECT_EQ(c.tank.knuckle_factor, 0.06);
  EXPECT_EQ(c.fluid.liquid_density, 998.0);
  EXPECT_EQ(c.fluid.contact_angle_deg, 40.0);
  // 40 deg = 2 pi / 9 rad = 0.6981317007977318 (Python math.radians(40)), to 4 ulps of rounding.
  EXPECT_DOUBLE_EQ(c.fluid.contact_angle_radians(), 0.6981317007977318);
  EXPECT_EQ(c.environment.gravity, Eigen::Vector3d::Zero());
  ASSERT_TRUE(c.initial.fill_ratio.has_value());
  EXPECT_EQ(*c.initial.fill_ratio, 0.7);
  EXPECT_EQ(c.initial.state, InitialState::settled);
  EXPECT_EQ(c.spacecraft.wheel_torque_limit, 0.006);
  EXPECT_EQ(c.spacecraft.inertia, Eigen::Matrix3d(Eigen::Matrix3d::Identity() * 0.058));
  EXPECT_FALSE(c.spacecraft.dry_com_offset.has_value());
  EXPECT_FALSE(c.excitation.t_dur.has_value());
  EXPECT_EQ(c.excitation.kind, ExcitationKind::none);
  EXPECT_EQ(c.run.duration, 1.0);
  EXPECT_EQ(c.output.directory, std::filesystem::absolute(directory / "out").lexically_normal());
  EXPECT_EQ(c.file, directory / "case.toml");
}

// The steps between history rows are counted in an int: output.history_interval / run.dt_max
// = 2147483647 (INT_MAX) loads, one more is refused at the key (the quotient used to go through
// lround unchecked, and 1e300 s came back as one row per step).
TEST(CliCaseLoader, HistoryIntervalStepsMustFitAnInt) {
  const ScratchDirectory scratch;
  const auto with_interval = [](const std::string& seconds) {
    return edited_case_toml("duration = 1.0\n", "duration = 1.0\ndt_max = 0.01\n\n[output]\n"
                                                "history_interval = " +
                                                    seconds + "\n");
  };
  const Case largest =
      load_case(write_case(scratch.path(), "largest", with_interval("21474836.47")));
  EXPECT_EQ(history_interval_steps(largest), 2147483647);
  for (const std::string seconds : {"21474836.48", "1e300"}) {
    const std::string message = error_of(scratch, "over" + seconds, with_interval(seconds));
    EXPECT_NE(message.find("case.toml:16:20: output.history_interval = "), std::string::npos)
        << message;
    EXPECT_NE(message.find(" coupling steps of run.dt_max = 0.01 s between history rows; allowed: "
                           "at most 2147483647"),
              std::string::npos)
        << message;
  }
}

TEST(CliCaseLoader, IntegersAreAcceptedForReals) {
  const ScratchDirectory scratch;
  const auto directory =
      write_case(scratch.path(), "integer", edited_case_toml("duration = 1.0", "duration = 100"));
  EXPECT_EQ(load_case(directory).run.duration, 100.0);
}

TEST(CliCaseLoader, FilesAreResolvedAgainstTheCaseDirectory) {
  const ScratchDirectory scratch;
  const std::string toml =
      minimal_case_toml() + "[excitation]\nkind = \"table\"\ntable_file = \"torque.csv\"\n";
  const auto directory = write_case(scratch.path(), "table", toml);
  std::ofstream(directory / "torque.csv") << "time [s],torque_x [N m]\n0,0\n";
  const Case c = load_case(directory);
  EXPECT_EQ(c.excitation.table_file,
            std::filesystem::absolute(directory / "torque.csv").lexically_normal());
}

TEST(CliCaseLoader, RegionStateNeedsNoFillRatio) {
  const ScratchDirectory scratch;
  const std::string toml = edited_case_toml(
      "fill_ratio = 0.7", "state = \"region\"\nregion_shape = \"sphere\"\nregion_radius = "
                          "0.03\nregion_phase = \"gas\"");
  const auto directory = write_case(scratch.path(), "region", toml);
  const Case c = load_case(directory);
  EXPECT_FALSE(c.initial.fill_ratio.has_value());
  ASSERT_TRUE(c.initial.region_radius.has_value());
  EXPECT_EQ(*c.initial.region_radius, 0.03);
  EXPECT_EQ(c.initial.region_phase, Phase::gas);
}

struct BadCase {
  std::string kind;
  std::string toml;
  std::vector<std::string> expected; ///< substrings of the message
};

std::vector<BadCase> bad_cases() {
  return {
      {"malformed TOML",
       edited_case_toml("diameter = 0.09", "diameter = 0.09 0.1"),
       {"case.toml:2:17: malformed TOML:"}},
      {"repeated key",
       edited_case_toml("diameter = 0.09", "diameter = 0.09\ndiameter = 0.08"),
       {"case.toml:3:", "malformed TOML:", "diameter"}},
      {"unknown key",
       edited_case_toml("diameter = 0.09", "diamter = 0.09"),
       {"case.toml:2:1: unknown key 'tank.diamter' = 0.09", "did you mean 'tank.diameter'?"}},
      {"key in the wrong section",
       edited_case_toml("fill_ratio = 0.7", "cell_size = 0.7"),
       {"case.toml:9:1: unknown key 'initial.cell_size'", "did you mean 'grid.cell_size'"}},
      {"unknown section",
       edited_case_toml("[grid]", "[gird]"),
       {"case.toml:5:", "unknown section [gird]; did you mean [grid]?"}},
      {"key outside any section",
       "fill_ratio = 0.7\n" + minimal_case_toml(),
       {"case.toml:1:1: key 'fill_ratio' = 0.7 is outside any section",
        "did you mean 'initial.fill_ratio'"}},
      {"wrong type",
       edited_case_toml("diameter = 0.09", "diameter = \"0.09\""),
       {"case.toml:2:12: tank.diameter = \"0.09\" has the wrong type",
        "expected a real number in m, > 0, got a string"}},
      {"wrong type (real for an integer)",
       minimal_case_toml() + "threads = 2.5\n",
       {"case.toml:13:11: run.threads = 2.5 has the wrong type", "expected an integer"}},
      {"wrong type (vector)",
       minimal_case_toml() + "[environment]\ngravity = [0.0, -9.81]\n",
       {"environment.gravity = [0.0, -9.81] has the wrong type",
        "expected an array of 3 real numbers in m/s^2, got an array of 2 elements"}},
      {"fill ratio above 1",
       edited_case_toml("fill_ratio = 0.7", "fill_ratio = 1.2"),
       {"case.toml:9:14: initial.fill_ratio = 1.2 is out of range; allowed: (0, 1)"}},
      {"fill ratio 0",
       edited_case_toml("fill_ratio = 0.7", "fill_ratio = 0.0"),
       {"initial.fill_ratio = 0.0 is out of range; allowed: (0, 1)"}},
      {"zero length",
       edited_case_toml("diameter = 0.09", "diameter = 0.0"),
       {"case.toml:2:12: tank.diameter = 0.0 m is out of range; allowed: > 0 m"}},
      {"negative length",
       edited_case_toml("straight_length = 0.1295", "straight_length = -0.1295"),
       {"case.toml:3:19: tank.straight_length = -0.1295 m is out of range; allowed: >= 0 m"}},
      {"knuckle radius not below the dish radius",
       edited_case_toml("straight_length = 0.1295",
                        "straight_length = 0.1295\ndish_factor = 0.3\nknuckle_factor = 0.3"),
       {"case.toml:5:18: tank.knuckle_factor = 0.3 is not smaller than tank.dish_factor = 0.3",
        "the knuckle radius must be smaller than the dish radius"}},
      {"head deeper than the tank radius",
       edited_case_toml("straight_length = 0.1295", "straight_length = 0.1295\ndish_factor = 0.4"),
       {"case.toml:4:15: tank.dish_factor = 0.4 makes the dish radius (0.036 m) smaller than the "
        "tank radius (0.045 m), so the head would be deeper than the tank radius; allowed: "
        "dish_factor >= 0.5"}},
      {"ellipsoidal head deeper than the tank radius",
       edited_case_toml("straight_length = 0.1295",
                        "straight_length = 0.1295\nhead = \"ellipsoidal\"\n"
                        "ellipsoidal_depth_ratio = 0.6"),
       {"tank.ellipsoidal_depth_ratio = 0.6 makes the head 0.054 m deep, deeper than the tank "
        "radius (0.045 m)"}},
      {"grid too coarse",
       edited_case_toml("cell_size = 0.003", "cell_size = 0.02"),
       {"case.toml:6:13: grid.cell_size = 0.02 m gives 4.5 cells across the tank diameter 0.09 m",
        "allowed: at most 0.01125 m (8 cells across the diameter)"}},
      {"grid too fine",
       edited_case_toml("cell_size = 0.003", "cell_size = 0.0001"),
       {"grid.cell_size = 0.0001 m gives about 1.8e+09 cells; allowed: at most 5e7 cells"}},
      {"missing required key",
       edited_case_toml("duration = 1.0", ""),
       {"case.toml: missing required key 'run.duration'", "allowed: a real number in s, > 0"}},
      {"missing conditional key",
       edited_case_toml("fill_ratio = 0.7", "state = \"both_ends\""),
       {"case.toml:9:9: missing key 'initial.fill_ratio' (required for initial.state = "
        "\"both_ends\")"}},
      {"choice not allowed",
       edited_case_toml("diameter = 0.09", "diameter = 0.09\nhead = \"flt\""),
       {"case.toml:3:8: tank.head = \"flt\" is not allowed; allowed: one of \"torispherical\", "
        "\"hemispherical\", \"ellipsoidal\", \"flat\" (did you mean \"flat\"?)"}},
      {"missing file",
       minimal_case_toml() + "[plant]\nkind = \"emm\"\nmodel_file = \"emm.toml\"\n",
       {"plant.model_file = \"emm.toml\": no such file"}},
      {"contact angle out of range",
       minimal_case_toml() + "[fluid]\ncontact_angle_deg = 200\n",
       {"fluid.contact_angle_deg = 200 deg is out of range; allowed: [0, 180] deg"}},
      {"non-physical inertia",
       minimal_case_toml() + "[spacecraft]\ninertia = [[1.0, 0, 0], [0, 0.1, 0], [0, 0, 0.1]]\n",
       {"spacecraft.inertia = [[1.0, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.0, 0.1]] kg m^2 has "
        "principal moments",
        "allowed: all positive, each at most the sum of the other two"}},
      {"array of tables",
       "[[tank]]\ndiameter = 0.09\n" + edited_case_toml("[tank]", "[fluid]"),
       {"case.toml:1:3: [[tank]] is an array of tables; allowed: one table per section, [tank]"}},
      {"output section written by slosh",
       minimal_case_toml() + "[program]\nversion = \"0.1\"\n",
       {"section [program] is written by slosh into out/resolved.toml and is not an input"}},
  };
}

TEST(CliCaseLoader, EveryKindOfBadInputGetsOneClearMessage) {
  const ScratchDirectory scratch;
  int index = 0;
  for (const BadCase& bad : bad_cases()) {
    const std::string message = error_of(scratch, "bad" + std::to_string(index++), bad.toml);
    std::printf("%-44s | %s\n", bad.kind.c_str(), message.c_str());
    ASSERT_FALSE(message.empty()) << bad.kind << ": loaded without an error";
    EXPECT_EQ(message.find('\n'), std::string::npos) << bad.kind << ": not one line";
    for (const std::string& part : bad.expected) {
      EXPECT_NE(message.find(part), std::string::npos)
          << bad.kind << ": message\n  " << message << "\nlacks\n  " << part;
    }
  }
}

TEST(CliCaseLoader, MissingDirectoryAndFile) {
  const ScratchDirectory scratch;
  try {
    (void)load_case(scratch.path() / "nowhere");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("nowhere: no such case directory"), std::string::npos)
        << error.what();
  }
  std::filesystem::create_directories(scratch.path() / "empty");
  try {
    (void)load_case(scratch.path() / "empty");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("empty/case.toml: no such file"), std::string::npos)
        << error.what();
  }
}

TEST(CliCaseLoader, FirstProblemInFileOrderIsReported) {
  // toml++ stores keys sorted; the loader must still report the first bad key as written.
  const ScratchDirectory scratch;
  const std::string message = error_of(
      scratch, "order",
      edited_case_toml("straight_length = 0.1295", "zzz = 1\nstraight_length = 0.1295\naaa = 2"));
  EXPECT_NE(message.find("'tank.zzz'"), std::string::npos) << message;
}

TEST(CliCaseSchema, DeclarationsAreConsistent) {
  std::set<std::string> names;
  std::vector<std::string> section_order;
  for (const Section& s : case_sections()) {
    section_order.push_back(s.name);
  }
  std::size_t last_section = 0;
  for (const Parameter& p : case_schema()) {
    EXPECT_TRUE(names.insert(p.name).second) << p.name << " declared twice";
    const auto section = std::find(section_order.begin(), section_order.end(), p.section());
    ASSERT_NE(section, section_order.end()) << p.name << ": section not in case_sections()";
    const auto position = static_cast<std::size_t>(section - section_order.begin());
    EXPECT_GE(position, last_section) << p.name << ": not grouped by section";
    last_section = position;
    EXPECT_FALSE(p.help.empty()) << p.name;
    EXPECT_TRUE(p.store && p.fetch) << p.name;
    if (p.presence == Presence::conditional) {
      EXPECT_FALSE(p.condition.empty()) << p.name;
    }
    if (p.presence != Presence::defaulted) {
      continue;
    }
    const Value& v = p.default_value;
    switch (p.type) {
    case ParameterType::real:
      EXPECT_TRUE(p.range.contains(std::get<double>(v))) << p.name;
      break;
    case ParameterType::integer:
      EXPECT_TRUE(p.range.contains(static_cast<double>(std::get<std::int64_t>(v)))) << p.name;
      break;
    case ParameterType::vector3:
      for (int k = 0; k < 3; ++k) {
        EXPECT_TRUE(p.range.contains(std::get<Eigen::Vector3d>(v)[k])) << p.name;
      }
      break;
    case ParameterType::choice:
      EXPECT_NE(std::find(p.choices.begin(), p.choices.end(), std::get<std::string>(v)),
                p.choices.end())
          << p.name;
      break;
    default:
      break;
    }
  }
}

TEST(CliCaseSchema, ConditionalParametersAreAbsentUntilGiven) {
  // So resolved.toml never writes a placeholder value that would not load back.
  const ScratchDirectory scratch;
  const std::string toml = edited_case_toml("fill_ratio = 0.7", "state = \"region\"\n"
                                                                "region_half_extents = [0.01, "
                                                                "0.01, 0.01]");
  const Case c = load_case(write_case(scratch.path(), "conditional", toml));
  for (const Parameter& p : case_schema()) {
    if (p.presence == Presence::conditional && p.name != "initial.region_half_extents") {
      EXPECT_FALSE(p.fetch(c).has_value()) << p.name;
    }
  }
}

TEST(CliResolvedToml, ReadsBackAsTheSameCase) {
  const ScratchDirectory scratch;
  const std::string toml =
      minimal_case_toml() +
      "[excitation]\nkind = \"bang_stop_bang\"\naxes = \"xyz\"\ntorque = -0.004\nstart = 30\n"
      "t_dur = 6\nt_dwell = 10\n[spacecraft]\ninertia = [[0.06, 0.001, 0], [0.001, 0.05, 0], "
      "[0, 0, 0.04]]\ndry_com_offset = [0.0, -0.0141, 0.0]\n[case]\ndescription = "
      "\"quotes \\\" and \\\\ back\"\n";
  const Case original = load_case(write_case(scratch.path(), "original", toml));
  std::ostringstream resolved;
  write_resolved_toml(resolved, original, ProgramInfo{"0.1.0", "abc", 2});
  const std::string text = resolved.str();
  EXPECT_NE(text.find("[program]\nversion = \"0.1.0\"\ngit_version = \"abc\"\nopenmp_threads = 2"),
            std::string::npos)
      << text;
  const std::string without_program = text.substr(0, text.find("\n[program]\n"));
  const Case reread = load_case(write_case(scratch.path(), "reread", without_program));
  // Paths are written relative to the case: read back in another directory they name that
  // directory's files and its own out/, never the original case's.
  const auto relative = [](const Case& c, const Value& path) {
    return Value(fs::path(std::get<std::string>(path))
                     .lexically_relative(fs::absolute(c.directory).lexically_normal())
                     .generic_string());
  };
  for (const Parameter& p : case_schema()) {
    auto a = p.fetch(original);
    auto b = p.fetch(reread);
    ASSERT_EQ(a.has_value(), b.has_value()) << p.name;
    if (a && (p.type == ParameterType::file || p.type == ParameterType::directory)) {
      a = relative(original, *a);
      b = relative(reread, *b);
    }
    if (a) {
      EXPECT_EQ(format_value(*a), format_value(*b)) << p.name;
      EXPECT_TRUE(*a == *b) << p.name << ": " << format_value(*a);
    }
  }
  EXPECT_NE(text.find("\ndirectory = \"out\"\n"), std::string::npos) << text;
  EXPECT_EQ(reread.output.directory, fs::absolute(scratch.path() / "reread" / "out"));
}

TEST(CliParameterFormat, NumbersRoundTripInShortestForm) {
  EXPECT_EQ(format_value(Value(0.09)), "0.09");
  EXPECT_EQ(format_value(Value(998.0)), "998.0");
  EXPECT_EQ(format_value(Value(1.8e-5)), "1.8e-05");
  EXPECT_EQ(format_value(Value(0.1 + 0.2)), "0.30000000000000004");
  EXPECT_EQ(format_value(Value(std::string("a\"b"))), "\"a\\\"b\"");
  EXPECT_EQ(format_value(Value(Eigen::Vector3d(0, 0.15, 0))), "[0.0, 0.15, 0.0]");
}

} // namespace

namespace {
TEST(CliCaseHelpers, AxisMaskSelectsTheExcitedAxes) {
  using sloshkit::cli::AxisSet;
  EXPECT_EQ(sloshkit::cli::axis_mask(AxisSet::x), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(sloshkit::cli::axis_mask(AxisSet::yz), Eigen::Vector3d(0, 1, 1));
  EXPECT_EQ(sloshkit::cli::axis_mask(AxisSet::xyz), Eigen::Vector3d(1, 1, 1));
}
} // namespace
