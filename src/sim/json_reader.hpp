#pragma once
// Strict reading of JSON input files: every error names the file, the field
// (as a path like densities[2].sigma[0]) and what is wrong; unknown fields
// are errors too, so a typo never goes unnoticed.

#include "swarmpaint/core/error.hpp"
#include "swarmpaint/core/file.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace swarmpaint::sim {

using Json = nlohmann::json;

// Parses `text`; throws InputError("FILE: line L, column C: ...") on malformed JSON.
Json parseJson(const std::string& text, const std::string& file);
// Reads and parses a file; throws InputError when it cannot be read.
Json readJsonFile(const std::string& path);

class ObjectReader {
public:
    // Throws unless `value` is an object.
    ObjectReader(const Json& value, std::string file, std::string path);

    bool has(std::string_view key) const;
    // The member, or nullptr when absent. Marks it as known.
    const Json* find(std::string_view key);
    const Json& require(std::string_view key);

    double number(std::string_view key, double fallback);
    double requireNumber(std::string_view key);
    std::string string(std::string_view key, const std::string& fallback);
    bool boolean(std::string_view key, bool fallback);

    // Throws for the first member that no find/require asked for.
    void finish() const;

    std::string fieldPath(std::string_view key) const;
    [[noreturn]] void fail(std::string_view key, const std::string& message) const;
    const std::string& file() const { return m_file; }

private:
    const Json& m_value;
    std::string m_file;
    std::string m_path;
    std::vector<std::string> m_known;
};

// A finite number at `path`, or an InputError.
double readNumber(const Json& value, const std::string& file, const std::string& path);
// A whole number in [lo, hi].
long long readInteger(const Json& value, const std::string& file, const std::string& path, long long lo,
                      long long hi);
// A two-element array of finite numbers.
std::array<double, 2> readPair(const Json& value, const std::string& file, const std::string& path);

}  // namespace swarmpaint::sim
