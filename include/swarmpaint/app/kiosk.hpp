#pragma once
// The gallery kiosk: the window left alone in a gallery, painting a
// playlist of pieces one after another, forever. Each piece starts a fresh
// painting; when it ends the painting is saved (nothing the swarm made is
// lost) and stays on show for a few seconds before the next piece begins.
// A piece that cannot be read is skipped with a notice; the kiosk only
// gives up (and says so) when no piece of the playlist can be played.

#include <filesystem>
#include <string>
#include <vector>

namespace swarmpaint::app {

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

// The file name of the n-th painting of the kiosk's run (from 1), after its
// piece: "0007-bach-prelude-c-major-bwv846.png".
std::string kioskPaintingName(int number, const std::string& musicPath);

}  // namespace swarmpaint::app
