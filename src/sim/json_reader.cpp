#include "json_reader.hpp"

#include "swarmpaint/core/file.hpp"
#include "swarmpaint/core/json_keys.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace swarmpaint::sim {
namespace {

std::string describe(const Json& v) {
    switch (v.type()) {
        case Json::value_t::null: return "null";
        case Json::value_t::boolean: return "a boolean";
        case Json::value_t::string: return "a string";
        case Json::value_t::array: return "an array";
        case Json::value_t::object: return "an object";
        case Json::value_t::binary: return "binary data";
        case Json::value_t::discarded: return "nothing";
        default: return "a number";
    }
}

}  // namespace

Json parseJson(const std::string& text, const std::string& file) {
    try {
        Json j = Json::parse(text);
        requireUniqueJsonKeys(text, file);
        return j;
    } catch (const Json::parse_error& e) {
        // Turn nlohmann's byte offset into a line and column.
        const std::size_t offset = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
        const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n');
        const std::size_t lineStart = text.rfind('\n', offset == 0 ? 0 : offset - 1);
        const std::size_t column = lineStart == std::string::npos ? offset + 1 : offset - lineStart;
        std::string what = e.what();
        // "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ..."
        const auto colon = what.find(": ");
        std::string reason = colon == std::string::npos ? what : what.substr(colon + 2);
        throw InputError(file, "", "malformed JSON at line " + std::to_string(line) + ", column " +
                                       std::to_string(column) + ": " + reason);
    } catch (const Json::exception& e) {
        // Out-of-range numbers such as 1e999 (nlohmann reports no position).
        std::string what = e.what();
        const auto bracket = what.find("] ");
        throw InputError(file, "", "malformed JSON: " + (bracket == std::string::npos ? what : what.substr(bracket + 2)));
    }
}

Json readJsonFile(const std::string& path) { return parseJson(readTextFile(path), path); }

ObjectReader::ObjectReader(const Json& value, std::string file, std::string path)
    : m_value(value), m_file(std::move(file)), m_path(std::move(path)) {
    if (!m_value.is_object()) {
        throw InputError(m_file, m_path.empty() ? "(top level)" : m_path,
                         "expected an object, got " + describe(m_value));
    }
}

std::string ObjectReader::fieldPath(std::string_view key) const {
    return m_path.empty() ? std::string(key) : m_path + "." + std::string(key);
}

void ObjectReader::fail(std::string_view key, const std::string& message) const {
    throw InputError(m_file, key.empty() ? m_path : fieldPath(key), message);
}

bool ObjectReader::has(std::string_view key) const { return m_value.contains(key); }

const Json* ObjectReader::find(std::string_view key) {
    m_known.emplace_back(key);
    auto it = m_value.find(key);
    return it == m_value.end() ? nullptr : &*it;
}

const Json& ObjectReader::require(std::string_view key) {
    const Json* v = find(key);
    if (!v) fail(key, "missing required field");
    return *v;
}

double ObjectReader::number(std::string_view key, double fallback) {
    const Json* v = find(key);
    return v ? readNumber(*v, m_file, fieldPath(key)) : fallback;
}

double ObjectReader::requireNumber(std::string_view key) {
    return readNumber(require(key), m_file, fieldPath(key));
}

std::string ObjectReader::string(std::string_view key, const std::string& fallback) {
    const Json* v = find(key);
    if (!v) return fallback;
    if (!v->is_string()) fail(key, "expected a string, got " + describe(*v));
    return v->get<std::string>();
}

bool ObjectReader::boolean(std::string_view key, bool fallback) {
    const Json* v = find(key);
    if (!v) return fallback;
    if (!v->is_boolean()) fail(key, "expected true or false, got " + describe(*v));
    return v->get<bool>();
}

void ObjectReader::finish() const {
    for (auto it = m_value.begin(); it != m_value.end(); ++it) {
        if (std::find(m_known.begin(), m_known.end(), it.key()) == m_known.end()) {
            fail(it.key(), "unknown field");
        }
    }
}

double readNumber(const Json& value, const std::string& file, const std::string& path) {
    if (!value.is_number()) throw InputError(file, path, "expected a number, got " + describe(value));
    const double x = value.get<double>();
    if (!std::isfinite(x)) throw InputError(file, path, "must be a finite number");
    return x;
}

long long readInteger(const Json& value, const std::string& file, const std::string& path, long long lo,
                      long long hi) {
    const double x = readNumber(value, file, path);
    if (x != std::floor(x)) throw InputError(file, path, "expected a whole number, got " + value.dump());
    if (x < static_cast<double>(lo) || x > static_cast<double>(hi)) {
        throw InputError(file, path,
                         "must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " + value.dump());
    }
    return static_cast<long long>(x);
}

std::array<double, 2> readPair(const Json& value, const std::string& file, const std::string& path) {
    if (!value.is_array() || value.size() != 2) {
        throw InputError(file, path, "expected an array of two numbers, got " + (value.is_array() ? "an array of " + std::to_string(value.size()) : describe(value)));
    }
    return {readNumber(value[0], file, path + "[0]"), readNumber(value[1], file, path + "[1]")};
}

}  // namespace swarmpaint::sim
