#include "swarmpaint/music/midi_file.hpp"

#include "swarmpaint/core/error.hpp"
#include "swarmpaint/core/file.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <iterator>
#include <fcntl.h>
#include <unistd.h>

namespace swarmpaint::music {
namespace {

constexpr std::size_t kMaxFileBytes = std::size_t{256} << 20;
constexpr auto kDefaultTempo = static_cast<std::uint32_t>(kMidiDefaultMicrosecondsPerQuarter);   // microseconds per quarter
constexpr std::uint32_t kMaxVlq = 0x0FFFFFFF;                 // largest 4-byte variable-length quantity
constexpr std::uint32_t kMaxTempo = 0xFFFFFF;                 // microseconds per quarter, 3 bytes
constexpr int kChannels = 16;
// Longer than this is damage or a joke (one delta time can span 142 years at
// the slowest tempo), and its features would not fit in memory.
constexpr double kMaxPieceSeconds = 24.0 * 3600.0;
constexpr int kPitches = 128;

std::string hexByte(unsigned value) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "0x%02X", value & 0xFFu);
    return buf;
}

std::string fmt(double x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
}

std::string indexed(const char* field, std::size_t i) { return std::string(field) + "[" + std::to_string(i) + "]"; }

std::string errnoText(int error) { return std::strerror(error); }

// ------------------------------------------------------------ reading

// Events gathered from the tracks, still in ticks.
struct TickNote {
    long long startTick;
    long long endTick;
    int pitch;
    int velocity;
    int channel;
    int track;
};
struct TickTempo {
    long long tick;
    double microsecondsPerQuarter;
};
struct TickTimeSignature {
    long long tick;
    int numerator;
    int denominator;
};
struct TickKeySignature {
    long long tick;
    int sharps;
    bool minor;
};

struct OpenNote {
    long long startTick;
    int velocity;
};

// A first-in, first-out queue of notes of one pitch on one channel.
class NoteQueue {
public:
    bool empty() const { return m_head == m_items.size(); }
    void push(const OpenNote& note) { m_items.push_back(note); }
    OpenNote pop() {
        const OpenNote note = m_items[m_head++];
        if (m_head == m_items.size()) clear();
        return note;
    }
    void clear() {
        m_items.clear();
        m_head = 0;
    }

private:
    std::vector<OpenNote> m_items;
    std::size_t m_head = 0;
};

// Note and pedal state of one channel within one track.
struct ChannelState {
    bool pedalDown = false;                       // CC64 >= 64
    int heldCount = 0;                            // notes in `held`
    std::array<NoteQueue, kPitches> open;         // key down, sounding
    std::array<NoteQueue, kPitches> held;         // key released, sounding because of the pedal
};

class Parser {
public:
    Parser(std::span<const std::uint8_t> bytes, const std::string& name, const MidiReadOptions& options)
        : m_bytes(bytes), m_name(name), m_options(options) {}

    MidiFile parse();

private:
    [[noreturn]] void failHeader(const std::string& message) const { throw InputError(m_name, "header", message); }
    [[noreturn]] void failAt(std::size_t offset, const std::string& message) const {
        std::string field = "byte " + std::to_string(offset);
        if (m_track >= 0) field = "track " + std::to_string(m_track) + ", " + field;
        throw InputError(m_name, field, message);
    }

    std::uint32_t be32(std::size_t pos) const {
        return (std::uint32_t{m_bytes[pos]} << 24) | (std::uint32_t{m_bytes[pos + 1]} << 16) |
               (std::uint32_t{m_bytes[pos + 2]} << 8) | std::uint32_t{m_bytes[pos + 3]};
    }
    unsigned be16(std::size_t pos) const { return (unsigned{m_bytes[pos]} << 8) | unsigned{m_bytes[pos + 1]}; }

    std::uint32_t readVlq(std::size_t& pos, std::size_t end, const char* what) const;
    void parseTrack(std::size_t begin, std::size_t end);
    void noteOn(int channel, int pitch, int velocity, long long tick);
    void noteOff(int channel, int pitch, long long tick);
    void sustain(int channel, int value, long long tick);
    void closeAll(long long tick);
    void emit(const OpenNote& note, int channel, int pitch, long long endTick) {
        --m_sounding;
        m_notes.push_back({note.startTick, endTick, pitch, note.velocity, channel, m_track});
    }

    std::span<const std::uint8_t> m_bytes;
    const std::string& m_name;
    MidiReadOptions m_options;
    int m_track = -1;   // index of the MTrk chunk being read, -1 outside tracks
    long long m_sounding = 0;   // notes of the current track not yet emitted

    std::array<ChannelState, kChannels> m_channels;
    std::vector<TickNote> m_notes;
    std::vector<TickTempo> m_tempos;
    std::vector<TickTimeSignature> m_timeSignatures;
    std::vector<TickKeySignature> m_keySignatures;
    std::vector<long long> m_trackEnds;   // ticks
};

std::uint32_t Parser::readVlq(std::size_t& pos, std::size_t end, const char* what) const {
    const std::size_t start = pos;
    std::uint32_t value = 0;
    for (int k = 0; k < 4; ++k) {
        if (pos >= end) failAt(start, std::string(what) + " is cut off by the end of the track chunk");
        const std::uint8_t b = m_bytes[pos++];
        value = (value << 7) | (b & 0x7Fu);
        if ((b & 0x80u) == 0) return value;
    }
    failAt(start, std::string(what) + " is a variable-length quantity longer than 4 bytes");
}

void Parser::noteOn(int channel, int pitch, int velocity, long long tick) {
    ChannelState& state = m_channels[static_cast<std::size_t>(channel)];
    NoteQueue& held = state.held[static_cast<std::size_t>(pitch)];
    while (!held.empty()) {   // struck again: the pedal-held note of this pitch stops
        emit(held.pop(), channel, pitch, tick);
        --state.heldCount;
    }
    state.open[static_cast<std::size_t>(pitch)].push({tick, velocity});
    ++m_sounding;
}

void Parser::noteOff(int channel, int pitch, long long tick) {
    ChannelState& state = m_channels[static_cast<std::size_t>(channel)];
    NoteQueue& open = state.open[static_cast<std::size_t>(pitch)];
    if (open.empty()) return;   // nothing to release
    const OpenNote note = open.pop();
    if (state.pedalDown) {
        state.held[static_cast<std::size_t>(pitch)].push(note);
        ++state.heldCount;
    } else {
        emit(note, channel, pitch, tick);
    }
}

void Parser::sustain(int channel, int value, long long tick) {
    ChannelState& state = m_channels[static_cast<std::size_t>(channel)];
    const bool down = value >= 64;
    if (state.pedalDown && !down && state.heldCount > 0) {
        for (int pitch = 0; pitch < kPitches; ++pitch) {
            NoteQueue& held = state.held[static_cast<std::size_t>(pitch)];
            while (!held.empty()) emit(held.pop(), channel, pitch, tick);
        }
        state.heldCount = 0;
    }
    state.pedalDown = down;
}

void Parser::closeAll(long long tick) {
    for (int channel = 0; channel < kChannels; ++channel) {
        ChannelState& state = m_channels[static_cast<std::size_t>(channel)];
        for (int pitch = 0; pitch < kPitches && m_sounding > 0; ++pitch) {
            NoteQueue& held = state.held[static_cast<std::size_t>(pitch)];
            while (!held.empty()) emit(held.pop(), channel, pitch, tick);
            NoteQueue& open = state.open[static_cast<std::size_t>(pitch)];
            while (!open.empty()) emit(open.pop(), channel, pitch, tick);
        }
        state.pedalDown = false;
        state.heldCount = 0;
    }
}

void Parser::parseTrack(std::size_t begin, std::size_t end) {
    std::size_t pos = begin;
    long long tick = 0;
    int running = -1;   // running status, -1 when none yet
    while (pos < end) {
        const std::size_t eventStart = pos;
        tick += readVlq(pos, end, "delta time");
        if (pos >= end) failAt(eventStart, "event is cut off after its delta time by the end of the track chunk");
        int status = m_bytes[pos];
        if (status & 0x80) {
            ++pos;
        } else if (running >= 0) {
            status = running;
        } else {
            failAt(pos, "data byte " + hexByte(m_bytes[pos]) + " with no status byte before it (no running status)");
        }

        if (status < 0xF0) {   // channel message
            running = status;
            const std::size_t dataBytes = (status & 0xE0) == 0xC0 ? 1 : 2;   // program change, channel pressure: 1
            if (end - pos < dataBytes) {
                failAt(eventStart, "channel message " + hexByte(static_cast<unsigned>(status)) +
                                       " is cut off by the end of the track chunk");
            }
            for (std::size_t k = 0; k < dataBytes; ++k) {
                if (m_bytes[pos + k] & 0x80) {
                    failAt(pos + k, "data byte " + hexByte(m_bytes[pos + k]) + " of channel message " +
                                        hexByte(static_cast<unsigned>(status)) + " has its high bit set");
                }
            }
            const int d1 = m_bytes[pos];
            const int d2 = dataBytes == 2 ? m_bytes[pos + 1] : 0;
            pos += dataBytes;
            const int channel = status & 0x0F;
            switch (status & 0xF0) {
                case 0x90:
                    if (d2 > 0) {
                        noteOn(channel, d1, d2, tick);
                    } else {
                        noteOff(channel, d1, tick);
                    }
                    break;
                case 0x80: noteOff(channel, d1, tick); break;
                case 0xB0:
                    if (d1 == 64 && m_options.applySustainPedal) sustain(channel, d2, tick);
                    break;
                default: break;
            }
        } else if (status == 0xF0 || status == 0xF7) {   // sysex or escape: skipped
            const std::uint32_t length = readVlq(pos, end, "sysex length");
            if (length > end - pos) {
                failAt(eventStart, "sysex event of " + std::to_string(length) +
                                       " bytes runs past the end of the track chunk");
            }
            pos += length;
        } else if (status == 0xFF) {   // meta event
            if (pos >= end) failAt(eventStart, "meta event is cut off by the end of the track chunk");
            const unsigned type = m_bytes[pos++];
            const std::uint32_t length = readVlq(pos, end, "meta event length");
            if (length > end - pos) {
                failAt(eventStart, "meta event " + hexByte(type) + " of " + std::to_string(length) +
                                       " bytes runs past the end of the track chunk");
            }
            const std::size_t data = pos;
            pos += length;
            if (type == 0x2F) {   // end of track; whatever follows in the chunk is ignored
                break;
            } else if (type == 0x51) {
                if (length < 3) failAt(eventStart, "tempo event has " + std::to_string(length) + " data bytes, expected 3");
                const std::uint32_t us = (std::uint32_t{m_bytes[data]} << 16) |
                                         (std::uint32_t{m_bytes[data + 1]} << 8) | std::uint32_t{m_bytes[data + 2]};
                if (us == 0) failAt(eventStart, "tempo of 0 microseconds per quarter note");
                m_tempos.push_back({tick, static_cast<double>(us)});
            } else if (type == 0x58) {
                if (length < 2) {
                    failAt(eventStart, "time signature has " + std::to_string(length) + " data bytes, expected 4");
                }
                const int numerator = m_bytes[data];
                const int power = m_bytes[data + 1];
                if (numerator == 0) failAt(eventStart, "time signature numerator is 0");
                if (power > 8) {
                    failAt(eventStart, "time signature denominator 2^" + std::to_string(power) + " is too large (at most 2^8)");
                }
                m_timeSignatures.push_back({tick, numerator, 1 << power});
            } else if (type == 0x59) {
                if (length < 2) {
                    failAt(eventStart, "key signature has " + std::to_string(length) + " data bytes, expected 2");
                }
                const int sharps = static_cast<std::int8_t>(m_bytes[data]);
                const int mode = m_bytes[data + 1];
                if (sharps < -7 || sharps > 7) {
                    failAt(eventStart, "key signature with " + std::to_string(sharps) + " sharps (must be -7..7)");
                }
                if (mode > 1) failAt(eventStart, "key signature mode " + std::to_string(mode) + " (must be 0 major or 1 minor)");
                m_keySignatures.push_back({tick, sharps, mode == 1});
            }
        } else {
            failAt(pos - 1, "undefined status byte " + hexByte(static_cast<unsigned>(status)) + " in a track");
        }
    }
    closeAll(tick);
    m_trackEnds.push_back(tick);
}

MidiFile Parser::parse() {
    const std::size_t size = m_bytes.size();
    if (size == 0) failHeader("the MIDI file is empty (0 bytes)");
    if (size < 4 || std::memcmp(m_bytes.data(), "MThd", 4) != 0) {
        failHeader("not a Standard MIDI File: it does not start with \"MThd\"");
    }
    if (size < 14) failHeader("truncated: the file has " + std::to_string(size) + " bytes, a MIDI header needs 14");
    const std::uint32_t headerLength = be32(4);
    if (headerLength < 6) failHeader("header chunk length " + std::to_string(headerLength) + " is less than 6");
    if (headerLength > size - 8) {
        failHeader("header chunk length " + std::to_string(headerLength) + " runs past the end of the file (" +
                   std::to_string(size - 8) + " bytes left)");
    }
    MidiFile out;
    out.format = static_cast<int>(be16(8));
    const unsigned trackCount = be16(10);
    const unsigned division = be16(12);
    if (out.format == 2) failHeader("format 2 (independent sequences) is not supported, only formats 0 and 1");
    if (out.format > 2) failHeader("unknown format " + std::to_string(out.format) + " (expected 0 or 1)");
    if (division & 0x8000u) {
        // SMPTE time division: the high byte is minus the frame rate, the low
        // byte ticks per frame; ticks are then a fixed clock, and tempo events
        // only say where the quarter notes fall.
        const unsigned fps = 256u - (division >> 8);
        const unsigned perFrame = division & 0xFFu;
        if (fps != 24 && fps != 25 && fps != 29 && fps != 30) {
            failHeader("SMPTE time division with " + std::to_string(fps) +
                       " frames per second (a MIDI file may use 24, 25, 29 or 30)");
        }
        if (perFrame == 0) failHeader("SMPTE time division with 0 ticks per frame");
        // 29 stands for 29.97 (drop-frame NTSC time code).
        out.ticksPerSecond = (fps == 29 ? 30000.0 / 1001.0 : static_cast<double>(fps)) * perFrame;
    } else {
        if (division == 0) failHeader("time division of 0 ticks per quarter note");
        out.ticksPerQuarter = static_cast<int>(division);
    }

    // Chunks: MTrk chunks up to the announced count; others skipped; what follows ignored.
    std::size_t pos = 8 + std::size_t{headerLength};
    unsigned tracksRead = 0;
    while (tracksRead < trackCount) {
        if (pos == size) {
            failHeader("truncated: the header announces " + std::to_string(trackCount) + " tracks but the file ends after " +
                       std::to_string(tracksRead));
        }
        if (size - pos < 8) {
            throw InputError(m_name, "byte " + std::to_string(pos),
                             "truncated: chunk header cut off (" + std::to_string(size - pos) + " of 8 bytes)");
        }
        const bool isTrack = std::memcmp(m_bytes.data() + pos, "MTrk", 4) == 0;
        const std::uint32_t length = be32(pos + 4);
        if (length > size - pos - 8) {
            const std::string field = isTrack ? "track " + std::to_string(tracksRead) + ", byte " + std::to_string(pos)
                                              : "byte " + std::to_string(pos);
            throw InputError(m_name, field,
                             std::string(isTrack ? "track" : "chunk") + " length " + std::to_string(length) +
                                 " runs past the end of the file (" + std::to_string(size - pos - 8) + " bytes left)");
        }
        const std::size_t begin = pos + 8;
        pos = begin + length;
        if (!isTrack) continue;
        m_track = static_cast<int>(tracksRead);
        parseTrack(begin, pos);
        m_track = -1;
        ++tracksRead;
    }

    // The tempo map: all tracks merged, the last event on a tick wins.
    const double tpq = out.ticksPerQuarter;
    const double tps = out.ticksPerSecond;   // > 0: SMPTE clock, tempo events time nothing
    std::stable_sort(m_tempos.begin(), m_tempos.end(),
                     [](const TickTempo& a, const TickTempo& b) { return a.tick < b.tick; });
    for (const TickTempo& t : m_tempos) {
        if (!out.tempos.empty() && out.tempos.back().tick == t.tick) {
            out.tempos.back().microsecondsPerQuarter = t.microsecondsPerQuarter;
        } else {
            out.tempos.push_back({0.0, t.tick, t.microsecondsPerQuarter});
        }
    }
    std::vector<TempoChange> map;   // with 120 BPM from tick 0 when the file sets no tempo there
    if (out.tempos.empty() || out.tempos.front().tick != 0) map.push_back({0.0, 0, kMidiDefaultMicrosecondsPerQuarter});
    for (TempoChange& t : out.tempos) {
        if (tps > 0.0) {
            t.time = static_cast<double>(t.tick) / tps;
        } else if (!map.empty()) {
            const TempoChange& prev = map.back();
            t.time = prev.time + static_cast<double>(t.tick - prev.tick) * prev.microsecondsPerQuarter / (1e6 * tpq);
        }
        map.push_back(t);
    }
    const auto seconds = [&map, tpq, tps](long long tick) {
        if (tps > 0.0) return static_cast<double>(tick) / tps;
        auto it = std::upper_bound(map.begin(), map.end(), tick,
                                   [](long long value, const TempoChange& t) { return value < t.tick; });
        const TempoChange& seg = *(it - 1);
        return seg.time + static_cast<double>(tick - seg.tick) * seg.microsecondsPerQuarter / (1e6 * tpq);
    };

    out.notes.reserve(m_notes.size());
    for (const TickNote& n : m_notes) {
        out.notes.push_back({seconds(n.startTick), seconds(n.endTick), n.pitch, n.velocity, n.channel, n.track});
    }
    std::sort(out.notes.begin(), out.notes.end(), [](const MidiNote& a, const MidiNote& b) {
        if (a.start != b.start) return a.start < b.start;
        if (a.pitch != b.pitch) return a.pitch < b.pitch;
        if (a.channel != b.channel) return a.channel < b.channel;
        if (a.track != b.track) return a.track < b.track;
        if (a.end != b.end) return a.end < b.end;
        return a.velocity < b.velocity;
    });

    std::stable_sort(m_timeSignatures.begin(), m_timeSignatures.end(),
                     [](const TickTimeSignature& a, const TickTimeSignature& b) { return a.tick < b.tick; });
    for (const TickTimeSignature& t : m_timeSignatures) out.timeSignatures.push_back({seconds(t.tick), t.numerator, t.denominator});
    std::stable_sort(m_keySignatures.begin(), m_keySignatures.end(),
                     [](const TickKeySignature& a, const TickKeySignature& b) { return a.tick < b.tick; });
    for (const TickKeySignature& k : m_keySignatures) out.keySignatures.push_back({seconds(k.tick), k.sharps, k.minor});

    out.duration = 0.0;
    long long lastTick = 0;
    for (long long end : m_trackEnds) {
        lastTick = std::max(lastTick, end);
        out.duration = std::max(out.duration, seconds(end));
    }
    for (const MidiNote& n : out.notes) out.duration = std::max(out.duration, n.end);
    if (out.duration > kMaxPieceSeconds) {
        throw InputError(m_name, "", "the piece lasts " + fmt(out.duration / 3600.0) + " hours (events up to tick " +
                   std::to_string(lastTick) + "); pieces longer than " +
                   fmt(kMaxPieceSeconds / 3600.0) + " hours are not read");
    }
    return out;
}

// ------------------------------------------------------------ writing

struct Segment {
    long long tick;
    double time;             // seconds
    std::uint32_t tempo;     // microseconds per quarter
};

struct Event {
    long long tick;
    int priority;            // order within a tick
    std::size_t seq;         // then order of creation
    std::array<std::uint8_t, 8> bytes;
    std::size_t size;
};

class Encoder {
public:
    Encoder(const MidiFile& file, const std::string& name) : m_file(file), m_name(name) {}
    std::vector<std::uint8_t> encode();

private:
    [[noreturn]] void fail(const std::string& field, const std::string& message) const {
        throw InputError(m_name, field, message);
    }
    double secondsPerTick(std::uint32_t tempo) const { return tempo / (1e6 * m_file.ticksPerQuarter); }
    void checkTime(double t, const std::string& field, const char* what) const {
        if (!std::isfinite(t) || t < 0.0) fail(field, std::string(what) + " must be a finite time >= 0 seconds, got " + fmt(t));
    }
    long long toTick(double t, const std::string& field) const;
    void buildTempoMap();
    void writeTrack(std::vector<Event>& events, long long endTick, const std::string& field);

    const MidiFile& m_file;
    const std::string& m_name;
    std::vector<Segment> m_map;
    bool m_implicitStart = false;   // m_map starts with 120 BPM not in m_file.tempos
    std::vector<std::uint8_t> m_out;
    std::size_t m_seq = 0;

    Event event(long long tick, int priority, std::initializer_list<std::uint8_t> bytes) {
        Event e{tick, priority, m_seq++, {}, bytes.size()};
        std::copy(bytes.begin(), bytes.end(), e.bytes.begin());
        return e;
    }
};

long long Encoder::toTick(double t, const std::string& field) const {
    auto it = std::upper_bound(m_map.begin(), m_map.end(), t, [](double value, const Segment& s) { return value < s.time; });
    const Segment& seg = *(it == m_map.begin() ? it : it - 1);
    const double ticks = (t - seg.time) / secondsPerTick(seg.tempo);
    if (ticks > 1e15) fail(field, "time " + fmt(t) + " seconds is too far from the start to be written");
    return seg.tick + std::llround(std::max(0.0, ticks));
}

void Encoder::buildTempoMap() {
    m_map.clear();
    const auto& tempos = m_file.tempos;
    m_implicitStart = !tempos.empty() && tempos.front().time > 0.0;
    if (tempos.empty() || m_implicitStart) m_map.push_back({0, 0.0, kDefaultTempo});
    double lastTime = 0.0;
    for (std::size_t i = 0; i < tempos.size(); ++i) {
        const TempoChange& t = tempos[i];
        const std::string field = indexed("tempos", i);
        checkTime(t.time, field, "time");
        if (t.time < lastTime) fail(field, "tempo changes must be in time order, " + fmt(t.time) + " s comes after " + fmt(lastTime) + " s");
        lastTime = t.time;
        const double us = t.microsecondsPerQuarter;
        if (!std::isfinite(us) || std::llround(us) < 1 || std::llround(us) > kMaxTempo) {
            fail(field, "microsecondsPerQuarter must be 1..16777215, got " + fmt(us));
        }
        const auto tempo = static_cast<std::uint32_t>(std::llround(us));
        if (m_map.empty()) {
            m_map.push_back({0, 0.0, tempo});
            continue;
        }
        const Segment prev = m_map.back();
        const double spt = secondsPerTick(prev.tempo);
        const double ticks = (t.time - prev.time) / spt;
        if (ticks > 1e15) fail(field, "time " + fmt(t.time) + " seconds is too far from the start to be written");
        const long long tick = prev.tick + std::llround(ticks);
        if (tick == prev.tick) {   // quantised onto the previous change: the later one wins
            m_map.back().tempo = tempo;
            if (m_map.size() == 1) m_implicitStart = false;
            continue;
        }
        // The same arithmetic as the reader, so both agree on the times of ticks.
        const double time = prev.time + static_cast<double>(tick - prev.tick) * prev.tempo / (1e6 * m_file.ticksPerQuarter);
        m_map.push_back({tick, time, tempo});
    }
}

void Encoder::writeTrack(std::vector<Event>& events, long long endTick, const std::string& field) {
    std::sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
        if (a.tick != b.tick) return a.tick < b.tick;
        if (a.priority != b.priority) return a.priority < b.priority;
        return a.seq < b.seq;
    });
    std::vector<std::uint8_t> data;
    long long last = 0;
    const auto put = [&](long long tick, const std::uint8_t* bytes, std::size_t n) {
        const long long delta = tick - last;
        if (delta > kMaxVlq) {
            fail(field, "a gap of " + std::to_string(delta) + " ticks between events is more than a MIDI delta time holds (" +
                            std::to_string(kMaxVlq) + ")");
        }
        last = tick;
        const auto value = static_cast<std::uint32_t>(delta);
        std::array<std::uint8_t, 4> vlq{};
        int count = 0;
        std::uint32_t rest = value;
        do {
            vlq[static_cast<std::size_t>(count++)] = static_cast<std::uint8_t>(rest & 0x7Fu);
            rest >>= 7;
        } while (rest != 0);
        for (int k = count - 1; k >= 0; --k) {
            data.push_back(static_cast<std::uint8_t>(vlq[static_cast<std::size_t>(k)] | (k > 0 ? 0x80u : 0u)));
        }
        data.insert(data.end(), bytes, bytes + n);
    };
    for (const Event& e : events) put(e.tick, e.bytes.data(), e.size);
    const std::uint8_t endOfTrack[] = {0xFF, 0x2F, 0x00};
    put(std::max(last, endTick), endOfTrack, sizeof endOfTrack);

    if (data.size() > 0xFFFFFFFFu) fail(field, "track too large for a MIDI file");
    const auto length = static_cast<std::uint32_t>(data.size());
    for (char c : std::string("MTrk")) m_out.push_back(static_cast<std::uint8_t>(c));
    for (int shift = 24; shift >= 0; shift -= 8) m_out.push_back(static_cast<std::uint8_t>((length >> shift) & 0xFFu));
    m_out.insert(m_out.end(), data.begin(), data.end());
}

std::vector<std::uint8_t> Encoder::encode() {
    const MidiFile& f = m_file;
    if (f.ticksPerQuarter < 1 || f.ticksPerQuarter > 0x7FFF) {
        fail("ticksPerQuarter", "must be 1..32767, got " + std::to_string(f.ticksPerQuarter));
    }
    checkTime(f.duration, "duration", "duration");
    buildTempoMap();

    // Notes, checked and quantised, grouped by channel.
    std::array<std::vector<Event>, kChannels> channelEvents;
    for (std::size_t i = 0; i < f.notes.size(); ++i) {
        const MidiNote& n = f.notes[i];
        const std::string field = indexed("notes", i);
        checkTime(n.start, field, "start");
        checkTime(n.end, field, "end");
        if (n.end < n.start) fail(field, "end " + fmt(n.end) + " s is before start " + fmt(n.start) + " s");
        if (n.pitch < 0 || n.pitch > 127) fail(field, "pitch must be a MIDI pitch number 0..127, got " + std::to_string(n.pitch));
        if (n.velocity < 1 || n.velocity > 127) fail(field, "velocity must be 1..127, got " + std::to_string(n.velocity));
        if (n.channel < 0 || n.channel >= kChannels) fail(field, "channel must be 0..15, got " + std::to_string(n.channel));
        const long long on = toTick(n.start, field);
        const long long off = std::max(on, toTick(n.end, field));
        const auto ch = static_cast<std::uint8_t>(n.channel);
        const auto pitch = static_cast<std::uint8_t>(n.pitch);
        auto& events = channelEvents[static_cast<std::size_t>(n.channel)];
        // Within a tick: releases of earlier notes, then new notes, then notes of no length.
        events.push_back(event(on, 1, {static_cast<std::uint8_t>(0x90u | ch), pitch, static_cast<std::uint8_t>(n.velocity)}));
        events.push_back(event(off, off > on ? 0 : 2, {static_cast<std::uint8_t>(0x80u | ch), pitch, 0x40}));
    }

    // Track 0: tempo map and signatures.
    std::vector<Event> meta;
    for (const Segment& s : m_map) {
        if (&s == &m_map.front() && m_implicitStart) continue;   // 120 BPM before the first change: the reader assumes it
        meta.push_back(event(s.tick, 0, {0xFF, 0x51, 0x03, static_cast<std::uint8_t>((s.tempo >> 16) & 0xFFu),
                                         static_cast<std::uint8_t>((s.tempo >> 8) & 0xFFu),
                                         static_cast<std::uint8_t>(s.tempo & 0xFFu)}));
    }
    for (std::size_t i = 0; i < f.timeSignatures.size(); ++i) {
        const TimeSignatureEvent& t = f.timeSignatures[i];
        const std::string field = indexed("timeSignatures", i);
        checkTime(t.time, field, "time");
        if (t.numerator < 1 || t.numerator > 255) fail(field, "numerator must be 1..255, got " + std::to_string(t.numerator));
        int power = 0;
        while (power <= 8 && (1 << power) != t.denominator) ++power;
        if (power > 8) fail(field, "denominator must be a power of two 1..256, got " + std::to_string(t.denominator));
        meta.push_back(event(toTick(t.time, field), 1,
                             {0xFF, 0x58, 0x04, static_cast<std::uint8_t>(t.numerator), static_cast<std::uint8_t>(power), 24, 8}));
    }
    for (std::size_t i = 0; i < f.keySignatures.size(); ++i) {
        const KeySignatureEvent& k = f.keySignatures[i];
        const std::string field = indexed("keySignatures", i);
        checkTime(k.time, field, "time");
        if (k.sharps < -7 || k.sharps > 7) fail(field, "sharps must be -7..7, got " + std::to_string(k.sharps));
        meta.push_back(event(toTick(k.time, field), 1,
                             {0xFF, 0x59, 0x02, static_cast<std::uint8_t>(k.sharps & 0xFF), static_cast<std::uint8_t>(k.minor ? 1 : 0)}));
    }

    int trackCount = 1;
    for (const auto& events : channelEvents) trackCount += events.empty() ? 0 : 1;
    m_out.clear();
    for (char c : std::string("MThd")) m_out.push_back(static_cast<std::uint8_t>(c));
    const std::uint8_t lengthAndFormat[] = {0, 0, 0, 6, 0, 1};
    m_out.insert(m_out.end(), std::begin(lengthAndFormat), std::end(lengthAndFormat));
    m_out.push_back(static_cast<std::uint8_t>(trackCount >> 8));
    m_out.push_back(static_cast<std::uint8_t>(trackCount & 0xFF));
    m_out.push_back(static_cast<std::uint8_t>(f.ticksPerQuarter >> 8));
    m_out.push_back(static_cast<std::uint8_t>(f.ticksPerQuarter & 0xFF));

    writeTrack(meta, toTick(f.duration, "duration"), "tempo track");
    for (int ch = 0; ch < kChannels; ++ch) {
        auto& events = channelEvents[static_cast<std::size_t>(ch)];
        if (!events.empty()) writeTrack(events, 0, "channel " + std::to_string(ch));
    }
    return std::move(m_out);
}

}  // namespace

MidiFile parseMidi(std::span<const std::uint8_t> bytes, const std::string& name, const MidiReadOptions& options) {
    return Parser(bytes, name, options).parse();
}

MidiFile readMidiFile(const std::string& path, const MidiReadOptions& options) {
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (file == nullptr) throw InputError(path, "", "cannot read MIDI file: " + errnoText(errno));
    std::vector<std::uint8_t> bytes;
    std::array<std::uint8_t, 65536> buffer;
    int error = 0;
    bool tooLarge = false;
    for (;;) {
        const std::size_t got = std::fread(buffer.data(), 1, buffer.size(), file);
        if (got > 0) {
            if (bytes.size() + got > kMaxFileBytes) {
                tooLarge = true;
                break;
            }
            bytes.insert(bytes.end(), buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(got));
        }
        if (got < buffer.size()) {
            if (std::ferror(file)) error = errno;
            break;
        }
    }
    std::fclose(file);
    if (error != 0) throw InputError(path, "", "cannot read MIDI file: " + errnoText(error));
    if (tooLarge) throw InputError(path, "", "file is larger than 256 MiB, too large for a MIDI file");
    return parseMidi(bytes, path, options);
}

std::vector<std::uint8_t> writeMidi(const MidiFile& file) { return Encoder(file, "MIDI data").encode(); }

void writeMidiFile(const std::string& path, const MidiFile& file) {
    const std::vector<std::uint8_t> bytes = Encoder(file, path).encode();
    const OutputPlace place = outputPlace(path);
    const int fd = openOutput(place);
    if (fd < 0) throw InputError(path, "", "cannot write MIDI file: " + errnoText(errno));
    const auto failWrite = [&](int error) {
        ::close(fd);
        discardOutput(place);
        throw InputError(path, "", "cannot write MIDI file: " + errnoText(error));
    };
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            failWrite(errno);
        }
        done += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) failWrite(errno);
    if (::close(fd) != 0) {
        const int error = errno;
        discardOutput(place);
        throw InputError(path, "", "cannot write MIDI file: " + errnoText(error));
    }
    if (const int error = commitOutput(place)) throw InputError(path, "", "cannot write MIDI file: " + errnoText(error));
}

}  // namespace swarmpaint::music
