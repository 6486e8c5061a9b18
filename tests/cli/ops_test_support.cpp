// Fixtures for the ops end-to-end tests: the fake per-case command and case directories.
#include "ops_test_support.hpp"

#include <sstream>

namespace ops_test {
namespace fs = std::filesystem;
using sloshkit::test_support::write_file;

fs::path write_fake_case_command(const fs::path& directory, double seconds) {
  const fs::path script = directory / "fake-case.sh";
  std::ostringstream text;
  text
      << "#!/bin/sh\n"
      << "# stands in for `slosh run <case>` in the batch tests\n"
      << "d=\"$1\"\n"
      << "echo \"run $OMP_NUM_THREADS\" >> \"$d/runs.log\"\n"
      << "if grep -q 'fail = true' \"$d/case.toml\"; then\n"
      << "  echo \"error: $d/case.toml: solver diverged at t = 1.5 s\" >&2; exit 3\n"
      << "fi\n"
      << "torque=$(sed -n 's/^torque = //p' \"$d/case.toml\")\n"
      << "for p in 20 40 60 80 100; do echo \"step $p%\"; sleep " << seconds / 5.0 << "; done\n"
      << "awk -v t=\"$torque\" 'BEGIN { printf \"{\\\"peak_gamma_s\\\": [%.17g, 0, 0], "
         "\\\"peak_force\\\": [%.17g, 0, 0]}\\n\", t * 0.96, t * 7.9 }' > \"$d/out/summary.json\"\n"
      << "echo \"time [s],gamma_s_x [N m]\" > \"$d/out/history.csv\"\n";
  write_file(script, text.str());
  return script;
}

void write_case(const fs::path& case_dir, double torque, bool fail) {
  std::ostringstream text;
  text.precision(17);
  text << "[excitation]\ntorque = " << torque << "\n" << (fail ? "fail = true\n" : "");
  write_file(case_dir / "case.toml", text.str());
}

} // namespace ops_test
