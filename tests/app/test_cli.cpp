// The command line as a user meets it: help, version, a short headless run,
// repeatability, and bad input (exit 2, one line, nothing written).
#include "testing.hpp"

#include "swarmpaint/canvas/image.hpp"
#include "swarmpaint/music/audio.hpp"
#include "swarmpaint/music/midi_file.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;

using Result = swarmpaint::testing::CommandResult;
using swarmpaint::testing::readFile;

std::string slurp(const fs::path& p) { return readFile(p); }

Result run(const std::string& args, const fs::path& dir) {
    return swarmpaint::testing::runCommand("'" SWARMPAINT_EXE "' " + args, dir);
}

std::string scenario() { return swarmpaint::testing::sourcePath("shared/short_scenario.json").string(); }

TEST(Cli, HelpAndVersion) {
    const auto dir = swarmpaint::testing::scratchDir("cli-help");
    const Result h = run("--help", dir);
    EXPECT_EQ(h.code, 0);
    EXPECT_NE(h.out.find("swarmpaint simulate SCENARIO.json"), std::string::npos);
    const Result hs = run("help simulate", dir);
    EXPECT_EQ(hs.code, 0);
    EXPECT_NE(hs.out.find("--trace FILE"), std::string::npos);
    const Result v = run("--version", dir);
    EXPECT_EQ(v.code, 0);
    EXPECT_EQ(v.out.rfind("swarmpaint ", 0), 0u);
    const Result none = run("", dir);
    EXPECT_EQ(none.code, 2);
    EXPECT_NE(none.err.find("Usage"), std::string::npos);
}

TEST(Cli, ListsTheSetups) {
    const auto dir = swarmpaint::testing::scratchDir("cli-setups");
    const Result r = run("setups", dir);
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("CM MY CY CM MY CY"), std::string::npos) << r.out;
}

TEST(Cli, SimulateWritesPaintingAndTraceAndRepeatsExactly) {
    const auto dir = swarmpaint::testing::scratchDir("cli-simulate");
    const std::string args = "simulate '" + scenario() + "' --seconds 1 --out a.png --trace a.csv --quiet";
    const Result r = run(args, dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("a.png"), std::string::npos);
    ASSERT_TRUE(fs::exists(dir / "a.png"));
    swarmpaint::canvas::PngText text;
    const auto img = swarmpaint::canvas::readPng((dir / "a.png").string(), &text);
    EXPECT_EQ(img.width, 256);
    bool hasL = false;
    for (const auto& [k, v] : text) hasL = hasL || (k == "swarmpaint:L_m" && v == "1");
    EXPECT_TRUE(hasL);
    // 100 steps x 6 robots + header.
    const std::string trace = slurp(dir / "a.csv");
    EXPECT_EQ(std::count(trace.begin(), trace.end(), '\n'), 601);

    const Result again = run("simulate '" + scenario() + "' --seconds 1 --out b.png --trace b.csv --quiet", dir);
    ASSERT_EQ(again.code, 0) << again.err;
    EXPECT_EQ(slurp(dir / "a.png"), slurp(dir / "b.png"));
    EXPECT_EQ(slurp(dir / "a.csv"), slurp(dir / "b.csv"));
}

TEST(Cli, SetupOptionReplacesTheRobots) {
    const auto dir = swarmpaint::testing::scratchDir("cli-setup");
    const Result r = run("simulate '" + scenario() + "' --seconds 0.2 --setup 3 --out s.png --quiet", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("12 robots"), std::string::npos) << r.out;
}

TEST(Cli, AnalyzeWritesLabAndJsonForMidiAndAudio) {
    const auto dir = swarmpaint::testing::scratchDir("cli-analyze");
    swarmpaint::music::MidiFile m;
    m.tempos.push_back({0.0, 0, 600000.0});   // 100 BPM
    double t = 0.0;
    for (int rep = 0; rep < 4; ++rep) {
        for (const auto& chord : std::vector<std::vector<int>>{{45, 57, 60, 64}, {40, 56, 59, 62, 64}}) {
            for (int p : chord) m.notes.push_back({t, t + 1.9, p, 90, 0, 0});
            t += 2.0;
        }
    }
    m.duration = t;
    swarmpaint::music::writeMidiFile((dir / "a-minor.mid").string(), m);
    const Result r = run("analyze a-minor.mid --lab a.lab --json a.json", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string json = slurp(dir / "a.json");
    EXPECT_NE(json.find("\"key\": \"A minor\""), std::string::npos) << json.substr(0, 200);
    EXPECT_NE(json.find("\"tempo_bpm\": 100"), std::string::npos);
    EXPECT_NE(json.find("\"function\""), std::string::npos);
    EXPECT_NE(slurp(dir / "a.lab").find("A:min"), std::string::npos);
    // With no --lab or --json, stdout is the .lab alone (to pipe or save) and
    // the summary goes to stderr.
    const Result piped = run("analyze a-minor.mid --quiet", dir);
    ASSERT_EQ(piped.code, 0) << piped.err;
    EXPECT_EQ(piped.out, slurp(dir / "a.lab"));
    EXPECT_NE(piped.err.find("a-minor.mid: A minor"), std::string::npos) << piped.err;

    // The same notes as audio (a plain sine per note is enough for the plumbing).
    // 0.37 s of silence at the end: a length that is not whole blocks of anything.
    std::vector<float> audio(static_cast<std::size_t>((t + 0.37) * 44100.0), 0.0f);
    for (const auto& n : m.notes) {
        const double f = 440.0 * std::pow(2.0, (n.pitch - 69) / 12.0);
        for (auto i = static_cast<std::size_t>(n.start * 44100.0); i < static_cast<std::size_t>(n.end * 44100.0); ++i) {
            audio[i] += static_cast<float>(0.05 * std::sin(2.0 * 3.14159265358979 * f * static_cast<double>(i) / 44100.0));
        }
    }
    swarmpaint::music::writeWav((dir / "a-minor.wav").string(), audio, 44100.0);
    const Result w = run("analyze a-minor.wav --json w.json --quiet", dir);
    ASSERT_EQ(w.code, 0) << w.err;
    EXPECT_NE(slurp(dir / "w.json").find("\"segments\""), std::string::npos);

    // Everything in time lies inside the piece: segments, local keys, beats
    // (tolerance: one 512-sample hop, 12 ms, of rounding at the end).
    for (const char* file : {"a.json", "w.json"}) {
        const auto j = nlohmann::json::parse(slurp(dir / file));
        const double duration = j["duration_s"];
        EXPECT_NEAR(duration, file == std::string("a.json") ? t : t + 0.37, 0.05) << file;
        ASSERT_FALSE(j["local_keys"].empty()) << file;
        for (const auto* list : {&j["segments"], &j["local_keys"]}) {
            for (const auto& s : *list) {
                EXPECT_GE(s["start"].get<double>(), 0.0) << file << " " << s.dump();
                EXPECT_LT(s["start"].get<double>(), s["end"].get<double>()) << file << " " << s.dump();
                EXPECT_LE(s["end"].get<double>(), duration + 0.012) << file << " " << s.dump();
            }
        }
        EXPECT_NEAR(j["local_keys"].back()["end"].get<double>(), duration, 0.012) << file;
        for (const auto& b : j["beats"]) EXPECT_LE(b.get<double>(), duration + 0.012) << file;
    }
}

struct BadRun {
    const char* args;
    const char* expected;
};

class CliBadInput : public ::testing::TestWithParam<BadRun> {};

TEST_P(CliBadInput, ExitsTwoWithOneLineAndWritesNothing) {
    // One folder per case: ctest runs the cases in parallel processes.
    const auto dir = swarmpaint::testing::scratchDir(std::string("cli-bad-") +
                                                      ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir / "in");
    std::ofstream(dir / "in" / "broken.json") << "{\"canvas\": ";
    std::ofstream(dir / "in" / "nan.json") << R"({"canvas": {"width_m": 10, "height_m": 10}, "robots": [],
        "densities": [{"pigment": "C", "mean": [5, 5], "sigma": [1, 1]}]})";
    std::ofstream(dir / "in" / "noise.json") << std::string("\x89PNG\r\n\x1a\n\x00\x01", 10);
    std::string args = GetParam().args;
    for (std::size_t p; (p = args.find("SCEN")) != std::string::npos;) args.replace(p, 4, "'" + scenario() + "'");
    if (args.find("--out") == std::string::npos && args.rfind("analyze", 0) != 0) args += " --out out.png";
    const Result r = run(args + (args.rfind("analyze", 0) == 0 ? " --quiet" : " --trace out.csv --quiet"), dir);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(GetParam().expected), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out.png"));
    EXPECT_FALSE(fs::exists(dir / "out.csv"));
    for (const auto& e : fs::directory_iterator(dir)) {
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
    }
}

INSTANTIATE_TEST_SUITE_P(
    Runs, CliBadInput,
    ::testing::Values(BadRun{"simulate /nonexistent.json", "/nonexistent.json: no such file"},
                      BadRun{"simulate in/broken.json", "in/broken.json: malformed JSON"},
                      BadRun{"simulate in/nan.json", "N = 0"},
                      BadRun{"simulate in/noise.json", "malformed JSON"},
                      BadRun{"simulate in", "is a directory"},
                      BadRun{"simulate SCEN --seconds -1", "--seconds: must be > 0"},
                      BadRun{"simulate SCEN --seconds abc", "--seconds: expected a number"},
                      BadRun{"simulate SCEN --L 0", "--L: must be > 0"},
                      BadRun{"simulate SCEN --width -3", "--width: must be >= 0"},
                      BadRun{"simulate SCEN --setup 14", "setups are numbered 1 to 13"},
                      BadRun{"simulate SCEN --size 2", "--size: must be between 16 and 8192"},
                      BadRun{"simulate SCEN --frobnicate", "unknown option '--frobnicate'"},
                      BadRun{"simulate", "missing SCENARIO.json"},
                      BadRun{"paint SCEN", "unknown command 'paint'"},
                      BadRun{"simulate SCEN --seconds 0.1 --out /nonexistent/dir/x.png", "does not exist"},
                      BadRun{"analyze /nonexistent.wav", "/nonexistent.wav: no such file"},
                      BadRun{"analyze in/broken.json", "in/broken.json"},
                      BadRun{"analyze in", "is a directory"},
                      BadRun{"analyze in/noise.json --lab /nonexistent/dir/x.lab", "does not exist"},
                      BadRun{"analyze", "missing FILE"},
                      BadRun{"analyze SCEN --lag -1", "--lag: must be between 0 and 10"},
                      BadRun{"analyze SCEN --lag 0.3", "--lag: sets the delay of --online or --stream"},
                      BadRun{"analyze SCEN --online --stream", "give one"},
                      BadRun{"analyze SCEN --lab a.lab --lab b.lab", "--lab: given twice"},
                      BadRun{"simulate SCEN --seconds 1 --seconds=2", "--seconds: given twice"},
                      BadRun{"simulate SCEN -o a.png --out b.png", "--out: given twice"}),
    [](const ::testing::TestParamInfo<BadRun>& param) {
        std::string n = std::to_string(param.index) + "_" + param.param.args;
        for (char& ch : n) if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
        return n;
    });

}  // namespace

// ------------------------------------------------------------ render, gallery, synth

namespace {

// I IV V7 I in C major, one chord every 1.5 s, block chords over a bass.
void writeProgression(const fs::path& path, double seconds) {
    swarmpaint::music::MidiFile m;
    m.tempos.push_back({0.0, 0, 500000.0});   // 120 BPM
    const std::vector<std::vector<int>> chords = {{48, 60, 64, 67}, {41, 60, 65, 69}, {43, 59, 62, 65, 67}, {48, 60, 64, 67}};
    double t = 0.0;
    for (int k = 0; t < seconds; ++k) {
        for (int p : chords[static_cast<std::size_t>(k) % chords.size()]) m.notes.push_back({t, t + 1.45, p, 80, 0, 0});
        t += 1.5;
    }
    m.duration = t;
    swarmpaint::music::writeMidiFile(path.string(), m);
}

}  // namespace

TEST(CliRender, PaintsMidiRepeatablyWithTheMusicInTheMetadata) {
    const auto dir = swarmpaint::testing::scratchDir("cli-render");
    writeProgression(dir / "prog.mid", 12.0);
    const Result a = run("render prog.mid --seconds 6 --size 128 --out a.png --quiet", dir);
    ASSERT_EQ(a.code, 0) << a.err;
    EXPECT_NE(a.out.find("C major"), std::string::npos) << a.out;
    const Result b = run("render prog.mid --seconds 6 --size 128 --out b.png --quiet", dir);
    ASSERT_EQ(b.code, 0) << b.err;
    EXPECT_EQ(slurp(dir / "a.png"), slurp(dir / "b.png"));
    swarmpaint::canvas::PngText text;
    const auto image = swarmpaint::canvas::readPng((dir / "a.png").string(), &text);
    EXPECT_EQ(image.width, 128);
    bool key = false, setup = false, music = false, rate = false, scenarioKey = false;
    for (const auto& [k, v] : text) {
        if (k == "swarmpaint:key") key = v == "C major";
        if (k == "swarmpaint:setup") setup = v == "9";
        if (k == "swarmpaint:music") music = v == "prog.mid";
        if (k == "swarmpaint:paint_rate_per_s") rate = !v.empty();
        scenarioKey = scenarioKey || k == "swarmpaint:scenario";   // no scenario file was read
    }
    EXPECT_TRUE(key);
    EXPECT_TRUE(setup);
    EXPECT_TRUE(music);
    EXPECT_TRUE(rate);
    EXPECT_FALSE(scenarioKey);
    // Something was painted.
    int painted = 0;
    for (std::size_t i = 0; i < image.rgb.size(); ++i) painted += image.rgb[i] < 240;
    EXPECT_GT(painted, 100);
    // --seed without --random-layout changes nothing in the picture: a warning says so.
    const Result seeded = run("render prog.mid --seconds 6 --size 128 --seed 5 --out s.png --quiet", dir);
    ASSERT_EQ(seeded.code, 0) << seeded.err;
    EXPECT_NE(seeded.err.find("warning: --seed: the robots start on a line"), std::string::npos) << seeded.err;
    EXPECT_EQ(swarmpaint::canvas::readPng((dir / "s.png").string()).rgb, image.rgb);
    const Result scattered = run("render prog.mid --seconds 6 --size 128 --seed 5 --random-layout --out r.png --quiet", dir);
    ASSERT_EQ(scattered.code, 0) << scattered.err;
    EXPECT_EQ(scattered.err, "");
    // A different setup paints differently.
    const Result c = run("render prog.mid --seconds 6 --size 128 --setup 1 --out c.png --quiet", dir);
    ASSERT_EQ(c.code, 0) << c.err;
    EXPECT_NE(slurp(dir / "a.png"), slurp(dir / "c.png"));
}

TEST(CliRender, ThroughTheSynthWithAVideoAndATrace) {
    const auto dir = swarmpaint::testing::scratchDir("cli-render-audio");
    writeProgression(dir / "prog.mid", 6.0);
    const Result r = run("render prog.mid --via-audio --size 96 --out p.png --video p.mp4 --video-seconds 1 --fps 10 "
                         "--trace t.csv --trace-every 50 --quiet",
                         dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("10 frames"), std::string::npos) << r.out;
    const std::string mp4 = slurp(dir / "p.mp4");
    ASSERT_GT(mp4.size(), 1000u);
    EXPECT_EQ(mp4.substr(4, 4), "ftyp");   // an MP4 container
    const std::string trace = slurp(dir / "t.csv");
    EXPECT_EQ(trace.rfind("t,robot,x,y,", 0), 0u);
    // No temporary files left behind.
    for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(CliRender, GalleryPutsTheSetupsSideBySide) {
    const auto dir = swarmpaint::testing::scratchDir("cli-gallery");
    writeProgression(dir / "prog.mid", 4.0);
    const Result r = run("gallery prog.mid --setups 1,8-9 --tile 64 --seconds 2 --out g.png --quiet", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("3 setups"), std::string::npos);
    const auto sheet = swarmpaint::canvas::readPng((dir / "g.png").string());
    EXPECT_GT(sheet.width, 2 * 64);    // two columns (about square) of 64 px tiles
    EXPECT_GT(sheet.height, 2 * 64);   // two rows

    // Small tiles in one row: each label stays within its tile and half the
    // 8 px gap, so the other half of every gap is white from top to bottom
    // (labels once ran into their neighbours' at 64 px).
    const Result row = run("gallery prog.mid --setups 1-4 --tile 64 --columns 4 --seconds 2 --out row.png --quiet", dir);
    ASSERT_EQ(row.code, 0) << row.err;
    const auto strip = swarmpaint::canvas::readPng((dir / "row.png").string());
    constexpr int kGap = 8, kTile = 64;
    ASSERT_EQ(strip.width, kGap + 4 * (kTile + kGap));
    for (int k = 0; k < 3; ++k) {
        const int x0 = kGap + k * (kTile + kGap) + kTile + kGap / 2 + 1;
        int inked = 0;
        for (int x = x0; x < x0 + kGap / 2 - 2; ++x) {   // short of the next tile's 1 px border
            for (int y = 30; y < strip.height; ++y) {   // below the title
                const std::size_t i = 3 * (static_cast<std::size_t>(y) * strip.width + x);
                inked += strip.rgb[i] < 200 || strip.rgb[i + 1] < 200 || strip.rgb[i + 2] < 200;
            }
        }
        EXPECT_EQ(inked, 0) << "gap after tile " << k << " (x " << x0 << ")";
    }
}

TEST(CliRender, SynthWritesTheMidiAsAudio) {
    const auto dir = swarmpaint::testing::scratchDir("cli-synth");
    writeProgression(dir / "prog.mid", 3.0);
    const Result r = run("synth prog.mid --out s.wav --quiet", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const auto audio = swarmpaint::music::readAudioFile((dir / "s.wav").string());
    // 3 s of notes plus the last release (about 1.4 s).
    EXPECT_GT(audio.size(), static_cast<std::size_t>(3.0 * 44100));
    EXPECT_LT(audio.size(), static_cast<std::size_t>(5.0 * 44100));
    float peak = 0.0f;
    for (float x : audio) peak = std::max(peak, std::fabs(x));
    EXPECT_NEAR(peak, 0.8f, 0.01f);
}

// A piece longer than a WAV file can hold (13.5 h of 16-bit mono at
// 44.1 kHz) is refused at once, not after hours of synthesis in gigabytes of
// memory.
TEST(CliRender, SynthRefusesAPieceTooLongForAWavAtOnce) {
    const auto dir = swarmpaint::testing::scratchDir("cli-synth-long");
    swarmpaint::music::MidiFile m;
    m.tempos.push_back({0.0, 0, 500000.0});
    m.notes.push_back({0.0, 20 * 3600.0, 60, 80, 0, 0});   // one C held for 20 h
    m.duration = 20 * 3600.0;
    swarmpaint::music::writeMidiFile((dir / "long.mid").string(), m);
    const Result r = run("synth long.mid --out long.wav --quiet", dir);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("long.mid: lasts 20.0 h; a WAV file holds at most 13.5 h"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "long.wav"));
}

TEST(CliRender, BadInputIsOneLineAndExitTwoWithNothingWritten) {
    const auto dir = swarmpaint::testing::scratchDir("cli-render-bad");
    writeProgression(dir / "prog.mid", 3.0);
    { std::ofstream(dir / "notes.txt") << "not music at all\n"; }
    { std::ofstream(dir / "bad-mapping.json") << "{\"sigma\": -2}\n"; }
    // A named pipe as the music would block the first open (and could be read
    // only once): refused before anything opens it.
    fs::remove(dir / "pipe.mid");
    ASSERT_EQ(::mkfifo((dir / "pipe.mid").c_str(), 0600), 0);
    struct Case {
        const char* args;
        const char* says;
    };
    const Case cases[] = {
        {"render missing.mid --out x.png", "missing.mid: no such file"},
        {"render notes.txt --out x.png", "notes.txt"},
        {"render prog.mid --setup 14 --out x.png", "setup"},
        {"render prog.mid --out no/such/dir/x.png", "does not exist"},
        {"render prog.mid --mapping bad-mapping.json --out x.png", "bad-mapping.json: sigma"},
        {"render prog.mid --video x.webm --out x.png", "written as .mp4"},
        {"render prog.mid --fps 0 --out x.png", "--fps"},
        {"render", "missing MUSIC file"},
        {"gallery prog.mid --setups 0 --out x.png", "--setups"},
        {"gallery prog.mid --setups 3-1 --out x.png", "range"},
        {"gallery prog.mid --setup 3 --out x.png", "--setups"},
        {"synth notes.txt --out x.wav", "not a MIDI file"},
        {"synth prog.mid", "--out"},
        {"render prog.mid --frobnicate", "unknown option"},
        {"render prog.mid --out notes.txt/x.png", "notes.txt is a file, not a folder"},
        {"render prog.mid --out x.jpg", "x.jpg: --out: is written as PNG; name it .png"},
        {"gallery prog.mid --setups 1-2 --out x.JPEG", "is written as PNG"},
        {"synth prog.mid --out x.mp3", "x.mp3: --out: is written as WAV; name it .wav"},
        {"render prog.mid --out --seed 3", "--out: needs a value, but the next argument is the option --seed"},
        {"render pipe.mid --out x.png", "pipe.mid: is a pipe or device"},
        {"analyze pipe.mid --lab x.png", "pipe.mid: is a pipe or device"},
        {"synth pipe.mid --out x.wav", "pipe.mid: is a pipe or device"},
        {"simulate pipe.mid --out x.png", "pipe.mid: is a pipe or device"},
    };
    for (const Case& c : cases) {
        const Result r = run(std::string(c.args) + " --quiet", dir);
        EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
        EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << "\n" << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << "\n" << r.err;
        EXPECT_FALSE(fs::exists(dir / "x.png")) << c.args;
        EXPECT_FALSE(fs::exists(dir / "x.wav")) << c.args;
    }
}

// An output never destroys an input or another output, and a device or a
// pipe named as an output is written into, never replaced (as root, renaming
// a PNG over /dev/null would break it for the whole machine).
TEST(CliRender, OutputsNeverReplaceInputsOtherOutputsOrDevices) {
    const auto dir = swarmpaint::testing::scratchDir("cli-outputs");
    writeProgression(dir / "prog.mid", 3.0);
    const std::string music = slurp(dir / "prog.mid");
    fs::create_directories(dir / "folder");
    fs::create_symlink("prog.mid", dir / "alias.mid");
    struct Case {
        std::string args;
        const char* says;
    };
    const Case cases[] = {
        {"render prog.mid --out prog.mid", "is the music as well"},
        {"render prog.mid --out alias.mid", "is the music as well"},   // through a link
        {"render prog.mid --out x.png --trace x.png", "give each output its own file"},
        {"render prog.mid --out x.png --video x.mp4 --trace ./x.mp4", "give each output its own file"},
        {"render prog.mid --out x.png --video /dev/null", "a video is written into a file"},
        {"render prog.mid --out folder", "is a folder"},
        {"render prog.mid --out ''", "empty file name"},
        {"synth prog.mid --out prog.mid", "is the MIDI file as well"},
        {"analyze prog.mid --lab x.txt --json x.txt", "give each output its own file"},
        {"gallery prog.mid --setups 1-2 --out prog.mid", "is the music as well"},
        {"simulate '" + scenario() + "' --seconds 1 --out x.png --trace x.png", "give each output its own file"},
    };
    for (const Case& c : cases) {
        const Result r = run(c.args + " --quiet", dir);
        EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
        EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args << "\n" << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << "\n" << r.err;
        EXPECT_EQ(slurp(dir / "prog.mid"), music) << c.args;
        EXPECT_TRUE(fs::is_symlink(dir / "alias.mid")) << c.args;
        EXPECT_FALSE(fs::exists(dir / "x.png")) << c.args;
        EXPECT_FALSE(fs::exists(dir / "x.txt")) << c.args;
        EXPECT_FALSE(fs::exists(dir / "x.mp4")) << c.args;
    }

    // A link as the output: the file it names gets the painting, the link stays.
    fs::create_directories(dir / "real");
    fs::create_symlink("real/p.png", dir / "link.png");
    Result r = run("render prog.mid --seconds 1 --out link.png --quiet", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::is_symlink(dir / "link.png"));
    EXPECT_GT(swarmpaint::canvas::readPng((dir / "real" / "p.png").string()).width, 0);

    // /dev/null takes a painting, a trace and a WAV and stays a device.
    r = run("render prog.mid --seconds 1 --out /dev/null --trace /dev/null --quiet", dir);
    EXPECT_EQ(r.code, 0) << r.err;
    r = run("synth prog.mid --out /dev/null --quiet", dir);
    EXPECT_EQ(r.code, 0) << r.err;
    r = run("analyze prog.mid --lab /dev/null --json /dev/null --quiet", dir);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::is_character_file("/dev/null"));

    // stdout as an output, piped or redirected: the data goes there and the
    // reports go to stderr; a file behind ">>" keeps what it had.
    r = swarmpaint::testing::runCommand("( '" SWARMPAINT_EXE "' wheel --size 200 --out /dev/stdout | wc -c )", dir);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_GT(std::atoi(r.out.c_str()), 1000) << r.out;   // a PNG, and no "wrote" line in it
    EXPECT_NE(r.err.find("wrote"), std::string::npos) << r.err;
    { std::ofstream(dir / "log.lab") << "old line\n"; }
    r = swarmpaint::testing::runCommand(
        "( '" SWARMPAINT_EXE "' analyze prog.mid --lab /dev/stdout --quiet >> log.lab ) && cat log.lab", dir);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out.rfind("old line\n", 0), 0u) << r.out;
    EXPECT_NE(r.out.find("C:maj"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("analysed in"), std::string::npos) << r.out;   // the summary went to stderr
    // A name whose "extension" is no format is a name.
    r = run("wheel --size 200 --out painting-v1.2", dir);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "painting-v1.2"));

    for (const auto& entry : fs::directory_iterator(dir)) {   // no temporaries left behind
        EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
    }
}

// A folder the user cannot write into is found before the job, not after.
// (Root may write into any folder but on a read-only disk, so this runs for
// other users only.)
TEST(CliRender, AnUnwritableFolderIsRefusedBeforeTheJob) {
    if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
    const auto dir = swarmpaint::testing::scratchDir("cli-unwritable");
    writeProgression(dir / "prog.mid", 3.0);
    fs::create_directories(dir / "locked");
    fs::permissions(dir / "locked", fs::perms::owner_read | fs::perms::owner_exec);
    const Result r = run("render prog.mid --out locked/x.png --quiet", dir);
    fs::permissions(dir / "locked", fs::perms::owner_all);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("cannot write into the folder"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("Permission denied"), std::string::npos) << r.err;
}

// A render stopped in the middle (kill, a closed terminal; Ctrl-C the same
// way): the trace and video under way are removed, nothing half-written
// stays, and the exit status says it was stopped. (SIGTERM here: a shell
// starts background jobs with SIGINT ignored.)
TEST(CliRender, StoppedRenderLeavesNoTemporaries) {
    const auto dir = swarmpaint::testing::scratchDir("cli-interrupted");
    writeProgression(dir / "long.mid", 600.0);
    const Result r = swarmpaint::testing::runCommand(
        "( '" SWARMPAINT_EXE "' render long.mid --out x.png --trace x.csv --video x.mp4 --quiet & pid=$!; sleep 1.5; "
        "ls; kill -TERM $pid; wait $pid; echo \"status $?\" )",
        dir);
    EXPECT_NE(r.out.find("x.csv.tmp-"), std::string::npos) << r.out;   // the render was under way
    EXPECT_NE(r.out.find("status 143"), std::string::npos) << r.out << r.err;   // 128 + SIGTERM
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        EXPECT_TRUE(name == "long.mid") << name;
    }
}

TEST(CliRender, AnalyzeStreamsAudioBlockByBlock) {
    const auto dir = swarmpaint::testing::scratchDir("cli-stream");
    writeProgression(dir / "prog.mid", 12.0);
    ASSERT_EQ(run("synth prog.mid --out prog.wav --quiet", dir).code, 0);
    const Result r = run("analyze prog.wav --stream --lab s.lab --json s.json --quiet", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string lab = slurp(dir / "s.lab");
    EXPECT_NE(lab.find("C:maj"), std::string::npos) << lab;
    EXPECT_NE(lab.find("G:7"), std::string::npos) << lab;
    // The JSON holds what the offline analysis's does: beats decided as the
    // stream went (increasing, at the tempo reported within 10 %), the
    // tempo each update heard, and the keys of the decided chords.
    const auto j = nlohmann::json::parse(slurp(dir / "s.json"));
    const double tempo = j["tempo_bpm"].get<double>();
    ASSERT_GT(tempo, 0.0);
    const auto beats = j["beats"].get<std::vector<double>>();
    ASSERT_GT(beats.size(), 8u);
    std::vector<double> intervals;
    for (std::size_t i = 1; i < beats.size(); ++i) intervals.push_back(beats[i] - beats[i - 1]);
    EXPECT_GT(*std::min_element(intervals.begin(), intervals.end()), 0.0);
    std::sort(intervals.begin(), intervals.end());
    EXPECT_NEAR(60.0 / intervals[intervals.size() / 2] / tempo, 1.0, 0.1) << tempo;
    EXPECT_LE(beats.back(), j["duration_s"].get<double>());
    EXPECT_FALSE(j["tempo_curve"].empty());
    ASSERT_FALSE(j["local_keys"].empty());
    EXPECT_EQ(j["local_keys"][0]["key"], "C major");
    EXPECT_DOUBLE_EQ(j["local_keys"][0]["start"].get<double>(), 0.0);
    const Result midi = run("analyze prog.mid --stream --quiet", dir);
    EXPECT_EQ(midi.code, 2);
    EXPECT_NE(midi.err.find("--stream reads audio"), std::string::npos) << midi.err;
}

// After "--" every argument is a file, so a file whose name starts with a
// dash can be given; and a run whose second output cannot be written leaves
// neither (the README: nothing half-done is left behind).
TEST(CliRender, AnalyzeTakesDashedNamesAndLeavesNoOutputOfTwo) {
    const auto dir = swarmpaint::testing::scratchDir("cli-dashes");
    writeProgression(dir / "-prog.mid", 6.0);
    const Result r = run("analyze --lab d.lab --quiet -- -prog.mid", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(slurp(dir / "d.lab").find("C:maj"), std::string::npos);
    if (fs::exists("/dev/full")) {
        const Result full = run("analyze --lab good.lab --json /dev/full --quiet -- -prog.mid", dir);
        EXPECT_EQ(full.code, 2) << full.err;
        EXPECT_NE(full.err.find("/dev/full"), std::string::npos) << full.err;
        EXPECT_FALSE(fs::exists(dir / "good.lab"));
        for (const auto& entry : fs::directory_iterator(dir))
            EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
    }
}

TEST(CliRender, HelpNamesEveryOption) {
    const auto dir = swarmpaint::testing::scratchDir("cli-render-help");
    const Result r = run("help render", dir);
    ASSERT_EQ(r.code, 0);
    for (const char* option : {"--setup", "--out", "--trace", "--light", "--seconds", "--seed", "--video", "--via-audio"}) {
        EXPECT_NE(r.out.find(option), std::string::npos) << option;
    }
    EXPECT_EQ(run("gallery --help", dir).code, 0);
    EXPECT_EQ(run("synth --help", dir).code, 0);
}
