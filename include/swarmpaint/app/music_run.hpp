#pragma once
// A painting of a piece of music: the analysis read by the mapping's
// MusicPainter drives the simulation's densities and L, step by step, on the
// music's own clock (the offline driver: no threads, deterministic). The
// command line's `render` and `gallery` and the GUI share it.

#include "swarmpaint/mapping/music_painter.hpp"
#include "swarmpaint/music/analyzer.hpp"
#include "swarmpaint/music/midi_file.hpp"
#include "swarmpaint/sim/simulation.hpp"

#include <functional>
#include <string>
#include <vector>

namespace swarmpaint::app {

// A piece, analysed.
struct LoadedMusic {
    std::string path;
    std::string title;                 // file name without folders
    bool fromMidi = false;             // analysed from MIDI notes (not audio)
    std::vector<float> audio;          // mono at music::kAnalysisRate; empty for the MIDI path
    music::Analysis analysis;
    std::string warning;               // one line for the user (the file was cut short), "" if none
};

struct MusicLoadOptions {
    bool online = false;               // causal chord decoding
    bool viaAudio = false;             // MIDI: synthesise it and analyse the audio
    bool keepAudio = false;            // keep the samples (for playback)
    bool analyse = true;               // false: only read (live analysis will hear it); the
                                       // analysis then holds just the duration
};

// True for a scenario file (a name ending in .json); the app takes any other
// file it is given to open for music.
bool isScenarioFile(const std::string& path);

// Reads a Standard MIDI file to be heard or analysed; one without a note is
// refused (InputError), as an audio file without samples is.
music::MidiFile readMidiWithNotes(const std::string& path);

// Reads an audio or MIDI file (MIDI recognised by its MThd header) and
// analyses it. progress(fraction, stage) for a bar. Throws InputError.
LoadedMusic loadMusic(const std::string& path, const MusicLoadOptions& options,
                      const std::function<void(double fraction, const char* stage)>& progress = {});

// The bundled Plutchik palette (assets/palettes/plutchik.json).
mapping::Palette bundledPalette();

// What a step of a music painting hands the simulation before it steps: the
// painter moved to `musicSeconds`, its densities (through `scratch`, reused)
// and L for the tempo, scaled from the user's L. MusicRun and the window
// both step this way, so they paint alike.
void handMusicToSimulation(mapping::MusicPainter& painter, double musicSeconds, double userL, sim::Simulation& sim,
                           coverage::DensityField& scratch);

class MusicRun {
public:
    MusicRun(const sim::Scenario& scenario, const mapping::MusicPainter& painter);

    // One fixed step: densities and L for time t, then the simulation's step.
    void step();
    void runUntil(double seconds);

    // The user's L, which the tempo scales (metres).
    void setUserL(double metres);
    double userL() const { return m_userL; }

    sim::Simulation& simulation() { return m_sim; }
    const sim::Simulation& simulation() const { return m_sim; }
    mapping::MusicPainter& painter() { return m_painter; }
    const mapping::MusicPainter& painter() const { return m_painter; }
    double time() const { return m_sim.time(); }

private:
    sim::Simulation m_sim;
    mapping::MusicPainter m_painter;
    coverage::DensityField m_field;
    double m_userL;
};

// PNG text chunks of a music painting: the run's, plus the music's.
canvas::PngText musicRunMetadata(const MusicRun& run, const LoadedMusic& music);

}  // namespace swarmpaint::app
