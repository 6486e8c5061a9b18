#pragma once
// Numbers as text in the campaign's listings, report and messages.

#include <iomanip>
#include <sstream>
#include <string>

namespace sloshkit::cli::campaign {

/// `value` with `digits` significant digits (shortest form, as std::ostream prints it).
inline std::string number_text(double value, int digits = 6) {
  std::ostringstream text;
  text << std::setprecision(digits) << value;
  return text.str();
}

} // namespace sloshkit::cli::campaign
