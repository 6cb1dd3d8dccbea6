// Beats from note onsets (the MIDI path's tracker) on onset lists the tests
// make: steady note patterns at 40-200 BPM, the same with a performer's
// timing jitter and a slow tempo drift, a rubato phrase, and the tempo-map
// check that tells a quantised score from a recorded performance.
#include "swarmpaint/music/analyzer.hpp"
#include "swarmpaint/music/beat_tracker.hpp"
#include "swarmpaint/music/midi_file.hpp"
#include "swarmpaint/music/onset_beats.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace swarmpaint::music {
namespace {

// A bar-long pattern of onsets: a strong beat note plus weaker eighths, at
// `bpm`, for `seconds`; timing jitter (s, standard deviation) and a tempo that
// drifts by `drift` (share, e.g. 0.1 = 10 % faster at the end).
std::vector<std::pair<double, double>> pattern(double bpm, double seconds, double jitter, double drift, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> j(0.0, jitter);
    std::vector<std::pair<double, double>> out;
    double t = 0.5, beat = 0;
    while (t < seconds) {
        const double period = 60.0 / (bpm * (1.0 + drift * t / seconds));
        out.emplace_back(t + (jitter > 0 ? j(rng) : 0.0), static_cast<long>(beat) % 4 == 0 ? 1.0 : 0.7);
        out.emplace_back(t + 0.5 * period + (jitter > 0 ? j(rng) : 0.0), 0.4);
        t += period;
        beat += 1;
    }
    return out;
}

double tempoOf(const OnsetBeats& b) { return estimateTempoFromBeats(b.beats, 0.0).bpm; }

// The tempo found is the pattern's or a related level (x2, x1/2, x3, x1/3), within 4 %.
bool relatedLevel(double found, double truth) {
    for (double f : {1.0, 2.0, 0.5, 3.0, 1.0 / 3.0}) {
        if (std::abs(found / (truth * f) - 1.0) < 0.04) return true;
    }
    return false;
}

class OnsetTempi : public ::testing::TestWithParam<double> {};

TEST_P(OnsetTempi, SteadyPatternGivesItsTempoOrARelatedLevel) {
    const double bpm = GetParam();
    const auto b = trackBeatsFromOnsets(pattern(bpm, 40.0, 0.0, 0.0, 1), 40.5);
    ASSERT_GT(b.beats.size(), 10u);
    EXPECT_TRUE(relatedLevel(tempoOf(b), bpm)) << tempoOf(b);
}

TEST_P(OnsetTempi, JitterAndDriftStillGiveTheTempo) {
    // 15 ms jitter and a 10 % accelerando: the median tempo is the pattern's
    // median (about 5 % above the start), within 4 % at a related level.
    const double bpm = GetParam();
    const auto b = trackBeatsFromOnsets(pattern(bpm, 40.0, 0.015, 0.1, 2), 40.5);
    EXPECT_TRUE(relatedLevel(tempoOf(b), bpm * 1.05)) << tempoOf(b);
}

INSTANTIATE_TEST_SUITE_P(Bpm, OnsetTempi, ::testing::Values(40.0, 60.0, 90.0, 120.0, 160.0, 200.0),
                         [](const ::testing::TestParamInfo<double>& p) {
                             return std::to_string(static_cast<int>(p.param)) + "bpm";
                         });

// A rubato performance of running sixteenths: each 16-beat phrase moves at
// its own tempo, beat by beat (`phrase`, BPM), pressing on through the
// middle and broadening towards the end.
std::vector<std::pair<double, double>> rubato(const std::vector<double>& phrase, int phrases, std::vector<double>& beatBpm) {
    std::vector<std::pair<double, double>> out;
    double t = 0.5;
    for (int p = 0; p < phrases; ++p) {
        for (std::size_t k = 0; k < phrase.size(); ++k) {
            const double period = 60.0 / phrase[k];
            for (int s = 0; s < 4; ++s) out.emplace_back(t + 0.25 * s * period, s == 0 ? (k % 4 == 0 ? 1.0 : 0.8) : 0.5);
            beatBpm.push_back(phrase[k]);
            t += period;
        }
    }
    return out;
}

TEST(OnsetBeats, ARubatoPerformanceGivesItsMedianTempoNotItsFastStretches) {
    // Per beat: 126-132 BPM through the middle of the phrase, broadening to
    // 90 at its end; the median of the beats' tempi is the reference (as
    // for the evaluation corpus's performances). Counted per beat, extra
    // beats slipped into the broadening earned their sixteenths, so the
    // tracker kept the fast stretches' period: 127 BPM, 6 % fast.
    const std::vector<double> phrase{112, 120, 126, 130, 132, 132, 130, 126, 120, 114, 108, 104, 100, 96, 92, 90};
    std::vector<double> beatBpm;
    const auto onsets = rubato(phrase, 10, beatBpm);
    std::nth_element(beatBpm.begin(), beatBpm.begin() + static_cast<long>(beatBpm.size() / 2), beatBpm.end());
    const double median = beatBpm[beatBpm.size() / 2];
    const auto b = trackBeatsFromOnsets(onsets, onsets.back().first + 0.5);
    ASSERT_GT(b.beats.size(), 100u);
    // Tolerance: the corpus's 4 %, at the beat or a related level.
    EXPECT_TRUE(relatedLevel(tempoOf(b), median)) << tempoOf(b) << " BPM against " << median;
}

TEST(OnsetBeats, BeatsFallOnTheOnsets) {
    const auto onsets = pattern(100.0, 30.0, 0.0, 0.0, 3);
    const auto b = trackBeatsFromOnsets(onsets, 30.5);
    ASSERT_GT(b.beats.size(), 20u);
    // Tolerance: 20 ms (two envelope samples) from some onset, for 90 % of the beats.
    std::size_t near = 0;
    for (double t : b.beats) {
        for (const auto& o : onsets) {
            if (std::abs(o.first - t) < 0.02) {
                ++near;
                break;
            }
        }
    }
    EXPECT_GE(static_cast<double>(near), 0.9 * static_cast<double>(b.beats.size()));
}

TEST(OnsetBeats, TooFewOnsetsGiveNoBeats) {
    const std::vector<std::pair<double, double>> two{{0.5, 1.0}, {1.0, 1.0}};
    EXPECT_TRUE(trackBeatsFromOnsets(two, 2.0).beats.empty());
    EXPECT_TRUE(trackBeatsFromOnsets({}, 0.0).beats.empty());
}

// A file with one tempo (us per quarter) lasting `duration` s, its notes
// sorted by start as parseMidi leaves them.
MidiFile midiOf(std::vector<MidiNote> notes, double usPerQuarter, double duration) {
    MidiFile m;
    m.tempos.push_back({0.0, 0, usPerQuarter});
    std::sort(notes.begin(), notes.end(), [](const MidiNote& a, const MidiNote& b) { return a.start < b.start; });
    m.notes = std::move(notes);
    m.duration = duration;
    return m;
}

MidiFile notesAt(const std::vector<std::pair<double, double>>& onsets) {
    std::vector<MidiNote> notes;
    for (const auto& [t, w] : onsets) notes.push_back({t, t + 0.2, 60, static_cast<int>(40 + 80 * w), 0, 0});
    return midiOf(std::move(notes), 500000.0, onsets.back().first + 1.0);   // 120 BPM
}

TEST(OnsetBeats, TempoMapCheckTellsAScoreFromAPerformance) {
    // On the grid of the 120 BPM map: eighths and triplets.
    std::vector<std::pair<double, double>> grid;
    for (int k = 0; k < 200; ++k) grid.emplace_back(0.25 * k + (k % 5 == 0 ? 1.0 / 6.0 : 0.0), 1.0);
    EXPECT_TRUE(tempoMapFitsOnsets(notesAt(grid)));
    // A performance at 97 BPM with jitter, recorded against the same map.
    EXPECT_FALSE(tempoMapFitsOnsets(notesAt(pattern(97.0, 60.0, 0.02, 0.05, 4))));
}

// A score at 120 quarters per minute: in 6/8 (quarter + eighth, then three
// eighths, per dotted-quarter pair) and in 2/4 (eighths and sixteenths).
MidiFile scoreOnGrid(bool compound) {
    std::vector<MidiNote> notes;
    double q = 0.0;   // quarters
    for (int bar = 0; bar < 32; ++bar) {
        const std::vector<double> rhythm = compound ? std::vector<double>{1.0, 0.5, 0.5, 0.5, 0.5}
                                                    : std::vector<double>{0.5, 0.5, 0.25, 0.25, 0.5};
        for (double d : rhythm) {
            notes.push_back({q * 0.5, (q + d) * 0.5, 60 + bar % 5, 80, 0, 0});
            if (q == std::floor(q / (compound ? 1.5 : 1.0)) * (compound ? 1.5 : 1.0)) {
                notes.push_back({q * 0.5, (q + d) * 0.5, 48, 80, 0, 0});   // bass on each beat
            }
            q += d;
        }
    }
    return midiOf(std::move(notes), 500000.0, q * 0.5);
}

TEST(OnsetBeats, CompoundMetreGivesTheDottedQuarterBeat) {
    EXPECT_TRUE(looksCompound(scoreOnGrid(true)));
    EXPECT_FALSE(looksCompound(scoreOnGrid(false)));
    // The score's tempo: 120 quarters = 80 dotted quarters per minute in 6/8.
    EXPECT_NEAR(analyseMidi(scoreOnGrid(true)).tempoBpm, 80.0, 1e-6);
    EXPECT_NEAR(analyseMidi(scoreOnGrid(false)).tempoBpm, 120.0, 1e-6);
}

TEST(OnsetBeats, ScoresWithFineFiguresStillFitTheirTempoMap) {
    // A slow movement at 40 quarters per minute: 32nds, sextuplets and a
    // grace note a 64th before some beats. Half of the onsets are off the
    // sixteenth and triplet-eighth grid, but all lie on 15 places of the beat.
    std::vector<MidiNote> notes;
    const double s = 1.5;   // s per quarter
    for (int beat = 0; beat < 40; ++beat) {
        const std::vector<double> figure = beat % 2 == 0 ? std::vector<double>{0, 0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875}
                                                         : std::vector<double>{0, 1.0 / 6, 2.0 / 6, 3.0 / 6, 4.0 / 6, 5.0 / 6};
        for (double q : figure) notes.push_back({(beat + q) * s, (beat + q + 0.1) * s, 72, 70, 0, 0});
        if (beat % 4 == 0 && beat > 0) notes.push_back({(beat - 1.0 / 16) * s, beat * s, 74, 60, 0, 0});
    }
    const MidiFile m = midiOf(std::move(notes), 1.5e6, 41 * s);   // 40 quarters per minute
    EXPECT_TRUE(tempoMapFitsOnsets(m));
    EXPECT_NEAR(analyseMidi(m).tempoBpm, 40.0, 1e-6);
}

TEST(OnsetBeats, TheTimeSignatureNamesTheBeat) {
    // Tolerance: exact arithmetic on the file's own map (120 quarters per minute).
    MidiFile m = scoreOnGrid(false);
    EXPECT_DOUBLE_EQ(beatQuarters(m), 1.0);   // no signature: the onsets say simple
    m.timeSignatures = {{0.0, 2, 2}};
    EXPECT_DOUBLE_EQ(beatQuarters(m), 2.0);   // alla breve: the half
    EXPECT_NEAR(analyseMidi(m).tempoBpm, 60.0, 1e-6);
    m.timeSignatures = {{0.0, 3, 8}};
    EXPECT_DOUBLE_EQ(beatQuarters(m), 0.5);   // 3/8: the eighth
    m.timeSignatures = {{0.0, 9, 16}};
    EXPECT_DOUBLE_EQ(beatQuarters(m), 0.75);  // the dotted eighth
    // The signature in force longest wins: a bar of 4/4, then 6/8.
    m.timeSignatures = {{0.0, 4, 4}, {2.0, 6, 8}};
    EXPECT_DOUBLE_EQ(beatQuarters(m), 1.5);
    EXPECT_NEAR(analyseMidi(m).tempoBpm, 80.0, 1e-6);
}

TEST(OnsetBeats, ThreeFourIsNotCompoundNorAreTriplets) {
    // 3/4: a bass note on each bar, quarters above; its strength recurs after
    // a dotted half (the bar) but not after a dotted quarter.
    std::vector<MidiNote> waltz;
    for (int bar = 0; bar < 24; ++bar) {
        waltz.push_back({bar * 1.5, bar * 1.5 + 1.5, 43, 80, 0, 0});
        for (int q = 0; q < 3; ++q) waltz.push_back({bar * 1.5 + q * 0.5, bar * 1.5 + q * 0.5 + 0.4, 67 + q, 70, 0, 0});
    }
    EXPECT_FALSE(looksCompound(midiOf(std::move(waltz), 500000.0, 36.0)));
    // 2/4 in running triplets with the bass on each quarter.
    std::vector<MidiNote> triplets;
    for (int beat = 0; beat < 64; ++beat) {
        triplets.push_back({beat * 0.5, beat * 0.5 + 0.5, 48, 80, 0, 0});
        for (int k = 0; k < 3; ++k) triplets.push_back({beat * 0.5 + k / 6.0, beat * 0.5 + (k + 1) / 6.0, 72 + k, 70, 0, 0});
    }
    EXPECT_FALSE(looksCompound(midiOf(std::move(triplets), 500000.0, 32.0)));
}

TEST(OnsetBeats, PerformanceMidiGetsItsTempoFromTheOnsets) {
    // Notes at 84 BPM (with jitter) in a file whose map says 120 BPM.
    const Analysis a = analyseMidi(notesAt(pattern(84.0, 60.0, 0.01, 0.0, 5)));
    EXPECT_TRUE(relatedLevel(a.tempoBpm, 84.0)) << a.tempoBpm;
    // Beats at that tempo over the minute (the tracked level's, resampled).
    EXPECT_NEAR(static_cast<double>(a.beats.size()), a.tempoBpm, 0.1 * a.tempoBpm) << a.tempoBpm << " BPM";
}

}  // namespace
}  // namespace swarmpaint::music
