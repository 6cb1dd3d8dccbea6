#include "swarmpaint/core/types.hpp"

#include <cctype>

namespace swarmpaint {

std::string PigmentSet::letters() const {
    std::string out;
    for (int j = 0; j < kPigmentCount; ++j) {
        if (has(j)) out.push_back(kPigmentLetters[static_cast<std::size_t>(j)]);
    }
    return out;
}

std::optional<PigmentSet> PigmentSet::parse(std::string_view text) {
    if (text.empty()) return std::nullopt;
    PigmentSet set;
    for (char ch : text) {
        int j = -1;
        switch (std::toupper(static_cast<unsigned char>(ch))) {
            case 'C': j = 0; break;
            case 'M': j = 1; break;
            case 'Y': j = 2; break;
            default: return std::nullopt;
        }
        if (set.has(j)) return std::nullopt;
        set.add(j);
    }
    return set;
}

}  // namespace swarmpaint
