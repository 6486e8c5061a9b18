// The `slosh` command. Each subcommand lives in its own cmd_*.cpp and only wires the case file to
// the module libraries; main owns the one place where errors become messages and exit statuses
// (commands.hpp): 0 on success, 2 for bad input, 3 for a solver or output failure, 130 when
// stopped by a signal.
#include "commands.hpp"
#include "sloshkit/cli/input_error.hpp"
#include "sloshkit/mesher/unresolved_geometry.hpp"
#include "sloshkit/version.hpp"

#include <CLI/CLI.hpp>

#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>
#include <system_error>

namespace {

/// A message of at most about 1000 characters: a longer one (a value thousands of characters
/// long echoed in full) keeps its beginning (file, line, key) and its end (what is allowed) and
/// says how much was left out between them.
std::string shortened(const std::string& message) {
  constexpr std::size_t head = 600;
  constexpr std::size_t tail = 300;
  if (message.size() <= head + tail + 100) {
    return message;
  }
  return message.substr(0, head) + " [... " + std::to_string(message.size() - head - tail) +
         " characters left out ...] " + message.substr(message.size() - tail);
}

} // namespace

int main(int argc, char** argv) {
  namespace cli = sloshkit::cli;
  CLI::App app{"sloshkit: propellant slosh in spacecraft tanks"};
  app.set_version_flag("--version",
                       std::string(sloshkit::kVersion) + " (" + sloshkit::kGitVersion + ")");
  app.require_subcommand(0, 1);
  cli::add_schema_command(app);
  cli::add_check_command(app);
  cli::add_mesh_command(app);
  cli::add_run_command(app);
  cli::add_identify_command(app);
  cli::add_spectrum_command(app);
  cli::add_batch_command(app);
  cli::add_sweep_command(app);
  cli::add_sizing_command(app);
  cli::add_report_command(app);
  cli::add_campaign_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) { // a command's own exit status (batch: 3, 130)
    std::cerr << shortened(e.what()) << "\n";
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e); // prints the help, the version, or the usage error
    return code == 0 ? 0 : 2;
  } catch (const cli::InputError& e) {
    std::cerr << "slosh: " << shortened(e.what()) << "\n";
    return 2;
  } catch (const sloshkit::mesher::UnresolvedGeometryError& e) { // not caught with its case
    std::cerr << "slosh: the tank cannot be meshed at this cell size: " << shortened(e.what())
              << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "slosh: invalid input: " << shortened(e.what()) << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    if (e.code() == std::errc::too_many_symbolic_link_levels) {
      std::cerr << "slosh: " << shortened(e.path1().string())
                << ": a loop of symbolic links (too many levels); allowed: a path that resolves\n";
      return 2;
    }
    std::cerr << "slosh: failed: " << shortened(e.what()) << "\n";
    return 3;
  } catch (const std::bad_alloc&) {
    std::cerr << "slosh: failed: out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "slosh: failed: " << shortened(e.what()) << "\n";
    return 3;
  } catch (...) {
    std::cerr << "slosh: failed with an exception of unknown type\n";
    return 3;
  }
  if (app.get_subcommands().empty()) {
    std::cout << app.help();
  }
  return 0;
}
