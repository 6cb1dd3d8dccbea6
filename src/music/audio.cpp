#include "swarmpaint/music/audio.hpp"

#include "swarmpaint/core/error.hpp"
#include "swarmpaint/core/file.hpp"
#include "swarmpaint/core/quiet_stderr.hpp"
#include "swarmpaint/music/audio_stream.hpp"

// AUBIO_UNSTABLE: for aubio's libsndfile source by name (Source below).
#define AUBIO_UNSTABLE 1
#include <aubio/aubio.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <mutex>
#include <numbers>
#include <numeric>
#include <optional>
#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace swarmpaint::music {
namespace {

static_assert(sizeof(smpl_t) == sizeof(float), "aubio must be built with single-precision samples");

constexpr uint_t kSourceHop = 2048;             // frames per aubio_source read
constexpr double kMaxBuiltinRate = 1.0e6;       // Hz, highest file rate the built-in resampler takes
constexpr unsigned kMinFileRate = 1000;           // Hz: below this a file holds no music (8 kHz telephone audio is fine)

std::string errnoText(int error) { return std::strerror(error); }

// ------------------------------------------------------------ aubio's error log

// aubio prints its errors (one per source backend it tries) on stderr. While a
// CaptureAubioErrors lives on a thread, that thread's errors are collected
// instead, so they can go into our one-line InputError. The handler (for
// errors and warnings) is set once for the process; messages outside a capture
// still go to stderr.
thread_local std::string* t_aubioErrors = nullptr;

// Errors go into the capture, warnings (e.g. "upsampling FILE from 22050 to
// 44100") are dropped while capturing.
void onAubioMessage(sint_t level, const char_t* message, void* /*data*/) {
    if (t_aubioErrors != nullptr) {
        if (level == AUBIO_LOG_ERR) t_aubioErrors->append(message);
        return;
    }
    std::fputs(message, stderr);
}

// aubio's libavcodec backend lets libav print its own diagnostics ("[wav @
// 0x...] Cannot check for SPDIF", "Format flac detected only with low
// score") on stderr, which breaks our one-line errors. libav is loaded with
// aubio when aubio was built with it; it is looked up at run time so that we
// need neither its headers nor a link dependency. -8 = AV_LOG_QUIET.
void silenceLibav() {
    using SetLevel = void (*)(int);
    if (void* f = ::dlsym(RTLD_DEFAULT, "av_log_set_level")) reinterpret_cast<SetLevel>(f)(-8);
}

class CaptureAubioErrors {
public:
    CaptureAubioErrors() {
        static std::once_flag once;
        std::call_once(once, [] {
            aubio_log_set_level_function(AUBIO_LOG_ERR, onAubioMessage, nullptr);
            aubio_log_set_level_function(AUBIO_LOG_WRN, onAubioMessage, nullptr);
            silenceLibav();
        });
        m_previous = t_aubioErrors;
        t_aubioErrors = &m_text;
    }
    ~CaptureAubioErrors() { t_aubioErrors = m_previous; }
    CaptureAubioErrors(const CaptureAubioErrors&) = delete;
    CaptureAubioErrors& operator=(const CaptureAubioErrors&) = delete;
    const std::string& text() const { return m_text; }

private:
    std::string m_text;
    std::string* m_previous = nullptr;
};

// The reason in "AUBIO ERROR: source_avcodec: Failed opening PATH (REASON)",
// from the first backend's line (libavcodec's, when built in, names the problem
// best); empty when there is none.
std::string aubioReason(const std::string& log) {
    std::size_t lineStart = log.find("source_avcodec");
    if (lineStart == std::string::npos) lineStart = 0;
    lineStart = log.rfind('\n', lineStart) == std::string::npos ? 0 : log.rfind('\n', lineStart) + 1;
    std::size_t lineEnd = log.find('\n', lineStart);
    if (lineEnd == std::string::npos) lineEnd = log.size();
    const std::string line = log.substr(lineStart, lineEnd - lineStart);
    const std::size_t close = line.rfind(')');
    const std::size_t open = close == std::string::npos ? std::string::npos : line.rfind('(', close);
    if (open == std::string::npos || close <= open + 1) return {};
    return line.substr(open + 1, close - open - 1);
}

struct SourceDeleter {
    void operator()(aubio_source_t* source) const { del_aubio_source(source); }
};
using SourcePtr = std::unique_ptr<aubio_source_t, SourceDeleter>;

struct MatrixDeleter {
    void operator()(fmat_t* matrix) const { del_fmat(matrix); }
};
using MatrixPtr = std::unique_ptr<fmat_t, MatrixDeleter>;

// The decoders behind aubio's backends (libmpg123, libsndfile, libav) write
// their own warnings to stderr while they probe a file that is not theirs
// ("Cannot read next header, a one-frame stream?"); our error says what is
// wrong in one line instead, so stderr is muted while a file opens
// (QuietStderr; it takes milliseconds).
// rate 0: the file's own rate.
SourcePtr openSource(const std::string& path, uint_t rate, std::string& errors) {
    const CaptureAubioErrors capture;
    const QuietStderr quiet;
    SourcePtr source(new_aubio_source(path.c_str(), rate, kSourceHop));
    errors = capture.text();
    return source;
}

struct SndfileDeleter {
    void operator()(aubio_source_sndfile_t* source) const { del_aubio_source_sndfile(source); }
};
using SndfilePtr = std::unique_ptr<aubio_source_sndfile_t, SndfileDeleter>;

// The decoder of one file. aubio's generic source tries libav first, and
// aubio 0.4.9's libav source converts each decoded packet into a buffer of
// 16384 samples over all channels and drops the rest: a 6-channel FLAC (4096
// frames a packet) came out at 2/3 of its length, an 8-channel one at 1/2, a
// stereo WavPack at 37 %, chopped and without a word. So a file libsndfile
// reads (FLAC, Ogg Vorbis, AIFF, MP3, ...) is read through aubio's libsndfile
// source at its own rate; WAV (which libav reads whole, in small packets),
// pipes and what libsndfile cannot read go through the generic source.
class Source {
public:
    // rate 0: the file's own rate. `libsndfileFirst`: try libsndfile before
    // the generic source; `errors` gets the generic source's log.
    static Source open(const std::string& path, uint_t rate, bool libsndfileFirst, std::string& errors) {
        Source s;
        if (libsndfileFirst) {
            const CaptureAubioErrors capture;
            const QuietStderr quiet;
            s.m_sndfile.reset(new_aubio_source_sndfile(path.c_str(), rate, kSourceHop));
        }
        if (s.m_sndfile) {
            s.m_durationFrames = aubio_source_sndfile_get_duration(s.m_sndfile.get());
            // libsndfile's "unknown" (SF_COUNT_MAX, e.g. a truncated Ogg file)
            // comes out of aubio's int as 0xFFFFFFFF; a length over 2^31
            // frames is one too. Then the generic source's estimate stands
            // (0 when it has none), for the progress and the truncation note.
            if (s.m_durationFrames > static_cast<uint_t>(std::numeric_limits<std::int32_t>::max())) {
                std::string ignored;
                const SourcePtr probe = openSource(path, rate, ignored);
                s.m_durationFrames = probe && aubio_source_get_samplerate(probe.get()) == s.rate()
                                         ? aubio_source_get_duration(probe.get())
                                         : 0;
            }
            return s;
        }
        s.m_generic = openSource(path, rate, errors);
        if (s.m_generic) s.m_durationFrames = aubio_source_get_duration(s.m_generic.get());
        return s;
    }
    explicit operator bool() const { return m_generic || m_sndfile; }
    bool isSndfile() const { return m_sndfile != nullptr; }
    uint_t rate() const {
        return m_sndfile ? aubio_source_sndfile_get_samplerate(m_sndfile.get()) : aubio_source_get_samplerate(m_generic.get());
    }
    uint_t channels() const {
        return m_sndfile ? aubio_source_sndfile_get_channels(m_sndfile.get()) : aubio_source_get_channels(m_generic.get());
    }
    uint_t durationFrames() const { return m_durationFrames; }   // 0: not known
    // libsndfile only: moves to `frame` (of the file's rate); false when it cannot.
    bool seek(uint_t frame) { return m_sndfile && aubio_source_sndfile_seek(m_sndfile.get(), frame) == 0; }
    // Up to block->length frames of every channel into `block`; `got` = how many.
    void read(fmat_t* block, uint_t* got) {
        if (m_sndfile) aubio_source_sndfile_do_multi(m_sndfile.get(), block, got);
        else aubio_source_do_multi(m_generic.get(), block, got);
    }

private:
    SourcePtr m_generic;
    SndfilePtr m_sndfile;
    uint_t m_durationFrames = 0;
};

bool readAt(int fd, unsigned char* out, std::size_t size, off_t offset) {
    return ::pread(fd, out, size, offset) == static_cast<ssize_t>(size);
}

std::uint32_t le32(const unsigned char* p) {
    return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 | std::uint32_t{p[3]} << 24;
}

// A RIFF WAVE header whose fmt chunk gives zero channels or a zero rate is
// rejected here: aubio's libavcodec source leaks memory on the first. Anything
// else (other formats, damaged headers) is left to aubio. Returns the length
// in s the header announces (the data chunk's declared size over the fmt
// chunk's byte rate), whatever the file holds: aubio reports the length of
// what is there for PCM, so a file cut short is only seen here. 0 for other
// formats, damaged headers and the "unknown length" sizes streaming writers
// leave (0 and 0xFFFFFFFF). `isWav`: the file starts as a RIFF WAVE does;
// `formatTag`: its fmt chunk's (1 PCM, 3 float, 0xFFFE extensible, 2 and
// 0x11 ADPCM ...; 0 when there is none).
double checkWavHeader(int fd, const std::string& path, bool& isWav, unsigned& formatTag) {
    unsigned char riff[12];
    formatTag = 0;
    isWav = readAt(fd, riff, sizeof riff, 0) && std::memcmp(riff, "RIFF", 4) == 0 && std::memcmp(riff + 8, "WAVE", 4) == 0;
    if (!isWav) return 0.0;
    std::uint32_t bytesPerSecond = 0;
    off_t pos = 12;
    for (int chunk = 0; chunk < 64; ++chunk) {
        unsigned char head[8];
        if (!readAt(fd, head, sizeof head, pos)) return 0.0;
        const std::uint32_t size = le32(head + 4);
        if (std::memcmp(head, "fmt ", 4) == 0) {
            // Format tag (2 bytes), channels (2), sample rate (4), byte rate (4).
            unsigned char fmt[12];
            if (size < 16 || !readAt(fd, fmt, sizeof fmt, pos + 8)) return 0.0;
            formatTag = unsigned{fmt[0]} | unsigned{fmt[1]} << 8;
            const unsigned channels = unsigned{fmt[2]} | unsigned{fmt[3]} << 8;
            if (channels == 0) throw InputError(path, "", "WAV header gives 0 channels");
            if (le32(fmt + 4) == 0) throw InputError(path, "", "WAV header gives a sample rate of 0 Hz");
            bytesPerSecond = le32(fmt + 8);
        } else if (std::memcmp(head, "data", 4) == 0) {
            if (size == 0 || size == 0xFFFFFFFFu || bytesPerSecond == 0) return 0.0;
            return static_cast<double>(size) / bytesPerSecond;
        }
        pos += 8 + static_cast<off_t>(size) + static_cast<off_t>(size & 1u);
    }
    return 0.0;
}

// What the file system says before aubio tries: a missing or unreadable file,
// a directory, an empty file; and a WAV header aubio would mishandle.
// Returns what checkWavHeader does (0 when it does not apply); `otherFormat`:
// a regular file that is no plain RIFF WAVE (a pipe is read once, by one
// decoder). A WAV of compressed samples (ADPCM, GSM, A-law ...) counts as
// another format: aubio's libav source fails on every packet of an ADPCM WAV
// (about 20 ms of a 74 s piece came through), libsndfile reads it whole.
// WavPack is refused: libsndfile cannot read it, and libav's packets are
// larger than aubio 0.4.9's buffer, so a quarter to two thirds of the music
// would be lost.
double checkReadable(const std::string& path, bool& otherFormat) {
    otherFormat = false;
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);   // a FIFO must not block here
    if (fd < 0) throw InputError(path, "", "cannot open audio file: " + errnoText(errno));
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0) throw InputError(path, "", "cannot open audio file: " + errnoText(errno));
    if (S_ISDIR(st.st_mode)) throw InputError(path, "", "cannot open audio file: it is a directory");
    if (S_ISREG(st.st_mode) && st.st_size == 0) throw InputError(path, "", "audio file is empty");
    if (!S_ISREG(st.st_mode)) return 0.0;
    unsigned char magic[4];
    if (readAt(fd, magic, sizeof magic, 0) && std::memcmp(magic, "wvpk", 4) == 0) {
        throw InputError(path, "", "WavPack cannot be read whole here (the decoder drops part of every block); "
                                   "convert it to FLAC or WAV first");
    }
    bool isWav = false;
    unsigned formatTag = 0;
    const double wavSeconds = checkWavHeader(fd, path, isWav, formatTag);
    constexpr unsigned kPcm = 1, kFloat = 3, kExtensible = 0xFFFE;
    otherFormat = !isWav || (formatTag != kPcm && formatTag != kFloat && formatTag != kExtensible);
    return wavSeconds;
}

// ------------------------------------------------------------ built-in resampler

// Modified Bessel function of the first kind, order 0 (power series).
double besselI0(double x) {
    double sum = 1.0;
    double term = 1.0;
    const double q = 0.25 * x * x;
    for (int k = 1; k < 200; ++k) {
        term *= q / (static_cast<double>(k) * static_cast<double>(k));
        sum += term;
        if (term < sum * 1e-17) break;
    }
    return sum;
}

float dot(const float* a, const float* b, std::size_t n) {
    // Four partial sums: independent chains the compiler can keep in flight.
    float s0 = 0.0f, s1 = 0.0f, s2 = 0.0f, s3 = 0.0f;
    std::size_t k = 0;
    for (; k + 4 <= n; k += 4) {
        s0 += a[k] * b[k];
        s1 += a[k + 1] * b[k + 1];
        s2 += a[k + 2] * b[k + 2];
        s3 += a[k + 3] * b[k + 3];
    }
    for (; k < n; ++k) s0 += a[k] * b[k];
    return (s0 + s1) + (s2 + s3);
}

// Streaming rate converter by band-limited interpolation: a Kaiser-windowed
// sinc low-pass at the lower of the two rates (anti-aliasing when
// downsampling, anti-imaging when upsampling), zero phase (output sample n
// lies at input time n * inRate / outRate exactly), input outside the data
// taken as 0. The ratio outRate/inRate = L/M in lowest terms; with L <= 1024
// one filter row per phase, else 512 rows and linear interpolation between
// neighbours (kernel error ~1e-5).
class SincResampler {
public:
    SincResampler(std::uint32_t inRate, std::uint32_t outRate);

    void push(std::span<const float> input);
    void finish();
    // Writes the output samples that the input so far determines, up to
    // out.size(); returns how many.
    std::size_t pull(std::span<float> out);

private:
    float sampleAt(const float* x) const;
    void compact();

    // Filter: the two rates' lower Nyquist frequency bounds the stop band.
    static constexpr double kHalfWidth = 48.0;        // zero crossings of the lower rate each side
    static constexpr double kAttenuation = 90.0;      // dB, Kaiser design target
    static constexpr std::uint64_t kMaxExactPhases = 1024;
    static constexpr std::uint64_t kInterpolatedPhases = 512;

    std::uint64_t m_up = 1;     // L
    std::uint64_t m_down = 1;   // M
    std::int64_t m_half = 1;    // K: taps each side, 2K in all
    std::size_t m_taps = 2;
    std::uint64_t m_phases = 1; // P
    bool m_exact = true;
    std::vector<float> m_rows;   // (P + 1) rows of m_taps coefficients
    std::vector<float> m_diffs;  // P rows: row p+1 - row p (interpolated mode only)

    std::vector<float> m_buffer;          // input samples from index m_bufferStart on
    std::int64_t m_bufferStart = 0;
    std::int64_t m_inputCount = 0;        // input samples pushed
    bool m_finished = false;
    std::int64_t m_index = 0;             // floor of the next output's input time
    std::uint64_t m_remainder = 0;        // its fraction, in units of 1/L
};

SincResampler::SincResampler(std::uint32_t inRate, std::uint32_t outRate) {
    const std::uint64_t g = std::gcd(std::uint64_t{inRate}, std::uint64_t{outRate});
    m_up = outRate / g;
    m_down = inRate / g;
    const double in = inRate;
    const double lower = std::min(in, static_cast<double>(outRate));
    const double reach = kHalfWidth * in / lower;                  // D, input samples each side
    m_half = static_cast<std::int64_t>(std::ceil(reach));
    m_taps = static_cast<std::size_t>(2 * m_half);
    // Kaiser: transition width (A - 8) / (2.285 * 2 pi * N) of the lower rate for
    // N = 2 * kHalfWidth; the cutoff sits half a transition below Nyquist, so the
    // stop band starts at the lower rate's Nyquist frequency.
    const double transition = (kAttenuation - 8.0) / (2.285 * 2.0 * std::numbers::pi * 2.0 * kHalfWidth);
    const double cutoff = (0.5 - 0.5 * transition) * lower / in;  // cycles per input sample
    const double beta = 0.1102 * (kAttenuation - 8.7);
    const double i0Beta = besselI0(beta);

    m_exact = m_up <= kMaxExactPhases;
    m_phases = m_exact ? m_up : kInterpolatedPhases;
    m_rows.assign((m_phases + 1) * m_taps, 0.0f);
    std::vector<double> row(m_taps);
    for (std::uint64_t p = 0; p <= m_phases; ++p) {
        const double phase = static_cast<double>(p) / static_cast<double>(m_phases);
        double sum = 0.0;
        for (std::size_t j = 0; j < m_taps; ++j) {
            const double d = phase + static_cast<double>(m_half - 1) - static_cast<double>(j);   // input samples from tap to output
            const double r = d / reach;
            double value = 0.0;
            if (std::abs(r) <= 1.0) {
                const double x = 2.0 * cutoff * d;
                const double sinc = x == 0.0 ? 1.0 : std::sin(std::numbers::pi * x) / (std::numbers::pi * x);
                value = 2.0 * cutoff * sinc * besselI0(beta * std::sqrt(1.0 - r * r)) / i0Beta;
            }
            row[j] = value;
            sum += value;
        }
        for (std::size_t j = 0; j < m_taps; ++j) m_rows[p * m_taps + j] = static_cast<float>(row[j] / sum);   // unit gain at DC
    }
    if (!m_exact) {
        m_diffs.resize(m_phases * m_taps);
        for (std::size_t k = 0; k < m_diffs.size(); ++k) m_diffs[k] = m_rows[k + m_taps] - m_rows[k];
    }
    // Input before the first sample is silence: K - 1 zeros lead the buffer.
    m_buffer.assign(static_cast<std::size_t>(m_half - 1), 0.0f);
    m_bufferStart = -(m_half - 1);
}

void SincResampler::push(std::span<const float> input) {
    m_buffer.insert(m_buffer.end(), input.begin(), input.end());
    m_inputCount += static_cast<std::int64_t>(input.size());
}

void SincResampler::finish() {
    if (m_finished) return;
    m_finished = true;
    m_buffer.insert(m_buffer.end(), m_taps, 0.0f);   // silence after the end
}

float SincResampler::sampleAt(const float* x) const {
    if (m_exact) return dot(x, &m_rows[m_remainder * m_taps], m_taps);
    const double position = static_cast<double>(m_remainder) * static_cast<double>(m_phases) / static_cast<double>(m_up);
    const auto p = std::min(static_cast<std::uint64_t>(position), m_phases - 1);
    const auto frac = static_cast<float>(position - static_cast<double>(p));
    return dot(x, &m_rows[p * m_taps], m_taps) + frac * dot(x, &m_diffs[p * m_taps], m_taps);
}

std::size_t SincResampler::pull(std::span<float> out) {
    std::size_t written = 0;
    while (written < out.size()) {
        if (m_finished ? m_index >= m_inputCount : m_index + m_half >= m_inputCount) break;
        const std::int64_t first = m_index - m_half + 1;   // input index of tap 0
        out[written++] = sampleAt(m_buffer.data() + (first - m_bufferStart));
        m_remainder += m_down;
        m_index += static_cast<std::int64_t>(m_remainder / m_up);
        m_remainder %= m_up;
    }
    compact();
    return written;
}

void SincResampler::compact() {
    const std::int64_t keepFrom = m_index - m_half + 1;
    const std::int64_t drop = std::min<std::int64_t>(keepFrom - m_bufferStart, static_cast<std::int64_t>(m_buffer.size()));
    if (drop < 8192 || 2 * drop < static_cast<std::int64_t>(m_buffer.size())) return;
    m_buffer.erase(m_buffer.begin(), m_buffer.begin() + drop);
    m_bufferStart += drop;
}

// ------------------------------------------------------------ progress

// Reports fraction done at most once per permille, below 1 until done().
class ProgressReporter {
public:
    ProgressReporter(const std::function<void(double)>& callback, std::size_t expected)
        : m_callback(callback), m_expected(static_cast<double>(expected)) {}

    void update(std::size_t done) {
        if (!m_callback || m_expected <= 0.0) return;
        const double fraction = std::min(static_cast<double>(done) / m_expected, 0.999);
        const auto permille = static_cast<int>(fraction * 1000.0);
        if (permille <= m_lastPermille) return;
        m_lastPermille = permille;
        m_callback(fraction);
    }
    void done() {
        if (m_callback) m_callback(1.0);
    }

private:
    const std::function<void(double)>& m_callback;
    double m_expected;
    int m_lastPermille = -1;
};

// ------------------------------------------------------------ WAV writing

void putLe(std::vector<std::uint8_t>& out, std::uint64_t value, int bytes) {
    for (int k = 0; k < bytes; ++k) out.push_back(static_cast<std::uint8_t>((value >> (8 * k)) & 0xFFu));
}

void putTag(std::vector<std::uint8_t>& out, const char* tag) {
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<std::uint8_t>(tag[k]));
}

class TempFile {
public:
    explicit TempFile(const std::string& path) : m_path(path), m_place(outputPlace(path)) {
        m_fd = openOutput(m_place);
        if (m_fd < 0) throw InputError(m_path, "", "cannot write WAV file: " + errnoText(errno));
    }
    ~TempFile() {
        if (m_fd >= 0) ::close(m_fd);
        if (!m_committed) discardOutput(m_place);
    }
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;

    void write(const std::uint8_t* data, std::size_t size) {
        std::size_t done = 0;
        while (done < size) {
            const ssize_t n = ::write(m_fd, data + done, size - done);
            if (n < 0) {
                if (errno == EINTR) continue;
                fail(errno);
            }
            done += static_cast<std::size_t>(n);
        }
    }
    void commit() {
        if (::fsync(m_fd) != 0 && errno != EINVAL && errno != EROFS) fail(errno);
        const int fd = m_fd;
        m_fd = -1;
        if (::close(fd) != 0) fail(errno);
        m_committed = true;   // commitOutput removes the temporary if the rename fails
        if (const int error = commitOutput(m_place)) fail(error);
    }

private:
    [[noreturn]] void fail(int error) const { throw InputError(m_path, "", "cannot write WAV file: " + errnoText(error)); }

    std::string m_path;
    OutputPlace m_place;
    int m_fd = -1;
    bool m_committed = false;
};

}  // namespace

// ------------------------------------------------------------ AudioFileReader

struct AudioFileReader::Impl {
    AudioInfo info;
    Source source;
    MatrixPtr block;                 // channels x kSourceHop
    std::vector<float> mono;         // the last block mixed down
    std::size_t monoPos = 0;
    std::size_t monoCount = 0;
    std::optional<SincResampler> resampler;
    bool aubioResamples = false;
    bool sourceDone = false;
    std::size_t sourceFrames = 0;    // frames read from the source
    std::size_t framesOut = 0;       // samples delivered by read()
    bool reachedEnd = false;         // read() has come to the end of the file
    double announcedSeconds = 0.0;   // s, the length the file's header announces
    std::size_t expected = 0;

    void pullBlock();
    bool resync();
    std::size_t pendingSilence = 0;  // frames of a damaged stretch still to give as silence
    std::size_t damagedParts = 0;    // stretches the decoder lost and found again
    std::size_t damagedFrames = 0;   // frames (file rate) read as silence there
    std::size_t lastDamageEnd = 0;   // frame the last skip went on from
    double firstDamage = 0.0;        // s, where the first lost stretch begins
    std::size_t nonFinite = 0;   // NaN or infinite samples read as 0 (over all channels)
    std::size_t decodeErrors = 0;   // blocks whose decoding the decoder reported an error in
};

// libsndfile gives up on a FLAC or Ogg file at its first damaged frame, and
// cannot seek from there (neither can libav). A fresh decoder can: the file
// is opened again a tenth of a second past the position reached, then twice
// as far while the seek fails (it fails inside the damage), and the stretch
// skipped is read as silence, so the rest of the music keeps its time. False
// when no later position opens (the end of the file is damaged or missing).
bool AudioFileReader::Impl::resync() {
    if (!source.isSndfile() || !(info.fileRate > 0.0)) return false;
    const std::size_t total = source.durationFrames();
    auto step = static_cast<std::size_t>(0.1 * info.fileRate);
    constexpr int kMaxTries = 16;   // 0.1 s doubled: past an hour of damage
    for (int tries = 0; tries < kMaxTries; ++tries, step *= 2) {
        const std::size_t to = sourceFrames + step;
        if (to >= total) return false;
        std::string ignored;
        Source fresh = Source::open(info.path, 0, true, ignored);
        if (!fresh.isSndfile() || fresh.channels() != static_cast<uint_t>(info.channels)) return false;
        const CaptureAubioErrors capture;   // the failed seeks' messages
        if (!fresh.seek(static_cast<uint_t>(to))) continue;
        source = std::move(fresh);
        // A stretch that begins where the last one ended is the same one.
        if (damagedParts == 0) firstDamage = static_cast<double>(sourceFrames) / info.fileRate;
        if (damagedParts == 0 || sourceFrames != lastDamageEnd) ++damagedParts;
        pendingSilence = to - sourceFrames;
        damagedFrames += pendingSilence;
        lastDamageEnd = to;
        return true;
    }
    return false;
}

void AudioFileReader::Impl::pullBlock() {
    uint_t got = 0;
    const bool silence = pendingSilence > 0;   // a damaged stretch skipped (resync)
    if (silence) {
        got = static_cast<uint_t>(std::min<std::size_t>(pendingSilence, kSourceHop));
        pendingSilence -= got;
        std::fill_n(mono.begin(), got, 0.0f);
    } else {
        {
            // A damaged packet makes aubio print a line per packet: counted for
            // the note instead (a bad ADPCM WAV gave 403 lines).
            const CaptureAubioErrors capture;
            source.read(block.get(), &got);
            if (!capture.text().empty()) ++decodeErrors;
        }
        got = std::min(got, kSourceHop);
        const auto channels = static_cast<std::size_t>(info.channels);
        const float scale = 1.0f / static_cast<float>(channels);
        for (uint_t i = 0; i < got; ++i) {
            float sum = 0.0f;
            for (std::size_t c = 0; c < channels; ++c) {
                const float v = block->data[c][i];
                // A float file can hold NaN or infinity, which would poison every
                // spectrum it touches: such a sample is silence (counted, reported).
                if (std::isfinite(v)) {
                    sum += v;
                } else {
                    ++nonFinite;
                }
            }
            mono[i] = channels == 1 ? sum : sum * scale;
        }
    }
    monoPos = 0;
    monoCount = got;
    sourceFrames += got;
    // Short of the length announced (by over a second): damage, unless no
    // later part of the file can be read either.
    const auto second = static_cast<std::size_t>(info.fileRate);
    if (!silence && got < kSourceHop && !(sourceFrames + second < source.durationFrames() && resync())) sourceDone = true;
    if (resampler) {
        resampler->push(std::span<const float>(mono.data(), got));
        monoCount = 0;
        if (sourceDone) resampler->finish();
    }
}

AudioFileReader::AudioFileReader(const std::string& path, ResampleMethod method) : m_impl(std::make_unique<Impl>()) {
    Impl& d = *m_impl;
    d.info.path = path;
    bool otherFormat = false;
    const double wavSeconds = checkReadable(path, otherFormat);

    std::string errors;
    Source native = Source::open(path, 0, otherFormat, errors);
    if (!native) {
        const std::string reason = aubioReason(errors);
        throw InputError(path, "", "not an audio file that can be decoded" + (reason.empty() ? "" : " (" + reason + ")"));
    }
    const uint_t fileRate = native.rate();
    const uint_t channels = native.channels();
    if (fileRate == 0) throw InputError(path, "", "audio file has a sample rate of 0 Hz");
    if (fileRate < kMinFileRate) {
        throw InputError(path, "", "audio file has a sample rate of " + std::to_string(fileRate) + " Hz, below the " +
                                       std::to_string(kMinFileRate) + " Hz that can carry music");
    }
    if (channels == 0) throw InputError(path, "", "audio file has no channels");
    if (channels > 65535) throw InputError(path, "", "audio file has " + std::to_string(channels) + " channels, more than 65535");
    d.info.fileRate = fileRate;
    d.info.channels = static_cast<int>(channels);
    d.info.duration = static_cast<double>(native.durationFrames()) / fileRate;
    d.announcedSeconds = std::max(d.info.duration, wavSeconds);
    d.expected = static_cast<std::size_t>(std::llround(d.info.duration * kAnalysisRate));

    const auto analysisRate = static_cast<uint_t>(kAnalysisRate);
    if (fileRate == analysisRate) {
        d.source = std::move(native);
    } else {
        // aubio converts only through the generic source (libav's resampler).
        if (method == ResampleMethod::Automatic && !native.isSndfile()) {
            Source converted = Source::open(path, analysisRate, false, errors);
            if (converted && converted.rate() == analysisRate && converted.channels() == channels) {
                d.source = std::move(converted);
                d.aubioResamples = true;
            }
        }
        if (!d.source) {
            if (fileRate > kMaxBuiltinRate) {
                throw InputError(path, "", "sample rate of " + std::to_string(fileRate) +
                                               " Hz is above the 1000000 Hz the resampler takes");
            }
            d.source = std::move(native);
            d.resampler.emplace(fileRate, analysisRate);
        }
    }
    d.block.reset(new_fmat(channels, kSourceHop));
    if (!d.block) throw InputError(path, "", "cannot allocate a block of " + std::to_string(channels) + " channels");
    d.mono.assign(kSourceHop, 0.0f);

    d.pullBlock();
    // (A file damaged from its start may give silence first and music after.)
    if (d.sourceFrames == 0 && d.pendingSilence == 0) throw InputError(path, "", "audio file holds no samples");
}

AudioFileReader::~AudioFileReader() = default;
AudioFileReader::AudioFileReader(AudioFileReader&&) noexcept = default;
AudioFileReader& AudioFileReader::operator=(AudioFileReader&&) noexcept = default;

const AudioInfo& AudioFileReader::info() const { return m_impl->info; }
std::size_t AudioFileReader::framesRead() const { return m_impl->framesOut; }
std::size_t AudioFileReader::expectedFrames() const { return m_impl->expected; }
bool AudioFileReader::aubioResamples() const { return m_impl->aubioResamples; }

std::string AudioFileReader::truncationNote() const {
    const Impl& d = *m_impl;
    if (!d.reachedEnd) return {};
    std::string note;
    const double got = static_cast<double>(d.framesOut) / kAnalysisRate;   // s
    const double announced = d.announcedSeconds;                           // s
    if (announced - got > std::max(1.0, 0.05 * announced)) {
        char text[160];
        std::snprintf(text, sizeof text,
                      ": decoding stops after %.1f s of the %.1f s its header announces (the file is cut short or damaged); "
                      "using the %.1f s there",
                      got, announced, got);
        note = d.info.path + text;
    }
    if (d.damagedParts > 0) {
        char text[200];
        std::snprintf(text, sizeof text, "%zu damaged %s from %.1f s on, %.1f s in all, skipped (read as silence)",
                      d.damagedParts, d.damagedParts == 1 ? "stretch" : "stretches", d.firstDamage,
                      static_cast<double>(d.damagedFrames) / d.info.fileRate);
        note += note.empty() ? d.info.path + ": " : "; ";
        note += text;
    }
    if (d.decodeErrors > 0) {
        note += note.empty() ? d.info.path + ": " : "; ";
        note += "the decoder reported errors in " + std::to_string(d.decodeErrors) + (d.decodeErrors == 1 ? " block" : " blocks");
    }
    if (d.nonFinite > 0) {
        note += note.empty() ? d.info.path + ": " : "; ";
        note += std::to_string(d.nonFinite) + " samples are not numbers (NaN or infinite); read as silence";
    }
    return note;
}

std::size_t AudioFileReader::read(std::span<float> out) {
    Impl& d = *m_impl;
    std::size_t written = 0;
    while (written < out.size()) {
        if (d.resampler) {
            const std::size_t n = d.resampler->pull(out.subspan(written));
            written += n;
            if (n > 0) continue;
            if (d.sourceDone) break;
            d.pullBlock();
        } else {
            if (d.monoPos < d.monoCount) {
                const std::size_t n = std::min(out.size() - written, d.monoCount - d.monoPos);
                std::copy_n(d.mono.begin() + static_cast<std::ptrdiff_t>(d.monoPos), n, out.begin() + static_cast<std::ptrdiff_t>(written));
                d.monoPos += n;
                written += n;
                continue;
            }
            if (d.sourceDone) break;
            d.pullBlock();
        }
    }
    d.framesOut += written;
    if (written < out.size()) d.reachedEnd = true;
    return written;
}

std::vector<float> readAudioFile(const std::string& path, const std::function<void(double fraction)>& progress,
                                 std::string* truncation) {
    AudioFileReader reader(path);
    ProgressReporter reporter(progress, reader.expectedFrames());
    std::vector<float> samples;
    samples.reserve(reader.expectedFrames() + kSourceHop);
    constexpr std::size_t kChunk = 1 << 16;
    for (;;) {
        const std::size_t old = samples.size();
        samples.resize(old + kChunk);
        const std::size_t n = reader.read(std::span<float>(samples.data() + old, kChunk));
        samples.resize(old + n);
        if (n == 0) break;
        reporter.update(samples.size());
    }
    reporter.done();
    if (truncation) *truncation = reader.truncationNote();
    return samples;
}

// ------------------------------------------------------------ streaming

void streamFile(AudioFileReader& reader, AudioSink& sink, std::size_t blockSize, const std::function<void(double)>& progress) {
    if (blockSize == 0) throw InputError(reader.info().path, "block size", "must be at least 1 sample");
    ProgressReporter reporter(progress, reader.expectedFrames());
    std::vector<float> buffer(blockSize);
    for (;;) {
        const std::size_t start = reader.framesRead();
        const std::size_t n = reader.read(buffer);
        if (n == 0) break;
        sink.process(AudioBlock{std::span<const float>(buffer.data(), n), static_cast<double>(start) / kAnalysisRate});
        reporter.update(reader.framesRead());
    }
    sink.finish();
    reporter.done();
}

// ------------------------------------------------------------ WAV writing

void writeWav(const std::string& path, std::span<const float> mono, double rate, WavSampleFormat format) {
    writeWav(path, mono, 1, rate, format);
}

namespace {

// The RIFF size of a WAV file (all but its first 8 bytes) holding dataBytes
// of samples; it must fit 32 bits.
std::uint64_t riffSize(WavSampleFormat format, std::uint64_t dataBytes) {
    const bool isFloat = format == WavSampleFormat::Float32;
    const std::uint64_t fmtBytes = isFloat ? 18 : 16;
    const std::uint64_t factBytes = isFloat ? 12 : 0;
    return 4 + (8 + fmtBytes) + factBytes + (8 + dataBytes);
}

std::uint64_t bytesPerSample(WavSampleFormat format) { return format == WavSampleFormat::Float32 ? 4 : 2; }

}  // namespace

double maxWavSeconds(double rate, WavSampleFormat format) {
    const auto header = static_cast<double>(riffSize(format, 0));
    return (static_cast<double>(0xFFFFFFFFu) - header) / static_cast<double>(bytesPerSample(format)) / rate;
}

void writeWav(const std::string& path, std::span<const float> interleaved, int channels, double rate, WavSampleFormat format) {
    if (channels < 1 || channels > 65535) {
        throw InputError(path, "", "cannot write WAV file: " + std::to_string(channels) + " channels, expected 1..65535");
    }
    const auto channelCount = static_cast<std::size_t>(channels);
    if (interleaved.size() % channelCount != 0) {
        throw InputError(path, "", "cannot write WAV file: " + std::to_string(interleaved.size()) +
                                       " samples do not make whole frames of " + std::to_string(channels) + " channels");
    }
    if (!(rate >= 1.0 && rate <= 4294967295.0) || rate != std::round(rate)) {
        throw InputError(path, "", "cannot write WAV file: sample rate " + std::to_string(rate) +
                                       " Hz is not a whole number in 1..4294967295");
    }
    const bool isFloat = format == WavSampleFormat::Float32;
    const std::uint64_t sampleBytes = bytesPerSample(format);
    const std::uint64_t blockAlign = sampleBytes * channelCount;
    const auto sampleRate = static_cast<std::uint64_t>(rate);
    const std::uint64_t byteRate = sampleRate * blockAlign;
    const std::uint64_t dataBytes = interleaved.size() * sampleBytes;
    const std::uint64_t fmtBytes = isFloat ? 18 : 16;
    const std::uint64_t riffBytes = riffSize(format, dataBytes);
    if (blockAlign > 0xFFFF || byteRate > 0xFFFFFFFFu || riffBytes > 0xFFFFFFFFu) {
        throw InputError(path, "", "cannot write WAV file: too much data for the format (4 GiB at most)");
    }

    std::vector<std::uint8_t> header;
    putTag(header, "RIFF");
    putLe(header, riffBytes, 4);
    putTag(header, "WAVE");
    putTag(header, "fmt ");
    putLe(header, fmtBytes, 4);
    putLe(header, isFloat ? 3 : 1, 2);   // WAVE_FORMAT_IEEE_FLOAT / WAVE_FORMAT_PCM
    putLe(header, channelCount, 2);
    putLe(header, sampleRate, 4);
    putLe(header, byteRate, 4);
    putLe(header, blockAlign, 2);
    putLe(header, sampleBytes * 8, 2);
    if (isFloat) {
        putLe(header, 0, 2);   // cbSize
        putTag(header, "fact");
        putLe(header, 4, 4);
        putLe(header, interleaved.size() / channelCount, 4);
    }
    putTag(header, "data");
    putLe(header, dataBytes, 4);

    TempFile file(path);
    file.write(header.data(), header.size());
    std::vector<std::uint8_t> chunk;
    constexpr std::size_t kChunkSamples = 1 << 15;
    chunk.reserve(kChunkSamples * 4);
    for (std::size_t begin = 0; begin < interleaved.size(); begin += kChunkSamples) {
        chunk.clear();
        const std::size_t end = std::min(interleaved.size(), begin + kChunkSamples);
        for (std::size_t k = begin; k < end; ++k) {
            const float x = std::isfinite(interleaved[k]) ? interleaved[k] : 0.0f;
            if (isFloat) {
                std::uint32_t bits = 0;
                std::memcpy(&bits, &x, sizeof bits);
                putLe(chunk, bits, 4);
            } else {
                const long value = std::lround(static_cast<double>(std::clamp(x, -1.0f, 1.0f)) * 32767.0);
                putLe(chunk, static_cast<std::uint16_t>(static_cast<std::int16_t>(value)), 2);
            }
        }
        file.write(chunk.data(), chunk.size());
    }
    file.commit();
}

}  // namespace swarmpaint::music
