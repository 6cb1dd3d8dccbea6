#include "swarmpaint/music/audio.hpp"

#include "swarmpaint/core/error.hpp"
#include "swarmpaint/music/audio_stream.hpp"
#include "swarmpaint/music/beat_tracker.hpp"
#include "testing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <numbers>
#include <random>
#include <string>
#include <tuple>
#include <vector>

namespace swarmpaint::music {
namespace {

namespace fs = std::filesystem;
using Samples = std::vector<float>;

// ------------------------------------------------------------ signals

Samples sine(double rate, double frequency, double amplitude, double seconds, double phase = 0.0) {
    Samples out(static_cast<std::size_t>(std::llround(rate * seconds)));
    for (std::size_t n = 0; n < out.size(); ++n) {
        out[n] = static_cast<float>(amplitude * std::sin(2.0 * std::numbers::pi * frequency * static_cast<double>(n) / rate + phase));
    }
    return out;
}

// Interleaves channels of equal length.
Samples interleave(const std::vector<Samples>& channels) {
    Samples out;
    out.reserve(channels.size() * channels.front().size());
    for (std::size_t n = 0; n < channels.front().size(); ++n) {
        for (const Samples& c : channels) out.push_back(c[n]);
    }
    return out;
}

// Clicks (20 ms decaying noise bursts, peak 0.8) every 60/bpm s from 0.5 s, over
// a -60 dB noise floor: aubio reports no beat in digitally silent hops, and a
// recording is never digitally silent.
Samples clickTrack(double bpm, double seconds, double rate = kAnalysisRate) {
    std::mt19937 random(12345);
    std::uniform_real_distribution<double> noise(-1.0, 1.0);
    Samples out(static_cast<std::size_t>(std::llround(rate * seconds)));
    for (float& x : out) x = static_cast<float>(0.001 * noise(random));
    const double period = 60.0 / bpm;
    const auto burst = static_cast<std::size_t>(0.02 * rate);
    for (double t = 0.5; t < seconds; t += period) {
        const auto start = static_cast<std::size_t>(std::llround(t * rate));
        for (std::size_t k = 0; k < burst && start + k < out.size(); ++k) {
            out[start + k] += static_cast<float>(0.8 * std::exp(-static_cast<double>(k) / (0.003 * rate)) * noise(random));
        }
    }
    return out;
}

// Frequency from upward zero crossings (linearly interpolated) in [from, to), Hz.
double zeroCrossingFrequency(const Samples& x, double rate, std::size_t from, std::size_t to) {
    double first = -1.0, last = -1.0;
    int count = 0;
    for (std::size_t n = from; n + 1 < to; ++n) {
        if (x[n] <= 0.0f && x[n + 1] > 0.0f) {
            const double t = static_cast<double>(n) + static_cast<double>(-x[n]) / static_cast<double>(x[n + 1] - x[n]);
            if (first < 0.0) first = t;
            last = t;
            ++count;
        }
    }
    if (count < 2) return 0.0;
    return (count - 1) * rate / (last - first);
}

// Peak amplitude of a steady sine in [from, to), from its RMS.
double sineAmplitude(const Samples& x, std::size_t from, std::size_t to) {
    double sum = 0.0;
    for (std::size_t n = from; n < to; ++n) sum += static_cast<double>(x[n]) * static_cast<double>(x[n]);
    return std::sqrt(2.0 * sum / static_cast<double>(to - from));
}

// Amplitude of the component at `frequency` in [from, to) (Hann-windowed DFT bin).
double componentAmplitude(const Samples& x, double rate, double frequency, std::size_t from, std::size_t to) {
    std::complex<double> sum = 0.0;
    double weights = 0.0;
    const double length = static_cast<double>(to - from);
    for (std::size_t n = from; n < to; ++n) {
        const double k = static_cast<double>(n - from);
        const double w = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * k / length);
        sum += w * static_cast<double>(x[n]) * std::polar(1.0, -2.0 * std::numbers::pi * frequency * static_cast<double>(n) / rate);
        weights += w;
    }
    return 2.0 * std::abs(sum) / weights;
}

std::size_t peakIndex(const Samples& x) {
    std::size_t best = 0;
    for (std::size_t n = 1; n < x.size(); ++n) {
        if (std::abs(x[n]) > std::abs(x[best])) best = n;
    }
    return best;
}

Samples readAll(const fs::path& path, ResampleMethod method) {
    AudioFileReader reader(path.string(), method);
    Samples out;
    Samples block(1000);
    while (const std::size_t n = reader.read(block)) out.insert(out.end(), block.begin(), block.begin() + static_cast<std::ptrdiff_t>(n));
    return out;
}

std::string methodName(ResampleMethod m) { return m == ResampleMethod::Automatic ? "Automatic" : "Builtin"; }

std::vector<std::uint8_t> fileBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

void putLe16(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint16_t value) {
    bytes[at] = static_cast<std::uint8_t>(value & 0xFFu);
    bytes[at + 1] = static_cast<std::uint8_t>(value >> 8);
}

void putLe32(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint32_t value) {
    for (int k = 0; k < 4; ++k) bytes[at + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>((value >> (8 * k)) & 0xFFu);
}

// Expects an InputError whose message is one line naming `path`.
void expectInputErrorNaming(const fs::path& path, ResampleMethod method = ResampleMethod::Automatic) {
    try {
        AudioFileReader reader(path.string(), method);
        ADD_FAILURE() << path << ": opened without error";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(path.string()), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        std::cout << "  [message] " << what << "\n";
    }
}

// ------------------------------------------------------------ writing and reading back

TEST(AudioWav, Pcm16AndFloatRoundTripAt44k) {
    const fs::path dir = testing::scratchDir("audio_roundtrip");
    const Samples tone = sine(kAnalysisRate, 440.0, 0.5, 1.0);
    for (const WavSampleFormat format : {WavSampleFormat::Pcm16, WavSampleFormat::Float32}) {
        const fs::path path = dir / (format == WavSampleFormat::Pcm16 ? "pcm16.wav" : "float32.wav");
        writeWav(path.string(), tone, kAnalysisRate, format);
        AudioFileReader reader(path.string());
        EXPECT_EQ(reader.info().fileRate, 44100.0);
        EXPECT_EQ(reader.info().channels, 1);
        EXPECT_NEAR(reader.info().duration, 1.0, 1e-9);
        EXPECT_EQ(reader.info().path, path.string());
        EXPECT_FALSE(reader.aubioResamples());
        const Samples back = readAll(path, ResampleMethod::Automatic);
        ASSERT_EQ(back.size(), tone.size());
        const float tolerance = format == WavSampleFormat::Pcm16 ? 1.0f / 32767.0f : 1e-7f;
        float worst = 0.0f;
        for (std::size_t n = 0; n < tone.size(); ++n) worst = std::max(worst, std::abs(back[n] - tone[n]));
        EXPECT_LE(worst, tolerance);
    }
    // The atomic write leaves no temporary files behind.
    for (const auto& entry : fs::directory_iterator(dir)) EXPECT_EQ(entry.path().extension(), ".wav") << entry.path();
}

TEST(AudioWav, ClampsAndZeroesBadSamples) {
    const fs::path path = testing::scratchDir("audio_clamp") / "clamp.wav";
    const Samples values = {2.0f, -3.0f, std::nanf(""), INFINITY, 0.25f};
    writeWav(path.string(), values, kAnalysisRate);
    const Samples back = readAudioFile(path.string());
    ASSERT_EQ(back.size(), values.size());
    EXPECT_NEAR(back[0], 1.0f, 1e-4f);
    EXPECT_NEAR(back[1], -1.0f, 1e-4f);
    EXPECT_EQ(back[2], 0.0f);
    EXPECT_EQ(back[3], 0.0f);
    EXPECT_NEAR(back[4], 0.25f, 1e-4f);
}

TEST(AudioWav, RejectsWhatAWavCannotHold) {
    const fs::path dir = testing::scratchDir("audio_write_errors");
    const Samples two = {0.0f, 0.0f};
    EXPECT_THROW(writeWav((dir / "a.wav").string(), two, 0.0), InputError);
    EXPECT_THROW(writeWav((dir / "a.wav").string(), two, 44100.5), InputError);
    EXPECT_THROW(writeWav((dir / "a.wav").string(), two, -44100.0), InputError);
    EXPECT_THROW(writeWav((dir / "a.wav").string(), two, std::nan("")), InputError);
    EXPECT_THROW(writeWav((dir / "a.wav").string(), Samples{0.0f, 0.0f, 0.0f}, 2, 44100.0), InputError);
    EXPECT_THROW(writeWav((dir / "a.wav").string(), two, 0, 44100.0), InputError);
    EXPECT_THROW(writeWav((dir / "missing" / "a.wav").string(), two, 44100.0), InputError);
    EXPECT_TRUE(fs::is_empty(dir));
}

// ------------------------------------------------------------ rate conversion

class AudioRate : public ::testing::TestWithParam<std::tuple<int, ResampleMethod>> {};

TEST_P(AudioRate, KeepsA440ToneAndItsAmplitude) {
    const auto [rate, method] = GetParam();
    const fs::path path = testing::scratchDir("audio_rate_" + std::to_string(rate) + "_" + methodName(method)) / "tone.wav";
    const double seconds = 3.0;
    writeWav(path.string(), sine(rate, 440.0, 0.5, seconds), rate);

    AudioFileReader reader(path.string(), method);
    EXPECT_EQ(reader.info().fileRate, rate);
    EXPECT_NEAR(reader.info().duration, seconds, 1e-9);
    std::cout << "  [resampling] " << rate << " Hz, " << methodName(method) << ": "
              << (rate == 44100 ? "no conversion" : reader.aubioResamples() ? "aubio converts" : "built-in resampler") << "\n";
    if (method == ResampleMethod::Builtin) {
        EXPECT_FALSE(reader.aubioResamples());
    }

    const Samples out = readAll(path, method);
    const double expected = seconds * kAnalysisRate;
    if (method == ResampleMethod::Builtin || rate == 44100) {
        EXPECT_EQ(out.size(), static_cast<std::size_t>(std::ceil(static_cast<double>(std::llround(seconds * rate)) * kAnalysisRate / rate)));
    } else {
        EXPECT_NEAR(static_cast<double>(out.size()), expected, 0.01 * kAnalysisRate);   // aubio drops a few ms at the end
    }
    ASSERT_GT(out.size(), static_cast<std::size_t>(2.5 * kAnalysisRate));
    const std::size_t from = out.size() / 10, to = out.size() - out.size() / 10;
    EXPECT_NEAR(zeroCrossingFrequency(out, kAnalysisRate, from, to), 440.0, 0.5);
    EXPECT_NEAR(sineAmplitude(out, from, to), 0.5, 0.5 * 0.02);
}

TEST_P(AudioRate, KeepsTheTimeOfAClick) {
    const auto [rate, method] = GetParam();
    const fs::path path = testing::scratchDir("audio_click_" + std::to_string(rate) + "_" + methodName(method)) / "click.wav";
    Samples x(static_cast<std::size_t>(2 * rate), 0.0f);
    x[static_cast<std::size_t>(rate)] = 0.9f;   // at 1 s
    writeWav(path.string(), x, rate);
    const Samples out = readAll(path, method);
    ASSERT_GT(out.size(), 44200u);
    EXPECT_NEAR(static_cast<double>(peakIndex(out)), 44100.0, 2.0);
}

INSTANTIATE_TEST_SUITE_P(Rates, AudioRate,
                         ::testing::Combine(::testing::Values(8000, 22050, 44100, 48000, 96000),
                                            ::testing::Values(ResampleMethod::Automatic, ResampleMethod::Builtin)),
                         [](const auto& p) {
                             return std::to_string(std::get<0>(p.param)) + "Hz_" + methodName(std::get<1>(p.param));
                         });

TEST(AudioResampler, BuiltinRemovesAliasesAndImages) {
    const fs::path dir = testing::scratchDir("audio_alias");
    struct Case {
        int rate;
        double tone;       // Hz in the file
        double look;       // Hz where it (or its alias or image) would show at 44.1 kHz
        double maxAmplitude;
    };
    const Case cases[] = {
        {96000, 30000.0, 44100.0 - 30000.0, 1e-3},   // above 22.05 kHz: must not fold to 14.1 kHz
        {48000, 23000.0, 44100.0 - 23000.0, 1e-3},   // just above: must not fold to 21.1 kHz
        {96000, 15000.0, 15000.0, 0.5 * 1.01},       // pass band
        {48000, 18000.0, 18000.0, 0.5 * 1.01},
        {8000, 3000.0, 8000.0 - 3000.0, 1e-3},       // upsampling: no image at 5 kHz
    };
    for (const Case& c : cases) {
        const fs::path path = dir / ("tone_" + std::to_string(c.rate) + "_" + std::to_string(static_cast<int>(c.tone)) + ".wav");
        writeWav(path.string(), sine(c.rate, c.tone, 0.5, 2.0), c.rate, WavSampleFormat::Float32);
        const Samples out = readAll(path, ResampleMethod::Builtin);
        const std::size_t from = out.size() / 10, to = out.size() - out.size() / 10;
        const double amplitude = componentAmplitude(out, kAnalysisRate, c.look, from, to);
        EXPECT_LE(amplitude, c.maxAmplitude) << c.rate << " Hz file, " << c.tone << " Hz tone";
        if (c.look == c.tone) {
            EXPECT_GE(amplitude, 0.5 * 0.99) << c.rate << " Hz file, " << c.tone << " Hz tone";
        }
    }
}

TEST(AudioResampler, BuiltinHandlesAnIrregularRatio) {
    // 44100/44056 = 11025/11014: too many phases for one filter row each, so
    // neighbouring rows are interpolated.
    const fs::path path = testing::scratchDir("audio_irregular") / "tone.wav";
    writeWav(path.string(), sine(44056, 1000.0, 0.5, 2.0), 44056);
    const Samples out = readAll(path, ResampleMethod::Builtin);
    EXPECT_EQ(out.size(), static_cast<std::size_t>(std::ceil(2.0 * 44056 * 44100.0 / 44056)));
    const std::size_t from = out.size() / 10, to = out.size() - out.size() / 10;
    EXPECT_NEAR(zeroCrossingFrequency(out, kAnalysisRate, from, to), 1000.0, 0.05);
    EXPECT_NEAR(sineAmplitude(out, from, to), 0.5, 0.5 * 0.005);
    // Against the exact sine at 44.1 kHz: the interpolated kernel is accurate.
    const Samples exact = sine(kAnalysisRate, 1000.0, 0.5, 2.0);
    double worst = 0.0;
    for (std::size_t n = from; n < to; ++n) worst = std::max(worst, std::abs(static_cast<double>(out[n] - exact[n])));
    EXPECT_LT(worst, 2e-3);
}

// ------------------------------------------------------------ channels and duration

TEST(AudioChannels, StereoIsAveraged) {
    const fs::path dir = testing::scratchDir("audio_stereo");
    const Samples tone = sine(kAnalysisRate, 440.0, 0.6, 2.0);
    const Samples silent(tone.size(), 0.0f);
    Samples inverted = tone;
    for (float& x : inverted) x = -x;

    writeWav((dir / "left.wav").string(), interleave({tone, silent}), 2, kAnalysisRate);
    AudioFileReader reader((dir / "left.wav").string());
    EXPECT_EQ(reader.info().channels, 2);
    const Samples left = readAudioFile((dir / "left.wav").string());
    ASSERT_EQ(left.size(), tone.size());
    EXPECT_NEAR(sineAmplitude(left, 0, left.size()), 0.3, 0.3 * 0.02);

    writeWav((dir / "cancel.wav").string(), interleave({tone, inverted}), 2, kAnalysisRate);
    const Samples cancel = readAudioFile((dir / "cancel.wav").string());
    ASSERT_EQ(cancel.size(), tone.size());
    EXPECT_LT(sineAmplitude(cancel, 0, cancel.size()), 1e-4);
}

TEST(AudioChannels, SixChannelsAt96kHz) {
    const fs::path path = testing::scratchDir("audio_six") / "six.wav";
    std::vector<Samples> channels;
    for (int c = 0; c < 6; ++c) channels.push_back(sine(96000, 440.0, 0.1 * (c + 1), 3.0));   // mean amplitude 0.35
    writeWav(path.string(), interleave(channels), 6, 96000);
    for (const ResampleMethod method : {ResampleMethod::Automatic, ResampleMethod::Builtin}) {
        AudioFileReader reader(path.string(), method);
        EXPECT_EQ(reader.info().channels, 6);
        EXPECT_EQ(reader.info().fileRate, 96000.0);
        EXPECT_NEAR(reader.info().duration, 3.0, 1e-9);
        const Samples out = readAll(path, method);
        EXPECT_NEAR(static_cast<double>(out.size()), 3.0 * kAnalysisRate, 0.01 * kAnalysisRate);
        const std::size_t from = out.size() / 10, to = out.size() - out.size() / 10;
        EXPECT_NEAR(zeroCrossingFrequency(out, kAnalysisRate, from, to), 440.0, 0.5) << methodName(method);
        EXPECT_NEAR(sineAmplitude(out, from, to), 0.35, 0.35 * 0.02) << methodName(method);
    }
}

TEST(AudioChannels, EightKilohertzMono) {
    const fs::path path = testing::scratchDir("audio_8k") / "speech_rate.wav";
    writeWav(path.string(), sine(8000, 300.0, 0.8, 1.5), 8000);
    AudioFileReader reader(path.string());
    EXPECT_EQ(reader.info().channels, 1);
    EXPECT_EQ(reader.info().fileRate, 8000.0);
    EXPECT_NEAR(reader.info().duration, 1.5, 1e-9);
    EXPECT_NEAR(static_cast<double>(reader.expectedFrames()), 1.5 * kAnalysisRate, 1.0);
    const Samples out = readAudioFile(path.string());
    EXPECT_NEAR(static_cast<double>(out.size()), 1.5 * kAnalysisRate, 0.01 * kAnalysisRate);
    EXPECT_NEAR(zeroCrossingFrequency(out, kAnalysisRate, out.size() / 10, out.size() * 9 / 10), 300.0, 0.5);
}

TEST(AudioRead, ReadReturnsFullBlocksUntilTheEnd) {
    const fs::path path = testing::scratchDir("audio_blocks") / "tone.wav";
    writeWav(path.string(), sine(kAnalysisRate, 440.0, 0.5, 1.0), kAnalysisRate);
    AudioFileReader reader(path.string());
    Samples block(777);
    std::size_t total = 0;
    for (;;) {
        const std::size_t n = reader.read(block);
        total += n;
        EXPECT_EQ(reader.framesRead(), total);
        if (n < block.size()) {
            EXPECT_EQ(total, 44100u);
            break;
        }
    }
    EXPECT_EQ(reader.read(block), 0u);
    EXPECT_EQ(reader.read(std::span<float>()), 0u);
}

TEST(AudioRead, ProgressRisesToOne) {
    const fs::path path = testing::scratchDir("audio_progress") / "tone.wav";
    writeWav(path.string(), sine(22050, 440.0, 0.5, 5.0), 22050);
    std::vector<double> reports;
    const Samples out = readAudioFile(path.string(), [&](double f) { reports.push_back(f); });
    ASSERT_FALSE(reports.empty());
    EXPECT_TRUE(std::is_sorted(reports.begin(), reports.end()));
    EXPECT_EQ(reports.back(), 1.0);
    EXPECT_LE(reports.size(), 1001u);
    for (double f : reports) {
        EXPECT_GE(f, 0.0);
        EXPECT_LE(f, 1.0);
    }
}

// ------------------------------------------------------------ bad input

TEST(AudioErrors, MissingEmptyDirectoryTextAndGarbage) {
    const fs::path dir = testing::scratchDir("audio_errors");
    expectInputErrorNaming(dir / "does_not_exist.wav");
    writeBytes(dir / "empty.wav", {});
    expectInputErrorNaming(dir / "empty.wav");
    fs::create_directory(dir / "folder.wav");
    expectInputErrorNaming(dir / "folder.wav");
    {
        std::ofstream text(dir / "notes.wav");
        text << "These are my notes, not a recording.\nSecond line.\n";
    }
    expectInputErrorNaming(dir / "notes.wav");
    std::mt19937 random(7);
    std::vector<std::uint8_t> garbage(50000);
    for (auto& b : garbage) b = static_cast<std::uint8_t>(random() & 0xFFu);
    writeBytes(dir / "garbage.wav", garbage);
    expectInputErrorNaming(dir / "garbage.wav");
}

TEST(AudioErrors, BrokenHeaders) {
    const fs::path dir = testing::scratchDir("audio_headers");
    writeWav((dir / "good.wav").string(), sine(kAnalysisRate, 440.0, 0.5, 0.5), kAnalysisRate);
    const std::vector<std::uint8_t> good = fileBytes(dir / "good.wav");
    ASSERT_GT(good.size(), 44u);

    std::vector<std::uint8_t> bytes = good;
    putLe16(bytes, 22, 0);   // zero channels
    writeBytes(dir / "zero_channels.wav", bytes);
    expectInputErrorNaming(dir / "zero_channels.wav");

    bytes = good;
    putLe32(bytes, 24, 0);   // zero sample rate
    writeBytes(dir / "zero_rate.wav", bytes);
    expectInputErrorNaming(dir / "zero_rate.wav");

    bytes.assign(good.begin(), good.begin() + 44);   // a header, no samples
    putLe32(bytes, 40, 0);
    putLe32(bytes, 4, 36);
    writeBytes(dir / "no_samples.wav", bytes);
    expectInputErrorNaming(dir / "no_samples.wav");

    bytes.assign(good.begin(), good.begin() + 20);   // cut inside the fmt chunk
    writeBytes(dir / "cut_header.wav", bytes);
    expectInputErrorNaming(dir / "cut_header.wav");
}

TEST(AudioErrors, TruncatedDataReadsWhatIsThere) {
    const fs::path dir = testing::scratchDir("audio_truncated");
    for (const int rate : {44100, 48000}) {
        const std::string name = "full_" + std::to_string(rate) + ".wav";
        writeWav((dir / name).string(), sine(rate, 440.0, 0.5, 2.0), rate);
        const std::vector<std::uint8_t> full = fileBytes(dir / name);
        // Cut to about one second, once at a sample boundary and once inside a sample.
        for (const std::size_t cut : {std::size_t{44} + 2 * static_cast<std::size_t>(rate), std::size_t{45} + 2 * static_cast<std::size_t>(rate)}) {
            const fs::path path = dir / ("truncated_" + std::to_string(rate) + "_" + std::to_string(cut) + ".wav");
            writeBytes(path, std::vector<std::uint8_t>(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(cut)));
            for (const ResampleMethod method : {ResampleMethod::Automatic, ResampleMethod::Builtin}) {
                try {
                    const Samples out = readAll(path, method);
                    // Graceful: about the one second present, the tone intact.
                    EXPECT_NEAR(static_cast<double>(out.size()), kAnalysisRate, 0.02 * kAnalysisRate) << path;
                    const std::size_t from = out.size() / 10, to = out.size() - out.size() / 10;
                    EXPECT_NEAR(zeroCrossingFrequency(out, kAnalysisRate, from, to), 440.0, 0.5) << path;
                    std::cout << "  [truncated] " << path.filename().string() << " " << methodName(method) << ": read "
                              << out.size() << " samples\n";
                } catch (const InputError& e) {
                    const std::string what = e.what();
                    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
                    std::cout << "  [truncated] " << path.filename().string() << ": " << what << "\n";
                }
            }
        }
    }
}

// A file cut short (4 s announced, 1.5 s there, at the analysis rate and at
// 48 kHz through the resampler) is read as far as it goes, and the reader
// says so once it has reached the end; a whole file, and a file not yet
// read to its end, give no note.
TEST(AudioErrors, CutShortFileIsNoted) {
    const fs::path dir = testing::scratchDir("audio_cut_short");
    for (const int rate : {44100, 48000}) {
        const fs::path whole = dir / ("whole_" + std::to_string(rate) + ".wav");
        writeWav(whole.string(), sine(rate, 440.0, 0.5, 4.0), rate);
        const std::vector<std::uint8_t> full = fileBytes(whole);
        const fs::path cut = dir / ("cut_" + std::to_string(rate) + ".wav");
        writeBytes(cut, std::vector<std::uint8_t>(full.begin(), full.begin() + 44 + 2 * (3 * rate / 2)));
        for (const fs::path& path : {whole, cut}) {
            AudioFileReader reader(path.string());
            Samples block(4096);
            ASSERT_EQ(reader.read(block), block.size());
            EXPECT_EQ(reader.truncationNote(), "") << "before the end: " << path;
            while (reader.read(block) > 0) {
            }
            const std::string note = reader.truncationNote();
            if (path == whole) {
                EXPECT_EQ(note, "") << path;
            } else {
                EXPECT_NE(note.find(path.string()), std::string::npos) << note;
                EXPECT_NE(note.find("1.5 s of the 4.0 s"), std::string::npos) << note;
                EXPECT_EQ(note.find('\n'), std::string::npos) << note;
            }
        }
        std::string viaRead;
        const std::vector<float> samples = readAudioFile(cut.string(), {}, &viaRead);
        EXPECT_NEAR(static_cast<double>(samples.size()), 1.5 * kAnalysisRate, 0.02 * kAnalysisRate);
        EXPECT_FALSE(viaRead.empty());
    }
}

// sox converts test files into other containers; it is installed with the
// test dependencies (scripts/install-deps.sh), and tests skip without it.
bool haveSox() { return std::system("command -v sox >/dev/null 2>&1") == 0; }
// True when sox wrote `to` from `from` (the format from the extension).
bool soxConvert(const fs::path& from, const fs::path& to) {
    const std::string command = "sox '" + from.string() + "' '" + to.string() + "' >/dev/null 2>&1";
    return std::system(command.c_str()) == 0;
}

TEST(AudioFormats, OtherContainersThroughSox) {
    if (!haveSox()) GTEST_SKIP() << "sox not installed";
    const fs::path dir = testing::scratchDir("audio_formats");
    const fs::path wav = dir / "tone.wav";
    writeWav(wav.string(), interleave({sine(48000, 440.0, 0.5, 2.0), sine(48000, 440.0, 0.5, 2.0)}), 2, 48000);
    for (const char* ext : {"flac", "ogg", "aiff"}) {
        const fs::path other = dir / (std::string("tone.") + ext);
        if (!soxConvert(wav, other)) {
            std::cout << "  [formats] sox cannot write " << ext << "\n";
            continue;
        }
        const Samples out = readAudioFile(other.string());
        EXPECT_NEAR(static_cast<double>(out.size()), 2.0 * kAnalysisRate, 0.02 * kAnalysisRate) << ext;
        const std::size_t from = out.size() / 10, to = out.size() - out.size() / 10;
        EXPECT_NEAR(zeroCrossingFrequency(out, kAnalysisRate, from, to), 440.0, 0.5) << ext;
        EXPECT_NEAR(sineAmplitude(out, from, to), 0.5, 0.5 * 0.03) << ext;   // Vorbis is lossy
        std::cout << "  [formats] " << ext << ": read\n";
    }
}

TEST(AudioFormats, MultichannelFlacIsReadWhole) {
    // aubio's libav source keeps 16384 samples of each decoded packet over
    // all channels: FLAC packets of 4096 frames lost a third at 6 channels
    // and half at 8, silently. Such files go through libsndfile.
    if (!haveSox()) GTEST_SKIP() << "sox not installed";
    const fs::path dir = testing::scratchDir("audio_multichannel_flac");
    for (const int channels : {6, 8}) {
        const fs::path wav = dir / ("tone" + std::to_string(channels) + ".wav");
        const fs::path flac = dir / ("tone" + std::to_string(channels) + ".flac");
        // Channel c at amplitude 0.1 (c + 1): the mono mix is their mean, so a
        // reader that took one channel for all would be seen too.
        std::vector<Samples> tracks;
        double mean = 0.0;
        for (int c = 0; c < channels; ++c) {
            tracks.push_back(sine(96000, 440.0, 0.1 * (c + 1), 2.0));
            mean += 0.1 * (c + 1) / channels;
        }
        writeWav(wav.string(), interleave(tracks), channels, 96000);
        ASSERT_TRUE(soxConvert(wav, flac)) << flac;
        std::string truncation;
        const Samples out = readAudioFile(flac.string(), {}, &truncation);
        // Tolerance: the resampler's edges, 2 %.
        EXPECT_NEAR(static_cast<double>(out.size()), 2.0 * kAnalysisRate, 0.02 * kAnalysisRate) << channels;
        EXPECT_EQ(truncation, "") << channels;
        const std::size_t from = out.size() / 10, to = out.size() - out.size() / 10;
        EXPECT_NEAR(zeroCrossingFrequency(out, kAnalysisRate, from, to), 440.0, 0.5) << channels;
        EXPECT_NEAR(sineAmplitude(out, from, to), mean, mean * 0.01) << channels;
    }
}

TEST(AudioFormats, ADamagedFlacIsReadPastTheDamage) {
    // libsndfile stopped at a FLAC file's first damaged frame, and cannot
    // seek from there: 20 s of a 60 s piece were read. The reader opens the
    // file again past the damage and reads the stretch lost as silence, so
    // the rest keeps its time.
    if (!haveSox()) GTEST_SKIP() << "sox not installed";
    const fs::path dir = testing::scratchDir("audio_damaged_flac");
    const fs::path wav = dir / "tone.wav", flac = dir / "tone.flac", damaged = dir / "damaged.flac";
    // A tone with a little noise, so the FLAC has frames worth damaging.
    Samples tone = sine(44100, 440.0, 0.5, 20.0);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> hiss(-0.01f, 0.01f);
    for (float& v : tone) v += hiss(rng);
    writeWav(wav.string(), interleave({tone, tone}), 2, 44100);
    ASSERT_TRUE(soxConvert(wav, flac)) << flac;
    std::string bytes = testing::readFile(flac);
    ASSERT_GT(bytes.size(), 100000u);
    for (std::size_t i = bytes.size() / 3; i < bytes.size() / 3 + 2000; ++i) bytes[i] = static_cast<char>(bytes[i] * 7 + 13);
    std::ofstream(damaged, std::ios::binary) << bytes;
    std::string note;
    const Samples out = readAudioFile(damaged.string(), {}, &note);
    // Tolerance: the resampler's edges, 2 %.
    EXPECT_NEAR(static_cast<double>(out.size()), 20.0 * kAnalysisRate, 0.02 * kAnalysisRate);
    EXPECT_NE(note.find("1 damaged stretch from "), std::string::npos) << note;
    EXPECT_NE(note.find("read as silence"), std::string::npos) << note;
    EXPECT_EQ(note.find('\n'), std::string::npos) << note;
    // The last quarter, after the damage, is the tone in its place.
    const std::size_t from = out.size() * 3 / 4, to = out.size() - out.size() / 20;
    EXPECT_NEAR(zeroCrossingFrequency(out, kAnalysisRate, from, to), 440.0, 0.5);
    EXPECT_NEAR(sineAmplitude(out, from, to), 0.5, 0.5 * 0.03);
    // Damaged in its first frames: it starts with the silence, then the tone
    // (it was refused as holding no samples).
    std::string front = testing::readFile(flac);
    std::size_t audioStart = 4;   // after "fLaC", the metadata blocks: a flag-and-type byte, a 3-byte length
    for (bool last = false; !last && audioStart + 4 <= front.size();) {
        const auto header = static_cast<unsigned char>(front[audioStart]);
        last = (header & 0x80u) != 0;
        const std::size_t length = static_cast<unsigned char>(front[audioStart + 1]) << 16 |
                                   static_cast<unsigned char>(front[audioStart + 2]) << 8 |
                                   static_cast<unsigned char>(front[audioStart + 3]);
        audioStart += 4 + length;
    }
    ASSERT_LT(audioStart + 2000, front.size());
    for (std::size_t i = audioStart; i < audioStart + 2000; ++i) front[i] = static_cast<char>(front[i] * 7 + 13);
    const fs::path early = dir / "early.flac";
    std::ofstream(early, std::ios::binary) << front;
    std::string earlyNote;
    const Samples late = readAudioFile(early.string(), {}, &earlyNote);
    EXPECT_NEAR(static_cast<double>(late.size()), 20.0 * kAnalysisRate, 0.02 * kAnalysisRate);
    EXPECT_NE(earlyNote.find("1 damaged stretch from 0.0 s on"), std::string::npos) << earlyNote;
    EXPECT_NEAR(sineAmplitude(late, late.size() / 2, late.size() - late.size() / 20), 0.5, 0.5 * 0.03);

    // A FLAC cut short is still read up to the cut, and said to stop there.
    const fs::path cut = dir / "cut.flac";
    std::ofstream(cut, std::ios::binary) << testing::readFile(flac).substr(0, bytes.size() / 2);
    std::string cutNote;
    const Samples half = readAudioFile(cut.string(), {}, &cutNote);
    EXPECT_NEAR(static_cast<double>(half.size()), 10.0 * kAnalysisRate, 1.0 * kAnalysisRate);
    EXPECT_NE(cutNote.find("decoding stops after"), std::string::npos) << cutNote;
}

TEST(AudioFormats, ATruncatedOggFileHasNoMadeUpLength) {
    // libsndfile cannot tell the length of an Ogg file cut short and aubio
    // turned its "unknown" into 97,000 s: the reader reserved 17 GB for it.
    // The length must be the generic decoder's estimate or unknown, never
    // more than the file held before it was cut.
    if (!haveSox()) GTEST_SKIP() << "sox not installed";
    const fs::path dir = testing::scratchDir("audio_truncated_ogg");
    const fs::path wav = dir / "tone.wav", ogg = dir / "tone.ogg", cut = dir / "cut.ogg";
    writeWav(wav.string(), interleave({sine(44100, 440.0, 0.5, 20.0), sine(44100, 440.0, 0.5, 20.0)}), 2, 44100);
    ASSERT_TRUE(soxConvert(wav, ogg)) << ogg;
    {
        std::ifstream in(ogg, std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        ASSERT_GT(bytes.size(), 1000u);
        std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    }
    AudioFileReader reader(cut.string());
    EXPECT_LE(reader.expectedFrames(), static_cast<std::size_t>(20.0 * kAnalysisRate) + 1);
    EXPECT_LE(reader.info().duration, 20.0);
    const Samples out = readAudioFile(cut.string());
    // About half of the 20 s (Vorbis packs the steady tone evenly).
    EXPECT_GT(static_cast<double>(out.size()), 5.0 * kAnalysisRate);
    EXPECT_LT(static_cast<double>(out.size()), 15.0 * kAnalysisRate);
}

// ------------------------------------------------------------ streaming

class CollectingSink : public AudioSink {
public:
    void process(const AudioBlock& block) override {
        EXPECT_FALSE(finished);
        EXPECT_FALSE(block.samples.empty());
        EXPECT_DOUBLE_EQ(block.time, static_cast<double>(samples.size()) / kAnalysisRate);
        samples.insert(samples.end(), block.samples.begin(), block.samples.end());
        sizes.push_back(block.samples.size());
    }
    void finish() override {
        EXPECT_FALSE(finished);
        finished = true;
    }
    Samples samples;
    std::vector<std::size_t> sizes;
    bool finished = false;
};

TEST(AudioStream, StreamFileDeliversTheWholeFileInBlocks) {
    const fs::path path = testing::scratchDir("audio_stream") / "tone.wav";
    writeWav(path.string(), sine(48000, 440.0, 0.5, 1.0), 48000);
    const Samples whole = readAudioFile(path.string());
    for (const std::size_t blockSize : {std::size_t{1}, std::size_t{100}, std::size_t{4096}}) {
        AudioFileReader reader(path.string());
        CollectingSink sink;
        std::vector<double> reports;
        streamFile(reader, sink, blockSize, [&](double f) { reports.push_back(f); });
        EXPECT_TRUE(sink.finished);
        EXPECT_EQ(sink.samples, whole) << blockSize;
        for (std::size_t k = 0; k + 1 < sink.sizes.size(); ++k) EXPECT_EQ(sink.sizes[k], blockSize);
        ASSERT_FALSE(reports.empty());
        EXPECT_TRUE(std::is_sorted(reports.begin(), reports.end()));
        EXPECT_EQ(reports.back(), 1.0);
        EXPECT_LE(reports.size(), 1001u);
    }
    AudioFileReader reader(path.string());
    CollectingSink sink;
    EXPECT_THROW(streamFile(reader, sink, 0), InputError);
}

// ------------------------------------------------------------ beat tracking

std::vector<double> trackBeats(const Samples& x, std::size_t blockSize) {
    BeatTracker tracker;
    for (std::size_t k = 0; k < x.size(); k += blockSize) {
        tracker.process(std::span<const float>(x).subspan(k, std::min(blockSize, x.size() - k)));
    }
    EXPECT_EQ(tracker.samplesProcessed(), x.size());
    return tracker.beats();
}

class ClickTrack : public ::testing::TestWithParam<int> {};

TEST_P(ClickTrack, TempoIsTheClickTempoOrARelatedLevel) {
    const int bpm = GetParam();
    const double seconds = 30.0;
    const fs::path path = testing::scratchDir("audio_clicks_" + std::to_string(bpm)) / "clicks.wav";
    writeWav(path.string(), clickTrack(bpm, seconds), kAnalysisRate);
    const Samples x = readAudioFile(path.string());

    BeatTracker tracker;
    tracker.process(x);
    const std::vector<double>& beats = tracker.beats();
    ASSERT_GE(beats.size(), 4u);
    EXPECT_TRUE(std::is_sorted(beats.begin(), beats.end()));
    EXPECT_GE(beats.front(), 0.0);
    EXPECT_LE(beats.back(), seconds);

    const TempoEstimate tempo = estimateTempoFromBeats(beats, seconds);
    const double ratio = tempo.bpm / bpm;
    const std::pair<double, const char*> levels[] = {{1.0, "1x"}, {2.0, "2x"}, {0.5, "1/2"}, {3.0, "3x"}, {1.0 / 3.0, "1/3"}};
    const char* level = nullptr;
    for (const auto& [factor, name] : levels) {
        if (std::abs(ratio / factor - 1.0) <= 0.04) level = name;
    }
    EXPECT_NE(level, nullptr) << "median tempo " << tempo.bpm << " BPM for a " << bpm << " BPM click track";
    std::cout << "  [clicks] " << bpm << " BPM: " << beats.size() << " beats, median tempo " << tempo.bpm << " BPM ("
              << (level ? level : "unrelated") << "), aubio's last estimate " << tracker.lastBpm() << " BPM, confidence "
              << tracker.confidence() << "\n";
    RecordProperty("level", level ? level : "unrelated");
    EXPECT_FALSE(tempo.curve.empty());

    // Beats fall near clicks (aubio's beat grid at the level it chose; the
    // median distance to the nearest click, in s).
    const double period = 60.0 / bpm;
    std::vector<double> offsets;
    for (double b : beats) offsets.push_back(std::abs(std::remainder(b - 0.5, period)));
    std::nth_element(offsets.begin(), offsets.begin() + static_cast<std::ptrdiff_t>(offsets.size() / 2), offsets.end());
    const double medianOffset = offsets[offsets.size() / 2];
    std::cout << "  [clicks] " << bpm << " BPM: median distance of a beat to the nearest click " << 1000.0 * medianOffset << " ms\n";
    EXPECT_LT(medianOffset, 0.035);
}

TEST(ClickTrackFileRate, ResampledFilesTrackLikeNativeOnes) {
    // A 48 kHz file goes through rate conversion to 44.1 kHz first.
    const fs::path path = testing::scratchDir("audio_clicks_48k") / "clicks.wav";
    writeWav(path.string(), clickTrack(120.0, 20.0, 48000.0), 48000.0);
    for (const ResampleMethod method : {ResampleMethod::Automatic, ResampleMethod::Builtin}) {
        BeatTracker tracker;
        tracker.process(readAll(path, method));
        const double bpm = estimateTempoFromBeats(tracker.beats(), 20.0).bpm;
        EXPECT_NEAR(bpm, 120.0, 120.0 * 0.04) << methodName(method);
        std::cout << "  [clicks] 120 BPM at 48 kHz, " << methodName(method) << ": median tempo " << bpm << " BPM\n";
    }
}

INSTANTIATE_TEST_SUITE_P(Tempi, ClickTrack, ::testing::Values(60, 90, 120, 160),
                         [](const auto& p) { return std::to_string(p.param) + "bpm"; });

TEST(BeatTracking, BeatsDoNotDependOnTheBlockSize) {
    const Samples x = clickTrack(120.0, 20.0);
    const std::vector<double> reference = trackBeats(x, 512);
    ASSERT_GE(reference.size(), 10u);
    for (const std::size_t blockSize : {std::size_t{1}, std::size_t{100}, std::size_t{4096}, std::size_t{1000003}}) {
        EXPECT_EQ(trackBeats(x, blockSize), reference) << "block size " << blockSize;
    }
}

TEST(BeatTracking, OnsetEnvelopePeaksAtTheClicks) {
    const Samples x = clickTrack(100.0, 12.0);
    BeatTracker tracker;
    tracker.process(x);
    const auto& env = tracker.onsetEnvelope();
    // One value per 512-sample hop.
    ASSERT_EQ(env.size(), x.size() / 512);
    // Tolerance: the largest value of each 0.6 s beat comes in a hop ending
    // from the click to 3 hops plus one 1024-sample window (58 ms) after it.
    for (int beat = 1; beat < 18; ++beat) {
        const double click = 0.5 + 0.6 * beat;
        const auto from = static_cast<std::size_t>((click - 0.25) * kAnalysisRate / 512.0);
        const auto to = std::min(env.size(), static_cast<std::size_t>((click + 0.3) * kAnalysisRate / 512.0));
        std::size_t peak = from;
        for (std::size_t k = from; k < to; ++k) {
            if (env[k] > env[peak]) peak = k;
        }
        const double peakEnd = static_cast<double>(peak + 1) * 512.0 / kAnalysisRate;   // end of that hop, s
        EXPECT_GE(peakEnd, click - 1e-9) << beat;
        EXPECT_LE(peakEnd, click + 3.0 * 512.0 / kAnalysisRate + 1024.0 / kAnalysisRate) << beat;
    }
    for (float v : env) EXPECT_GE(v, 0.0f);
}

TEST(BeatTracking, StreamingAFileThroughASinkGivesTheSameBeats) {
    const fs::path path = testing::scratchDir("audio_beat_sink") / "clicks.wav";
    writeWav(path.string(), clickTrack(90.0, 15.0), kAnalysisRate);
    const std::vector<double> reference = trackBeats(readAudioFile(path.string()), 4096);
    class TrackerSink : public AudioSink {
    public:
        void process(const AudioBlock& block) override { tracker.process(block.samples); }
        BeatTracker tracker;
    };
    for (const std::size_t blockSize : {std::size_t{1}, std::size_t{100}, std::size_t{4096}}) {
        AudioFileReader reader(path.string());
        TrackerSink sink;
        streamFile(reader, sink, blockSize);
        EXPECT_EQ(sink.tracker.beats(), reference) << "block size " << blockSize;
    }
}

TEST(BeatTracking, SilenceAndNoise) {
    const fs::path dir = testing::scratchDir("audio_silence_noise");
    writeWav((dir / "silence.wav").string(), Samples(static_cast<std::size_t>(10 * kAnalysisRate), 0.0f), kAnalysisRate);
    const Samples silence = readAudioFile((dir / "silence.wav").string());
    ASSERT_EQ(silence.size(), static_cast<std::size_t>(10 * kAnalysisRate));
    EXPECT_TRUE(std::all_of(silence.begin(), silence.end(), [](float v) { return v == 0.0f; }));
    BeatTracker quiet;
    quiet.process(silence);
    EXPECT_TRUE(quiet.beats().empty());
    EXPECT_TRUE(std::isfinite(quiet.lastBpm()));
    EXPECT_TRUE(std::isfinite(quiet.confidence()));
    const TempoEstimate none = estimateTempoFromBeats(quiet.beats(), 10.0);
    EXPECT_EQ(none.bpm, 0.0);
    EXPECT_TRUE(none.curve.empty());

    std::mt19937 random(99);
    std::normal_distribution<double> gauss(0.0, 0.2);
    Samples noise(static_cast<std::size_t>(10 * kAnalysisRate));
    for (float& v : noise) v = static_cast<float>(gauss(random));
    writeWav((dir / "noise.wav").string(), noise, kAnalysisRate);
    BeatTracker noisy;
    noisy.process(readAudioFile((dir / "noise.wav").string()));
    EXPECT_TRUE(std::is_sorted(noisy.beats().begin(), noisy.beats().end()));
    for (double b : noisy.beats()) {
        EXPECT_GE(b, 0.0);
        EXPECT_LE(b, 10.0);
    }
    EXPECT_TRUE(std::isfinite(noisy.lastBpm()));
}

TEST(BeatTracking, RejectsBadArguments) {
    EXPECT_THROW(BeatTracker(0.0), InputError);
    EXPECT_THROW(BeatTracker(-44100.0), InputError);
    EXPECT_THROW(BeatTracker(44100.5), InputError);
    EXPECT_THROW(BeatTracker(std::nan("")), InputError);
    EXPECT_THROW(BeatTracker(44100.0, 0, 1024), InputError);
    EXPECT_THROW(BeatTracker(44100.0, -5, 1024), InputError);
    EXPECT_THROW(BeatTracker(44100.0, 512, 1000), InputError);
    EXPECT_THROW(BeatTracker(44100.0, 512, 1), InputError);
    EXPECT_THROW(BeatTracker(44100.0, 2048, 1024), InputError);
    const BeatTracker ok(44100.0, 256, 2048);
    EXPECT_EQ(ok.hop(), 256);
    EXPECT_EQ(ok.rate(), 44100.0);
    EXPECT_TRUE(ok.beats().empty());
}

TEST(BeatTracking, MovesKeepState) {
    const Samples x = clickTrack(120.0, 12.0);
    BeatTracker a;
    a.process(std::span<const float>(x).first(x.size() / 2));
    BeatTracker b = std::move(a);
    b.process(std::span<const float>(x).subspan(x.size() / 2));
    EXPECT_EQ(b.beats(), trackBeats(x, 4096));
}

// ------------------------------------------------------------ tempo from beats

TEST(TempoFromBeats, SteadyBeats) {
    std::vector<double> beats;
    for (int k = 0; k < 40; ++k) beats.push_back(0.25 + 0.5 * k);   // 120 BPM to 19.75 s
    const TempoEstimate t = estimateTempoFromBeats(beats, 20.0);
    EXPECT_NEAR(t.bpm, 120.0, 1e-9);
    ASSERT_EQ(t.curve.size(), 13u);   // windows [0, 8) .. [12, 20)
    for (std::size_t k = 0; k < t.curve.size(); ++k) {
        EXPECT_NEAR(t.curve[k].first, 4.0 + static_cast<double>(k), 1e-9);
        EXPECT_NEAR(t.curve[k].second, 120.0, 1e-9);
    }
}

TEST(TempoFromBeats, FollowsATempoChangeAndIgnoresOutliers) {
    std::vector<double> beats;
    double t = 0.0;
    while (t < 15.0) {
        beats.push_back(t);
        t += 0.5;   // 120 BPM
    }
    while (t < 30.0) {
        beats.push_back(t);
        t += 60.0 / 90.0;
    }
    beats.push_back(beats.back() + 0.01);   // a spurious extra beat
    std::reverse(beats.begin(), beats.end());   // order does not matter
    const TempoEstimate est = estimateTempoFromBeats(beats, 30.0);
    ASSERT_FALSE(est.curve.empty());
    EXPECT_NEAR(est.curve.front().second, 120.0, 1e-6);
    EXPECT_NEAR(est.curve.back().second, 90.0, 1e-6);
    for (std::size_t k = 1; k < est.curve.size(); ++k) EXPECT_GT(est.curve[k].first, est.curve[k - 1].first);
    EXPECT_TRUE(est.bpm >= 90.0 - 1e-6 && est.bpm <= 120.0 + 1e-6);
}

TEST(TempoFromBeats, ShortPiecesAndFewBeats) {
    EXPECT_EQ(estimateTempoFromBeats({}, 10.0).bpm, 0.0);
    EXPECT_EQ(estimateTempoFromBeats({1.0}, 10.0).bpm, 0.0);
    EXPECT_EQ(estimateTempoFromBeats({1.0, 1.0}, 10.0).bpm, 0.0);
    const TempoEstimate two = estimateTempoFromBeats({1.0, 2.0}, 3.0);
    EXPECT_NEAR(two.bpm, 60.0, 1e-9);
    ASSERT_EQ(two.curve.size(), 1u);   // shorter than a window: one window over all
    EXPECT_NEAR(two.curve[0].first, 1.5, 1e-9);
    EXPECT_NEAR(two.curve[0].second, 60.0, 1e-9);
    const TempoEstimate noDuration = estimateTempoFromBeats({0.0, 0.4, 0.8, 1.2}, 0.0);
    EXPECT_NEAR(noDuration.bpm, 150.0, 1e-9);
    EXPECT_EQ(noDuration.curve.size(), 1u);
    EXPECT_THROW(estimateTempoFromBeats({0.0, 1.0}, 2.0, 0.0, 1.0), InputError);
    EXPECT_THROW(estimateTempoFromBeats({0.0, 1.0}, 2.0, 8.0, -1.0), InputError);
}

}  // namespace
}  // namespace swarmpaint::music
