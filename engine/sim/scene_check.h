// What a scene asks for, checked against the body it will run on when the scene
// loads, so that every command (render, run, the window) finds the same mistakes
// and names the scene's line and field: the files it names, the taxels it selects,
// logs and aims showers at, the objects it places.
//
// [SECTION] Files            the skin's calibration files and the representation to start from
// [SECTION] Representation   fitting a representation file to the skin
// [SECTION] Scene            every cross-check of load_scene
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/camera_intrinsics.h"
#include "core/error.h"
#include "pps/part_representation.h"
#include "robot/robot_model.h"
#include "sim/scene.h"
#include "skin/skin_model.h"

namespace periskin {

// ---- [SECTION] Files ---------------------------------------------------------------------------
// The procedural skin with the scene's [skin.calibration] files in place. A missing or
// unreadable file is an Error at the scene's line; a malformed one names its own line.
// Slots that report to a representative with no taxel to stand on (the real palm files'
// fingertips) report to none, with a Warning at the scene's line (in `warnings`).
SkinModel scene_skin(const RobotModel& robot, const SceneDescription& scene,
                     std::vector<Warning>* warnings = nullptr);
// Slots of `part` that report to a representative with no taxel to stand on (no taxel
// of its own, none reporting to it) report to none, as the original reads them; one
// Warning at `where` names them. Whoever loads a position file calls it (scene_skin does).
void drop_unplaceable_representatives(SkinPart& part, const SourceLocation& where,
                                      std::vector<Warning>* warnings);

// A representation read for a skin: the parts, fitted to it, and what the reader and the
// fit had to say.
struct LoadedRepresentation {
  BodyRepresentation body;
  std::vector<Warning> warnings;
  // "4 parts: l_hand, l_forearm, r_hand, r_forearm" (a file cut at a group boundary
  // reads as fewer parts: saying what was read shows it).
  std::string summary;
};

enum class RepresentationFormat { Pps, Ini };
// By the file's extension: ".ini" is the original format, anything else Periskin's.
RepresentationFormat representation_format(const std::filesystem::path& path);

// Reads `path` (Periskin's .pps, or the original .ini: its ranges and bins, the rest
// from `base`) and fits it to `skin` (fit_to_skin).
LoadedRepresentation read_representation_for(const std::filesystem::path& path,
                                             RepresentationFormat format, const SkinModel& skin,
                                             const PpsParams& base);

// The scene's [pps] load for `skin`; a missing file is an Error at the scene's line.
LoadedRepresentation scene_representation(const SceneDescription& scene, const SkinModel& skin);

// The eye cameras' intrinsics: the scene's [perception] calibration (an icubEyes.ini-style
// file, perception/eye_calibration.h) or the defaults. A missing file is an Error at the
// scene's line; a malformed one names its own line and key.
StereoIntrinsics scene_cameras(const SceneDescription& scene);

// ---- [SECTION] Representation ------------------------------------------------------------------
// Fits a representation read from a file to `skin`. Errors name the part's line in the
// file (PartRepresentation::origin): a part the skin lacks, more slots than the skin's
// port vector, other bins than the first part, a virtual taxel with no taxel on the skin.
// A part with fewer slots than the port vector (the original's blank l_hand template
// has 191 of the hand's 192) is read as the original reads it, with a Warning: the
// missing trailing slots have no representation. Skin parts the file lacks start blank
// (with a Warning when `warn_missing_parts`).
BodyRepresentation fit_to_skin(const BodyRepresentation& body, const SkinModel& skin,
                               std::vector<Warning>& warnings, bool warn_missing_parts);

// ---- [SECTION] Scene ---------------------------------------------------------------------------
// The checks of load_scene after parsing, against `robot` and the skin the scene makes:
// the files it names, [skin] selected, [run] log and [[showers]] slots on taxels that
// exist, virtual taxels to aim the showers without slots at. Throws Error at the scene's
// line; appends what the files brought to scene.notes and their quirks to scene.warnings.
void check_scene(SceneDescription& scene, const RobotModel& robot);

}  // namespace periskin
