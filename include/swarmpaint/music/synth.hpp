#pragma once
// A small additive piano-like synthesiser of our own: it turns a MIDI piece
// into audio so the bundled demo (a MIDI file) exercises the whole audio path
// (chroma, beats, chords) and the GUI has something to play, without shipping
// a recording.
//
// Each note is a sum of up to `partials` harmonics k = 1, 2, ... with a
// piano's slight stretch (f_k = k f0 sqrt(1 + B k^2)), amplitudes falling as
// 1 / k^1.2 and brighter with velocity, each decaying exponentially (higher
// partials and higher notes faster), a 4 ms attack and an exponential release
// after the note ends. Notes on General MIDI's drum channel (isPercussion)
// are drums instead: a swept sine body and a noise burst for each hit, by
// the General MIDI drum map (bass drum, snare, toms, hi-hats, cymbals; other
// percussion as a short click). Deterministic: the same piece gives the same samples.

#include "swarmpaint/music/midi_file.hpp"

#include <functional>
#include <vector>

namespace swarmpaint::music {

struct SynthOptions {
    double sampleRate = 44100.0;    // Hz
    int partials = 8;               // harmonics per note, 1..32 (fewer above Nyquist)
    double inharmonicity = 2e-4;    // B of the stretch above (0 = harmonic)
    double decaySeconds = 2.5;      // time constant of the fundamental at middle C, s
    double releaseSeconds = 0.15;   // time constant after the note ends, s
    double peak = 0.8;              // the loudest sample's magnitude (full scale = 1)
};

// The whole piece as mono samples at options.sampleRate, from time 0 to the
// piece's duration plus the last release. `progress` gets 0..1. Throws
// InputError for options out of range.
std::vector<float> synthesize(const MidiFile& piece, const SynthOptions& options = {},
                              const std::function<void(double)>& progress = {});

}  // namespace swarmpaint::music
