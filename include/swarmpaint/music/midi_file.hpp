#pragma once
// Standard MIDI Files (SMF): reading the notes, tempo map and signatures of a
// piece, and writing a piece back out.
//
// Reading accepts format 0 and format 1 files, timed in ticks per quarter
// note or in SMPTE frames (24, 25, 29.97 or 30 frames per second, ticks per
// frame). Rejected with swarmpaint::InputError: format 2 (independent
// sequences, no shared timeline), other SMPTE frame rates, a piece lasting
// more than 24 hours, and any structural damage: a file that is empty, not MIDI,
// truncated, has a chunk or event length past the end of its data, a
// variable-length quantity over 4 bytes, a data byte with no status before it,
// an undefined status byte, or a malformed tempo, time or key signature event.
// Messages read "NAME: track N, byte B: what is wrong" (B counts from the
// start of the file, N from 0 in MTrk order) or "NAME: header: ...".
// Tolerated: chunks other than MTrk (skipped), bytes after the last track the
// header announces, a track without an end-of-track event (it ends at its last
// event), meta events other than tempo, time and key signature (skipped),
// sysex F0/F7 (skipped), running status, also across meta and sysex events.
//
// Timing: all tempo events of all tracks form one tempo map (120 BPM until the
// first one); when several fall on one tick, the last one (track order, then
// file order) counts. Ticks become seconds through that map; in a file with
// SMPTE time division they are a fixed clock instead, and the tempo map only
// places the quarter notes (each TempoChange at its tick's time).
//
// Percussion: by General MIDI, channel 10 (index 9) plays unpitched drums;
// its notes are read like any other (isPercussion() tells them apart), so
// the rhythm keeps them and the harmony can leave them out.
//
// Notes: note-on with velocity 0 is a note-off. A note-off closes the earliest
// open note of its pitch and channel in its track (first in, first out); a
// note-off with no open note is ignored. Notes still open when their track ends
// are closed there. With MidiReadOptions::applySustainPedal, a note released
// while the sustain pedal (CC64 >= 64) of its channel is down, in its track,
// lasts until the pedal is released, the same pitch is struck again on that
// channel, or the track ends.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace swarmpaint::music {

struct MidiNote {
    double start = 0.0;     // seconds
    double end = 0.0;       // seconds, >= start
    int pitch = 60;         // MIDI pitch number, 0..127 (60 = middle C)
    int velocity = 100;     // 1..127
    int channel = 0;        // 0..15
    int track = 0;          // index of the MTrk chunk, from 0
};

// General MIDI's percussion channel (channel 10, counted from 1): its note
// numbers pick drums, not pitches.
constexpr int kPercussionChannel = 9;
inline bool isPercussion(const MidiNote& note) { return note.channel == kPercussionChannel; }

// Standard MIDI's tempo until a file's first tempo event: 120 quarter notes a minute.
inline constexpr double kMidiDefaultMicrosecondsPerQuarter = 500000.0;

struct TempoChange {
    double time = 0.0;                       // seconds
    long long tick = 0;                      // ticks from the start of the piece
    double microsecondsPerQuarter = kMidiDefaultMicrosecondsPerQuarter;
};

struct TimeSignatureEvent {
    double time = 0.0;   // seconds
    int numerator = 4;   // beats per bar
    int denominator = 4; // note value of a beat: 1, 2, 4, 8, ... (a power of two)
};

struct KeySignatureEvent {
    double time = 0.0;   // seconds
    int sharps = 0;      // -7..7: number of sharps, negative for flats
    bool minor = false;
};

struct MidiFile {
    int format = 1;                 // 0 or 1 as read; writeMidi always writes 1
    int ticksPerQuarter = 480;      // time division, ticks per quarter note, 1..32767 (480 when read from SMPTE)
    // > 0: the file was timed by SMPTE frames, this many ticks per second
    // (frames per second x ticks per frame); 0: by ticksPerQuarter and the
    // tempo map. writeMidi ignores it (it writes ticks per quarter).
    double ticksPerSecond = 0.0;
    std::vector<MidiNote> notes;    // sorted by start, then pitch (then channel, track, end)
    std::vector<TempoChange> tempos;                  // sorted by tick, one per tick
    std::vector<TimeSignatureEvent> timeSignatures;   // sorted by time
    std::vector<KeySignatureEvent> keySignatures;     // sorted by time
    double duration = 0.0;          // seconds: the end of the longest track (>= every note's end)
};

struct MidiReadOptions {
    bool applySustainPedal = true;  // extend notes held by CC64, see above
};

// Parses an SMF held in memory; `name` names it in error messages.
// Throws InputError for bad input (see above).
MidiFile parseMidi(std::span<const std::uint8_t> bytes, const std::string& name,
                   const MidiReadOptions& options = {});

// Reads and parses a file (at most 256 MiB). Throws InputError naming the path
// when it cannot be read or is not a valid SMF.
MidiFile readMidiFile(const std::string& path, const MidiReadOptions& options = {});

// Encodes a piece as a format 1 SMF at file.ticksPerQuarter: track 0 holds the
// tempo map (file.tempos; 120 BPM when empty), time and key signatures; then
// one track per channel used, in channel order. Times in seconds are quantised
// to the nearest tick through the tempo map. The tempo map is placed by each
// TempoChange's `time` (its `tick` is ignored and recomputed), so a piece can
// be described in seconds only. MidiNote::track is ignored. The tempo track
// ends at file.duration (or its last event, if later). Overlapping notes of one
// pitch and channel read back first in, first out.
// Throws InputError (field names the offending entry, e.g. "notes[3]") for
// values a SMF cannot hold: ticksPerQuarter outside 1..32767, pitch outside
// 0..127, velocity outside 1..127, channel outside 0..15, negative or
// non-finite times, end < start, tempos out of time order or outside
// 1..16777215 microseconds per quarter, signatures out of range, or a gap of
// more than 0x0FFFFFFF ticks between events.
std::vector<std::uint8_t> writeMidi(const MidiFile& file);

// writeMidi to a file, atomically: written to `path`.tmp-PID-N beside it, then
// renamed into place. Throws InputError naming the path on failure.
void writeMidiFile(const std::string& path, const MidiFile& file);

}  // namespace swarmpaint::music
