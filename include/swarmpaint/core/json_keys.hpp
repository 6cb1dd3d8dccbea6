#pragma once
// A check every JSON file we read goes through: a key given twice in one
// object ("L": 1, "L": 2) would let the second win without a word, a typo
// that goes unnoticed.

#include <string>

namespace swarmpaint {

// The first key given twice in one object of the JSON `text`, with its path
// ("densities[0].K"); "" when there is none or the text is not JSON (the
// caller's own parse reports that).
std::string duplicateJsonKey(const std::string& text);

// Throws InputError(file, key, ...) for the first key given twice in `text`.
void requireUniqueJsonKeys(const std::string& text, const std::string& file);

}  // namespace swarmpaint
