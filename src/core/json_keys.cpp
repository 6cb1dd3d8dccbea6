#include "swarmpaint/core/json_keys.hpp"

#include "swarmpaint/core/error.hpp"

#include <nlohmann/json.hpp>

#include <set>
#include <vector>

namespace swarmpaint {

std::string duplicateJsonKey(const std::string& text) {
    using Json = nlohmann::json;
    // The containers being read, outermost first: an object's keys so far
    // and the key last read, or an array's index of the next element.
    struct Level {
        bool object = false;
        std::set<std::string> keys;
        std::string key;
        std::size_t index = 0;
    };
    std::vector<Level> levels;
    std::string twice;
    // The path of what the innermost container holds now ("densities[0].K").
    const auto path = [&levels](const std::string& last) {
        std::string p;
        for (std::size_t i = 0; i + 1 < levels.size(); ++i) {
            const Level& l = levels[i];
            if (l.object) {
                p += (p.empty() ? "" : ".") + l.key;
            } else {
                p += "[" + std::to_string(l.index) + "]";
            }
        }
        return p + (p.empty() ? "" : ".") + last;
    };
    const auto elementDone = [&levels] {
        if (!levels.empty() && !levels.back().object) ++levels.back().index;
    };
    const Json::parser_callback_t check = [&](int, Json::parse_event_t event, Json& parsed) {
        switch (event) {
        case Json::parse_event_t::object_start:
            levels.push_back({true, {}, {}, 0});
            break;
        case Json::parse_event_t::array_start:
            levels.push_back({false, {}, {}, 0});
            break;
        case Json::parse_event_t::object_end:
        case Json::parse_event_t::array_end:
            if (!levels.empty()) levels.pop_back();
            elementDone();
            break;
        case Json::parse_event_t::key:
            if (!levels.empty() && parsed.is_string()) {
                Level& l = levels.back();
                l.key = parsed.get<std::string>();
                if (!l.keys.insert(l.key).second && twice.empty()) twice = path(l.key);
            }
            break;
        case Json::parse_event_t::value:
            elementDone();
            break;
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
