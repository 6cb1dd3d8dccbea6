#include "swarmpaint/mapping/emotion.hpp"

#include "swarmpaint/core/assert.hpp"

namespace swarmpaint::mapping {
namespace {

using E = Emotion;
using F = music::HarmonicFunction;

constexpr std::array<std::string_view, kEmotionCount> kNames = {
    "ecstasy",   "joy",      "serenity",    "admiration",   "trust",        "acceptance", "terror",
    "fear",      "apprehension", "amazement", "surprise",   "distraction",  "grief",      "sadness",
    "pensiveness", "loathing", "disgust",   "boredom",      "rage",         "anger",      "annoyance",
    "vigilance", "anticipation", "interest", "love",        "remorse",      "aggressiveness", "anxiety",
    "despair",   "bittersweet", "yearning"};

constexpr std::array<Emotion, kEmotionCount> kAll = {
    E::Ecstasy,   E::Joy,      E::Serenity,    E::Admiration, E::Trust,       E::Acceptance,
    E::Terror,    E::Fear,     E::Apprehension, E::Amazement, E::Surprise,    E::Distraction,
    E::Grief,     E::Sadness,  E::Pensiveness, E::Loathing,   E::Disgust,     E::Boredom,
    E::Rage,      E::Anger,    E::Annoyance,   E::Vigilance,  E::Anticipation, E::Interest,
    E::Love,      E::Remorse,  E::Aggressiveness, E::Anxiety, E::Despair,     E::Bittersweet,
    E::Yearning};

// Plutchik's dyads, as harmony.md reads them ("yearning" is not Plutchik's
// term: sadness + anticipation).
constexpr std::array<std::array<Petal, 2>, kEmotionCount - kPetalEmotionCount> kDyads = {{
    {Petal::Joy, Petal::Trust},            // love
    {Petal::Sadness, Petal::Disgust},      // remorse
    {Petal::Anger, Petal::Anticipation},   // aggressiveness
    {Petal::Anticipation, Petal::Fear},    // anxiety
    {Petal::Fear, Petal::Sadness},         // despair
    {Petal::Joy, Petal::Sadness},          // bittersweet (joy)
    {Petal::Sadness, Petal::Anticipation}, // yearning
}};

// Table II, row by row (harmony.md's order of categories).
constexpr std::array<E, 3> kMajorTonic = {E::Serenity, E::Acceptance, E::Trust};
constexpr std::array<E, 3> kMinorTonic = {E::Grief, E::Sadness, E::Anger};
constexpr std::array<E, 2> kNaturalMinor = {E::Vigilance, E::Aggressiveness};
constexpr std::array<E, 3> kDominant = {E::Joy, E::Ecstasy, E::Amazement};
constexpr std::array<E, 3> kSeventh = {E::Rage, E::Grief, E::Disgust};
constexpr std::array<E, 2> kSecondaryDominant = {E::Surprise, E::Bittersweet};
constexpr std::array<E, 3> kMajorSubdominant = {E::Joy, E::Admiration, E::Serenity};
constexpr std::array<E, 3> kMajorSubdominantSeventh = {E::Pensiveness, E::Sadness, E::Yearning};
constexpr std::array<E, 3> kAddedSixthMajor = {E::Love, E::Trust, E::Acceptance};
constexpr std::array<E, 3> kAddedSixthMinor = {E::Grief, E::Sadness, E::Remorse};
constexpr std::array<E, 3> kNeapolitanSixth = {E::Grief, E::Sadness, E::Pensiveness};
constexpr std::array<E, 3> kDiminishedSeventh = {E::Fear, E::Despair, E::Terror};
constexpr std::array<E, 3> kAugmented = {E::Amazement, E::Surprise, E::Ecstasy};
constexpr std::array<E, 3> kMinorSixth = {E::Fear, E::Anxiety, E::Apprehension};

int indexOf(Emotion e) { return static_cast<int>(e); }

}  // namespace

std::string_view emotionName(Emotion emotion) { return kNames[static_cast<std::size_t>(indexOf(emotion))]; }

std::optional<Emotion> parseEmotion(std::string_view name) {
    for (std::size_t i = 0; i < kNames.size(); ++i) {
        if (kNames[i] == name) return kAll[i];
    }
    return std::nullopt;
}

std::span<const Emotion> allEmotions() { return kAll; }

bool isDyad(Emotion emotion) { return indexOf(emotion) >= kPetalEmotionCount; }

Petal petalOf(Emotion emotion) {
    if (isDyad(emotion)) return (*dyadPetals(emotion))[0];
    return static_cast<Petal>(indexOf(emotion) / 3);
}

Intensity intensityOf(Emotion emotion) {
    if (isDyad(emotion)) return Intensity::Basic;
    return static_cast<Intensity>(indexOf(emotion) % 3);
}

std::optional<std::array<Petal, 2>> dyadPetals(Emotion emotion) {
    if (!isDyad(emotion)) return std::nullopt;
    return kDyads[static_cast<std::size_t>(indexOf(emotion) - kPetalEmotionCount)];
}

std::span<const Emotion> emotionsOf(music::HarmonicFunction function) {
    switch (function) {
        case F::None: return {};
        case F::DiminishedSeventh: return kDiminishedSeventh;
        case F::Augmented: return kAugmented;
        case F::NeapolitanSixth: return kNeapolitanSixth;
        case F::SecondaryDominant: return kSecondaryDominant;
        case F::Seventh: return kSeventh;
        case F::Dominant: return kDominant;
        case F::MajorSubdominantSeventh: return kMajorSubdominantSeventh;
        case F::AddedSixthMajor: return kAddedSixthMajor;
        case F::AddedSixthMinor: return kAddedSixthMinor;
        case F::MajorSubdominant: return kMajorSubdominant;
        case F::MajorTonic: return kMajorTonic;
        case F::MinorTonic: return kMinorTonic;
        case F::MinorSixth: return kMinorSixth;
        case F::NaturalMinor: return kNaturalMinor;
    }
    SP_ASSERT(false, "unknown harmonic function");
    return {};
}

}  // namespace swarmpaint::mapping
