// `swarmpaint analyze` on awkward and broken audio, run as a user would run
// it (the built executable): signals the analysis must survive (silence,
// noise, 8 kHz mono, 96 kHz multichannel) and files it must refuse with one
// clear line and exit code 2 (empty, truncated, not audio at all).
#include "testing.hpp"

#include "swarmpaint/music/audio.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>

namespace {

namespace fs = std::filesystem;

using Result = swarmpaint::testing::CommandResult;

std::string slurp(const fs::path& p) { return swarmpaint::testing::readFile(p); }

Result analyze(const std::string& file, const fs::path& dir) {
    return swarmpaint::testing::runCommand("'" SWARMPAINT_EXE "' analyze '" + file + "' --lab out.lab --json out.json --quiet", dir);
}

fs::path freshDir() {
    return swarmpaint::testing::scratchDir(std::string("cli-analyze-") +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
}

// Share of the labelled time (out.lab) whose label is `label`, and the total time.
std::pair<double, double> shareOf(const fs::path& lab, const std::string& label) {
    std::istringstream in(slurp(lab));
    double a = 0, b = 0, match = 0, total = 0;
    std::string l;
    while (in >> a >> b >> l) {
        total += b - a;
        if (l == label) match += b - a;
    }
    return {total > 0 ? match / total : 0.0, total};
}

// A C major triad (C4 E4 G4) of decaying harmonic tones, `seconds` long, at `rate`.
std::vector<float> cMajor(double rate, double seconds) {
    std::vector<float> out(static_cast<std::size_t>(rate * seconds));
    for (std::size_t i = 0; i < out.size(); ++i) {
        const double t = static_cast<double>(i) / rate;
        double v = 0;
        for (int pitch : {48, 60, 64, 67}) {
            const double f0 = 440.0 * std::pow(2.0, (pitch - 69) / 12.0);
            for (int k = 1; k <= 4 && k * f0 < 0.45 * rate; ++k) v += 0.04 / k * std::sin(2 * std::numbers::pi * k * f0 * t);
        }
        out[i] = static_cast<float>(v * (0.4 + 0.6 * std::exp(-std::fmod(t, 2.0))));
    }
    return out;
}

TEST(CliAnalyzeInput, SilenceGivesNoChordAndExitsZero) {
    const auto dir = freshDir();
    swarmpaint::music::writeWav((dir / "silence.wav").string(), std::vector<float>(44100 * 5, 0.0f), 44100.0);
    const Result r = analyze("silence.wav", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    const auto [share, total] = shareOf(dir / "out.lab", "N");
    EXPECT_NEAR(total, 5.0, 0.1);
    EXPECT_DOUBLE_EQ(share, 1.0);
    // No key, rather than a made-up C major; the summary says so.
    const auto j = nlohmann::json::parse(slurp(dir / "out.json"));
    ASSERT_TRUE(j.contains("key"));
    EXPECT_TRUE(j["key"].is_null()) << j["key"];
    for (const auto& s : j["segments"]) EXPECT_TRUE(s["key"].is_null()) << s;
    EXPECT_TRUE(j["local_keys"].empty());
    EXPECT_TRUE(j["tempo_bpm"].is_number());
    EXPECT_NE(r.out.find("no key"), std::string::npos) << r.out;
}

TEST(CliAnalyzeInput, WhiteNoiseIsMostlyNoChord) {
    const auto dir = freshDir();
    std::mt19937 rng(7);
    std::normal_distribution<float> g(0.0f, 0.1f);
    std::vector<float> noise(44100 * 6);
    for (float& v : noise) v = g(rng);
    swarmpaint::music::writeWav((dir / "noise.wav").string(), noise, 44100.0);
    const Result r = analyze("noise.wav", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    // Tolerance: noise has no harmony; at least 80 % of its time must be N.
    EXPECT_GE(shareOf(dir / "out.lab", "N").first, 0.8) << slurp(dir / "out.lab");
}

// Writes cMajor at `rate` to dir/name and analyses it: it must exit 0 and
// read C:maj 70 % of the time (the edges and onsets may differ).
void expectReadAsCMajor(const fs::path& dir, const std::string& name, double rate) {
    swarmpaint::music::writeWav((dir / name).string(), cMajor(rate, 6.0), rate);
    const Result r = analyze(name, dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_GE(shareOf(dir / "out.lab", "C:maj").first, 0.7) << slurp(dir / "out.lab");
}

TEST(CliAnalyzeInput, EightKilohertzMonoIsResampledAndRead) {
    const auto dir = freshDir();
    expectReadAsCMajor(dir, "low.wav", 8000.0);
    if (HasFatalFailure()) return;
    EXPECT_EQ(nlohmann::json::parse(slurp(dir / "out.json"))["key"], "C major");
}

TEST(CliAnalyzeInput, NinetySixKilohertzFourChannelsIsMixedAndRead) {
    const auto dir = freshDir();
    const auto mono = cMajor(96000.0, 6.0);
    std::vector<float> quad(mono.size() * 4);
    for (std::size_t i = 0; i < mono.size(); ++i) {
        for (std::size_t c = 0; c < 4; ++c) quad[4 * i + c] = mono[i] * (c < 2 ? 1.0f : 0.5f);
    }
    swarmpaint::music::writeWav((dir / "hi.wav").string(), quad, 4, 96000.0);
    const Result r = analyze("hi.wav", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_GE(shareOf(dir / "out.lab", "C:maj").first, 0.7) << slurp(dir / "out.lab");
}

// A 32-bit float WAV (format 3) of mono samples, written byte by byte: the
// program's own writer makes only 16-bit files.
void writeFloatWav(const fs::path& path, const std::vector<float>& samples, std::uint32_t rate) {
    std::string out;
    auto u32 = [&](std::uint32_t v) { for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF)); };
    auto u16 = [&](std::uint16_t v) { for (int i = 0; i < 2; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF)); };
    const auto bytes = static_cast<std::uint32_t>(samples.size() * 4);
    out += "RIFF";
    u32(36 + bytes);
    out += "WAVEfmt ";
    u32(16);
    u16(3);   // IEEE float
    u16(1);
    u32(rate);
    u32(rate * 4);
    u16(4);
    u16(32);
    out += "data";
    u32(bytes);
    for (float v : samples) {
        std::uint32_t b = 0;
        std::memcpy(&b, &v, 4);
        u32(b);
    }
    std::ofstream(path, std::ios::binary) << out;
}

// An IMA ADPCM WAV (format 0x11, 4 bits a sample, blocks of 1017 samples),
// encoded here: the common compressed WAV of voice recorders and games.
void writeImaAdpcmWav(const fs::path& path, const std::vector<float>& samples, std::uint32_t rate) {
    static const int steps[89] = {7, 8, 9, 10, 11, 12, 13, 14, 16, 17, 19, 21, 23, 25, 28, 31, 34, 37, 41, 45, 50, 55, 60,
                                  66, 73, 80, 88, 97, 107, 118, 130, 143, 157, 173, 190, 209, 230, 253, 279, 307, 337, 371,
                                  408, 449, 494, 544, 598, 658, 724, 796, 876, 963, 1060, 1166, 1282, 1411, 1552, 1707,
                                  1878, 2066, 2272, 2499, 2749, 3024, 3327, 3660, 4026, 4428, 4871, 5358, 5894, 6484, 7132,
                                  7845, 8630, 9493, 10442, 11487, 12635, 13899, 15289, 16818, 18500, 20350, 22385, 24623,
                                  27086, 29794, 32767};
    static const int indexShift[8] = {-1, -1, -1, -1, 2, 4, 6, 8};
    constexpr std::uint32_t blockAlign = 512, perBlock = (blockAlign - 4) * 2 + 1;
    std::string data;
    auto pcm = [&](std::size_t i) {
        const float v = i < samples.size() ? samples[i] : 0.0f;
        return static_cast<int>(std::lround(std::clamp(v, -1.0f, 1.0f) * 32767.0f));
    };
    int index = 0;
    for (std::size_t first = 0; first < samples.size(); first += perBlock) {
        int predictor = pcm(first);
        data.push_back(static_cast<char>(predictor & 0xFF));
        data.push_back(static_cast<char>((predictor >> 8) & 0xFF));
        data.push_back(static_cast<char>(index));
        data.push_back('\0');
        std::uint8_t pending = 0;
        for (std::uint32_t k = 1; k < perBlock; ++k) {
            int diff = pcm(first + k) - predictor, code = 0, step = steps[index];
            if (diff < 0) { code = 8; diff = -diff; }
            int delta = step >> 3;
            if (diff >= step) { code |= 4; diff -= step; delta += step; }
            step >>= 1;
            if (diff >= step) { code |= 2; diff -= step; delta += step; }
            step >>= 1;
            if (diff >= step) { code |= 1; delta += step; }
            predictor = std::clamp(predictor + ((code & 8) ? -delta : delta), -32768, 32767);
            index = std::clamp(index + indexShift[code & 7], 0, 88);
            if (k % 2 == 1) {
                pending = static_cast<std::uint8_t>(code);
            } else {
                data.push_back(static_cast<char>(pending | code << 4));
            }
        }
    }
    std::string out;
    auto u32 = [&](std::uint32_t v) { for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF)); };
    auto u16 = [&](std::uint32_t v) { for (int i = 0; i < 2; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF)); };
    const auto blocks = static_cast<std::uint32_t>(data.size() / blockAlign);
    out += "RIFF";
    u32(4 + 28 + 12 + 8 + static_cast<std::uint32_t>(data.size()));
    out += "WAVEfmt ";
    u32(20);
    u16(0x11);
    u16(1);
    u32(rate);
    u32(rate * blockAlign / perBlock);
    u16(blockAlign);
    u16(4);
    u16(2);
    u16(perBlock);
    out += "fact";
    u32(4);
    u32(blocks * perBlock);
    out += "data";
    u32(static_cast<std::uint32_t>(data.size()));
    std::ofstream(path, std::ios::binary) << out << data;
}

// A compressed WAV is read whole (aubio's libav source failed on every
// packet of an ADPCM WAV and let 20 ms of 74 s through, with a line of
// errors per packet). Tolerance: the length within 0.1 s (the last block is
// padded), 70 % of the time C:maj as for plain WAVs.
TEST(CliAnalyzeInput, AnAdpcmWavIsReadWhole) {
    const auto dir = freshDir();
    writeImaAdpcmWav(dir / "voice.wav", cMajor(44100.0, 6.0), 44100);
    const Result r = analyze("voice.wav", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_NEAR(nlohmann::json::parse(slurp(dir / "out.json"))["duration_s"].get<double>(), 6.0, 0.1);
    EXPECT_GE(shareOf(dir / "out.lab", "C:maj").first, 0.7) << slurp(dir / "out.lab");
}

// WavPack would lose part of every block in the decoder: refused, saying so.
TEST(CliAnalyzeInput, WavPackIsRefusedWithAReason) {
    const auto dir = freshDir();
    std::ofstream(dir / "take.wv", std::ios::binary) << "wvpk" << std::string(4000, '\x01');
    const Result r = analyze("take.wv", dir);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("take.wv: WavPack cannot be read whole here"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out.json"));
}

// A float file with NaN and infinite samples in it (a broken export): they are
// silence, the rest is read, and a warning says how many there were.
TEST(CliAnalyzeInput, NanAndInfiniteSamplesAreSilenceWithAWarning) {
    const auto dir = freshDir();
    std::vector<float> samples = cMajor(44100.0, 4.0);
    for (std::size_t i = 44100; i < 44100 + 300; ++i) samples[i] = std::numeric_limits<float>::quiet_NaN();
    for (std::size_t i = 88200; i < 88200 + 200; ++i) samples[i] = (i % 2 ? 1.0f : -1.0f) * std::numeric_limits<float>::infinity();
    writeFloatWav(dir / "nan.wav", samples, 44100);
    const Result r = analyze("nan.wav", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("warning: nan.wav: 500 samples are not numbers"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    // Tolerance: 70 % of the time C:maj, as for the clean signals above.
    EXPECT_GE(shareOf(dir / "out.lab", "C:maj").first, 0.7) << slurp(dir / "out.lab");
    EXPECT_EQ(slurp(dir / "out.json").find("nan"), std::string::npos);   // no NaN leaks into the numbers

    // A file that is all NaN is silence: no chord, no key, still exit 0.
    writeFloatWav(dir / "allnan.wav", std::vector<float>(44100 * 2, std::numeric_limits<float>::quiet_NaN()), 44100);
    const Result all = analyze("allnan.wav", dir);
    ASSERT_EQ(all.code, 0) << all.err;
    EXPECT_EQ(nlohmann::json::parse(slurp(dir / "out.json"))["key"], nullptr);
}

// A sample rate no music fits in (a header with a broken rate field) is
// refused by name, instead of resampling 400 Hz "audio" up to 44.1 kHz.
TEST(CliAnalyzeInput, ASampleRateBelowAKilohertzIsRefused) {
    const auto dir = freshDir();
    writeFloatWav(dir / "low.wav", std::vector<float>(4000, 0.1f), 400);
    const Result r = analyze("low.wav", dir);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("low.wav: audio file has a sample rate of 400 Hz"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out.json"));
}

struct BadFile {
    const char* name;
    const char* what;   // how the test makes it
    const char* says = "";   // the error names this too (a MIDI file is called one)
};

class CliAnalyzeBadFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(CliAnalyzeBadFile, ExitsTwoWithOneLineAndWritesNothing) {
    const auto dir = freshDir();
    const std::string what = GetParam().what;
    const fs::path file = dir / GetParam().name;
    if (what == "empty") {
        std::ofstream(file, std::ios::binary);
    } else if (what == "text") {
        std::ofstream(file) << "this is not audio, just a few words of text\n";
    } else if (what == "random") {
        std::mt19937 rng(3);
        std::string bytes(20000, '\0');
        for (char& c : bytes) c = static_cast<char>(rng() & 0xFF);
        std::ofstream(file, std::ios::binary) << bytes;
    } else if (what == "header-only" || what == "riff-only") {
        swarmpaint::music::writeWav(file.string(), cMajor(44100.0, 1.0), 44100.0);
        const std::string full = slurp(file);
        std::ofstream(file, std::ios::binary | std::ios::trunc) << full.substr(0, what == "header-only" ? 44 : 12);
    } else if (what == "midi-no-notes") {
        // A valid Standard MIDI file: one track holding only its end.
        const unsigned char bytes[] = {'M', 'T', 'h', 'd', 0, 0, 0, 6, 0, 0, 0, 1, 0x01, 0xE0,
                                       'M', 'T', 'r', 'k', 0, 0, 0, 4, 0x00, 0xFF, 0x2F, 0x00};
        std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(bytes), sizeof bytes);
    }
    const Result r = analyze(file.filename().string(), dir);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(GetParam().name), std::string::npos) << r.err;   // names the file
    EXPECT_NE(r.err.find(GetParam().says), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out.lab"));
    EXPECT_FALSE(fs::exists(dir / "out.json"));
}

INSTANTIATE_TEST_SUITE_P(Files, CliAnalyzeBadFile,
                         ::testing::Values(BadFile{"empty.wav", "empty"}, BadFile{"words.wav", "text"},
                                           BadFile{"garbage.mp3", "random"}, BadFile{"garbage.flac", "random"},
                                           BadFile{"nodata.wav", "header-only"}, BadFile{"cut.wav", "riff-only"},
                                           BadFile{"silent.mid", "midi-no-notes"},
                                           BadFile{"empty.mid", "empty", "MIDI file is empty"},
                                           BadFile{"garbage.mid", "random", "not a Standard MIDI File"},
                                           BadFile{"words.MIDI", "text", "not a Standard MIDI File"}),
                         [](const ::testing::TestParamInfo<BadFile>& p) {
                             std::string n = p.param.name;
                             for (char& ch : n) if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return n;
                         });

// A WAV misnamed .mid is still audio, read as audio.
TEST(CliAnalyzeInput, AWavNamedMidIsReadAsAudio) { expectReadAsCMajor(freshDir(), "chord.mid", 44100.0); }

// A WAV cut in the middle of its samples still holds audio: read what is there.
TEST(CliAnalyzeInput, WavCutInItsSamplesIsReadUpToTheCut) {
    const auto dir = freshDir();
    swarmpaint::music::writeWav((dir / "full.wav").string(), cMajor(44100.0, 4.0), 44100.0);
    const std::string full = slurp(dir / "full.wav");
    std::ofstream(dir / "half.wav", std::ios::binary) << full.substr(0, full.size() / 2 + 1);   // odd: a split sample
    const Result r = analyze("half.wav", dir);
    if (r.code == 0) {
        EXPECT_NEAR(shareOf(dir / "out.lab", "C:maj").second, 2.0, 0.2);
        // ... and says so, in one line naming the file.
        EXPECT_NE(r.err.find("warning: half.wav: decoding stops after 2.0 s of the 4.0 s"), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        const Result streamed = swarmpaint::testing::runCommand("'" SWARMPAINT_EXE "' analyze half.wav --stream --quiet", dir);
        EXPECT_EQ(streamed.code, 0) << streamed.err;
        EXPECT_NE(streamed.err.find("warning: half.wav: decoding stops after 2.0 s"), std::string::npos) << streamed.err;
    } else {
        EXPECT_EQ(r.code, 2);
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
}

}  // namespace
