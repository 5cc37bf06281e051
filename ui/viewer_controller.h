#pragma once

#include <string>
#include <vector>

#include "render/scene.h"
#include "ui/viewer_session.h"

namespace roomslam {

struct ViewerState {
  bool playing = false;
  int speed_index = 2;  // into ViewerController::kSpeeds: 1x real time
  SceneLayers layers;
  SceneView view = SceneView::kPerspective;
  bool help = false;
  bool panes = true;  // the floor plan and the plot beside the 3D scene
  bool fast_forward = false;  // processing the rest of the sequence, a slice per tick
  double frames_owed = 0.0;  // fractional frames accumulated while playing
};

// The viewer's keys and playback, without a window: the state a key press or a timer tick
// leads to, so it can be tested by driving it.
class ViewerController {
 public:
  static constexpr double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0};

  explicit ViewerController(ViewerSession* session) : session_(session) {}

  struct Effect {
    bool redraw = false, screenshot = false, reset_camera = false, view_changed = false, quit = false,
         layout_changed = false;
  };
  // VTK key symbols: space, Right, Left, Home, End, plus, minus, 1..9, 0, t, r, s, h, g, p, q,
  // Escape; KeyNames() lists every one it answers.
  Effect HandleKey(const std::string& key);
  static const std::vector<std::string>& KeyNames();
  // Time passing: while playing, frames at the playback speed, at most 10 a tick; while fast
  // forwarding, as many frames as fit in about 80 ms, so the window stays responsive.
  Effect Tick(double elapsed_seconds);

  const ViewerState& state() const { return state_; }
  double speed() const { return kSpeeds[state_.speed_index]; }
  std::string Status() const;
  static std::string HelpText();

 private:
  ViewerSession* session_;
  ViewerState state_;
};

}  // namespace roomslam
