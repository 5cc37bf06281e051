#include "ui/viewer.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkObjectFactory.h>
#include <vtkPNGWriter.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkSliderRepresentation2D.h>
#include <vtkSliderWidget.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <optional>

#include "core/common/atomic_file.h"
#include "core/common/interrupt.h"
#include "ui/key_script.h"
#include "ui/viewer_controller.h"
#include "ui/viewer_inspector.h"
#include "ui/viewer_panes.h"
#include "ui/viewer_session.h"
#include "ui/x_display.h"

namespace roomslam {
namespace {

using Clock = std::chrono::steady_clock;

// The trackball camera with VTK's own keys (w, s, r, q, e, ...) replaced by the viewer's.
class KeyStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static KeyStyle* New();
  vtkTypeMacro(KeyStyle, vtkInteractorStyleTrackballCamera)
  std::function<void(const std::string&)> on_key;
  // A left click at a window position (pixels, origin bottom left): true when it was taken.
  std::function<bool(int, int)> on_click;
  void OnKeyPress() override {
    if (on_key) on_key(GetInteractor()->GetKeySym());
  }
  void OnChar() override {}
  // A press and release at the same place in the 3D view (no drag): a pick there.
  std::function<void(int, int)> on_pick;
  void OnLeftButtonDown() override {
    const int* at = GetInteractor()->GetEventPosition();
    if (on_click && on_click(at[0], at[1])) return;
    pressed_[0] = at[0], pressed_[1] = at[1];
    vtkInteractorStyleTrackballCamera::OnLeftButtonDown();
  }
  void OnLeftButtonUp() override {
    vtkInteractorStyleTrackballCamera::OnLeftButtonUp();
    const int* at = GetInteractor()->GetEventPosition();
    if (on_pick && std::abs(at[0] - pressed_[0]) <= 2 && std::abs(at[1] - pressed_[1]) <= 2) on_pick(at[0], at[1]);
    pressed_[0] = pressed_[1] = -100;
  }

 private:
  int pressed_[2] = {-100, -100};
};
vtkStandardNewMacro(KeyStyle);

// The 3D scene takes the left of the window; the floor plan (top) and the plot (bottom) the
// rest, when shown.
constexpr double kSceneRight = 0.62, kPlotTop = 0.42;

// Everything one viewer window holds.
class Viewer {
 public:
  explicit Viewer(const ViewerOptions& options)
      : options_(options), session_(options), controller_(&session_) {
    for (KeyStep& step : ParseKeyScript(options.keys)) script_.push_back(std::move(step));
  }

  void Run() {
    window_ = vtkSmartPointer<vtkRenderWindow>::New();
    window_->SetSize(options_.width, options_.height);
    window_->SetWindowName("roomslam view");
    window_->SetMultiSamples(0);
    scene_.AttachTo(window_);
    plan_.AttachTo(window_);
    plot_.AttachTo(window_);
    interactor_ = vtkSmartPointer<vtkRenderWindowInteractor>::New();
    interactor_->SetRenderWindow(window_);
    auto style = vtkSmartPointer<KeyStyle>::New();
    style->on_key = [this](const std::string& key) { Apply(controller_.HandleKey(key)); };
    style->on_click = [this](int x, int y) { return Click(x, y); };
    style->on_pick = [this](int x, int y) { PickInScene(x, y); };
    interactor_->SetInteractorStyle(style);
    interactor_->Initialize();
    MakeSlider();
    Layout();
    while (session_.cursor() < options_.start_frame && session_.StepForward()) {
    }
    scene_.SetView(controller_.state().view);
    Redraw(/*reset_camera=*/true);

    auto timer = vtkSmartPointer<vtkCallbackCommand>::New();
    timer->SetClientData(this);
    timer->SetCallback([](vtkObject*, unsigned long, void* self, void*) { static_cast<Viewer*>(self)->OnTimer(); });
    interactor_->AddObserver(vtkCommand::TimerEvent, timer);
    interactor_->CreateRepeatingTimer(33);
    last_tick_ = Clock::now();
    interactor_->Start();
    std::printf("viewer: %d of %d frames processed", session_.processed(), session_.frames());
    if (playing_renders_ > 1) {
      std::printf("; while playing, %d renders in %.1f s (%.1f per second)", playing_renders_, playing_seconds_,
                  playing_renders_ / playing_seconds_);
    }
    std::printf("; up to %zu points in view", most_points_);
    if (rendered_frames_ > 0) {
      std::printf("; per redraw: scene %.1f ms, actors %.1f ms, render %.1f ms", scene_ms_ / rendered_frames_,
                  build_ms_ / rendered_frames_, render_ms_ / rendered_frames_);
    }
    std::printf("\n");
  }

 private:
  void MakeSlider() {
    slider_rep_ = vtkSmartPointer<vtkSliderRepresentation2D>::New();
    slider_rep_->SetMinimumValue(0);
    slider_rep_->SetMaximumValue(1);
    slider_rep_->SetValue(0);
    slider_rep_->SetTitleText("frame");
    slider_rep_->SetLabelFormat("%.0f");
    slider_rep_->GetTitleProperty()->SetColor(0.2, 0.2, 0.2);
    slider_rep_->GetLabelProperty()->SetColor(0.2, 0.2, 0.2);
    slider_rep_->GetSliderProperty()->SetColor(0.12, 0.35, 0.78);
    slider_rep_->GetTubeProperty()->SetColor(0.7, 0.7, 0.7);
    slider_rep_->GetCapProperty()->SetColor(0.5, 0.5, 0.5);
    slider_rep_->GetPoint1Coordinate()->SetCoordinateSystemToNormalizedDisplay();
    slider_rep_->GetPoint1Coordinate()->SetValue(0.3, 0.06);
    slider_rep_->GetPoint2Coordinate()->SetCoordinateSystemToNormalizedDisplay();
    slider_rep_->GetPoint2Coordinate()->SetValue(0.97, 0.06);
    slider_ = vtkSmartPointer<vtkSliderWidget>::New();
    slider_->SetInteractor(interactor_);
    slider_->SetRepresentation(slider_rep_);
    slider_->SetAnimationModeToJump();
    scene_.AttachWidget(slider_);
    slider_->EnabledOn();
    auto moved = vtkSmartPointer<vtkCallbackCommand>::New();
    moved->SetClientData(this);
    moved->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      auto* viewer = static_cast<Viewer*>(self);
      viewer->session_.Seek(static_cast<int>(std::lround(viewer->slider_rep_->GetValue())));
      viewer->Redraw(false);
    });
    slider_->AddObserver(vtkCommand::InteractionEvent, moved);
  }

  // Places the scene, the panes and the slider for whether the panes are shown.
  void Layout() {
    const bool panes = controller_.state().panes;
    const double right = panes ? kSceneRight : 1.0;
    scene_.SetViewport(0.0, 0.0, right, 1.0);
    plan_.SetViewport(panes ? kSceneRight : 0.0, panes ? kPlotTop : 0.0, panes ? 1.0 : 0.0, panes ? 1.0 : 0.0);
    plot_.SetViewport(panes ? kSceneRight : 0.0, 0.0, panes ? 1.0 : 0.0, panes ? kPlotTop : 0.0);
    slider_rep_->GetPoint1Coordinate()->SetValue(0.3 * right, 0.06);
    slider_rep_->GetPoint2Coordinate()->SetValue(0.97 * right, 0.06);
  }

  // A click in the floor plan turns the 3D view to look at that point; one in the plot goes to
  // the frame under it. Elsewhere it is the camera's.
  bool Click(int x, int y) {
    if (const auto pixel = plan_.ToDrawing(x, y)) {
      const Eigen::Vector2d at = plan_pane_.frame.ToWorld(*pixel);
      scene_.CentreOn(at);
      std::printf("viewer: the 3D view looks at (%.2f, %.2f)\n", at.x(), at.y());
      Inspect(PickInMap(shown_map_, at, shown_robot_ ? &*shown_robot_ : nullptr));
      return true;
    }
    if (const auto pixel = plot_.ToDrawing(x, y)) {
      session_.Seek(PlotPaneFrameAt(plot_pane_, pixel->x()));
      std::printf("viewer: frame %d\n", session_.cursor());
      Redraw(false);
      return true;
    }
    return false;
  }

  // A click in the 3D view that did not drag: what its ray meets.
  void PickInScene(int x, int y) {
    const auto ray = scene_.RayAt(x, y);
    if (!ray) return;
    Inspect(PickAlongRay(shown_map_, ray->origin, ray->direction, shown_robot_ ? &*shown_robot_ : nullptr));
  }

  void Inspect(const MapPick& pick) {
    session_.Inspect(pick);
    const std::string& text = session_.inspection().text;
    std::printf("viewer: %s\n", text.empty() ? "nothing picked" : text.substr(0, text.find('\n')).c_str());
    Redraw(false);
  }

  void Apply(const ViewerController::Effect& effect) {
    if (effect.quit) {
      interactor_->TerminateApp();
      return;
    }
    if (effect.layout_changed) Layout();
    if (effect.view_changed) scene_.SetView(controller_.state().view);
    if (effect.redraw || effect.view_changed || effect.reset_camera || effect.layout_changed) {
      Redraw(effect.reset_camera || effect.view_changed);
    }
    if (effect.screenshot) Screenshot();
  }

  void OnTimer() {
    if (InterruptRequested()) {  // SIGINT or SIGTERM: close the window and return from Run
      interactor_->TerminateApp();
      return;
    }
    const auto now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - last_tick_).count();
    last_tick_ = now;
    if (!script_.empty() && now >= script_resume_) {
      const KeyStep step = script_.front();
      script_.pop_front();
      if (step.kind == KeyStep::Kind::kWait) {
        script_resume_ = now + std::chrono::milliseconds(static_cast<int>(1000 * step.seconds));
      } else if (step.kind == KeyStep::Kind::kClick) {
        const int* size = window_->GetSize();
        const int x = static_cast<int>(step.x * size[0]), y = static_cast<int>(step.y * size[1]);
        if (!Click(x, y)) PickInScene(x, y);  // as a click in the 3D view that does not drag
      } else {
        const ViewerController::Effect effect = controller_.HandleKey(step.key);
        Apply(effect);
        if (effect.quit) return;
      }
    }
    Apply(controller_.Tick(elapsed));
  }

  void Redraw(bool reset_camera) {
    const auto t0 = Clock::now();
    SceneFrame frame = session_.Scene();
    const auto t1 = Clock::now();
    frame.hud.status = controller_.Status();
    frame.hud.fps = fps_;
    scene_.SetHelp(controller_.state().help ? ViewerController::HelpText() : "");
    // The scene places its camera for a new view; otherwise the user's camera is kept.
    const SceneRenderer::Camera camera = scene_.SaveCamera();
    scene_.Show(frame, controller_.state().layers);
    if (!reset_camera && rendered_frames_ > 0) scene_.RestoreCamera(camera);
    shown_map_ = frame.map;
    shown_robot_.reset();
    if (frame.has_robot) shown_robot_ = frame.robot.translation();
    if (controller_.state().panes) {
      plan_pane_ = BuildPlanPane(frame, plan_.width(), plan_.height());
      plan_.Show(plan_pane_.drawing);
      plot_pane_ = BuildPlotPane(session_.Records(), session_.frames(), session_.cursor(), plot_.width(), plot_.height());
      plot_.Show(plot_pane_.drawing);
    }
    const auto t2 = Clock::now();
    slider_rep_->SetMaximumValue(std::max(1, session_.processed() - 1));
    slider_rep_->SetValue(session_.cursor());
    window_->Render();
    const auto now = Clock::now();
    scene_ms_ += std::chrono::duration<double, std::milli>(t1 - t0).count();
    build_ms_ += std::chrono::duration<double, std::milli>(t2 - t1).count();
    render_ms_ += std::chrono::duration<double, std::milli>(now - t2).count();
    most_points_ = std::max(most_points_, frame.accumulated_count + frame.cloud.xyz.size());
    if (controller_.state().playing && rendered_frames_ > 0) {
      ++playing_renders_;
      playing_seconds_ += std::chrono::duration<double>(now - last_render_).count();
    }
    const double render_seconds = std::chrono::duration<double>(now - last_render_).count();
    last_render_ = now;
    fps_ = render_seconds > 0 ? 0.8 * fps_ + 0.2 / render_seconds : fps_;
    ++rendered_frames_;
  }

  void Screenshot() {
    char name[64];
    std::snprintf(name, sizeof(name), "roomslam-%06d-%d.png", session_.cursor(), ++screenshots_);
    const std::filesystem::path path = options_.screenshots / name;
    auto capture = vtkSmartPointer<vtkWindowToImageFilter>::New();
    capture->SetInput(window_);
    capture->ReadFrontBufferOff();
    capture->Update();
    AtomicFile file(path);
    auto writer = vtkSmartPointer<vtkPNGWriter>::New();
    writer->SetFileName(file.temp_path().c_str());
    writer->SetInputConnection(capture->GetOutputPort());
    writer->Write();
    file.Commit();
    std::printf("viewer: screenshot %s\n", path.c_str());
  }

  ViewerOptions options_;
  ViewerSession session_;
  ViewerController controller_;
  SceneRenderer scene_;
  DrawingPane plan_, plot_;
  PlanPane plan_pane_;
  PlotPane plot_pane_;
  MapSnapshot shown_map_;                     // what picks are made in
  std::optional<Eigen::Vector2d> shown_robot_;
  vtkSmartPointer<vtkRenderWindow> window_;
  vtkSmartPointer<vtkRenderWindowInteractor> interactor_;
  vtkSmartPointer<vtkSliderRepresentation2D> slider_rep_;
  vtkSmartPointer<vtkSliderWidget> slider_;
  std::deque<KeyStep> script_;
  Clock::time_point script_resume_ = Clock::now(), last_tick_, last_render_ = Clock::now();
  double fps_ = 0.0;
  int rendered_frames_ = 0;
  int screenshots_ = 0;
  int playing_renders_ = 0;
  double playing_seconds_ = 0.0;
  std::size_t most_points_ = 0;
  double scene_ms_ = 0.0, build_ms_ = 0.0, render_ms_ = 0.0;
};

}  // namespace

void RunViewer(const ViewerOptions& options) {
  Viewer viewer(options);  // opens the sequence first: bad input is reported as such
  CheckXDisplay();
  viewer.Run();
}

}  // namespace roomslam
