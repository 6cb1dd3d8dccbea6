#include "swarmpaint/core/error.hpp"

namespace swarmpaint {
namespace {
std::string join(const std::string& file, const std::string& field, const std::string& message) {
    std::string out;
    if (!file.empty()) out += file + ": ";
    if (!field.empty()) out += field + ": ";
    return out + message;
}
}  // namespace

InputError::InputError(const std::string& file, const std::string& field, const std::string& message)
    : std::runtime_error(join(file, field, message)) {}

}  // namespace swarmpaint
