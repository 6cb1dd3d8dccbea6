#include "swarmpaint/app/music_run.hpp"

#include "commands.hpp"

#include "swarmpaint/core/error.hpp"
#include "swarmpaint/core/file.hpp"
#include "swarmpaint/music/audio.hpp"
#include "swarmpaint/music/midi_file.hpp"
#include "swarmpaint/music/synth.hpp"
#include "swarmpaint/sim/assets.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace swarmpaint::app {

bool looksLikeMidi(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char magic[8] = {};
    in.read(magic, 8);
    const std::string head(magic, static_cast<std::size_t>(in.gcount()));
    if (head.starts_with("MThd")) return true;
    // Audio misnamed as MIDI is still audio.
    for (const char* audio : {"RIFF", "RIFX", "RF64", "FORM", "fLaC", "OggS", "ID3"}) {
        if (head.starts_with(audio)) return false;
    }
    // An MP3 without a tag starts with a frame sync (11 bits set); an M4A
    // or other MP4 has "ftyp" at byte 4.
    if (head.size() >= 2 && static_cast<unsigned char>(head[0]) == 0xFF && (static_cast<unsigned char>(head[1]) & 0xE0) == 0xE0) {
        return false;
    }
    if (head.size() == 8 && head.substr(4) == "ftyp") return false;
    // Otherwise a file named as MIDI is read as MIDI, so that a damaged or
    // empty one is reported as the MIDI file it was meant to be, not as
    // undecodable audio.
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".mid" || ext == ".midi" || ext == ".smf" || ext == ".kar";
}

bool isScenarioFile(const std::string& path) { return path.ends_with(".json"); }

music::MidiFile readMidiWithNotes(const std::string& path) {
    music::MidiFile midi = music::readMidiFile(path);
    if (midi.notes.empty()) throw InputError(path, "", "the MIDI file has no notes");
    return midi;
}

LoadedMusic loadMusic(const std::string& path, const MusicLoadOptions& options,
                      const std::function<void(double, const char*)>& progress) {
    requireInputFile(path);
    LoadedMusic m;
    m.path = path;
    m.title = std::filesystem::path(path).filename().string();
    music::AnalysisOptions ao;
    ao.online = options.online;
    auto report = [&](const char* stage) {
        return [&progress, stage](double f) {
            if (progress) progress(f, stage);
        };
    };
    if (looksLikeMidi(path)) {
        const music::MidiFile midi = readMidiWithNotes(path);
        if (options.viaAudio) {
            m.audio = music::synthesize(midi, {}, report("synthesising"));
            if (options.analyse) m.analysis = music::analyseAudio(m.audio, ao, report("analysing"));
        } else {
            m.fromMidi = true;
            m.analysis = music::analyseMidi(midi, ao);
        }
    } else {
        m.audio = music::readAudioFile(path, report("reading"), &m.warning);
        if (options.analyse) m.analysis = music::analyseAudio(m.audio, ao, report("analysing"));
    }
    if (!options.analyse) m.analysis.duration = static_cast<double>(m.audio.size()) / music::kAnalysisRate;
    if (!options.keepAudio) {
        m.audio.clear();
        m.audio.shrink_to_fit();
    }
    return m;
}

MusicRun::MusicRun(const sim::Scenario& scenario, const mapping::MusicPainter& painter)
    : m_sim(scenario), m_painter(painter), m_userL(scenario.L) {}

void MusicRun::setUserL(double metres) {
    if (metres > 0.0) m_userL = metres;
}

mapping::Palette bundledPalette() { return mapping::loadPalette(sim::assetPath("palettes/plutchik.json").string()); }

void handMusicToSimulation(mapping::MusicPainter& painter, double musicSeconds, double userL, sim::Simulation& sim,
                           coverage::DensityField& scratch) {
    painter.update(musicSeconds);
    painter.densities(scratch);
    sim.setDensities(scratch);
    sim.setL(painter.effectiveL(userL));
}

void MusicRun::step() {
    handMusicToSimulation(m_painter, m_sim.time(), m_userL, m_sim, m_field);
    m_sim.step();
}

void MusicRun::runUntil(double seconds) {
    const double dt = m_sim.scenario().dt;
    while (m_sim.time() < seconds - 1e-9 * dt) step();
}

canvas::PngText musicRunMetadata(const MusicRun& run, const LoadedMusic& music) {
    canvas::PngText text = sim::runMetadata(run.simulation());
    auto num = [](double x) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.6g", x);
        return std::string(buf);
    };
    // The robots come from a setup, not a scenario file: the music names the run.
    std::erase_if(text, [](const auto& entry) { return entry.first == "swarmpaint:scenario"; });
    for (auto& [key, value] : text) {
        if (key == "Title") value = music.title;
        if (key == "swarmpaint:L_m") key = "swarmpaint:L_m_last";   // tempo-scaled: the value at the end
    }
    text.emplace_back("swarmpaint:paint_rate_per_s", num(run.simulation().scenario().paintRate));
    text.emplace_back("swarmpaint:music", music.path);
    text.emplace_back("swarmpaint:music_path", music.fromMidi ? "midi" : "audio");
    text.emplace_back("swarmpaint:key", music::keyName(music.analysis));
    text.emplace_back("swarmpaint:tempo_bpm", num(music.analysis.tempoBpm));
    text.emplace_back("swarmpaint:user_L_m", num(run.userL()));
    return text;
}

}  // namespace swarmpaint::app
