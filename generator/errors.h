// errors.h: the one exception type of the generator. Its message is what the
// user sees after "ttbgen: ", and names the file, line, parameter or coordinate.
#pragma once
#include <stdexcept>
#include <string>

namespace ttb {
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};
}  // namespace ttb
