#include "swarmpaint/core/json_keys.hpp"

#include "swarmpaint/core/error.hpp"

#include <nlohmann/json.hpp>

#include <set>
#include <vector>

namespace swarmpaint {

std::string duplicateJsonKey(const std::string& text) {
    using Json = nlohmann::json;
    std::vector<std::set<std::string>> keys;   // one set per object being read
    std::string twice;
    const Json::parser_callback_t check = [&](int, Json::parse_event_t event, Json& parsed) {
        if (event == Json::parse_event_t::object_start) {
            keys.emplace_back();
        } else if (event == Json::parse_event_t::object_end) {
            if (!keys.empty()) keys.pop_back();
        } else if (event == Json::parse_event_t::key && !keys.empty() && parsed.is_string()) {
            if (!keys.back().insert(parsed.get<std::string>()).second && twice.empty()) twice = parsed.get<std::string>();
        }
        return true;
    };
    try {
        const Json parsed = Json::parse(text, check);
        (void)parsed;
    } catch (const Json::exception&) {
        return {};
    }
    return twice;
}

void requireUniqueJsonKeys(const std::string& text, const std::string& file) {
    const std::string key = duplicateJsonKey(text);
    if (!key.empty()) throw InputError(file, key, "given twice in one object (which one is meant?)");
}

}  // namespace swarmpaint
