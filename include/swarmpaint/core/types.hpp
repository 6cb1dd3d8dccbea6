#pragma once
// Basic types shared by every module: 2-D vectors (SI units, metres unless a
// name says otherwise), pigments and pigment sets.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace swarmpaint {

using Vec2 = Eigen::Vector2d;   // metres in the simulation, unless named otherwise

// The three subtractive pigments. Index order is fixed: C = 0, M = 1, Y = 2.
enum class Pigment : std::uint8_t { Cyan = 0, Magenta = 1, Yellow = 2 };
inline constexpr int kPigmentCount = 3;
inline constexpr std::array<char, kPigmentCount> kPigmentLetters{'C', 'M', 'Y'};

// A set of pigments a robot carries, as a bit mask (bit j = pigment j).
class PigmentSet {
public:
    constexpr PigmentSet() = default;
    constexpr explicit PigmentSet(std::uint8_t bits) : m_bits(static_cast<std::uint8_t>(bits & 7u)) {}

    constexpr bool has(int pigment) const { return (m_bits >> pigment) & 1u; }
    constexpr bool has(Pigment p) const { return has(static_cast<int>(p)); }
    constexpr void add(int pigment) { m_bits = static_cast<std::uint8_t>(m_bits | (1u << pigment)); }
    constexpr bool empty() const { return m_bits == 0; }
    constexpr int count() const { return has(0) + has(1) + has(2); }
    constexpr std::uint8_t bits() const { return m_bits; }
    constexpr bool operator==(const PigmentSet&) const = default;

    // "CMY", "CM", "Y" …; letters in C, M, Y order.
    std::string letters() const;
    // Parses letters from "CMY" in any order, case-insensitive, without repeats.
    // Returns nothing for an empty string, a repeat or another letter.
    static std::optional<PigmentSet> parse(std::string_view text);

private:
    std::uint8_t m_bits = 0;
};

// An axis-aligned rectangle [min, max] in metres.
struct Rect {
    Vec2 min = Vec2::Zero();
    Vec2 max = Vec2::Zero();

    double width() const { return max.x() - min.x(); }
    double height() const { return max.y() - min.y(); }
    bool contains(const Vec2& p) const {
        return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
    }
};

// Pigment amounts in C, M, Y order, each in [0, 1].
using Cmy = std::array<double, kPigmentCount>;

}  // namespace swarmpaint
