// The pieces of live playback: the audio player (its silent clock when there
// is no sound card, the callback's copy) and the background loader.
#include "swarmpaint/app/audio_player.hpp"
#include "swarmpaint/app/music_loader.hpp"
#include "swarmpaint/music/midi_file.hpp"

#include "testing.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace swarmpaint::app {
namespace {

TEST(AudioPlayer, SilentClockPlaysPausesAndSeeks) {
    AudioPlayer player(/*useDevice=*/false);
    EXPECT_EQ(player.output(), AudioPlayer::Output::Silent);
    EXPECT_FALSE(player.notice().empty());
    player.load(std::vector<float>(44100 * 2, 0.1f), 44100.0);
    EXPECT_DOUBLE_EQ(player.duration(), 2.0);
    EXPECT_DOUBLE_EQ(player.position(), 0.0);
    player.play();
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    const double moved = player.position();
    EXPECT_GT(moved, 0.0);
    player.pause();
    const double held = player.position();
    EXPECT_GE(held, moved);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_DOUBLE_EQ(player.position(), held);   // paused: the clock stands
    player.seek(1.5);
    EXPECT_DOUBLE_EQ(player.position(), 1.5);
    player.seek(99.0);
    EXPECT_DOUBLE_EQ(player.position(), 2.0);   // clamped to the piece
    EXPECT_TRUE(player.finished());
}

TEST(AudioPlayer, TheCallbackCopiesTheSamplesWithTheGainThenSilence) {
    AudioPlayer player(false);
    player.load({0.5f, -0.5f, 0.25f}, 44100.0);
    player.setVolume(0.5);
    float out[8] = {9, 9, 9, 9, 9, 9, 9, 9};
    player.fill(out, 4, 2);   // paused: silence
    for (float v : out) EXPECT_EQ(v, 0.0f);
    player.play();
    player.fill(out, 4, 2);
    const float want[8] = {0.25f, 0.25f, -0.25f, -0.25f, 0.125f, 0.125f, 0.0f, 0.0f};
    for (int i = 0; i < 8; ++i) EXPECT_FLOAT_EQ(out[i], want[i]) << i;
}

TEST(MusicLoader, LoadsInTheBackgroundAndReportsErrors) {
    const auto dir = swarmpaint::testing::scratchDir("loader");
    music::MidiFile m;
    for (int k = 0; k < 4; ++k) {
        for (int p : {60, 64, 67}) m.notes.push_back({1.0 * k, 1.0 * k + 0.9, p, 80, 0, 0});
    }
    m.duration = 4.0;
    music::writeMidiFile((dir / "c.mid").string(), m);
    MusicLoader loader;
    ASSERT_TRUE(loader.start((dir / "c.mid").string()));
    for (int i = 0; i < 3000 && loader.busy(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_FALSE(loader.busy());
    auto result = loader.takeResult();
    ASSERT_TRUE(result);
    EXPECT_GT(result->audio.size(), 4u * 44100u);   // played through the synth, kept for playback
    EXPECT_FALSE(result->analysis.segments.empty());
    EXPECT_FALSE(loader.takeResult());              // handed out once

    ASSERT_TRUE(loader.start((dir / "missing.mid").string()));
    for (int i = 0; i < 3000 && loader.busy(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    const auto error = loader.takeError();
    ASSERT_TRUE(error);
    EXPECT_NE(error->find("no such file"), std::string::npos) << *error;
    EXPECT_FALSE(loader.takeResult());
}

}  // namespace
}  // namespace swarmpaint::app
