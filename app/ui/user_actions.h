// What a shortcut or a button does, in one place, so that the key and the button
// always do the same thing. Each reports what happened in the status bar.
#pragma once

#include "app/ui/app_state.h"
#include "app/ui/session_record.h"

namespace periskin::app {

void toggle_pause(AppState& state, double now);
// Runs `ticks` fixed ticks at the next advance (works while paused).
void step_ticks(AppState& state, int ticks);
void speed_up(AppState& state, double now);
void slow_down(AppState& state, double now);
void toggle_learning(AppState& state, double now);

// The approach the Objects panel describes, at the inspected taxel when asked and
// there is one, else at the chosen part.
ApproachRequest approach_request(const AppState& state);
// The skin part the approach and the shower go to.
SkinPartId target_part(const AppState& state);
void approach(AppState& state, double now);
// Starts a shower as the Objects panel describes it, or stops the one under way.
void toggle_shower(AppState& state, double now);
// Throws the Objects panel's object from the camera along `ray` (see object_gestures.h).
void throw_along(AppState& state, const Ray& ray, double now);
void clear_objects(AppState& state, double now);

// Parameters (ParameterControls). Live fields (threshold, sigma, normalisation, RF,
// buffer, sampling) of `edited` apply at once, keeping the counts; an invalid value
// is reported and the World keeps its parameters.
void apply_live_parameters(AppState& state, const PpsParams& edited, double now);
// A change of bins, modality or ranges in state.ui.parameters.edited:
enum class BinChange {
  None,               // the layout is the World's
  Applied,            // nothing was learned yet: applied at once
  NeedsConfirmation,  // counts would be lost: layout_pending is set, the panel asks
};
BinChange propose_bins(AppState& state, double now);
void confirm_bins(AppState& state, double now);  // applies the pending bins, resetting the counts
void cancel_bins(AppState& state);               // back to the World's parameters

// The avoidance / reaching controller (Controller panel, M). The threshold is the
// peripersonal space's: set_threshold changes PpsParams::threshold (the controller
// follows, World::set_pps_params) and keeps a change of bins awaiting confirmation.
void set_control_mode(AppState& state, ControlMode mode, double now);
void cycle_control_mode(AppState& state, double now);  // off -> avoid -> reach -> off
void set_threshold(AppState& state, double threshold, double now);
// Invalid values are reported in the status bar; the World keeps its parameters.
void apply_control_params(AppState& state, const AvoidReachParams& params, double now);
void apply_gaze_params(AppState& state, const GazeParams& params, double now);

// Ctrl+left drag: the object follows `target`; released, it keeps its speed.
void drag_object(AppState& state, int object, const Vec3& target);
void release_drag(AppState& state);

// A click on a taxel: selects and inspects it (`add`: Ctrl+click keeps the selection).
void select_taxel(AppState& state, const TaxelRef& taxel, bool add, double now);

// Projector mode on or off (F11, View > Projector mode).
void toggle_projector(AppState& state, double now);

// The Robot panel's joint sliders: the body moves there (World::set_joints, Move).
void set_joints(AppState& state, const JointVector& q);
// A change of the World that a session record cannot repeat (a file loaded...).
void note_unrecorded(AppState& state, const std::string& what);
// Makes the World request a recorded action made (session_record.h), at `where` in the
// session file for errors. Every action above that changes the World records one.
void replay_action(AppState& state, const SessionEvent& event, const SourceLocation& where);

// A posture preset (a teleport), the robot's model errors, forgetting what was learned.
void set_posture(AppState& state, const std::string& name, double now);
void set_belief(AppState& state, const BodyErrors& belief, double now);
void reset_counts(AppState& state, double now);
// The Parameters panel's contacts rule ([pps] contacts): which contacts teach, live.
void set_contact_rule(AppState& state, ContactRule rule, double now);
// The Skin panel's model error: the robot believes the skin of the inspected taxel's part
// `offset` m out along that taxel's normal (negative: into the body), as a miscalibration
// would (paper Figs. 7 and 9). False when no taxel is inspected.
bool set_skin_offset(AppState& state, double offset, double now);
// The offset along the inspected taxel's normal that the belief holds now (m).
double skin_offset(const AppState& state);
// The World afresh from `scene` (a lesson's restart, a dropped scene file); the UI's
// own choices (projector mode, the lesson) stay.
void reload_scene(AppState& state, const SceneDescription& scene, double now);
// Opens a panel by its name in [view] panels ("inspector", "lesson"...); false when unknown.
bool open_panel(UiState& ui, const std::string& name);

// The perception (Eyes panel, V): the oracle or the robot's own eyes, switched live
// (World::set_perception_mode: the learned counts stay). On a robot, whose perception is
// its own, it is refused in the status bar.
void set_perception_mode(AppState& state, PerceptionMode mode, double now);
void toggle_perception_mode(AppState& state, double now);  // oracle <-> stereo

// The robot (Connect panel, periskin connect / replay). The name server is the panel's
// HOST:PORT, else YARP's search (yarp.conf); a bad field or no name server is reported and
// changes nothing. Connecting never waits for the robot: its ports connect on their own.
RobotLinkOptions robot_link_options(AppState& state);  // throws Error naming the field
void connect_robot(AppState& state, double now);
void disconnect_robot(AppState& state, double now);
// Starts or stops recording every connected port to the panel's directory.
void toggle_robot_recording(AppState& state, double now);
// Replays a dataDumper log (or a folder of them) instead of the simulation; throws Error.
void replay_log(AppState& state, const std::filesystem::path& log, double speed);

// Adds the taxel to the live plots, or removes it when it is there already.
void toggle_pin(AppState& state, const TaxelRef& taxel, double now);
bool is_pinned(const AppState& state, const TaxelRef& taxel);

}  // namespace periskin::app
