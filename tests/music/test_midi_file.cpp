#include "swarmpaint/music/midi_file.hpp"

#include "swarmpaint/core/error.hpp"
#include "testing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <random>
#include <string>
#include <tuple>
#include <vector>

namespace swarmpaint::music {
namespace {

using Bytes = std::vector<std::uint8_t>;

// ------------------------------------------------------------ SMF builder

void putBe(Bytes& out, std::uint32_t value, int bytes) {
    for (int shift = 8 * (bytes - 1); shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>((value >> shift) & 0xFFu));
}

void putVlq(Bytes& out, std::uint32_t value) {
    Bytes groups;
    do {
        groups.push_back(static_cast<std::uint8_t>(value & 0x7Fu));
        value >>= 7;
    } while (value != 0);
    for (std::size_t k = groups.size(); k-- > 0;) out.push_back(static_cast<std::uint8_t>(groups[k] | (k > 0 ? 0x80u : 0u)));
}

// Events of one track, each after a delta time in ticks.
class Track {
public:
    Track& raw(std::uint32_t delta, std::initializer_list<std::uint8_t> bytes) {
        putVlq(m_data, delta);
        m_data.insert(m_data.end(), bytes);
        return *this;
    }
    Track& on(std::uint32_t delta, int channel, int pitch, int velocity = 100) {
        return raw(delta, {byte(0x90 | channel), byte(pitch), byte(velocity)});
    }
    Track& off(std::uint32_t delta, int channel, int pitch) { return raw(delta, {byte(0x80 | channel), byte(pitch), 64}); }
    Track& cc(std::uint32_t delta, int channel, int controller, int value) {
        return raw(delta, {byte(0xB0 | channel), byte(controller), byte(value)});
    }
    Track& tempo(std::uint32_t delta, std::uint32_t microsecondsPerQuarter) {
        return raw(delta, {0xFF, 0x51, 0x03, byte(microsecondsPerQuarter >> 16), byte(microsecondsPerQuarter >> 8),
                           byte(microsecondsPerQuarter)});
    }
    Track& timeSignature(std::uint32_t delta, int numerator, int power) {
        return raw(delta, {0xFF, 0x58, 0x04, byte(numerator), byte(power), 24, 8});
    }
    Track& keySignature(std::uint32_t delta, int sharps, bool minor) {
        return raw(delta, {0xFF, 0x59, 0x02, byte(sharps), byte(minor ? 1 : 0)});
    }
    Track& text(std::uint32_t delta, const std::string& s) {
        putVlq(m_data, delta);
        m_data.push_back(0xFF);
        m_data.push_back(0x01);
        putVlq(m_data, static_cast<std::uint32_t>(s.size()));
        m_data.insert(m_data.end(), s.begin(), s.end());
        return *this;
    }
    Track& end(std::uint32_t delta = 0) { return raw(delta, {0xFF, 0x2F, 0x00}); }
    const Bytes& data() const { return m_data; }

    static std::uint8_t byte(int v) { return static_cast<std::uint8_t>(v & 0xFF); }
    static std::uint8_t byte(std::uint32_t v) { return static_cast<std::uint8_t>(v & 0xFFu); }

private:
    Bytes m_data;
};

Bytes chunk(const std::string& type, const Bytes& data) {
    Bytes out(type.begin(), type.end());
    putBe(out, static_cast<std::uint32_t>(data.size()), 4);
    out.insert(out.end(), data.begin(), data.end());
    return out;
}

Bytes header(int format, int trackCount, unsigned division) {
    Bytes data;
    putBe(data, static_cast<std::uint32_t>(format), 2);
    putBe(data, static_cast<std::uint32_t>(trackCount), 2);
    putBe(data, division, 2);
    return chunk("MThd", data);
}

Bytes smf(int format, unsigned ticksPerQuarter, const std::vector<Track>& tracks) {
    Bytes out = header(format, static_cast<int>(tracks.size()), ticksPerQuarter);
    for (const Track& t : tracks) {
        const Bytes c = chunk("MTrk", t.data());
        out.insert(out.end(), c.begin(), c.end());
    }
    return out;
}

MidiFile parse(const Bytes& bytes, const MidiReadOptions& options = {}) { return parseMidi(bytes, "test.mid", options); }

// The message of the InputError that parsing throws, or "" (with a failure) if none.
std::string parseError(const Bytes& bytes) {
    try {
        parse(bytes);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError";
    return "";
}

constexpr double kExact = 1e-9;   // seconds

// ------------------------------------------------------------ reading

TEST(MidiRead, SimpleNotesAtGivenTempo) {
    // 480 ticks per quarter at 100 BPM (600000 us per quarter): one tick = 1/800 s.
    Track t;
    t.tempo(0, 600000).on(0, 0, 60, 90).off(480, 0, 60).on(0, 2, 64, 70).off(240, 2, 64).end(240);
    const MidiFile f = parse(smf(0, 480, {t}));
    EXPECT_EQ(f.format, 0);
    EXPECT_EQ(f.ticksPerQuarter, 480);
    ASSERT_EQ(f.notes.size(), 2u);
    EXPECT_NEAR(f.notes[0].start, 0.0, kExact);
    EXPECT_NEAR(f.notes[0].end, 0.6, kExact);
    EXPECT_EQ(f.notes[0].pitch, 60);
    EXPECT_EQ(f.notes[0].velocity, 90);
    EXPECT_EQ(f.notes[0].channel, 0);
    EXPECT_EQ(f.notes[0].track, 0);
    EXPECT_NEAR(f.notes[1].start, 0.6, kExact);
    EXPECT_NEAR(f.notes[1].end, 0.9, kExact);
    EXPECT_EQ(f.notes[1].pitch, 64);
    EXPECT_EQ(f.notes[1].velocity, 70);
    EXPECT_EQ(f.notes[1].channel, 2);
    EXPECT_NEAR(f.duration, 1.2, kExact);
    ASSERT_EQ(f.tempos.size(), 1u);
    EXPECT_EQ(f.tempos[0].tick, 0);
    EXPECT_EQ(f.tempos[0].microsecondsPerQuarter, 600000.0);
}

TEST(MidiRead, DefaultTempoIs120Bpm) {
    Track t;
    t.on(0, 0, 60).off(960, 0, 60).end();
    const MidiFile f = parse(smf(0, 480, {t}));
    ASSERT_EQ(f.notes.size(), 1u);
    EXPECT_NEAR(f.notes[0].end, 1.0, kExact);
    EXPECT_TRUE(f.tempos.empty());
}

TEST(MidiRead, NotesSortedByStartThenPitch) {
    Track t;
    t.on(0, 0, 67).on(0, 0, 60).on(0, 1, 64).off(100, 0, 67).off(0, 0, 60).off(0, 1, 64).on(0, 0, 50).off(10, 0, 50).end();
    const MidiFile f = parse(smf(0, 96, {t}));
    ASSERT_EQ(f.notes.size(), 4u);
    EXPECT_EQ(f.notes[0].pitch, 60);
    EXPECT_EQ(f.notes[1].pitch, 64);
    EXPECT_EQ(f.notes[2].pitch, 67);
    EXPECT_EQ(f.notes[3].pitch, 50);
}

TEST(MidiRead, TempoChangeMidPiece) {
    // 120 BPM for two quarters, then 240 BPM, then 60 BPM at tick 1920.
    Track t;
    t.tempo(0, 500000).on(0, 0, 60).on(0, 0, 72).off(960, 0, 60).tempo(0, 250000).on(0, 0, 62).off(480, 0, 62)
        .off(480, 0, 72).tempo(0, 1000000).on(0, 0, 64).off(480, 0, 64).end();
    const MidiFile f = parse(smf(0, 480, {t}));
    ASSERT_EQ(f.notes.size(), 4u);
    // sorted: 60@0, 72@0, 62@1.0, 64@1.5
    EXPECT_EQ(f.notes[0].pitch, 60);
    EXPECT_NEAR(f.notes[0].end, 1.0, kExact);
    EXPECT_EQ(f.notes[1].pitch, 72);
    EXPECT_NEAR(f.notes[1].end, 1.5, kExact);   // 1.0 s + 960 ticks at 240 BPM
    EXPECT_EQ(f.notes[2].pitch, 62);
    EXPECT_NEAR(f.notes[2].start, 1.0, kExact);
    EXPECT_NEAR(f.notes[2].end, 1.25, kExact);
    EXPECT_EQ(f.notes[3].pitch, 64);
    EXPECT_NEAR(f.notes[3].start, 1.5, kExact);
    EXPECT_NEAR(f.notes[3].end, 2.5, kExact);
    ASSERT_EQ(f.tempos.size(), 3u);
    EXPECT_EQ(f.tempos[1].tick, 960);
    EXPECT_NEAR(f.tempos[1].time, 1.0, kExact);
    EXPECT_EQ(f.tempos[2].tick, 1920);
    EXPECT_NEAR(f.tempos[2].time, 1.5, kExact);
    EXPECT_NEAR(f.duration, 2.5, kExact);
}

// SMPTE time division: 25 frames per second x 40 ticks per frame is 1000
// ticks a second whatever the tempo events say; they only place the quarter
// notes (and give the tempo map its times). 29 frames means 29.97 (NTSC).
TEST(MidiRead, SmpteTimeDivisionIsAFixedClock) {
    Track t;
    t.tempo(0, 1000000).on(500, 0, 60).off(1000, 0, 60).tempo(0, 250000).on(1000, 0, 64).off(500, 0, 64).end();
    const MidiFile m = parse(smf(0, 0xE728u, {t}));   // high byte -25, low byte 40
    EXPECT_DOUBLE_EQ(m.ticksPerSecond, 1000.0);
    ASSERT_EQ(m.notes.size(), 2u);
    EXPECT_NEAR(m.notes[0].start, 0.5, kExact);
    EXPECT_NEAR(m.notes[0].end, 1.5, kExact);
    EXPECT_NEAR(m.notes[1].start, 2.5, kExact);
    EXPECT_NEAR(m.notes[1].end, 3.0, kExact);
    EXPECT_NEAR(m.duration, 3.0, kExact);
    ASSERT_EQ(m.tempos.size(), 2u);
    EXPECT_NEAR(m.tempos[1].time, 1.5, kExact);
    EXPECT_DOUBLE_EQ(m.tempos[1].microsecondsPerQuarter, 250000.0);

    Track u;
    u.on(0, 0, 60).off(3000, 0, 60).end();
    const MidiFile ntsc = parse(smf(1, 0xE364u, {u}));   // -29 frames, 100 ticks per frame
    EXPECT_NEAR(ntsc.ticksPerSecond, 3000000.0 / 1001.0, 1e-9);
    EXPECT_NEAR(ntsc.notes[0].end, 1.001, 1e-9);
    // A metrical file says 0.
    EXPECT_EQ(parse(smf(1, 480, {u})).ticksPerSecond, 0.0);
}

TEST(MidiRead, TempoEventsInOtherTracksApplyToAll) {
    // Format 1: track 0 has a first tempo, track 2 (after the notes' track) a change.
    Track conductor;
    conductor.tempo(0, 1000000).end();   // 60 BPM
    Track notes;
    notes.on(0, 3, 60).off(480, 3, 60).on(0, 3, 62).off(480, 3, 62).on(0, 3, 64).off(480, 3, 64).end();
    Track later;
    later.text(0, "change").tempo(960, 500000).end();   // 120 BPM from tick 960
    const MidiFile f = parse(smf(1, 480, {conductor, notes, later}));
    EXPECT_EQ(f.format, 1);
    ASSERT_EQ(f.notes.size(), 3u);
    EXPECT_NEAR(f.notes[0].start, 0.0, kExact);
    EXPECT_NEAR(f.notes[0].end, 1.0, kExact);
    EXPECT_NEAR(f.notes[1].end, 2.0, kExact);
    EXPECT_NEAR(f.notes[2].start, 2.0, kExact);
    EXPECT_NEAR(f.notes[2].end, 2.5, kExact);
    EXPECT_EQ(f.notes[2].track, 1);
    EXPECT_EQ(f.notes[2].channel, 3);
    ASSERT_EQ(f.tempos.size(), 2u);
    EXPECT_NEAR(f.tempos[1].time, 2.0, kExact);
}

TEST(MidiRead, LastTempoOnATickWins) {
    Track a;
    a.tempo(0, 1000000).end();
    Track b;
    b.tempo(0, 250000).on(0, 0, 60).off(480, 0, 60).end();
    const MidiFile f = parse(smf(1, 480, {a, b}));
    ASSERT_EQ(f.tempos.size(), 1u);
    EXPECT_EQ(f.tempos[0].microsecondsPerQuarter, 250000.0);
    ASSERT_EQ(f.notes.size(), 1u);
    EXPECT_NEAR(f.notes[0].end, 0.25, kExact);
}

TEST(MidiRead, RunningStatus) {
    Track t;
    t.raw(0, {0x91, 60, 100})
        .raw(0, {64, 80})              // running: note-on 64
        .raw(240, {60, 0})             // running: note-on velocity 0 = off
        .text(0, "meta keeps status")  // tolerated: running status across a meta event
        .raw(240, {64, 0})
        .raw(0, {0xC1, 5})             // program change, 1 data byte
        .raw(0, {7})                   // running program change
        .raw(0, {0x91, 67, 90})
        .raw(480, {0x81, 67, 0})
        .end();
    const MidiFile f = parse(smf(0, 480, {t}));
    ASSERT_EQ(f.notes.size(), 3u);
    EXPECT_EQ(f.notes[0].pitch, 60);
    EXPECT_NEAR(f.notes[0].end, 0.25, kExact);
    EXPECT_EQ(f.notes[1].pitch, 64);
    EXPECT_EQ(f.notes[1].velocity, 80);
    EXPECT_NEAR(f.notes[1].end, 0.5, kExact);
    EXPECT_EQ(f.notes[1].channel, 1);
    EXPECT_EQ(f.notes[2].pitch, 67);
    EXPECT_NEAR(f.notes[2].start, 0.5, kExact);
    EXPECT_NEAR(f.notes[2].end, 1.0, kExact);
}

TEST(MidiRead, VelocityZeroIsNoteOff) {
    Track t;
    t.on(0, 5, 70, 64).on(480, 5, 70, 0).end(480);
    const MidiFile f = parse(smf(0, 480, {t}));
    ASSERT_EQ(f.notes.size(), 1u);
    EXPECT_NEAR(f.notes[0].end, 0.5, kExact);
    EXPECT_EQ(f.notes[0].velocity, 64);
    EXPECT_NEAR(f.duration, 1.0, kExact);
}

TEST(MidiRead, SustainPedalExtendsNotes) {
    // Pedal down at 0; C4 0..240, E4 240..480 (released under the pedal); pedal up at 960.
    // Channel 1 has no pedal: its note is not extended.
    Track t;
    t.cc(0, 0, 64, 127).on(0, 0, 60).on(0, 1, 48).off(240, 0, 60).off(0, 1, 48).on(0, 0, 64).off(240, 0, 64)
        .cc(480, 0, 64, 0).on(0, 0, 67).off(480, 0, 67).end();
    const Bytes bytes = smf(0, 480, {t});

    const MidiFile pedal = parse(bytes);
    ASSERT_EQ(pedal.notes.size(), 4u);
    EXPECT_EQ(pedal.notes[0].pitch, 48);
    EXPECT_NEAR(pedal.notes[0].end, 0.25, kExact);
    EXPECT_EQ(pedal.notes[1].pitch, 60);
    EXPECT_NEAR(pedal.notes[1].end, 1.0, kExact);
    EXPECT_EQ(pedal.notes[2].pitch, 64);
    EXPECT_NEAR(pedal.notes[2].start, 0.25, kExact);
    EXPECT_NEAR(pedal.notes[2].end, 1.0, kExact);
    EXPECT_EQ(pedal.notes[3].pitch, 67);
    EXPECT_NEAR(pedal.notes[3].end, 1.5, kExact);   // played after the pedal is up

    const MidiFile dry = parse(bytes, MidiReadOptions{.applySustainPedal = false});
    ASSERT_EQ(dry.notes.size(), 4u);
    EXPECT_NEAR(dry.notes[1].end, 0.25, kExact);
    EXPECT_NEAR(dry.notes[2].end, 0.5, kExact);
    EXPECT_NEAR(dry.notes[3].end, 1.5, kExact);
}

TEST(MidiRead, SustainedNoteStopsWhenStruckAgainOrTrackEnds) {
    Track t;
    t.cc(0, 2, 64, 100).on(0, 2, 60).off(100, 2, 60).on(380, 2, 60).off(100, 2, 60).on(0, 2, 62).off(10, 2, 62).end(490);
    const MidiFile f = parse(smf(0, 480, {t}));
    ASSERT_EQ(f.notes.size(), 3u);
    EXPECT_NEAR(f.notes[0].start, 0.0, kExact);
    EXPECT_NEAR(f.notes[0].end, 0.5, kExact);   // struck again at tick 480
    EXPECT_NEAR(f.notes[1].start, 0.5, kExact);
    EXPECT_NEAR(f.notes[1].end, 1.125, kExact);  // pedal never released: the track's end at tick 1080
    EXPECT_EQ(f.notes[2].pitch, 62);
    EXPECT_NEAR(f.notes[2].end, 1.125, kExact);
}

TEST(MidiRead, OverlappingSamePitchPairsFirstInFirstOut) {
    Track t;
    t.on(0, 0, 60, 10).on(100, 0, 60, 20).off(100, 0, 60).off(100, 0, 60).off(100, 0, 60).end();   // last off: no open note
    const MidiFile f = parse(smf(0, 100, {t}));   // 100 ticks = 0.5 s
    ASSERT_EQ(f.notes.size(), 2u);
    EXPECT_NEAR(f.notes[0].start, 0.0, kExact);
    EXPECT_NEAR(f.notes[0].end, 1.0, kExact);
    EXPECT_EQ(f.notes[0].velocity, 10);
    EXPECT_NEAR(f.notes[1].start, 0.5, kExact);
    EXPECT_NEAR(f.notes[1].end, 1.5, kExact);
    EXPECT_EQ(f.notes[1].velocity, 20);
}

TEST(MidiRead, OpenNotesCloseAtTrackEnd) {
    Track a;
    a.on(0, 0, 60).end(960);
    Track b;
    b.on(480, 1, 40).raw(480, {0xB1, 7, 100});   // no end-of-track event: ends at its last event
    const MidiFile f = parse(smf(1, 480, {a, b}));
    ASSERT_EQ(f.notes.size(), 2u);
    EXPECT_NEAR(f.notes[0].end, 1.0, kExact);
    EXPECT_NEAR(f.notes[1].start, 0.5, kExact);
    EXPECT_NEAR(f.notes[1].end, 1.0, kExact);
    EXPECT_EQ(f.notes[1].track, 1);
}

TEST(MidiRead, TimeAndKeySignatures) {
    Track meta;
    meta.timeSignature(0, 3, 2).keySignature(0, -3, true).timeSignature(1440, 6, 3).keySignature(0, 2, false).end();
    Track notes;
    notes.on(0, 0, 60).off(480, 0, 60).end();
    const MidiFile f = parse(smf(1, 480, {meta, notes}));
    ASSERT_EQ(f.timeSignatures.size(), 2u);
    EXPECT_EQ(f.timeSignatures[0].numerator, 3);
    EXPECT_EQ(f.timeSignatures[0].denominator, 4);
    EXPECT_NEAR(f.timeSignatures[0].time, 0.0, kExact);
    EXPECT_EQ(f.timeSignatures[1].numerator, 6);
    EXPECT_EQ(f.timeSignatures[1].denominator, 8);
    EXPECT_NEAR(f.timeSignatures[1].time, 1.5, kExact);
    ASSERT_EQ(f.keySignatures.size(), 2u);
    EXPECT_EQ(f.keySignatures[0].sharps, -3);
    EXPECT_TRUE(f.keySignatures[0].minor);
    EXPECT_EQ(f.keySignatures[1].sharps, 2);
    EXPECT_FALSE(f.keySignatures[1].minor);
    EXPECT_NEAR(f.keySignatures[1].time, 1.5, kExact);
    EXPECT_NEAR(f.duration, 1.5, kExact);
}

TEST(MidiRead, ToleratesSysexOtherChunksAndTrailingBytes) {
    Track t;
    t.raw(0, {0xF0, 0x03, 0x7E, 0x09, 0xF7}).raw(0, {0xF7, 0x02, 0x01, 0x02}).text(0, "title").on(0, 0, 60).off(480, 0, 60).end();
    Bytes bytes = header(1, 1, 480);
    const Bytes alien = chunk("XFIH", {1, 2, 3, 4, 5});
    bytes.insert(bytes.end(), alien.begin(), alien.end());
    const Bytes track = chunk("MTrk", t.data());
    bytes.insert(bytes.end(), track.begin(), track.end());
    for (int k = 0; k < 37; ++k) bytes.push_back(static_cast<std::uint8_t>(k * 7));   // trailing garbage
    const MidiFile f = parse(bytes);
    ASSERT_EQ(f.notes.size(), 1u);
    EXPECT_NEAR(f.notes[0].end, 0.5, kExact);
}

TEST(MidiRead, FileWithoutNotesIsValid) {
    Track t;
    t.tempo(0, 400000).end(100);
    const MidiFile f = parse(smf(1, 480, {t}));
    EXPECT_TRUE(f.notes.empty());
    EXPECT_EQ(f.tempos.size(), 1u);
    const MidiFile none = parse(header(1, 0, 96));
    EXPECT_TRUE(none.notes.empty());
    EXPECT_EQ(none.duration, 0.0);
}

// ------------------------------------------------------------ bad input

::testing::AssertionResult mentions(const std::string& message, std::initializer_list<const char*> parts) {
    for (const char* p : parts) {
        if (message.find(p) == std::string::npos) return ::testing::AssertionFailure() << "\"" << message << "\" lacks \"" << p << "\"";
    }
    return ::testing::AssertionSuccess();
}

Bytes validFile() {
    Track meta;
    meta.tempo(0, 500000).timeSignature(0, 4, 2).keySignature(0, 1, false).tempo(960, 400000).end();
    Track notes;
    notes.cc(0, 0, 64, 127).on(0, 0, 60).raw(0, {62, 90}).off(240, 0, 60).on(240, 0, 62, 0).cc(0, 0, 64, 0)
        .raw(0, {0xF0, 0x02, 0x01, 0xF7}).on(0, 1, 70).off(480, 1, 70).end(10);
    return smf(1, 480, {meta, notes});
}

TEST(MidiBadInput, EmptyFile) { EXPECT_TRUE(mentions(parseError({}), {"test.mid", "empty"})); }

TEST(MidiBadInput, NotMidi) {
    const std::string text = "hello, this is a text file and not music at all";
    EXPECT_TRUE(mentions(parseError(Bytes(text.begin(), text.end())), {"test.mid", "not a Standard MIDI File"}));
    EXPECT_TRUE(mentions(parseError({'M', 'T'}), {"not a Standard MIDI File"}));
}

TEST(MidiBadInput, TruncatedHeader) {
    Bytes bytes = header(1, 1, 480);
    bytes.resize(10);
    EXPECT_TRUE(mentions(parseError(bytes), {"header", "truncated"}));
}

TEST(MidiBadInput, Format2Rejected) {
    Track t;
    t.end();
    EXPECT_TRUE(mentions(parseError(smf(2, 480, {t})), {"format 2", "not supported"}));
    EXPECT_TRUE(mentions(parseError(smf(7, 480, {t})), {"unknown format 7"}));
}

TEST(MidiBadInput, SmpteDivisionWithAnUnknownFrameRate) {
    Track t;
    t.end();
    // -23 frames per second, 40 ticks per frame: no such time code
    EXPECT_TRUE(mentions(parseError(smf(1, 0xE928u, {t})), {"SMPTE", "23 frames per second"}));
    EXPECT_TRUE(mentions(parseError(smf(1, 0xE700u, {t})), {"SMPTE", "0 ticks per frame"}));
    EXPECT_TRUE(mentions(parseError(smf(1, 0, {t})), {"0 ticks per quarter"}));
}

// One delta time can reach 2^28 ticks; at one tick to the slowest quarter
// (16.8 s) that is 142 years of silence, whose features would not fit in
// memory. A piece lasting more than a day is refused by name; a day is read.
TEST(MidiBadInput, PieceLongerThanADay) {
    Track t;
    t.tempo(0, 16777215).on(0, 0, 60).off(0x0FFFFFFF, 0, 60).end();
    EXPECT_TRUE(mentions(parseError(smf(0, 1, {t})), {"test.mid", "hours", "longer than 24 hours"}));
    Track day;
    day.tempo(0, 1000000).on(0, 0, 60).off(24 * 3600, 0, 60).end();   // 1 s a tick
    EXPECT_NEAR(parse(smf(0, 1, {day})).duration, 24.0 * 3600.0, kExact);
}

TEST(MidiBadInput, TruncatedTrack) {
    Bytes bytes = validFile();
    bytes.erase(bytes.end() - 5, bytes.end());   // cut inside the last track
    EXPECT_TRUE(mentions(parseError(bytes), {"track 1", "runs past the end of the file"}));
}

TEST(MidiBadInput, ChunkLengthThatLies) {
    Bytes bytes = smf(0, 480, {Track().on(0, 0, 60).end()});
    bytes[14 + 4] = 0x7F;   // MTrk length high byte
    EXPECT_TRUE(mentions(parseError(bytes), {"track 0, byte 14", "length", "runs past the end"}));
    Bytes head = header(0, 1, 480);
    head[7] = 200;   // MThd length 200
    EXPECT_TRUE(mentions(parseError(head), {"header chunk length 200", "runs past"}));
}

TEST(MidiBadInput, MissingTracks) {
    Bytes bytes = smf(1, 480, {Track().end()});
    bytes[11] = 3;   // announces 3 tracks
    EXPECT_TRUE(mentions(parseError(bytes), {"announces 3 tracks", "ends after 1"}));
    bytes.push_back('M');
    bytes.push_back('T');
    EXPECT_TRUE(mentions(parseError(bytes), {"chunk header cut off"}));
}

TEST(MidiBadInput, LongVariableLengthQuantity) {
    // A delta time of 5 bytes at the track's first byte (file byte 22).
    Bytes bytes = header(0, 1, 480);
    const Bytes c = chunk("MTrk", {0x81, 0x80, 0x80, 0x80, 0x00, 0x90, 60, 100});
    bytes.insert(bytes.end(), c.begin(), c.end());
    EXPECT_TRUE(mentions(parseError(bytes), {"track 0, byte 22", "delta time", "longer than 4 bytes"}));
    // The same in a meta event's length.
    EXPECT_TRUE(mentions(parseError(smf(0, 480, {Track().raw(0, {0xFF, 0x01, 0xFF, 0xFF, 0xFF, 0xFF, 0x01})})),
                         {"meta event length", "longer than 4 bytes"}));
}

TEST(MidiBadInput, EventErrorsNameTrackAndByte) {
    // Data byte before any status.
    EXPECT_TRUE(mentions(parseError(smf(0, 480, {Track().raw(0, {60, 100}).end()})),
                         {"track 0, byte 23", "no status byte"}));
    // Undefined status byte.
    EXPECT_TRUE(mentions(parseError(smf(1, 480, {Track().end(), Track().raw(0, {0xF4}).end()})),
                         {"track 1", "undefined status byte 0xF4"}));
    // Channel message cut off by the chunk's end.
    EXPECT_TRUE(mentions(parseError(smf(0, 480, {Track().raw(0, {0x90, 60})})), {"channel message 0x90", "cut off"}));
    // Data byte with its high bit set.
    EXPECT_TRUE(mentions(parseError(smf(0, 480, {Track().raw(0, {0x90, 60, 0xA0}).end()})), {"has its high bit set"}));
    // Meta and sysex lengths past the chunk.
    EXPECT_TRUE(mentions(parseError(smf(0, 480, {Track().raw(0, {0xFF, 0x01, 0x40, 'a'})})), {"meta event 0x01", "runs past"}));
    EXPECT_TRUE(mentions(parseError(smf(0, 480, {Track().raw(0, {0xF0, 0x40, 1})})), {"sysex", "runs past"}));
    // Delta time cut off.
    EXPECT_TRUE(mentions(parseError(smf(0, 480, {Track().raw(0, {0x90, 60, 1, 0x81})})),
                         {"delta time", "cut off"}));
    // Malformed known meta events.
    EXPECT_TRUE(mentions(parseError(smf(0, 480, {Track().raw(0, {0xFF, 0x51, 0x02, 1, 2}).end()})), {"tempo", "2 data bytes"}));
    EXPECT_TRUE(mentions(parseError(smf(0, 480, {Track().tempo(0, 0).end()})), {"tempo of 0"}));
    EXPECT_TRUE(mentions(parseError(smf(0, 480, {Track().timeSignature(0, 4, 40).end()})), {"denominator"}));
    EXPECT_TRUE(mentions(parseError(smf(0, 480, {Track().keySignature(0, 9, false).end()})), {"key signature", "9 sharps"}));
}

TEST(MidiBadInput, UnreadableFile) {
    try {
        readMidiFile("/nonexistent/dir/song.mid");
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_TRUE(mentions(e.what(), {"/nonexistent/dir/song.mid", "cannot read"}));
    }
}

// Random bytes and mutations of a valid file must parse or throw InputError:
// never crash, hang or read out of bounds (the sanitizer build checks the last).
TEST(MidiBadInput, RandomAndMutatedBytesNeverCrash) {
    const auto startTime = std::chrono::steady_clock::now();
    std::mt19937 rng(20240611u);
    std::uniform_int_distribution<int> byteDist(0, 255);
    int parsed = 0;
    int rejected = 0;
    const auto attempt = [&](const Bytes& bytes) {
        try {
            parse(bytes);
            ++parsed;
        } catch (const InputError&) {
            ++rejected;
        }
    };
    // Pure noise, and noise behind a plausible header (so the track parser sees it).
    for (int i = 0; i < 2000; ++i) {
        Bytes bytes(static_cast<std::size_t>(rng() % 80));
        for (auto& b : bytes) b = static_cast<std::uint8_t>(byteDist(rng));
        if (i % 2 == 1) {
            Bytes head = header(static_cast<int>(rng() % 2), 1 + static_cast<int>(rng() % 3), 96);
            Bytes track = chunk("MTrk", bytes);
            if (i % 4 == 3) track[7] = static_cast<std::uint8_t>(byteDist(rng));   // length that may lie
            head.insert(head.end(), track.begin(), track.end());
            bytes = head;
        }
        attempt(bytes);
    }
    const Bytes valid = validFile();
    ASSERT_NO_THROW(parse(valid));
    for (int i = 0; i < 4000; ++i) {
        Bytes bytes = valid;
        const int edits = 1 + static_cast<int>(rng() % 4);
        for (int e = 0; e < edits && !bytes.empty(); ++e) {
            const std::size_t at = rng() % bytes.size();
            switch (rng() % 4) {
                case 0: bytes[at] = static_cast<std::uint8_t>(byteDist(rng)); break;
                case 1: bytes[at] ^= static_cast<std::uint8_t>(1u << (rng() % 8)); break;
                case 2: bytes.insert(bytes.begin() + static_cast<std::ptrdiff_t>(at), static_cast<std::uint8_t>(byteDist(rng))); break;
                default: bytes.resize(at); break;
            }
        }
        attempt(bytes);
    }
    EXPECT_GT(parsed, 0);
    EXPECT_GT(rejected, 0);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - startTime).count();
    EXPECT_LT(elapsed, 2.0) << "seconds";
}

// ------------------------------------------------------------ writing

MidiFile generatedPiece() {
    MidiFile f;
    f.ticksPerQuarter = 384;
    f.tempos = {{0.0, 0, 500000.0}, {2.3, 0, 375000.0}, {5.01, 0, 800000.0}};
    f.timeSignatures = {{0.0, 4, 4}, {4.0, 7, 8}};
    f.keySignatures = {{0.0, -2, false}, {3.0, 3, true}};
    std::mt19937 rng(7u);
    std::uniform_real_distribution<double> startDist(0.0, 9.0);
    std::uniform_real_distribution<double> lengthDist(0.0, 1.5);
    const int channels[] = {0, 3, 9};
    // Per channel and pitch, notes do not overlap (overlaps would pair FIFO).
    std::vector<double> busyUntil(16 * 128, -1.0);
    for (int i = 0; i < 300; ++i) {
        MidiNote n;
        n.channel = channels[rng() % 3];
        n.pitch = 36 + static_cast<int>(rng() % 48);
        n.velocity = 1 + static_cast<int>(rng() % 127);
        n.start = startDist(rng);
        n.end = n.start + (i % 10 == 0 ? 0.0 : lengthDist(rng));
        double& busy = busyUntil[static_cast<std::size_t>(n.channel * 128 + n.pitch)];
        if (n.start < busy + 0.01) continue;
        busy = n.end;
        f.notes.push_back(n);
    }
    f.duration = 11.0;
    return f;
}

using NoteKey = std::tuple<int, int, double>;
std::vector<MidiNote> byChannelPitchStart(std::vector<MidiNote> notes) {
    std::sort(notes.begin(), notes.end(), [](const MidiNote& a, const MidiNote& b) {
        return NoteKey{a.channel, a.pitch, a.start} < NoteKey{b.channel, b.pitch, b.start};
    });
    return notes;
}

TEST(MidiWrite, RoundTripWithinHalfATick) {
    const MidiFile piece = generatedPiece();
    ASSERT_GT(piece.notes.size(), 100u);
    const MidiFile back = parse(writeMidi(piece));
    EXPECT_EQ(back.format, 1);
    EXPECT_EQ(back.ticksPerQuarter, 384);
    // Half a tick at the slowest tempo (800000 us per quarter), plus rounding.
    const double halfTick = 0.5 * 0.8 / 384 + 1e-9;
    ASSERT_EQ(back.notes.size(), piece.notes.size());
    const auto want = byChannelPitchStart(piece.notes);
    const auto got = byChannelPitchStart(back.notes);
    for (std::size_t i = 0; i < want.size(); ++i) {
        SCOPED_TRACE("note " + std::to_string(i));
        EXPECT_EQ(got[i].channel, want[i].channel);
        EXPECT_EQ(got[i].pitch, want[i].pitch);
        EXPECT_EQ(got[i].velocity, want[i].velocity);
        EXPECT_NEAR(got[i].start, want[i].start, halfTick);
        EXPECT_NEAR(got[i].end, want[i].end, halfTick);
        EXPECT_GE(got[i].end, got[i].start);
    }
    for (std::size_t i = 1; i < back.notes.size(); ++i) {
        const MidiNote& a = back.notes[i - 1];
        const MidiNote& b = back.notes[i];
        EXPECT_TRUE(a.start < b.start || (a.start == b.start && a.pitch <= b.pitch));
    }
    // Track 0 is the tempo track; then one track per channel, in channel order.
    for (const MidiNote& n : back.notes) EXPECT_EQ(n.track, n.channel == 0 ? 1 : n.channel == 3 ? 2 : 3);
    ASSERT_EQ(back.tempos.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_NEAR(back.tempos[i].time, piece.tempos[i].time, halfTick);
        EXPECT_EQ(back.tempos[i].microsecondsPerQuarter, piece.tempos[i].microsecondsPerQuarter);
    }
    ASSERT_EQ(back.timeSignatures.size(), 2u);
    EXPECT_EQ(back.timeSignatures[1].numerator, 7);
    EXPECT_EQ(back.timeSignatures[1].denominator, 8);
    EXPECT_NEAR(back.timeSignatures[1].time, 4.0, halfTick);
    ASSERT_EQ(back.keySignatures.size(), 2u);
    EXPECT_EQ(back.keySignatures[0].sharps, -2);
    EXPECT_TRUE(back.keySignatures[1].minor);
    EXPECT_NEAR(back.duration, 11.0, halfTick);

    // Writing what was read gives the same bytes again.
    EXPECT_EQ(writeMidi(back), writeMidi(piece));
}

TEST(MidiWrite, DefaultsTo120BpmAndTempoAfterStart) {
    MidiFile f;
    f.notes = {{0.0, 0.5, 60, 100, 0, 0}, {1.0, 1.25, 62, 100, 4, 0}};
    MidiFile back = parse(writeMidi(f));
    ASSERT_EQ(back.tempos.size(), 1u);
    EXPECT_EQ(back.tempos[0].microsecondsPerQuarter, 500000.0);
    ASSERT_EQ(back.notes.size(), 2u);
    EXPECT_NEAR(back.notes[1].end, 1.25, kExact);
    EXPECT_NEAR(back.duration, 1.25, kExact);

    // The first tempo change after 0: 120 BPM before it, as the reader assumes.
    f.tempos = {{1.0, 0, 250000.0}};
    back = parse(writeMidi(f));
    ASSERT_EQ(back.tempos.size(), 1u);
    EXPECT_NEAR(back.tempos[0].time, 1.0, kExact);
    EXPECT_EQ(back.tempos[0].tick, 960);
    EXPECT_NEAR(back.notes[1].end, 1.25, kExact);
}

TEST(MidiWrite, FileRoundTripIsAtomic) {
    const std::filesystem::path dir = swarmpaint::testing::scratchDir("midi_write");
    const std::string path = (dir / "piece.mid").string();
    const MidiFile piece = generatedPiece();
    writeMidiFile(path, piece);
    writeMidiFile(path, piece);   // replaces
    const MidiFile back = readMidiFile(path);
    EXPECT_EQ(back.notes.size(), piece.notes.size());
    int files = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
    EXPECT_EQ(files, 1) << "temporary file left behind";

    try {
        writeMidiFile((dir / "missing" / "x.mid").string(), piece);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_TRUE(mentions(e.what(), {"x.mid", "cannot write"}));
    }
    try {
        readMidiFile(dir.string());   // a directory
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_TRUE(mentions(e.what(), {"cannot read"}));
    }
}

TEST(MidiWrite, RejectsValuesAMidiFileCannotHold) {
    const auto writeError = [](const MidiFile& f) -> std::string {
        try {
            writeMidi(f);
        } catch (const InputError& e) {
            return e.what();
        }
        ADD_FAILURE() << "no InputError";
        return "";
    };
    MidiFile f;
    f.notes = {{0.0, 1.0, 60, 100, 0, 0}, {0.0, 1.0, 128, 100, 0, 0}};
    EXPECT_TRUE(mentions(writeError(f), {"notes[1]", "pitch", "128"}));
    f.notes = {{0.0, 1.0, 60, 0, 0, 0}};
    EXPECT_TRUE(mentions(writeError(f), {"notes[0]", "velocity"}));
    f.notes = {{0.0, 1.0, 60, 100, 16, 0}};
    EXPECT_TRUE(mentions(writeError(f), {"channel"}));
    f.notes = {{1.0, 0.5, 60, 100, 0, 0}};
    EXPECT_TRUE(mentions(writeError(f), {"before start"}));
    f.notes = {{-1.0, 0.5, 60, 100, 0, 0}};
    EXPECT_TRUE(mentions(writeError(f), {"start", ">= 0"}));
    f.notes = {{0.0, 1e300, 60, 100, 0, 0}};
    EXPECT_TRUE(mentions(writeError(f), {"too far"}));
    f.notes = {{0.0, 1e6, 60, 100, 0, 0}};   // 2e9 ticks in one delta
    EXPECT_TRUE(mentions(writeError(f), {"delta time"}));
    f.notes.clear();
    f.tempos = {{1.0, 0, 500000.0}, {0.5, 0, 500000.0}};
    EXPECT_TRUE(mentions(writeError(f), {"tempos[1]", "time order"}));
    f.tempos = {{0.0, 0, 0.0}};
    EXPECT_TRUE(mentions(writeError(f), {"tempos[0]", "microsecondsPerQuarter"}));
    f.tempos.clear();
    f.timeSignatures = {{0.0, 3, 6}};
    EXPECT_TRUE(mentions(writeError(f), {"timeSignatures[0]", "power of two"}));
    f.timeSignatures.clear();
    f.keySignatures = {{0.0, 8, false}};
    EXPECT_TRUE(mentions(writeError(f), {"keySignatures[0]", "sharps"}));
    f.keySignatures.clear();
    f.ticksPerQuarter = 40000;
    EXPECT_TRUE(mentions(writeError(f), {"ticksPerQuarter"}));
}

}  // namespace
}  // namespace swarmpaint::music
