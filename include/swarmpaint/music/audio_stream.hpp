#pragma once
// Streaming audio: a source hands blocks of mono samples at kAnalysisRate to a
// sink, the same way for a file (streamFile) and, later, for live input.

#include "swarmpaint/music/audio.hpp"

#include <cstddef>
#include <functional>
#include <span>

namespace swarmpaint::music {

struct AudioBlock {
    std::span<const float> samples;   // mono, at kAnalysisRate; valid only during process()
    double time = 0.0;                // s of the first sample, from the start of the stream
};

// Receives consecutive blocks (any size >= 1; sizes may vary from block to
// block) and, once, the end of the stream.
class AudioSink {
public:
    virtual ~AudioSink() = default;
    virtual void process(const AudioBlock& block) = 0;
    virtual void finish() {}
};

// Reads `reader` from where it stands to the end in blocks of `blockSize`
// samples (the last one may be shorter), hands each to sink.process(), then
// calls sink.finish(). Block times count from the start of the file.
// `progress` (if set) gets the fraction done, 0..1, non-decreasing, at most
// about a thousand times, last with 1. Throws InputError when blockSize is 0;
// exceptions from the sink pass through (finish() is then not called).
void streamFile(AudioFileReader& reader, AudioSink& sink, std::size_t blockSize,
                const std::function<void(double)>& progress = {});

}  // namespace swarmpaint::music
