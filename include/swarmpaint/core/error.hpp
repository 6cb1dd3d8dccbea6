#pragma once
// Errors caused by what the user gave us (a file, a field, an option). The
// command line prints what() as one line and exits with code 2.

#include <stdexcept>
#include <string>

namespace swarmpaint {

class InputError : public std::runtime_error {
public:
    // what() reads "FILE: FIELD: MESSAGE", leaving out parts that are empty.
    InputError(const std::string& file, const std::string& field, const std::string& message);
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace swarmpaint
