#include "ui/viewer_controller.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iterator>

namespace roomslam {

const std::vector<std::string>& ViewerController::KeyNames() {
  static const std::vector<std::string> names = {
      "space", "Right", "n", "Left", "b", "Home", "End", "g", "plus", "equal", "KP_Add", "minus", "KP_Subtract",
      "1", "2", "3", "4", "5", "6", "7", "8", "9", "0", "F11", "F12", "t", "p", "r", "s", "h", "question", "q",
      "Escape"};
  return names;
}

ViewerController::Effect ViewerController::HandleKey(const std::string& key) {
  Effect effect;
  effect.redraw = true;
  if (key == "space") {
    state_.playing = !state_.playing;
    state_.frames_owed = 0.0;
  } else if (key == "Right" || key == "n") {
    state_.playing = false;
    session_->StepForward();
  } else if (key == "Left" || key == "b") {
    state_.playing = false;
    session_->StepBack();
  } else if (key == "Home") {
    session_->JumpToStart();
  } else if (key == "End") {
    session_->JumpToEnd();
  } else if (key == "g") {  // process the rest of the sequence (again: stop)
    state_.fast_forward = !state_.fast_forward;
    state_.playing = false;
    if (state_.fast_forward) session_->JumpToEnd();
  } else if (key == "plus" || key == "equal" || key == "KP_Add") {
    state_.speed_index = std::min<int>(state_.speed_index + 1, std::size(kSpeeds) - 1);
  } else if (key == "minus" || key == "KP_Subtract") {
    state_.speed_index = std::max(state_.speed_index - 1, 0);
  } else if (key.size() == 1 && key[0] >= '0' && key[0] <= '9') {
    // 1..9 toggle the first nine layers, 0 the tenth; F11/F12 the legend and the HUD.
    const int index = key[0] == '0' ? 9 : key[0] - '1';
    state_.layers[index] = !state_.layers[index];
  } else if (key == "F11" || key == "F12") {
    const int index = key == "F11" ? 10 : 11;
    state_.layers[index] = !state_.layers[index];
  } else if (key == "t") {
    state_.view = state_.view == SceneView::kTopDown ? SceneView::kPerspective : SceneView::kTopDown;
    effect.view_changed = true;
  } else if (key == "p") {
    state_.panes = !state_.panes;
    effect.layout_changed = true;
  } else if (key == "r") {
    effect.reset_camera = true;
  } else if (key == "s") {
    effect.screenshot = true;
    effect.redraw = false;
  } else if (key == "h" || key == "question") {
    state_.help = !state_.help;
  } else if (key == "q" || key == "Escape") {
    effect.quit = true;
    effect.redraw = false;
  } else {
    effect.redraw = false;
  }
  return effect;
}

ViewerController::Effect ViewerController::Tick(double elapsed_seconds) {
  Effect effect;
  if (state_.fast_forward) {
    const auto start = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(80)) {
      if (!session_->StepForward()) {
        state_.fast_forward = false;
        break;
      }
      effect.redraw = true;
    }
    return effect;
  }
  if (!state_.playing) return effect;
  state_.frames_owed += speed() * elapsed_seconds / session_->seconds_per_frame();
  const int steps = std::min(10, static_cast<int>(std::floor(state_.frames_owed)));
  state_.frames_owed -= steps;
  for (int i = 0; i < steps; ++i) {
    if (!session_->StepForward()) {
      state_.playing = false;  // the end of the sequence
      break;
    }
    effect.redraw = true;
  }
  if (steps == 0 && state_.frames_owed > 10.0) state_.frames_owed = 0.0;
  return effect;
}

std::string ViewerController::Status() const {
  char text[96];
  std::snprintf(text, sizeof(text), "%s  x%g  (h: keys)",
                state_.fast_forward ? "processing" : state_.playing ? "playing" : "paused", speed());
  return text;
}

std::string ViewerController::HelpText() {
  std::string text =
      "space  play / pause          right, n  step forward\n"
      "left, b  step back           home, end  first / last frame\n"
      "+ -  playback speed          g  process the rest (g again: stop)\n"
      "t  top-down / perspective    r  reset the camera\n"
      "s  screenshot (PNG)          p  floor plan and plot panes\n"
      "h  this help                 q  quit\n"
      "mouse: rotate, pan (shift), zoom (wheel); the slider seeks;\n"
      "click the floor plan: the 3D view looks there; click the plot: go to that frame\n\n";
  for (int i = 0; i < 10; ++i) {
    text += std::to_string((i + 1) % 10) + "  " + SceneLayers::Name(i) + (i % 2 ? "\n" : "        ");
  }
  text += "F11  legend    F12  HUD";
  return text;
}

}  // namespace roomslam
