#pragma once
// Every constant of the music -> painting mapping, with its unit and the
// paper's (or its authors' simulator's) value. Lengths are fractions of the
// canvas, so a mapping looks the same on any canvas size; docs/mapping.md
// shows them on the default 20 m canvas.

#include "swarmpaint/mapping/chord_wheel.hpp"
#include "swarmpaint/mapping/emotion.hpp"

#include <string>

namespace swarmpaint::mapping {

struct MappingSettings {
    // --- density motion -------------------------------------------------
    // Seconds the densities take to glide to a new chord's place and colours
    // (a smoothstep in time; no teleporting). The authors' simulator jumped
    // once a second.
    double transitionSeconds = 1.0;
    // Chord segments shorter than this (s) do not move the densities: a
    // noisy decoder's flicker is not a new colour. 0 accepts every segment.
    double minChordSeconds = 0.3;

    // --- shape of the emotion Gaussians ---------------------------------
    // Spread sigma of each Gaussian, as a fraction of the canvas width
    // (authors: 3 on their 20-wide arena = 0.15; narrower here so chords far
    // apart on the wheel paint apart).
    double sigma = 0.1;
    // The Gaussians of one chord sit evenly on a small circle around its
    // place, radius as a fraction of the canvas width (authors: rho = 3 of
    // 20 = 0.15) ...
    double orbitRadius = 0.1;
    // ... which turns at this rate, rad/s (authors: 1 degree per 0.01 s step
    // = 1.745 rad/s). This gives the paintings their swirl; 0 holds still.
    double orbitRadPerSecond = 1.745;
    // Where chords sit (chord_wheel.hpp).
    WheelGeometry wheel;

    // --- weights K ----------------------------------------------------------
    // Each emotion's Gaussian has a peak height by intensity, as the authors'
    // unnormalised Gaussians (peak 1): its total mass is
    // K = weight * 2 pi sigma^2 (sigma in metres), times the colour's C, M or
    // Y component in each pigment. The controller's pull u = k sum M (C - x)
    // grows with K; intense emotions pull harder.
    double intenseWeight = 1.5;
    double basicWeight = 1.0;
    double mildWeight = 0.6;

    // --- tempo -> L -------------------------------------------------------
    // L_eff = L_user * (lMaxFactor - (lMaxFactor - lMinFactor) * min(bpm, tempoMaxBpm) / tempoMaxBpm):
    // slow music turns in wide arcs, fast music tightly (authors: 10, 1, 200).
    double lMaxFactor = 10.0;
    double lMinFactor = 1.0;
    double tempoMaxBpm = 200.0;   // BPM
    // Tempo assumed while the analysis has none yet (BPM).
    double defaultTempoBpm = 100.0;

    double weightOf(Intensity intensity) const;
};

// The tempo -> L law above; bpm <= 0 or non-finite counts as defaultTempoBpm.
double tempoToL(double userL, double bpm, const MappingSettings& settings);

// Reads a settings file: a JSON object with any of the fields above by their
// snake_case names (transition_s, min_chord_s, sigma, orbit_radius,
// orbit_rad_per_s, wheel_major_radius, wheel_minor_radius, wheel_other_radius,
// intense_weight, basic_weight, mild_weight, l_max_factor, l_min_factor,
// tempo_max_bpm, default_tempo_bpm); missing fields keep their defaults.
// Throws InputError naming the file and field for unknown fields and values
// out of range.
MappingSettings loadMappingSettings(const std::string& path);
MappingSettings parseMappingSettings(const std::string& jsonText, const std::string& displayName);
// Checks ranges; throws InputError(displayName, field, ...).
void validate(const MappingSettings& settings, const std::string& displayName);

}  // namespace swarmpaint::mapping
