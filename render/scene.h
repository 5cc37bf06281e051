#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/common/pose2.h"
#include "core/types/measurements.h"
#include "core/io/sensor.h"
#include "core/types/map_snapshot.h"

class vtkAbstractWidget;
class vtkRenderWindow;

namespace roomslam {

// The 3D scene of one step: everything is in the map frame, z up. It is built from an
// immutable snapshot; the renderer never reaches into the SLAM state.
struct SceneHud {
  int frame = 0, frames = 0;
  double timestamp = 0.0;
  int room = -1;
  bool corridor = false;
  int nodes = 0, edges = 0;
  double frontend_ms = 0.0, backend_ms = 0.0;
  double fps = 0.0;
  std::string status;  // "playing x2", "paused", ...
};

// What the viewer's inspector shows of a picked room, wall or object (or the robot): a text, the
// places of the graph poses that measured it, and covariance ellipses.
struct SceneInspection {
  std::string text;  // empty: nothing picked
  std::vector<Eigen::Vector2d> poses;  // map frame
  struct Ellipse {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();  // of a position, m^2: drawn at 95 %
  };
  std::vector<Ellipse> ellipses;
  std::vector<std::array<Eigen::Vector2d, 2>> segments;  // a picked wall's side, drawn over it
};

// The half axes of the 95 % ellipse of a 2D Gaussian position (m), the larger first.
Eigen::Vector2d CovarianceEllipseAxes(const Eigen::Matrix2d& covariance);
// The 95 % ellipse of a 2D Gaussian position, as `count` points around `centre`.
std::vector<Eigen::Vector2d> CovarianceEllipse(const Eigen::Vector2d& centre, const Eigen::Matrix2d& covariance,
                                               int count = 48);

struct SceneFrame {
  MapSnapshot map;
  CloudPoints cloud;        // the current frame's points, map frame
  // Earlier frames' points, thinned, map frame: the first accumulated_count points of
  // *accumulated (which must outlive Show()). An unchanged accumulated_version tells the renderer
  // the points themselves are unchanged, so only the count is applied.
  const CloudPoints* accumulated = nullptr;
  std::size_t accumulated_count = 0;
  std::uint64_t accumulated_version = 0;
  std::vector<Eigen::Vector2d> estimate, odometry, groundtruth;
  bool has_robot = false;
  Pose2 robot;
  SensorSetup sensor;       // the camera frustum is drawn from it
  SceneHud hud;
  SceneInspection inspection;
};

// What is drawn; each layer can be toggled.
struct SceneLayers {
  bool cloud = true, accumulated = true, rooms = true, objects = true, labels = true,
       estimate = true, odometry = true, groundtruth = true, robot = true, grid = true,
       legend = true, hud = true;
  static constexpr int kCount = 12;
  bool& operator[](int index);
  static const char* Name(int index);
};

enum class SceneView { kTopDown, kPerspective };

// What SceneRenderer::OpenVideo checks of its file name (Ogg Theora, FILE.ogv), for a caller to
// check before any work: throws the InputError it would.
void CheckVideoPath(const std::filesystem::path& path);

// The scene in VTK actors. No VTK header is included here: a window and a widget are only
// named, for the interactive viewer to hand them over.
class SceneRenderer {
 public:
  SceneRenderer();
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  void Show(const SceneFrame& frame, const SceneLayers& layers);
  void SetView(SceneView view);
  SceneView view() const;
  // Frames the map (top-down) or looks at it from above and behind the robot (perspective).
  void ResetCamera();
  void SetHelp(const std::string& text);  // empty hides the key help

  // Headless: renders into an offscreen EGL window of the given size (made on first use and
  // kept) and writes a PNG atomically.
  void WritePng(const std::filesystem::path& path, int width, int height);

  // Headless video (Ogg Theora, FILE.ogv): OpenVideo() starts it at the offscreen size,
  // AddVideoFrame() renders the scene as shown into it, CloseVideo() finishes the file and moves
  // it into place. A video not closed (an error, an interruption) leaves no file.
  void OpenVideo(const std::filesystem::path& path, int width, int height, int frames_per_second);
  void AddVideoFrame();
  void CloseVideo();

  // The interactive viewer's hooks: the scene draws into its window, and a widget of the
  // window's (the frame slider) draws over the scene.
  void AttachTo(vtkRenderWindow* window);
  void AttachWidget(vtkAbstractWidget* widget);
  // The scene's rectangle in the window, normalised (0 to 1, origin bottom left): all of it
  // unless set, the left part when the viewer shows its panes beside it.
  void SetViewport(double x0, double y0, double x1, double y1);
  // Moves the camera, as it is turned, so that it looks at the floor point `at` (map frame).
  void CentreOn(const Eigen::Vector2d& at);
  // The ray under a window position (pixels, origin bottom left) in the map frame: a point on
  // it and its unit direction; nothing outside the scene's viewport.
  struct Ray {
    Eigen::Vector3d origin, direction;
  };
  std::optional<Ray> RayAt(int display_x, int display_y) const;

  // The camera as the user left it: Show() frames the scene anew, the viewer puts it back.
  struct Camera {
    double position[3] = {0, 0, 1}, focal_point[3] = {0, 0, 0}, view_up[3] = {0, 1, 0};
    double parallel_scale = 1.0;
  };
  Camera SaveCamera() const;
  void RestoreCamera(const Camera& camera);

 private:
  struct Internal;
  std::unique_ptr<Internal> internal_;
};

}  // namespace roomslam
