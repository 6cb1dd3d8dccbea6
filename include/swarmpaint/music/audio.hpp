#pragma once
// Audio file input (decoded by aubio) and a small WAV writer.
//
// Every reader delivers mono samples (the average of the file's channels) at
// kAnalysisRate, whatever the file's own rate and channel count, so the
// analysers downstream see one format.
//
// Formats: whatever this build of aubio decodes. On Debian 12 aubio 0.4.9 is
// built with libavcodec, libsndfile and its own WAV reader, and reads WAV
// (16/24-bit PCM, 32-bit float), AIFF, FLAC, Ogg Vorbis, Opus, MP3 and
// AAC/M4A. A WAV file goes through aubio's generic source (libavcodec first);
// any other file through aubio's libsndfile source when libsndfile reads it
// (here AIFF, FLAC, Ogg Vorbis and MP3), because aubio's libavcodec source
// drops what does not fit its per-packet buffer of 16384 samples over all
// channels (a 6-channel FLAC lost a third of every packet). What libsndfile
// does not read (AAC/M4A, WavPack, ...) goes through libavcodec; a WavPack
// file, whose packets are large, still comes out short, with the truncation
// warning. libavcodec may print its own diagnostics on stderr (e.g.
// "Estimating duration from bitrate") which we cannot silence without
// linking it ourselves; aubio's own error lines are caught and folded into
// the InputError message instead.
//
// Rate conversion (default: Builtin, so an analysis gives the same result on
// every machine whatever aubio was built with, and keeps the file's last
// samples): ResampleMethod::Automatic lets aubio convert the files its
// generic source reads (it does here, through libswresample); for files read
// through libsndfile, when aubio cannot open the file at kAnalysisRate but
// can at its own rate, or with ResampleMethod::Builtin, our own
// Kaiser-windowed sinc resampler converts
// (zero phase, flat to ~19.4 kHz at 44.1 kHz output, about 90 dB rejection at
// and above the lower rate's Nyquist frequency). aubio's conversion drops the
// last few milliseconds of the file (its filter is not flushed: 16 samples for
// 48 kHz, 88 for 8 kHz input); the built-in one delivers
// ceil(fileFrames * 44100 / fileRate) samples.

#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace swarmpaint::music {

// The one sample rate the analysis runs at, in Hz: files are converted to it
// on reading, so tempo and onset results do not depend on the file's rate
// (aubio's tempo tracker works in hops of samples and is tuned for 44.1 kHz).
inline constexpr double kAnalysisRate = 44100.0;

struct AudioInfo {
    double fileRate = 0.0;   // Hz, the file's own sample rate
    int channels = 0;        // the file's channel count (the reader mixes them to mono)
    double duration = 0.0;   // s, as the decoder reports it (an estimate for some compressed formats)
    std::string path;
};

enum class ResampleMethod {
    Automatic,   // aubio's conversion when it offers one, the built-in resampler otherwise
    Builtin,     // always the built-in resampler (same result whatever aubio was built with)
};

// Reads an audio file as mono samples at kAnalysisRate. Not copyable; movable.
class AudioFileReader {
public:
    // Opens the file and decodes its first block. Throws InputError with a
    // one-line message naming the path when the file does not exist or cannot
    // be read, is empty, is not audio aubio can decode, reports zero channels
    // or a sample rate under 1000 Hz, or holds no samples. A truncated file (data
    // shorter than its header says) reads as far as its data goes, and
    // truncationNote() says so at the end.
    explicit AudioFileReader(const std::string& path, ResampleMethod method = ResampleMethod::Builtin);
    ~AudioFileReader();
    AudioFileReader(AudioFileReader&&) noexcept;
    AudioFileReader& operator=(AudioFileReader&&) noexcept;
    AudioFileReader(const AudioFileReader&) = delete;
    AudioFileReader& operator=(const AudioFileReader&) = delete;

    const AudioInfo& info() const;

    // Fills `out` with the next mono samples at kAnalysisRate; returns how many
    // were written: out.size() except at the end of the file, 0 once it is
    // reached.
    std::size_t read(std::span<float> out);

    // Samples delivered by read() so far (at kAnalysisRate).
    std::size_t framesRead() const;

    // Samples the whole file should give at kAnalysisRate, from info().duration
    // (an estimate: use it for progress, not for sizing exactly).
    std::size_t expectedFrames() const;

    // True when aubio converts the rate, false when the built-in resampler does
    // (or no conversion is needed).
    bool aubioResamples() const;

    // Once read() has returned 0: a one-line note naming the path when the
    // file gave clearly fewer samples than its header announced (over 1 s and
    // 5 % short, which a compressed format's duration estimate is not: a
    // file cut short, e.g. by an interrupted copy), when stretches of a
    // FLAC or Ogg file were damaged (the decoder is started again past
    // them, and they read as silence), and when it held NaN or
    // infinite samples (a float file; they are read as 0); "" otherwise,
    // also before the end.
    std::string truncationNote() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

// Reads a whole file with AudioFileReader. `progress` (if set) is called with
// the fraction done, 0..1, non-decreasing, at most about a thousand times,
// last with 1.
// `truncation` (if set) receives AudioFileReader::truncationNote().
std::vector<float> readAudioFile(const std::string& path,
                                 const std::function<void(double fraction)>& progress = {},
                                 std::string* truncation = nullptr);

enum class WavSampleFormat {
    Pcm16,     // 16-bit signed integer PCM; samples clamped to [-1, 1], NaN written as 0
    Float32,   // 32-bit IEEE float (format tag 3, with a fact chunk)
};

// The longest mono audio a WAV file holds at `rate` Hz (> 0) in `format`, in
// seconds: its sizes are 32-bit, so 4 GiB of samples (13.5 h of 16-bit
// audio at 44.1 kHz).
double maxWavSeconds(double rate, WavSampleFormat format = WavSampleFormat::Pcm16);

// Writes a mono WAV file at `rate` Hz (a whole number, 1..2^32-1), atomically:
// written to `path`.tmp-PID-N beside it, then renamed into place. Throws
// InputError naming the path on failure or when the data does not fit a WAV
// file (4 GiB).
void writeWav(const std::string& path, std::span<const float> mono, double rate,
              WavSampleFormat format = WavSampleFormat::Pcm16);

// The same for `channels` interleaved channels (frame after frame);
// interleaved.size() must be a multiple of channels (1..65535).
void writeWav(const std::string& path, std::span<const float> interleaved, int channels, double rate,
              WavSampleFormat format = WavSampleFormat::Pcm16);

}  // namespace swarmpaint::music
