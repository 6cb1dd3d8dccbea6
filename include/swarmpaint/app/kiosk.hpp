#pragma once
// The gallery kiosk: the window left alone in a gallery, painting a
// playlist of pieces one after another, forever. Each piece starts a fresh
// painting; when it ends the painting is saved (nothing the swarm made is
// lost) and stays on show for a few seconds before the next piece begins.
// A piece that cannot be read is skipped with a notice (on screen and on
// stderr, for the operator's log); when no piece of the playlist can be
// played the kiosk says so and tries the playlist again after
// kKioskRetrySeconds. Paintings are numbered on from those already in the
// folder, and none is ever written over.

#include <filesystem>
#include <string>
#include <vector>

namespace swarmpaint::app {

// s of wall time the kiosk waits, when no piece could be played, before it
// tries the playlist again.
inline constexpr double kKioskRetrySeconds = 60.0;

struct KioskOptions {
    std::vector<std::string> playlist;   // music files, played in this order, then again
    std::filesystem::path saveDir;       // where each finished painting goes (created if missing)
    double showSeconds = 8.0;            // a finished painting stays on show this long, s
};

// The music files of a folder (MIDI, WAV, FLAC, Ogg, MP3, Opus, AIFF, M4A by
// extension, case-insensitive), sorted by name. Throws InputError naming the
// folder when it cannot be read or holds none.
std::vector<std::string> musicFilesIn(const std::filesystem::path& folder);

// Where kiosk paintings go by default: $XDG_DATA_HOME/swarmpaint/kiosk, or
// ~/.local/share/swarmpaint/kiosk.
std::filesystem::path defaultKioskDir();

// The file name of the n-th painting of the kiosk (from 1), after its
// piece: "0007-bach-prelude-c-major-bwv846.png".
std::string kioskPaintingName(int number, const std::string& musicPath);

// The largest number a painting in `folder` is named with (its name's
// leading 4 to 6 digits before a '-', ending .png, as kioskPaintingName
// writes them); 0 when there is none or the folder cannot be read. A kiosk started
// again goes on from there, so the paintings of an earlier run are kept.
int lastKioskNumber(const std::filesystem::path& folder);

}  // namespace swarmpaint::app
