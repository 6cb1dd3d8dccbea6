#include "swarmpaint/mapping/settings.hpp"

#include "swarmpaint/core/error.hpp"
#include "swarmpaint/core/json_keys.hpp"
#include "swarmpaint/core/file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace swarmpaint::mapping {

double MappingSettings::weightOf(Intensity intensity) const {
    switch (intensity) {
        case Intensity::Intense: return intenseWeight;
        case Intensity::Basic: return basicWeight;
        case Intensity::Mild: return mildWeight;
    }
    return basicWeight;
}

double tempoToL(double userL, double bpm, const MappingSettings& s) {
    if (!(bpm > 0.0) || !std::isfinite(bpm)) bpm = s.defaultTempoBpm;
    const double share = std::min(bpm, s.tempoMaxBpm) / s.tempoMaxBpm;
    return userL * (s.lMaxFactor - (s.lMaxFactor - s.lMinFactor) * share);
}

namespace {

struct Field {
    const char* name;
    double MappingSettings::*member;
    double WheelGeometry::*wheelMember;
    double min;
    double max;
};

// The file's names, the struct's members and their ranges (inclusive).
const Field kFields[] = {
    {"transition_s", &MappingSettings::transitionSeconds, nullptr, 0.0, 60.0},
    {"min_chord_s", &MappingSettings::minChordSeconds, nullptr, 0.0, 10.0},
    {"sigma", &MappingSettings::sigma, nullptr, 0.005, 2.0},
    {"orbit_radius", &MappingSettings::orbitRadius, nullptr, 0.0, 1.0},
    {"orbit_rad_per_s", &MappingSettings::orbitRadPerSecond, nullptr, -100.0, 100.0},
    {"wheel_major_radius", nullptr, &WheelGeometry::majorRadius, 0.0, 1.0},
    {"wheel_minor_radius", nullptr, &WheelGeometry::minorRadius, 0.0, 1.0},
    {"wheel_other_radius", nullptr, &WheelGeometry::otherRadius, 0.0, 1.0},
    {"intense_weight", &MappingSettings::intenseWeight, nullptr, 0.0, 1e3},
    {"basic_weight", &MappingSettings::basicWeight, nullptr, 0.0, 1e3},
    {"mild_weight", &MappingSettings::mildWeight, nullptr, 0.0, 1e3},
    {"l_max_factor", &MappingSettings::lMaxFactor, nullptr, 1e-3, 1e3},
    {"l_min_factor", &MappingSettings::lMinFactor, nullptr, 1e-3, 1e3},
    {"tempo_max_bpm", &MappingSettings::tempoMaxBpm, nullptr, 1.0, 1000.0},
    {"default_tempo_bpm", &MappingSettings::defaultTempoBpm, nullptr, 1.0, 1000.0},
};

double& valueOf(MappingSettings& s, const Field& f) { return f.member ? s.*(f.member) : s.wheel.*(f.wheelMember); }
double valueOf(const MappingSettings& s, const Field& f) { return f.member ? s.*(f.member) : s.wheel.*(f.wheelMember); }

}  // namespace

void validate(const MappingSettings& s, const std::string& displayName) {
    for (const Field& f : kFields) {
        const double v = valueOf(s, f);
        if (!std::isfinite(v) || v < f.min || v > f.max) {
            std::ostringstream msg;
            msg << "must be between " << f.min << " and " << f.max << ", got " << v;
            throw InputError(displayName, f.name, msg.str());
        }
    }
    if (s.intenseWeight + s.basicWeight + s.mildWeight <= 0.0) {
        throw InputError(displayName, "basic_weight", "the three weights cannot all be 0");
    }
}

MappingSettings parseMappingSettings(const std::string& jsonText, const std::string& displayName) {
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(jsonText);
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError(displayName, "", std::string("not valid JSON: ") + e.what());
    }
    requireUniqueJsonKeys(jsonText, displayName);
    if (!doc.is_object()) throw InputError(displayName, "", "expected a JSON object of settings");
    MappingSettings s;
    for (const auto& [key, value] : doc.items()) {
        if (key == "description" || key == "comment") continue;
        const auto it = std::find_if(std::begin(kFields), std::end(kFields),
                                     [&](const Field& f) { return key == f.name; });
        if (it == std::end(kFields)) throw InputError(displayName, key, "unknown setting");
        if (!value.is_number()) throw InputError(displayName, key, "expected a number");
        valueOf(s, *it) = value.get<double>();
    }
    validate(s, displayName);
    return s;
}

MappingSettings loadMappingSettings(const std::string& path) {
    return parseMappingSettings(readTextFile(path), path);
}

}  // namespace swarmpaint::mapping
