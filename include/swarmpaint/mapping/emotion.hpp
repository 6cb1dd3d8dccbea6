#pragma once
// Emotions of Plutchik's wheel and the paper's Table II (chord function ->
// emotions), read through shared/docs/harmony.md's categories.
//
// The wheel has eight petals, each in three intensities (intense / basic /
// mild, inner to outer ring), and blends of two petals (dyads). Table II names
// 17 of the 24 petal emotions and seven blends; every one of them has a colour
// in the palette (palette.hpp).

#include "swarmpaint/music/harmonic_function.hpp"

#include <array>
#include <optional>
#include <span>
#include <string_view>

namespace swarmpaint::mapping {

enum class Petal { Joy, Trust, Fear, Surprise, Sadness, Disgust, Anger, Anticipation };
inline constexpr int kPetalCount = 8;

enum class Intensity { Intense, Basic, Mild };

enum class Emotion {
    // Petal emotions, petal by petal, intense -> basic -> mild.
    Ecstasy, Joy, Serenity,
    Admiration, Trust, Acceptance,
    Terror, Fear, Apprehension,
    Amazement, Surprise, Distraction,
    Grief, Sadness, Pensiveness,
    Loathing, Disgust, Boredom,
    Rage, Anger, Annoyance,
    Vigilance, Anticipation, Interest,
    // Dyads (blends of two petals) that Table II names.
    Love, Remorse, Aggressiveness, Anxiety, Despair, Bittersweet, Yearning,
};
inline constexpr int kPetalEmotionCount = 24;
inline constexpr int kEmotionCount = 31;

// Lower-case English name: "ecstasy", "bittersweet" (Table II's "bittersweet joy").
std::string_view emotionName(Emotion emotion);
std::optional<Emotion> parseEmotion(std::string_view name);
// Every emotion in declaration order.
std::span<const Emotion> allEmotions();

bool isDyad(Emotion emotion);
// A petal emotion's petal and ring; for a dyad, its first component's petal
// and Intensity::Basic.
Petal petalOf(Emotion emotion);
Intensity intensityOf(Emotion emotion);
// The two petals a dyad blends (love = joy + trust); nullopt for petal emotions.
std::optional<std::array<Petal, 2>> dyadPetals(Emotion emotion);

// Table II: the emotions of a harmonic function, in the table's order.
// HarmonicFunction::None has none (the painter keeps the previous densities).
std::span<const Emotion> emotionsOf(music::HarmonicFunction function);

}  // namespace swarmpaint::mapping
