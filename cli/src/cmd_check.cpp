// `slosh check <case>`: loads and checks a case (every key, every rule between keys) and reports
// what it found, and lays the CFD plant's pads out on the tank as `slosh run` does; writes
// nothing. Exit status 2 with the message when the case is bad.
#include "case_pads.hpp"
#include "commands.hpp"
#include "sloshkit/cli/case.hpp"
#include "sloshkit/cli/case_schema.hpp"
#include "sloshkit/cli/mesher_inputs.hpp"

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
    // `slosh run` lays the pads out for the CFD plant and for the governor's pad bound.
    if (the_case.pads.enabled &&
        (the_case.plant.kind == PlantKind::cfd || the_case.controller.governor)) {
      pads_of_case(the_case, make_tank(the_case)); // the pad strips fit their wall parts
    }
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
