// swarmpaint render / gallery / synth: music in, paintings (and videos) out.
#include "commands.hpp"
#include "frames.hpp"

#include "swarmpaint/app/music_run.hpp"
#include "swarmpaint/app/progress.hpp"
#include "swarmpaint/core/error.hpp"
#include "swarmpaint/core/file.hpp"
#include "swarmpaint/mapping/palette.hpp"
#include "swarmpaint/music/audio.hpp"
#include "swarmpaint/music/synth.hpp"
#include "swarmpaint/sim/assets.hpp"
#include "swarmpaint/sim/trace.hpp"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <unistd.h>

namespace swarmpaint::app {
namespace {

using Clock = std::chrono::steady_clock;

LoadedMusic loadWithProgress(const MusicPaintOptions& o) {
    MusicLoadOptions lo;
    lo.online = o.online;
    lo.viaAudio = o.viaAudio;
    std::unique_ptr<ProgressBar> bar;
    std::string stage;
    LoadedMusic m = loadMusic(o.musicPath, lo, [&](double f, const char* s) {
        if (o.quiet) return;
        if (stage != s) {
            if (bar) bar->finish();
            stage = s;
            bar = std::make_unique<ProgressBar>(stage, 1.0, true);
        }
        bar->update(f);
    });
    if (bar) bar->finish();
    if (m.analysis.duration <= 0.0) throw InputError(o.musicPath, "", "the music is empty (0 s)");
    warn(m.warning);
    return m;
}

// The scenario of a music painting: the default 20 m canvas, the setup's
// robots on the authors' starting line (or at random), no keyframes (the
// music gives the densities).
sim::Scenario musicScenario(const MusicPaintOptions& o, const LoadedMusic& m, const sim::RobotSetup& setup) {
    sim::Scenario s;
    s.name = std::filesystem::path(m.path).stem().string();
    s.description = "painted from " + m.title;
    s.sourceFile = m.path;
    s.layout = o.randomLayout ? sim::Layout::Random : sim::Layout::Line;
    applyOverrides(s, o.scenario, &setup);
    if (o.paintRate) s.paintRate = *o.paintRate;
    // The whole piece, or its first --seconds: not past its end.
    s.duration = o.scenario.seconds ? std::min(*o.scenario.seconds, m.analysis.duration) : m.analysis.duration;
    sim::validate(s);
    return s;
}

// The files a music painting reads: the music, a setup file, a mapping file.
std::vector<NamedPath> musicInputs(const MusicPaintOptions& o) {
    std::vector<NamedPath> inputs{{"the music", o.musicPath}};
    std::error_code ec;
    if (o.scenario.setup && std::filesystem::exists(*o.scenario.setup, ec)) inputs.push_back({"the setup file", *o.scenario.setup});
    if (o.mappingFile) inputs.push_back({"the mapping file", *o.mappingFile});
    return inputs;
}

// The setup of a music painting (o.scenario.setup or kDefaultSetup).
sim::RobotSetup paintSetup(const MusicPaintOptions& o) {
    return sim::loadSetupArgument(o.scenario.setup ? *o.scenario.setup : std::to_string(kDefaultSetup));
}

mapping::MappingSettings paintSettings(const MusicPaintOptions& o) {
    return o.mappingFile ? mapping::loadMappingSettings(*o.mappingFile) : mapping::MappingSettings{};
}

// The painter of a music painting; it depends on the canvas, not the robots.
mapping::MusicPainter makePainter(const mapping::MappingSettings& settings, const LoadedMusic& m, const sim::Scenario& s) {
    mapping::MusicPainter painter(settings, bundledPalette(), s.canvas);
    painter.setMusic(m.analysis);
    return painter;
}

// The containers OpenCV's FFmpeg writer takes with the codecs we ask for.
void checkVideoName(const std::string& path) {
    const std::string ext = lowerExtension(path);
    if (resolveOutput(path).direct) throw InputError(path, "", "a video is written into a file, not into a device or pipe");
    if (ext != ".mp4" && ext != ".avi") {
        throw InputError(path, "", "videos are written as .mp4 (MPEG-4) or .avi (Motion JPEG), not '" + ext + "'");
    }
}

// A time-lapse written through OpenCV into a temporary file beside the
// target, renamed into place when complete.
class VideoOut {
public:
    VideoOut(const std::string& path, double fps, int width, int height) : m_path(path) {
        checkVideoName(path);                               // a file named .mp4 or .avi
        m_target = resolveOutput(path).target;             // follows a symlink to the file it names
        const auto p = std::filesystem::absolute(m_target);
        m_temp = (p.parent_path() / ("." + p.stem().string() + ".tmp-" + std::to_string(::getpid()) +
                                     p.extension().string()))
                     .string();
        trackTemporary(m_temp);   // removed if the render is stopped (Ctrl-C)
        const std::string ext = lowerExtension(path);
        const int fourcc = ext == ".avi" ? cv::VideoWriter::fourcc('M', 'J', 'P', 'G')
                                         : cv::VideoWriter::fourcc('m', 'p', '4', 'v');
        // Even sizes: most encoders need them.
        m_size = cv::Size(width & ~1, height & ~1);
        // FFmpeg directly: OpenCV's other backends print warnings of their own.
        m_writer.open(m_temp, cv::CAP_FFMPEG, fourcc, fps, m_size);
        if (!m_writer.isOpened()) {
            untrackTemporary(m_temp);   // no destructor runs for a constructor that throws
            throw InputError(path, "", "cannot write the video (OpenCV's FFmpeg writer refused '" + ext + "')");
        }
    }
    ~VideoOut() {
        if (m_writer.isOpened()) m_writer.release();
        if (!m_done) std::filesystem::remove(m_temp, m_ec);
        untrackTemporary(m_temp);
    }
    void add(const canvas::Image8& rgb) {
        cv::Mat in(rgb.height, rgb.width, CV_8UC3, const_cast<std::uint8_t*>(rgb.rgb.data()));
        cv::cvtColor(in(cv::Rect(0, 0, m_size.width, m_size.height)), m_bgr, cv::COLOR_RGB2BGR);
        m_writer.write(m_bgr);
        ++m_frames;
    }
    void commit() {
        m_writer.release();
        std::filesystem::rename(m_temp, m_target, m_ec);
        if (m_ec) throw InputError(m_path, "", "cannot move the finished video into place: " + m_ec.message());
        m_done = true;
    }
    int frames() const { return m_frames; }

private:
    std::string m_path, m_target, m_temp;
    cv::VideoWriter m_writer;
    cv::Size m_size;
    cv::Mat m_bgr;
    int m_frames = 0;
    bool m_done = false;
    std::error_code m_ec;
};

}  // namespace

int runRender(const RenderOptions& o) {
    // Check everything cheap before the long analysis.
    const mapping::MappingSettings settings = paintSettings(o.paint);
    const sim::RobotSetup setup = paintSetup(o.paint);
    const std::string out = o.out ? *o.out : defaultPngName(std::filesystem::path(o.paint.musicPath).stem().string(), "painting");
    std::vector<NamedPath> outputs{{"--out", out, ".png"}};
    if (o.trace) outputs.push_back({"--trace", *o.trace});
    if (o.video) outputs.push_back({"--video", *o.video});
    if (o.video) checkVideoName(*o.video);
    checkOutputs(musicInputs(o.paint), outputs);

    const auto start = Clock::now();
    const LoadedMusic music = loadWithProgress(o.paint);
    const sim::Scenario scenario = musicScenario(o.paint, music, setup);
    MusicRun run(scenario, makePainter(settings, music, scenario));
    const auto analysed = Clock::now();

    std::unique_ptr<sim::TraceWriter> trace;
    if (o.trace) trace = std::make_unique<sim::TraceWriter>(*o.trace);
    std::unique_ptr<VideoOut> video;
    const auto& spec = run.simulation().canvas().spec();
    long long framesWanted = 0;
    if (o.video) {
        video = std::make_unique<VideoOut>(*o.video, o.videoFps, spec.widthPx, spec.heightPx);
        framesWanted = std::max<long long>(2, std::llround(o.videoSeconds * o.videoFps));
    }

    const auto steps = static_cast<long long>(std::ceil(scenario.duration / scenario.dt - 1e-9));
    ProgressBar bar("painting", scenario.duration, !o.paint.quiet);
    long long nextFrame = 0;
    for (long long k = 0; k < steps; ++k) {
        run.step();
        if (trace && k % o.traceEvery == 0) trace->write(run.simulation());
        // Frame f shows the painting after step round(f * steps / (frames - 1)).
        while (video && nextFrame < framesWanted && (k + 1) * (framesWanted - 1) >= nextFrame * steps) {
            video->add(paintingWithRobots(run.simulation()));
            ++nextFrame;
        }
        if ((k & 63) == 0) bar.update(run.time());
    }
    bar.finish();
    const double paintWall = std::chrono::duration<double>(Clock::now() - analysed).count();
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();

    canvas::writePng(out, run.simulation().canvas().toImage(), musicRunMetadata(run, music));
    if (trace) trace->commit();
    if (video) video->commit();
    const std::size_t changes = run.painter().events().size();
    std::fprintf(reportStream(), "%s: %s, %s, %zu chord %s\n", music.title.c_str(),
                music::keyName(music.analysis).c_str(), music::tempoName(music.analysis).c_str(), changes,
                changes == 1 ? "change" : "changes");
    std::fprintf(reportStream(), "wrote %s (%dx%d px, %zu %s, %.1f s of music painted in %.2f s, %.0fx real time; %.2f s in all)\n",
                std::filesystem::absolute(out).c_str(), spec.widthPx, spec.heightPx, scenario.robots.size(),
                scenario.robots.size() == 1 ? "robot" : "robots",
                run.time(), paintWall, paintWall > 0.0 ? run.time() / paintWall : 0.0, wall);
    if (o.trace) std::fprintf(reportStream(), "wrote %s\n", std::filesystem::absolute(*o.trace).c_str());
    if (video) {
        std::fprintf(reportStream(), "wrote %s (%d frames, %.1f s at %.0f fps)\n", std::filesystem::absolute(*o.video).c_str(),
                    video->frames(), video->frames() / o.videoFps, o.videoFps);
    }
    return 0;
}

int runGallery(const GalleryOptions& o) {
    std::vector<int> numbers = o.setups;
    if (numbers.empty()) {
        for (int n = 1; n <= 13; ++n) numbers.push_back(n);
    }
    std::vector<sim::RobotSetup> setups;
    for (const int n : numbers) setups.push_back(sim::loadSetup(n));   // fail early on a bad number
    const mapping::MappingSettings settings = paintSettings(o.paint);
    checkOutputs(musicInputs(o.paint), {{"--out", o.out, ".png"}});

    const LoadedMusic music = loadWithProgress(o.paint);
    MusicPaintOptions paint = o.paint;
    paint.scenario.widthPx = o.tilePx;
    std::vector<canvas::Image8> tiles;
    std::vector<std::string> labels;
    std::vector<sim::Scenario> scenarios;
    for (const auto& setup : setups) scenarios.push_back(musicScenario(paint, music, setup));
    // The robots differ, the canvas (all the painter depends on) does not.
    const mapping::MusicPainter painter = makePainter(settings, music, scenarios.front());
    ProgressBar bar("painting", scenarios.front().duration * static_cast<double>(scenarios.size()), !o.paint.quiet);
    double done = 0.0;
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
        const sim::Scenario& scenario = scenarios[i];
        MusicRun run(scenario, painter);
        const auto steps = static_cast<long long>(std::ceil(scenario.duration / scenario.dt - 1e-9));
        for (long long k = 0; k < steps; ++k) {
            run.step();
            if ((k & 255) == 0) bar.update(done + run.time());
        }
        done += run.time();
        tiles.push_back(run.simulation().canvas().toImage());
        char label[96];
        std::snprintf(label, sizeof label, "Setup %d: N=%zu L=%g w=%g", numbers[i], scenario.robots.size(), scenario.L,
                      scenario.trailWidth);
        labels.emplace_back(label);
    }
    bar.finish();
    int columns = o.columns;
    if (columns <= 0) columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(tiles.size()))));
    const std::string title = music.title + "  (" + music::keyName(music.analysis) + ", " +
                              music::tempoName(music.analysis) + ")";
    canvas::writePng(o.out, contactSheet(tiles, labels, columns, title),
                     {{"Software", "swarmpaint"}, {"Title", "gallery of " + music.title}, {"swarmpaint:music", music.path}});
    std::fprintf(reportStream(), "wrote %s (%zu setup%s)\n", std::filesystem::absolute(o.out).c_str(), tiles.size(), tiles.size() == 1 ? "" : "s");
    return 0;
}

int runWheel(const WheelOptions& o) {
    std::vector<NamedPath> inputs;
    if (o.mappingFile) inputs.push_back({"the mapping file", *o.mappingFile});
    checkOutputs(inputs, {{"--out", o.out, ".png"}});
    const auto key = music::parseKey(o.key);
    if (!key) throw InputError("", "--key", "expected a key such as 'C major' or 'F# minor', got '" + o.key + "'");
    const mapping::MappingSettings settings =
        o.mappingFile ? mapping::loadMappingSettings(*o.mappingFile) : mapping::MappingSettings{};
    const auto palette = bundledPalette();
    canvas::writePng(o.out, chordWheelPicture(settings, palette, *key, o.sizePx),
                     {{"Software", "swarmpaint"}, {"Title", "chord wheel in " + music::toString(*key)}});
    std::fprintf(reportStream(), "wrote %s\n", std::filesystem::absolute(o.out).c_str());
    return 0;
}

int runSynth(const SynthCommandOptions& o) {
    requireInputFile(o.midiPath);
    checkOutputs({{"the MIDI file", o.midiPath}}, {{"--out", o.out, ".wav"}});
    if (!looksLikeMidi(o.midiPath)) {
        throw InputError(o.midiPath, "", "not a MIDI file (no MThd header)");
    }
    const music::MidiFile midi = readMidiWithNotes(o.midiPath);
    // Refused before hours of synthesis and gigabytes of memory, not after
    // (with room for the last notes' release, which the synth adds).
    constexpr double kReleaseRoom = 10.0;   // s
    const double longest = music::maxWavSeconds(music::kAnalysisRate);
    if (midi.duration + kReleaseRoom > longest) {
        char text[160];
        std::snprintf(text, sizeof text, "lasts %.1f h; a WAV file holds at most %.1f h of 16-bit mono audio at %.0f Hz",
                      midi.duration / 3600.0, longest / 3600.0, music::kAnalysisRate);
        throw InputError(o.midiPath, "", text);
    }
    ProgressBar bar("synthesising", 1.0, !o.quiet);
    const std::vector<float> audio = music::synthesize(midi, {}, [&](double f) { bar.update(f); });
    bar.finish();
    music::writeWav(o.out, audio, music::kAnalysisRate);
    std::fprintf(reportStream(), "wrote %s (%.1f s, mono, %.0f Hz)\n", std::filesystem::absolute(o.out).c_str(),
                static_cast<double>(audio.size()) / music::kAnalysisRate, music::kAnalysisRate);
    return 0;
}

}  // namespace swarmpaint::app
