#pragma once
// Mutes file descriptor 2 while one lives. For third-party libraries that
// print their own diagnostics while probing (aubio's decoders, ALSA and
// PulseAudio under RtAudio) where we report the problem in one line of ours.
// Nested and concurrent scopes (the music loader's thread opening a file
// while the UI thread opens the sound card) share one redirection: the first
// to enter mutes, the last to leave restores, so stderr is never lost.
// Anything written to stderr meanwhile, from any thread, is dropped: keep the
// scopes short (opening a file or a device).

namespace swarmpaint {

class QuietStderr {
public:
    QuietStderr();
    ~QuietStderr();
    QuietStderr(const QuietStderr&) = delete;
    QuietStderr& operator=(const QuietStderr&) = delete;
};

}  // namespace swarmpaint
