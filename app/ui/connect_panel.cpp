// The Connect panel: the robot or the log the World runs on. A live robot: the name server
// and robot prefix, Connect / Disconnect, Record to dumper logs, a table of the ports read
// (state, rate, messages, last message, error) and of the outputs served; a replayed log: its
// position, pause and seek. Both: the contact threshold and the recent errors. Nothing here
// waits on the network: the readers run on their own threads, and a lost robot shows as
// such (red) while the World goes on ticking.
#include <imgui.h>

#include <cstdio>

#include "app/ui/panels.h"
#include "app/ui/user_actions.h"
#include "core/error.h"
#include "net/name_client.h"

namespace periskin::app {

namespace {
const ImVec4 kGood(0.55f, 0.85f, 0.55f, 1.0f);
const ImVec4 kBad(1.0f, 0.45f, 0.35f, 1.0f);
const ImVec4 kWait(0.98f, 0.80f, 0.40f, 1.0f);

ImVec4 state_colour(net::LinkState s) {
  switch (s) {
    case net::LinkState::Connected:
      return kGood;
    case net::LinkState::Lost:
    case net::LinkState::Stopped:
      return kBad;
    default:
      return kWait;
  }
}

void connect_controls(AppState& state, double now) {
  ConnectControls& c = state.ui.connect;
  ImGui::SetNextItemWidth(150);
  ImGui::InputTextWithHint("name server", "yarp.conf", c.name_server, sizeof c.name_server);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("HOST:PORT; empty: yarp.conf (%s)", c.name_server_found_in.empty()
                                                              ? "YARP's search"
                                                              : c.name_server_found_in.c_str());
  ImGui::SetNextItemWidth(150);
  ImGui::InputText("robot prefix", c.robot, sizeof c.robot);
  const bool connected = state.robot && state.robot->feed().connected();
  if (ImGui::Button(connected ? "Reconnect" : "Connect")) connect_robot(state, now);
  ImGui::SameLine();
  ImGui::BeginDisabled(!connected);
  if (ImGui::Button("Disconnect")) disconnect_robot(state, now);
  ImGui::SameLine();
  const bool recording = state.robot && state.robot->recording();
  if (ImGui::Button(recording ? "Stop recording" : "Record")) toggle_robot_recording(state, now);
  ImGui::EndDisabled();
  ImGui::SetNextItemWidth(150);
  ImGui::InputText("record to", c.record_directory, sizeof c.record_directory);
  if (recording) {
    ImGui::SameLine();
    ImGui::TextColored(kBad, "REC");
  }
}

void replay_controls(AppState& state, LogReplay& replay) {
  if (ImGui::Button(replay.paused() ? "Play" : "Pause", ImVec2(58, 0))) replay.pause(!replay.paused());
  ImGui::SameLine();
  float at = static_cast<float>(replay.position());
  ImGui::SetNextItemWidth(170);
  if (ImGui::SliderFloat("##seek", &at, 0.0f, static_cast<float>(replay.duration()), "%.1f s"))
    replay.seek(at);
  ImGui::SameLine();
  float speed = static_cast<float>(replay.speed());
  ImGui::SetNextItemWidth(60);
  if (ImGui::DragFloat("##logspeed", &speed, 0.02f, 0.1f, 20.0f, "%.1fx",
                       ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp))
    replay.set_speed(speed);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the log's speed on the World's clock");
  (void)state;
}

void port_table(const RobotFeed& feed) {
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingFixedFit;
  if (const RobotLink* link = feed.link()) {
    if (!ImGui::BeginTable("ports", 4, flags, ImVec2(0, 150))) return;
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("port", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("state");
    ImGui::TableSetupColumn("Hz");
    ImGui::TableSetupColumn("msgs");
    ImGui::TableHeadersRow();
    for (const RobotLink::PortRow& row : link->ports()) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(row.port.c_str());
      if (ImGui::IsItemHovered()) {
        ImGui::BeginTooltip();
        ImGui::Text("%s, at %s", row.kind.c_str(),
                    row.status.contact.empty() ? "?" : row.status.contact.c_str());
        ImGui::Text("last: %s", row.status.last_message.empty() ? "-" : row.status.last_message.c_str());
        if (!row.status.last_error.empty()) ImGui::TextColored(kBad, "%s", row.status.last_error.c_str());
        ImGui::Text("%llu connects, %llu dropped", static_cast<unsigned long long>(row.status.connects),
                    static_cast<unsigned long long>(row.status.dropped));
        ImGui::EndTooltip();
      }
      ImGui::TableNextColumn();
      ImGui::TextColored(state_colour(row.status.state), "%s", net::link_state_name(row.status.state));
      ImGui::TableNextColumn();
      ImGui::Text("%.0f", row.status.rate_hz);
      ImGui::TableNextColumn();
      ImGui::Text("%llu", static_cast<unsigned long long>(row.status.messages));
    }
    ImGui::EndTable();
  } else if (const LogReplay* replay = feed.replay()) {
    if (!ImGui::BeginTable("ports", 1, flags, ImVec2(0, 90))) return;
    ImGui::TableSetupColumn("port (replayed)", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableHeadersRow();
    for (const std::string& port : replay->ports()) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(port.c_str());
    }
    ImGui::EndTable();
  }
}
}  // namespace

void draw_connect_panel(AppState& state, double now) {
  if (!begin_panel(PanelId::Connect, "Connect", &state.ui.connect_panel)) return;
  if (state.robot && state.robot->feed().replay()) {
    replay_controls(state, *state.robot->feed().replay());
  } else {
    connect_controls(state, now);
  }
  if (!state.ui.connect.last_error.empty())
    ImGui::TextColored(kBad, "%s", state.ui.connect.last_error.c_str());
  if (!state.robot) {
    ImGui::TextDisabled("the simulation (no robot): Connect reads a robot's ports");
    ImGui::End();
    return;
  }
  RobotFeed& feed = state.robot->feed();
  ImGui::PushStyleColor(ImGuiCol_Text, feed.all_connected() ? kGood : kBad);
  ImGui::TextWrapped("%s", feed.summary().c_str());
  ImGui::PopStyleColor();

  float threshold = static_cast<float>(feed.params().contact_threshold);
  ImGui::SetNextItemWidth(150);
  if (ImGui::SliderFloat("contact threshold", &threshold, 0.0f, 100.0f, "%.1f"))
    feed.params().contact_threshold = threshold;
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("skin values (0..255) above it touch; a contact needs %d taxels",
                      feed.params().min_contact_taxels);

  port_table(feed);
  ImGui::Text("frames: %llu joints, %llu skin, %llu objects",
              static_cast<unsigned long long>(feed.joint_frames()),
              static_cast<unsigned long long>(feed.skin_frames()),
              static_cast<unsigned long long>(feed.object_messages()));
  if (const RobotOutputs* out = state.robot->outputs()) {
    std::size_t readers = 0;
    for (const net::Port* p : out->ports()) readers += p->outputs().size();
    ImGui::Text("serving %s", out->events_port_name().c_str());
    ImGui::SameLine();
    ImGui::TextDisabled("+ skinGui, %zu reader%s", readers, readers == 1 ? "" : "s");
  } else if (!state.robot->outputs_error().empty()) {
    ImGui::TextColored(kWait, "%s", state.robot->outputs_error().c_str());
  }
  if (feed.errors_seen() > 0) {
    ImGui::TextColored(kBad, "%llu bad frame%s; the last:",
                       static_cast<unsigned long long>(feed.errors_seen()),
                       feed.errors_seen() == 1 ? "" : "s");
    ImGui::TextWrapped("%s", feed.recent_errors().back().c_str());
  }
  ImGui::End();
}

}  // namespace periskin::app
