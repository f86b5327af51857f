#!/usr/bin/env python3
"""Fuzzes the files Periskin reads, as a hostile or careless user would.

Families of mutations (all seeded, so a run can be repeated exactly):
  truncation  the file cut at a byte
  flips       one to three bytes replaced (random bytes and the formats' own punctuation)
  tokens      a number replaced by NaN, inf, 1e308, a denormal, a huge count...; a word
              replaced by another of the file; a line deleted, doubled or swapped
  handcrafted the cases found by hand (a deleted taxel line, zero-width bins, a slot
              without a taxel, a directory as the scene, 4,096 bins...)
over eight formats: scenes (.toml), Periskin representations (.pps), the original
representations (.ini), skinGui position files (.txt), the eye cameras' icubEyes.ini
calibrations (read through a scene's [perception] calibration), recorded sessions
(periskin --record), lessons (scenes/lessons/*.toml) and the journal's real-robot sessions
(JSON, `periskin experiment journal --data`). Every case is run through
`periskin run --duration 0`, which loads a scene and everything it names exactly as every
command does (representations, position files and calibrations through a scene that names
them); a session through `periskin run --replay` (its seed runs 0.4 s), a lesson through
`periskin lesson --check` (its scene, steps, checks and actions, headless), a journal file
through `periskin experiment journal` (its replay, report and figure).

It asserts, for every case:
  - the exit code is 0 (valid) or 2 (a clean error), never a signal or another code;
  - it never hangs (20 s per case) and never takes more than 4 GiB;
  - an exit-2 message names a location (file:line, with the column where there is one);
  - a mutated .pps that loads has the counts it states (version 2: `taxels N`, one
    taxel line per virtual taxel, for every part).
and prints the table: tried, clean error with location, error without location, valid,
crash, hang (and, for .pps, loaded with other counts than stated or implied).

  tests/fuzz/fuzz_inputs.py --periskin build/app/periskin             # CI size, <= 60 s
  tests/fuzz/fuzz_inputs.py --periskin build/app/periskin --long      # thousands of cases
Exit code 0 when every assertion held, 1 otherwise (the failures are listed).
"""

import argparse
import json
import os
import random
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time
import threading

CASE_TIMEOUT = 20.0            # s: beyond this a case is a hang
MEMORY_LIMIT = 4 << 30         # bytes of address space per case
LOCATION = re.compile(r"[^\s:]+:\d+(?::\d+)?: ")
# What is wrong with a whole file (a directory given as a file) has the file as its location.
FILE_LOCATION = re.compile(r"^periskin \w+: \S+: (is a directory|is not a regular file|no such file)")

FORMATS = ("scene", "pps", "ini", "position", "eyes", "session", "lesson", "journal")
FAMILIES = ("truncation", "flips", "tokens", "handcrafted")

# ---- the corpus ----------------------------------------------------------------------------------


def read(path):
    with open(path, "rb") as f:
        return f.read()


def position_part(text):
    """The skin part a position file is for (its `name` line; 'chest' is the torso)."""
    m = re.search(rb"^\s*name\s+(\S+)", text, re.M)
    name = m.group(1).decode() if m else "l_hand"
    return "torso" if name == "chest" else name


def corpus(source, shared):
    """Seed files per format: what the project ships and writes, plus real data if present."""
    seeds = {f: [] for f in FORMATS}
    scenes = os.path.join(source, "scenes")
    for name in sorted(os.listdir(scenes)):
        if name.endswith(".toml"):
            seeds["scene"].append((name, read(os.path.join(scenes, name))))
    reps = os.path.join(source, "assets", "representations")
    for name in sorted(os.listdir(reps)):
        if name.endswith(".pps"):
            seeds["pps"].append((name, read(os.path.join(reps, name))))
    fixtures = os.path.join(source, "tests", "fixtures")
    for name in sorted(os.listdir(os.path.join(fixtures, "pps"))):
        kind = "pps" if name.endswith(".pps") else "ini" if name.endswith(".ini") else None
        if kind:
            seeds[kind].append((name, read(os.path.join(fixtures, "pps", name))))
    for name in sorted(os.listdir(os.path.join(fixtures, "skin"))):
        seeds["position"].append((name, read(os.path.join(fixtures, "skin", name))))
    for name in sorted(os.listdir(os.path.join(fixtures, "sessions"))):
        seeds["session"].append((name, read(os.path.join(fixtures, "sessions", name))))
    lessons = os.path.join(scenes, "lessons")
    for name in sorted(os.listdir(lessons)):
        if name.endswith(".toml"):
            seeds["lesson"].append((name, read(os.path.join(lessons, name))))
    for name in sorted(os.listdir(os.path.join(fixtures, "eyes"))):
        seeds["eyes"].append((name, read(os.path.join(fixtures, "eyes", name))))
    for name in sorted(os.listdir(os.path.join(fixtures, "journal"))):
        seeds["journal"].append((name, read(os.path.join(fixtures, "journal", name))))
    if shared:
        learned = os.path.join(shared, "data", "pps-learned")
        if os.path.isdir(learned):
            for name in sorted(os.listdir(learned)):
                seeds["ini"].append((name, read(os.path.join(learned, name))))
        positions = os.path.join(shared, "data", "icub-skin-positions")
        if os.path.isdir(positions):
            for name in sorted(os.listdir(positions)):
                seeds["position"].append((name, read(os.path.join(positions, name))))
    return seeds


# ---- mutations -----------------------------------------------------------------------------------

SPECIAL_NUMBERS = [b"nan", b"inf", b"-inf", b"1e308", b"-1e308", b"4.9e-324", b"0", b"-0",
                   b"-1", b"1.5", b"1e9", b"4096", b"65536", b"2147483648", b"99999999999999999999",
                   b'""', b"[]", b"()"]
FLIP_BYTES = list(b"()[]{}\"'=#,.-+:\n\t 0123456789eE") + [0, 0xFF, 0x80, 0xC3]
NUMBER = re.compile(rb"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")
WORD = re.compile(rb"[A-Za-z_][A-Za-z_0-9]*")


def truncate(rng, text):
    cut = rng.randrange(0, max(1, len(text)))
    return text[:cut], "cut at byte %d" % cut


def flip(rng, text):
    if not text:
        return text, "empty"
    data = bytearray(text)
    where = []
    for _ in range(rng.randint(1, 3)):
        i = rng.randrange(len(data))
        data[i] = rng.choice(FLIP_BYTES) if rng.random() < 0.7 else rng.randrange(256)
        where.append(i)
    return bytes(data), "bytes %s" % where


def token_edit(rng, text):
    lines = text.split(b"\n")
    kind = rng.choice(["number", "number", "number", "word", "delete", "double", "swap"])
    if kind in ("delete", "double", "swap") and len(lines) > 1:
        i = rng.randrange(len(lines) - 1)
        if kind == "delete":
            del lines[i]
        elif kind == "double":
            lines.insert(i, lines[i])
        else:
            lines[i], lines[i + 1] = lines[i + 1], lines[i]
        return b"\n".join(lines), "%s line %d" % (kind, i + 1)
    pattern = NUMBER if kind == "number" else WORD
    spots = list(pattern.finditer(text))
    if not spots:
        return text, "no token"
    m = rng.choice(spots)
    if kind == "number":
        new = rng.choice(SPECIAL_NUMBERS)
    else:
        new = rng.choice(spots).group(0) if rng.random() < 0.7 else b"unknown_key"
    return text[:m.start()] + new + text[m.end():], "%r -> %r at byte %d" % (
        m.group(0)[:20], new, m.start())


def handcrafted(source, shared):
    """(format, description, text) of the cases found by hand. Scenes name files as if
    they stood in scenes/ of the source tree (the runner links assets/ there)."""
    cases = []
    lf = read(os.path.join(source, "assets", "representations", "left-forearm.pps")).split(b"\n")
    # sed '57d': one line of the shipped representation deleted (a taxel line in the
    # version 1 file), and the first taxel line of each part.
    lines = [57, 40, 20, 25]
    lines += [i + 1 for i, l in enumerate(lf) if l.startswith(b"taxel ") and
              (i == 0 or not lf[i - 1].startswith(b"taxel "))]
    for n in lines:
        if n <= len(lf):
            cut = list(lf)
            del cut[n - 1]
            what = lf[n - 1].split(b" (")[0].decode("utf-8", "replace")[:30]
            cases.append(("pps", "left-forearm.pps with line %d (%s) deleted" % (n, what),
                          b"\n".join(cut)))
    cut = [l for l in lf if not l.startswith(b"sigma_bins")]
    cases.append(("pps", "left-forearm.pps without its sigma_bins lines", b"\n".join(cut)))
    cases.append(("pps", "a part the skin lacks",
                  b"periskin_pps 1\npart l_foot\nmapping (3 3)\ntaxel 3 (0 0 0 0 0 0 0 0 0 0 0 0 0 0"
                  b" 0 0 0 0 0 0) (0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0)\nend_part\nend\n"))
    cases.append(("pps", "more slots than the skin",
                  b"periskin_pps 1\npart l_hand\nd_bins 2\nmapping (" + b" ".join([b"3"] * 200) +
                  b")\ntaxel 3 (0 0) (0 0)\nend_part\nend\n"))
    cases.append(("pps", "4,096 bins", b"periskin_pps 1\npart l_hand\nd_bins 4096\nend_part\nend\n"))
    small = read(os.path.join(source, "tests", "fixtures", "pps", "small_1d.ini"))
    cases.append(("ini", "4,096 bins", re.sub(rb"binsNum\s*\([^)]*\)", b"binsNum (4096 1)", small)))
    cases.append(("ini", "zero-width bins", re.sub(rb"ext\s*\([^)]*\)", b"ext (0.0 4.9e-324)", small)))
    cases.append(("ini", "Mapping shorter than size",
                  b"[l_hand]\nmodality 1D\nsize 192\nnTaxels 1\next (-0.1 0.2)\nbinsNum (2 1)\n"
                  b"Mapping (3 3 3 3)\n3 (1 2) (3 4)\n"))
    cases.append(("ini", "size 191 of the hand's 192",
                  b"[l_hand]\nmodality 1D\nsize 191\nnTaxels 1\next (-0.1 0.2)\nbinsNum (2 1)\n"
                  b"Mapping (" + b" ".join([b"3"] * 191) + b")\n3 (1 2) (3 4)\n"))
    if shared:
        for name in ("taxels1D_empty.ini", "taxels1D_learned_rightHandLeftForearm.ini"):
            path = os.path.join(shared, "data", "pps-learned", name)
            if os.path.exists(path):
                text = read(path)
                cases.append(("ini", "the real " + name, text))
                second = [m.start() for m in re.finditer(rb"^\[", text, re.M)]
                if len(second) > 1:
                    cases.append(("ini", name + " cut at a group boundary", text[:second[1]]))
    scene = b"[scene]\nname = \"hand-made\"\n"
    for desc, body in [
        ("zero-width bins", b"[pps]\nd_range = [0.0, 4.9e-324]\n"),
        ("1,000 D bins and a small sigma", b"[pps]\nd_bins = 1000\nsigma = 0.05\n"),
        ("200 D bins and a small sigma", b"[pps]\nd_bins = 200\nsigma = 0.05\n"),
        ("64 x 64 bins in 2D, small sigma", b"[pps]\nmodality = \"2D\"\nd_bins = 64\nttc_bins = 64\n"
         b"sigma = 0.05\n"),
        ("a selected slot with no taxel", b"[skin]\nselected = [\"l_forearm:6\"]\n"),
        ("a logged slot with no taxel", b"[run]\nlog = [\"l_forearm:6\"]\n"),
        ("a shower at a slot with no taxel", b"[[showers]]\npart = \"l_forearm\"\nslot = 10\n"),
        ("a shower at slots with no taxel", b"[[showers]]\npart = \"l_forearm\"\nslots = [6, 10]\n"),
        ("an object absurdly far away", b"[[objects]]\nposition = [1e5, 0, 0]\n"),
        ("an object beyond the world", b"[[objects]]\nposition = [25, 0, 0]\n"),
        ("a missing load file", b"[pps]\nload = \"nowhere.pps\"\n"),
        ("a directory as the load file", b"[pps]\nload = \".\"\n"),
        ("a missing calibration file", b"[skin.calibration]\nl_forearm = \"nowhere.txt\"\n"),
        ("1,000 copies of one screenshot time",
         b"[run]\nscreenshots = [" + b", ".join([b"0.0"] * 1000) + b"]\n"),
        ("500 distinct screenshot times",
         b"[run]\nscreenshots = [" + b", ".join(b"%d" % (i + 100) for i in range(500)) + b"]\n"),
        ("an unknown panel", b"[view]\npanels = [\"robots\"]\n"),
        ("a huge image", b"[view]\nsize = [8192, 8192]\n"),
        ("5,000 objects allowed", b"[physics]\nmax_objects = 5000\n"),
        ("a buffer of 60,000 samples", b"[pps]\nbuffer_length = 60\nsample_step = 0.001\n"),
        ("200 showers", b"[[showers]]\npart = \"l_forearm\"\n" * 200),
    ]:
        cases.append(("scene", desc, scene + body))
    for key in (b"threshold", b"sigma", b"rf_angle", b"rf_extent", b"buffer_length", b"sample_step"):
        for value in (b"nan", b"inf", b"1e308", b"-1e308"):
            cases.append(("scene", "[pps] %s = %s" % (key.decode(), value.decode()),
                          scene + b"[pps]\n" + key + b" = " + value + b"\n"))
    cases.append(("scene-dir", "a directory as the scene", b""))
    session = read(os.path.join(source, "tests", "fixtures", "sessions", "short.txt"))
    for desc, body in [
        ("an end 10^11 ticks away", re.sub(rb"end \d+", b"end 99999999999", session)),
        ("a tick past 2^64", session.replace(b"at 40 ", b"at 99999999999999999999999 ")),
        ("a shower of 2^31 approaches", session.replace(b"count 3", b"count 2147483648")),
        ("an approach of NaN speed", session.replace(b"speed_max 0.15", b"speed_max nan", 1)),
        ("an unknown action", session.replace(b"clear_objects", b"explode")),
        ("a missing scene", session.replace(b"src-scenes/default.toml", b"nowhere.toml")),
    ]:
        cases.append(("session", desc, body))
    lesson = read(os.path.join(source, "scenes", "lessons", "01-skin.toml"))
    step = b'[[steps]]\ntitle = "s"\ntext = "t"\ntask = "k"\ncheck = "selected >= 1"\n'
    for desc, body in [
        ("201 steps", lesson + step * 201),
        ("a check on an unknown quantity", lesson.replace(b"panel(skin) == 1", b"warp(skin) == 1")),
        ("a check with 10,000 clauses", lesson.replace(b"check = \"panel(skin) == 1\"",
                                                       b"check = \"" + b" and ".join(
                                                           [b"panel(skin) == 1"] * 10000) + b"\"")),
        ("an unknown panel in a step", lesson.replace(b'camera = "left_arm"', b'panels = ["dock"]')),
        ("no steps", lesson[:lesson.index(b"\n[[steps]]")]),
    ]:
        cases.append(("lesson", desc, body))
    hand = read(os.path.join(source, "tests", "fixtures", "skin", "quirky_l_hand.txt"))
    rows = hand.split(b"[calibration]")
    if len(rows) == 2:
        body = rows[1].split(b"\n")
        cases.append(("position", "a row deleted", rows[0] + b"[calibration]" +
                      b"\n".join(body[:5] + body[6:])))
        cases.append(("position", "a coordinate of 1e308", rows[0] + b"[calibration]" +
                      re.sub(rb"-?\d+\.\d+", b"1e308", rows[1], count=1)))
        cases.append(("position", "no [calibration]", rows[0]))
    eyes = read(os.path.join(source, "tests", "fixtures", "eyes", "icub_eyes_640.ini"))
    cases.append(("eyes", "w of 1e308", re.sub(rb"\bw\s+640", b"w 1e308", eyes, count=1)))
    cases.append(("eyes", "a zero focal length", re.sub(rb"fx\s+[\d.]+", b"fx 0", eyes, count=1)))
    cases.append(("eyes", "a NaN distortion", re.sub(rb"k1\s+\S+", b"k1 nan", eyes, count=1)))
    cases.append(("eyes", "the left group twice", eyes + b"\n[CAMERA_CALIBRATION_LEFT]\nfx 1\n"))
    cases.append(("eyes", "no right group", eyes.replace(b"CAMERA_CALIBRATION_RIGHT", b"OTHER")))
    cases.append(("eyes", "an unterminated group header", eyes.replace(b"[general]", b"[general")))
    journal = read(os.path.join(source, "tests", "fixtures", "journal", "two_sessions.json"))
    for desc, body in [
        ("10,000 events declared", journal.replace(b'"_cell_dims":[3,2]', b'"_cell_dims":[10000,2]')),
        ("1,000 D bins", journal.replace(b'"nSamplX":8', b'"nSamplX":1000')),
        ("a field angle of 0", journal.replace(b'"angl":41.4096', b'"angl":0', 1)),
        ("a session sharing its own events", journal.replace(b"IDENTICAL_TO_A", b"IDENTICAL_TO_B")),
        ("10,000 events learned", journal.replace(b'"posEv":2', b'"posEv":9999', 1)),
        ("an empty trajectory", re.sub(rb'"PosRaw":\[\[.*?\]\],"Outcome":(-?1),"line":(\d+),"PosClocked":\[\[.*?\]\],'
                                       rb'"Pos":\[\[.*?\]\],"Vel":\[\[.*?\]\]',
                                       rb'"PosRaw":[],"Outcome":\1,"line":\2,"PosClocked":[],"Pos":[],"Vel":[]',
                                       journal, count=1)),
        ("NaN positions", journal.replace(b'"Pos":[[0.0,0,0.25]', b'"Pos":[[null,0,null]', 1)),
    ]:
        cases.append(("journal", desc, body))
    return cases


def lines_of(text):
    return text.split(b"\n")


# ---- running a case ------------------------------------------------------------------------------


class Runner:
    def __init__(self, periskin, source, work):
        self.periskin = periskin
        self.source = source
        self.work = work

    def workspace(self, slot):
        root = os.path.join(self.work, "w%d" % slot)
        scenes = os.path.join(root, "scenes")
        os.makedirs(scenes, exist_ok=True)
        assets = os.path.join(root, "assets")
        if not os.path.exists(assets):
            os.symlink(os.path.join(self.source, "assets"), assets)
        # The session seeds name their scene as src-scenes/..., from the workspace.
        src_scenes = os.path.join(root, "src-scenes")
        if not os.path.exists(src_scenes):
            os.symlink(os.path.join(self.source, "scenes"), src_scenes)
        # Lessons stand in scenes/lessons/ and name files from there (../../assets).
        os.makedirs(os.path.join(scenes, "lessons"), exist_ok=True)
        return root, scenes

    def run(self, slot, fmt, text, part):
        """Runs one case; returns (outcome, message, loaded counts or None)."""
        root, scenes = self.workspace(slot)
        out = os.path.join(root, "out")
        shutil.rmtree(out, ignore_errors=True)
        scene = os.path.join(scenes, "case.toml")
        if os.path.isdir(scene):
            shutil.rmtree(scene)
        if fmt == "scene":
            data = text
        elif fmt == "scene-dir":
            os.makedirs(os.path.join(scenes, "case_dir.toml"), exist_ok=True)
            scene = os.path.join(scenes, "case_dir.toml")
            data = None
        elif fmt == "pps":
            write(os.path.join(scenes, "case.pps"), text)
            data = b"[pps]\nload = \"case.pps\"\n"
        elif fmt == "ini":
            write(os.path.join(scenes, "case.ini"), text)
            data = b"[pps]\nload = \"case.ini\"\n"
        elif fmt in ("session", "lesson", "journal"):
            data = None  # written below, where their command reads them
        elif fmt == "eyes":
            write(os.path.join(scenes, "case_eyes.ini"), text)
            data = b"[perception]\ncalibration = \"case_eyes.ini\"\n"
        else:  # position file, read in place of the part its seed is for
            write(os.path.join(scenes, "case.txt"), text)
            data = b"[skin.calibration]\n" + part.encode() + b" = \"case.txt\"\n"
        if data is not None and fmt not in ("session", "lesson", "journal"):
            write(scene, data)
        cmd = [self.periskin, "run", "--scene", scene, "--duration", "0", "--out", out]
        prefix = "periskin run: "
        if fmt == "session":
            session = os.path.join(scenes, "case-session.txt")
            write(session, text)
            cmd = [self.periskin, "run", "--replay", session, "--out", out]
        elif fmt == "lesson":
            lesson = os.path.join(scenes, "lessons", "case.toml")
            write(lesson, text)
            cmd = [self.periskin, "lesson", "--check", lesson]
            prefix = "periskin lesson: "
        elif fmt == "journal":
            data_file = os.path.join(scenes, "case-journal.json")
            write(data_file, text)
            cmd = [self.periskin, "experiment", "journal", "--data", data_file, "--out", out]
            prefix = "periskin experiment"

        def limits():
            resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))

        env = dict(os.environ)
        env.pop("DISPLAY", None)
        env.pop("WAYLAND_DISPLAY", None)
        try:
            p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env,
                               timeout=CASE_TIMEOUT, preexec_fn=limits, cwd=root)
        except subprocess.TimeoutExpired:
            return "hang", "no exit within %.0f s" % CASE_TIMEOUT, None
        err = p.stderr.decode("utf-8", "replace")
        last = [l for l in err.splitlines() if l.startswith(prefix)]
        message = last[-1] if last else err.strip()[-300:]
        if p.returncode == 0:
            counts = None
            rep = os.path.join(out, "representation.pps")
            if fmt == "pps" and os.path.exists(rep):
                counts = pps_counts(read(rep))
            return "valid", message, counts
        if p.returncode == 2:
            located = LOCATION.search(message) or FILE_LOCATION.search(message)
            return ("located" if located else "unlocated"), message, None
        if p.returncode < 0:
            return "crash", "signal %d: %s" % (-p.returncode, message), None
        return "crash", "exit code %d: %s" % (p.returncode, message), None


def write(path, data):
    with open(path, "wb") as f:
        f.write(data)


def pps_counts(text):
    """Per part: (taxel lines, the stated `taxels N` or None, distinct mapping ids)."""
    parts = {}
    name = None
    for raw in text.split(b"\n"):
        tokens = raw.split(b"#", 1)[0].split()
        if not tokens:
            continue
        key = tokens[0]
        if key == b"part" and len(tokens) > 1:
            name = tokens[1].decode("utf-8", "replace")
            parts[name] = [0, None, None]
        elif name is None:
            continue
        elif key == b"taxel":
            parts[name][0] += 1
        elif key == b"taxels" and len(tokens) > 1:
            parts[name][1] = tokens[1].decode("utf-8", "replace")
        elif key == b"mapping":
            ids = set()
            for t in re.findall(rb"-?\d+", raw):
                if int(t) >= 0:
                    ids.add(int(t))
            parts[name][2] = len(ids)
        elif key == b"end_part":
            name = None
    return parts


def count_mismatch(mutated, loaded):
    """Why the loaded counts differ from what the mutated file states (version 2) or
    implies (version 1: one taxel line per distinct mapping id), or None."""
    stated = pps_counts(mutated)
    v2 = re.search(rb"^\s*periskin_pps\s+2\b", mutated, re.M) is not None
    for part, (lines, says, implied) in stated.items():
        if part not in loaded:
            continue
        got = loaded[part][0]
        if v2 and says is not None and str(got) != says:
            return "%s: loaded %d virtual taxels, the file states %s" % (part, got, says), True
        if not v2 and implied is not None and got != implied:
            return "%s: loaded %d virtual taxels, its mapping names %d" % (part, got, implied), False
    return None, v2


# ---- the campaign --------------------------------------------------------------------------------


def plan(seeds, hand, rng, count, long_run):
    """The cases: (format, family, description, text, seed name). The handcrafted ones
    first, then the generated ones round-robin over format and family, so that a run cut
    short by its budget has tried every kind."""
    crafted = [(f, "handcrafted", d, t, "l_hand") for f, d, t in hand]
    generated = []
    generators = {"truncation": truncate, "flips": flip, "tokens": token_edit}
    kinds = [(f, fam) for f in FORMATS if seeds[f] for fam in generators]
    for k in range(count):
        fmt, family = kinds[k % len(kinds)]
        round_ = k // len(kinds)
        name, text = seeds[fmt][round_ % len(seeds[fmt])]
        if family == "truncation" and long_run and len(text) > 0:
            # The long run spreads its cuts over every part of the seeds.
            cut = (round_ * 2654435761) % len(text)
            mutated, how = text[:cut], "cut at byte %d" % cut
        else:
            mutated, how = generators[family](rng, text)
        part = position_part(text) if fmt == "position" else ""
        generated.append((fmt, family, "%s: %s" % (name, how), mutated, part))
    # One handcrafted case, then one generated case of each kind, and so on.
    cases = []
    step = max(1, len(kinds))
    while crafted or generated:
        if crafted:
            cases.append(crafted.pop(0))
        cases.extend(generated[:step])
        del generated[:step]
    return cases


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--periskin", required=True, help="the periskin binary")
    ap.add_argument("--source", default=os.path.dirname(os.path.dirname(
        os.path.dirname(os.path.abspath(__file__)))), help="the source tree (default: this one)")
    ap.add_argument("--shared", default=None, help="../shared with real data (default: beside "
                    "the source tree, when present)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--cases", type=int, default=None, help="generated cases (default: 48, "
                    "--long: 3000)")
    ap.add_argument("--budget", type=float, default=None, help="s after which no case starts "
                    "(default: 45, --long: none)")
    ap.add_argument("--long", action="store_true", help="the long campaign")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--report", default=None, help="write the table and every case as JSON")
    ap.add_argument("--no-assert", action="store_true", help="report only (e.g. on an old "
                    "build); the exit code is 0")
    args = ap.parse_args()
    shared = args.shared
    if shared is None:
        guess = os.path.join(os.path.dirname(args.source), "shared")
        shared = guess if os.path.isdir(os.path.join(guess, "data")) else None
    count = args.cases if args.cases is not None else (3000 if args.long else 48)
    budget = args.budget if args.budget is not None else (1e9 if args.long else 45.0)

    rng = random.Random(args.seed)
    cases = plan(corpus(args.source, shared), handcrafted(args.source, shared), rng, count, args.long)
    work = tempfile.mkdtemp(prefix="periskin-fuzz-")
    runner = Runner(os.path.abspath(args.periskin), os.path.abspath(args.source), work)
    t0 = time.monotonic()
    results = [None] * len(cases)

    def one(index, slot):
        if time.monotonic() - t0 > budget:
            return
        fmt, family, desc, text, part = cases[index]
        start = time.monotonic()
        outcome, message, loaded = runner.run(slot, fmt, text, part)
        mismatch, stated = (None, False)
        if fmt == "pps" and loaded is not None:
            mismatch, stated = count_mismatch(text, loaded)
        results[index] = {"format": "scene" if fmt == "scene-dir" else fmt, "family": family,
                          "case": desc, "outcome": outcome, "message": message,
                          "count_mismatch": mismatch, "count_stated": stated,
                          "seconds": round(time.monotonic() - start, 3)}

    next_case = iter(range(len(cases)))
    lock = threading.Lock()

    def worker(slot):
        while True:
            with lock:
                i = next(next_case, None)
            if i is None:
                return
            one(i, slot)

    try:
        threads = [threading.Thread(target=worker, args=(k,)) for k in range(max(1, args.jobs))]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    finally:
        shutil.rmtree(work, ignore_errors=True)

    done = [r for r in results if r]
    table = summarise(done)
    print_table(table, time.monotonic() - t0, len(cases) - len(done))
    failures = [r for r in done if r["outcome"] in ("crash", "hang", "unlocated") or
                (r["count_mismatch"] and r["count_stated"])]
    for r in failures[:40]:
        print("FAIL [%s/%s] %s: %s: %s%s" % (r["format"], r["family"], r["case"], r["outcome"],
                                             r["message"], " (" + r["count_mismatch"] + ")"
                                             if r["count_mismatch"] else ""))
    if args.report:
        with open(args.report, "w") as f:
            json.dump({"table": table, "cases": done}, f, indent=1)
    if args.no_assert:
        return 0
    return 1 if failures else 0


def summarise(results):
    table = {}
    for r in results:
        for key in (r["format"], "all"):
            row = table.setdefault(key, {"tried": 0, "located": 0, "unlocated": 0, "valid": 0,
                                         "crash": 0, "hang": 0, "other counts": 0})
            row["tried"] += 1
            row[r["outcome"]] += 1
            if r["count_mismatch"]:
                row["other counts"] += 1
    return table


def print_table(table, seconds, skipped):
    print("| format | tried | clean error with location | error without location | valid "
          "| crash | hang | .pps loaded with other counts |")
    print("|---|---|---|---|---|---|---|---|")
    for key in list(FORMATS) + ["all"]:
        if key in table:
            r = table[key]
            print("| %s | %d | %d | %d | %d | %d | %d | %d |" % (
                key, r["tried"], r["located"], r["unlocated"], r["valid"], r["crash"], r["hang"],
                r["other counts"]))
    print("%.1f s%s" % (seconds, ", %d cases not started (budget)" % skipped if skipped else ""))


if __name__ == "__main__":
    sys.exit(main())
