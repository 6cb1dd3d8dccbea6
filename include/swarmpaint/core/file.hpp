#pragma once
// Reading a user's file whole, with the one-line errors the command line
// prints; and where an output file is written.

#include <cstdio>
#include <string>

namespace swarmpaint {

// The whole file as bytes; throws InputError naming the path when it is a
// folder, cannot be opened or cannot be read.
std::string readTextFile(const std::string& path);

// Throws InputError naming `path` unless it is a regular file (or a link to
// one): "no such file", "is a directory, not a file", or a pipe, device or
// socket, which swarmpaint cannot read (a FIFO would block the first open and
// could be read only once; inputs are opened more than once).
void requireInputFile(const std::string& path);

// Where the data of an output named `path` goes. Writers replace a regular
// file atomically: they write `temporary`, a fresh name beside it, and
// rename it over `target` once complete, so a failed run leaves the old file
// (or none). A symlink is followed: its target is replaced, the link stays.
// A device, FIFO or socket already there (/dev/null, /dev/stdout, a named
// pipe) cannot be replaced, and renaming over it would break it for every
// other program (as root, /dev/null would become a PNG): it is written in
// place (`direct`, temporary == target, nothing to rename or remove).
struct OutputPlace {
    std::string target;      // the file the data ends up in
    std::string temporary;   // where the writer writes
    bool direct = false;
};
OutputPlace outputPlace(const std::string& path);

// The target and `direct` of outputPlace(path), with no temporary named:
// for checking outputs before a job. A name that goes through a descriptor
// (/dev/stdout, /dev/fd/N, /proc/self/fd/N) is direct too, whatever it ends
// at: a shell's "> file" is the shell's to replace, not ours.
OutputPlace resolveOutput(const std::string& path);

// Opens place.temporary for writing: a direct output appended to (">> log"
// keeps its lines), a temporary created fresh (never an existing file).
// Returns the descriptor, or -1 with errno set.
int openOutput(const OutputPlace& place);
// The same as a stdio stream ("wb" over that descriptor); nullptr with errno set.
std::FILE* openOutputFile(const OutputPlace& place);

// Whether `path` is the file this process's stdout writes to (then reports
// such as "wrote ..." belong on stderr).
bool isStandardOutput(const std::string& path);

// After the temporary is complete and closed: renames it over the target
// (nothing when direct). Returns 0 or the errno of the failed rename, after
// removing the temporary.
int commitOutput(const OutputPlace& place);

// Removes an unfinished temporary (nothing when direct).
void discardOutput(const OutputPlace& place);

// Temporaries that a stopped process must not leave behind. outputPlace
// tracks its temporary until commitOutput or discardOutput; a writer with a
// temporary of its own (a video) tracks it itself. Up to 32 at a time (more
// are written as usual, only not cleaned up on a signal).
void trackTemporary(const std::string& path);
void untrackTemporary(const std::string& path);

// Installs, once, handlers for SIGINT, SIGTERM and SIGHUP (Ctrl-C, kill, a
// closed terminal) that remove the tracked temporaries and then let the
// signal end the process as it would have (same exit status).
void removeTemporariesOnSignals();

}  // namespace swarmpaint
