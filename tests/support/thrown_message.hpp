#pragma once
// The message of the exception a call throws, for tests of error messages.

#include <string>

namespace sloshkit::test_support {

/// what() of the `Exception` that `call()` throws; "" when it throws none.
template <class Exception, class Call> std::string thrown_message(Call&& call) {
  try {
    call();
  } catch (const Exception& e) {
    return e.what();
  }
  return "";
}

} // namespace sloshkit::test_support
