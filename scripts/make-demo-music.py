#!/usr/bin/env python3
"""Writes the bundled demo music under assets/music/ as Standard MIDI files.

The notes are data of our own: J. S. Bach's Prelude in C major, BWV 846
(Well-Tempered Clavier I, 1722; public domain), entered bar by bar by the
swarmpaint developers from the well-known score, and two short pieces
composed for swarmpaint (a slow lament in A minor and a quick dance in
D major) that exercise more rows of the paper's Table II. Run it again after
changing a table; the .mid files are committed so a user needs no Python.

    python3 scripts/make-demo-music.py [OUTDIR]
"""
import os
import struct
import sys

TPQ = 480  # ticks per quarter note


def vlq(n):
    out = [n & 0x7F]
    n >>= 7
    while n:
        out.append(0x80 | (n & 0x7F))
        n >>= 7
    return bytes(reversed(out))


def track(events):
    """events: (tick, bytes) in any order -> an MTrk chunk."""
    events = sorted(events, key=lambda e: (e[0], e[1][0] & 0xF0 == 0x90))  # note-offs first on a tick
    data = b""
    now = 0
    for tick, msg in events:
        data += vlq(tick - now) + msg
        now = tick
    data += vlq(0) + b"\xff\x2f\x00"
    return b"MTrk" + struct.pack(">I", len(data)) + data


def write_midi(path, notes, tempos, numerator, denominator, key_sharps, minor, title):
    """notes: (start_tick, length_ticks, pitch, velocity); tempos: (tick, bpm)."""
    meta = [(0, b"\xff\x03" + vlq(len(title)) + title.encode("ascii"))]
    meta.append((0, b"\xff\x58\x04" + bytes([numerator, {2: 1, 4: 2, 8: 3}[denominator], 24, 8])))
    meta.append((0, b"\xff\x59\x02" + struct.pack(">bB", key_sharps, 1 if minor else 0)))
    for tick, bpm in tempos:
        us = round(60_000_000 / bpm)
        meta.append((tick, b"\xff\x51\x03" + us.to_bytes(3, "big")))
    music = []
    for start, length, pitch, vel in notes:
        music.append((start, bytes([0x90, pitch, vel])))
        music.append((start + length, bytes([0x80, pitch, 0])))
    header = b"MThd" + struct.pack(">IHHH", 6, 1, 2, TPQ)
    with open(path, "wb") as f:
        f.write(header + track(meta) + track(music))


NAMES = {"C": 0, "D": 2, "E": 4, "F": 5, "G": 7, "A": 9, "B": 11}


def pitch(name):
    """'C4' = 60, 'F#3', 'Bb2'."""
    base = NAMES[name[0]]
    rest = name[1:]
    while rest and rest[0] in "#b":
        base += 1 if rest[0] == "#" else -1
        rest = rest[1:]
    return 12 * (int(rest) + 1) + base


# ---------------------------------------------------------------- BWV 846
# Bars 1-32: five notes per bar, played in each half bar as the figure
# n1 n2 n3 n4 n5 n3 n4 n5 (sixteenths), n1 held for the half bar, n2 from
# the second sixteenth to the end of the half bar.
BWV846_BARS = """
C4 E4 G4 C5 E5 | C4 D4 A4 D5 F5 | B3 D4 G4 D5 F5 | C4 E4 G4 C5 E5 |
C4 E4 A4 E5 A5 | C4 D4 F#4 A4 D5 | B3 D4 G4 D5 G5 | B3 C4 E4 G4 C5 |
A3 C4 E4 G4 C5 | D3 A3 D4 F#4 C5 | G3 B3 D4 G4 B4 | G3 Bb3 E4 G4 C#5 |
F3 A3 D4 A4 D5 | F3 Ab3 D4 F4 B4 | E3 G3 C4 G4 C5 | E3 F3 A3 C4 F4 |
D3 F3 A3 C4 F4 | G2 D3 G3 B3 F4 | C3 E3 G3 C4 E4 | C3 G3 Bb3 C4 E4 |
F2 F3 A3 C4 E4 | F#2 C3 A3 C4 Eb4 | Ab2 F3 B3 C4 D4 | G2 F3 G3 B3 D4 |
G2 E3 G3 C4 E4 | G2 D3 G3 C4 F4 | G2 D3 G3 B3 F4 | G2 Eb3 A3 C4 F#4 |
G2 E3 G3 C4 G4 | G2 D3 G3 C4 F4 | G2 D3 G3 B3 F4 | C2 C3 G3 Bb3 E4
"""
# Bars 33-34: a held low C under a free run of sixteenths; bar 35: the final chord.
BWV846_CODA = [
    ("C2", "C3 F3 A3 C4 F4 C4 A3 C4 A3 F3 A3 F3 D3 F3 D3"),
    ("C2", "B2 G4 B4 D5 F5 D5 B4 D5 B4 G4 B4 D4 F4 E4 D4"),
]


def bwv846():
    s16 = TPQ // 4
    bar = 16 * s16
    notes = []
    bars = [b.split() for b in BWV846_BARS.replace("\n", " ").split("|")]
    for i, (n1, n2, n3, n4, n5) in enumerate(bars):
        for half in range(2):
            t = i * bar + half * 8 * s16
            notes.append((t, 8 * s16, pitch(n1), 72))
            notes.append((t + s16, 7 * s16, pitch(n2), 64))
            for k, n in enumerate([n3, n4, n5, n3, n4, n5]):
                notes.append((t + (2 + k) * s16, s16, pitch(n), 60 + (6 if k % 3 == 0 else 0)))
    t0 = len(bars) * bar
    for j, (low, run) in enumerate(BWV846_CODA):
        t = t0 + j * bar
        notes.append((t, bar, pitch(low), 70))
        for k, n in enumerate(run.split()):
            notes.append((t + (1 + k) * s16, s16, pitch(n), 62))
    t = t0 + 2 * bar
    for n in ["C2", "C3", "E4", "G4", "C5"]:
        notes.append((t, bar, pitch(n), 66))
    tempos = [(0, 66.0), (t0 + bar, 60.0), (t0 + 2 * bar, 52.0)]
    return notes, tempos


# --------------------------------------------------------- our own pieces
# Chords as (beats, bass, upper voices); each bar's chord is played as a
# bass note plus eighths going up and down over the chord.


def chordal(progression, velocity):
    notes = []
    t = 0
    for beats, bass, upper in progression:
        length = beats * TPQ
        ups = [pitch(n) for n in upper.split()]
        notes.append((t, length, pitch(bass), velocity + 6))
        order = ups + ups[-2:0:-1]
        for k in range(beats * 2):
            notes.append((t + k * TPQ // 2, TPQ // 2, order[k % len(order)], velocity - (4 if k % 2 else 0)))
        t += length
    return notes


# A minor, slow: i iv V7 i | VI iv6 N6 V7 | i v VII III | iv6 vii-dim7 V i |
# iv(add6) VI V7 and a Picardy close (minor tonic, natural minor, Neapolitan,
# diminished seventh, added sixth in minor, dominant seventh).
LAMENT = [
    (3, "A2", "C4 E4 A4"), (3, "D3", "D4 F4 A4"), (3, "E2", "D4 G#4 B4"), (3, "A2", "C4 E4 A4"),
    (3, "F2", "C4 F4 A4"), (3, "D3", "F4 A4 D5"), (3, "D3", "Bb3 F4 Bb4"), (3, "E2", "D4 G#4 B4"),
    (3, "A2", "C4 E4 A4"), (3, "E3", "G3 B3 E4"), (3, "G2", "B3 D4 G4"), (3, "C3", "C4 E4 G4"),
    (3, "F3", "A3 D4 F4"), (3, "G#2", "B3 D4 F4"), (3, "E2", "B3 E4 G#4"), (3, "A2", "C4 E4 A4"),
    (3, "D3", "D4 F4 A4 B4"), (3, "Bb2", "D4 F4 Bb4"), (3, "E2", "D4 G#4 B4"), (6, "A2", "C#4 E4 A4"),
]

# D major, quick: I V/V V I | IV I6/4 V7 I | vi V/vi vi I+ | IV IV(add6) V7 I |
# V7/IV IV ii V7 | I V7 I (major tonic, secondary dominants, augmented, added sixth);
# played twice.
DANCE = [
    (2, "D3", "F#4 A4 D5"), (2, "E3", "G#4 B4 D5"), (2, "A2", "E4 A4 C#5"), (2, "D3", "F#4 A4 D5"),
    (2, "G2", "G4 B4 D5"), (2, "A2", "F#4 A4 D5"), (2, "A2", "E4 G4 C#5"), (2, "D3", "F#4 A4 D5"),
    (2, "B2", "F#4 B4 D5"), (2, "F#2", "E4 A#4 C#5"), (2, "B2", "F#4 B4 D5"), (2, "D3", "F#4 A#4 D5"),
    (2, "G2", "G4 B4 D5"), (2, "G2", "E4 G4 B4 D5"), (2, "A2", "E4 G4 C#5"), (2, "D3", "F#4 A4 D5"),
    (2, "D3", "C4 F#4 A4"), (2, "G2", "G4 B4 D5"), (2, "E3", "G4 B4 E5"), (2, "A2", "E4 G4 C#5"),
    (2, "D3", "F#4 A4 D5"), (2, "A2", "E4 G4 C#5"), (4, "D3", "F#4 A4 D5"),
]


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "assets", "music")
    os.makedirs(out, exist_ok=True)
    notes, tempos = bwv846()
    write_midi(os.path.join(out, "bach-prelude-c-major-bwv846.mid"), notes, tempos, 4, 4, 0, False,
               "J. S. Bach: Prelude in C major, BWV 846")
    write_midi(os.path.join(out, "lament-a-minor.mid"), chordal(LAMENT, 58), [(0, 52.0)], 3, 4, 0,
               True, "swarmpaint: Lament in A minor")
    write_midi(os.path.join(out, "dance-d-major.mid"), chordal(DANCE + DANCE, 74), [(0, 152.0)], 2, 4, 2,
               False, "swarmpaint: Dance in D major")
    for f in sorted(os.listdir(out)):
        if f.endswith(".mid"):
            print("wrote", os.path.join(out, f))


if __name__ == "__main__":
    main()
