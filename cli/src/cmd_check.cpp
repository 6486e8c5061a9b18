// `slosh check <case>`: loads and checks a case (every key, every rule between keys, among them
// the bound on the run's work), then runs the checks of `slosh run` that need the mesh or the
// files the case names (case_simulation.hpp: the dry body, the pads, the model and table files,
// the controller) without building the flow solver, and reports what it found; writes nothing.
// Exit status 2 with the message when the case is bad.
#include "case_simulation.hpp"
#include "command_support.hpp"
#include "commands.hpp"
#include "sloshkit/cli/case.hpp"
#include "sloshkit/cli/case_schema.hpp"

#include <iostream>
#include <memory>
#include <string>

namespace sloshkit::cli {

void add_check_command(CLI::App& app) {
  CLI::App* command = app.add_subcommand("check", "Check a case directory without running it");
  auto directory = std::make_shared<std::string>();
  command->add_option("case", *directory, "case directory (holding case.toml)")->required();
  command->callback([directory] {
    const Case the_case = load_case(*directory);
    check_simulation(the_case, read_table_file);
    std::size_t absent = 0;
    for (const Parameter& p : case_schema()) {
      if (!p.fetch(the_case)) {
        ++absent;
      }
    }
    std::cout << the_case.file.string() << ": ok (" << case_schema().size() - absent
              << " parameters set, defaults included; " << absent << " not used)\n";
  });
}

} // namespace sloshkit::cli
