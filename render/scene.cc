#include "render/scene.h"

#include <vtkActor.h>
#include <vtkAbstractWidget.h>
#include <vtkActor2D.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkOggTheoraWriter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/object_class.h"
#include "render/internal/offscreen_window.h"
#include "render/internal/scene_internal.h"

namespace roomslam {
namespace {

void SetVertexCount(vtkPolyData* data, std::size_t count) {
  auto vertices = vtkSmartPointer<vtkCellArray>::New();
  std::vector<vtkIdType> ids(count);
  for (std::size_t i = 0; i < count; ++i) ids[i] = static_cast<vtkIdType>(i);
  if (count > 0) vertices->InsertNextCell(static_cast<vtkIdType>(count), ids.data());
  data->SetVerts(vertices);
}

struct Rgbf {
  double r, g, b;
};
constexpr Rgbf kRealWall{0.08, 0.59, 0.24}, kVirtualWall{0.84, 0.16, 0.16};
constexpr Rgbf kEstimate{0.12, 0.35, 0.78}, kOdometry{0.92, 0.55, 0.12}, kGroundTruth{0.45, 0.45, 0.45};
constexpr Rgbf kRobot{0.1, 0.1, 0.1}, kGrid{0.9, 0.9, 0.9}, kText{0.12, 0.12, 0.12};
constexpr double kWallHeight = 2.5;

// The points as one poly-vertex cell, written straight into VTK's arrays (a few hundred
// thousand points are built in milliseconds). `count` limits the cell to the first points.
vtkSmartPointer<vtkPolyData> PointsData(const CloudPoints& cloud, std::size_t count) {
  const auto n = static_cast<vtkIdType>(cloud.xyz.size());
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  float* xyz = static_cast<float*>(points->GetVoidPointer(0));
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(n);
  unsigned char* rgb = colors->GetPointer(0);
  for (vtkIdType i = 0; i < n; ++i) {
    std::copy_n(cloud.xyz[i].data(), 3, xyz + 3 * i);
    std::copy_n(cloud.rgb[i].data(), 3, rgb + 3 * i);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->GetPointData()->SetScalars(colors);
  SetVertexCount(data, std::min<std::size_t>(count, cloud.xyz.size()));
  return data;
}

vtkSmartPointer<vtkActor> PointsActor(vtkPolyData* data, double size) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetPointSize(static_cast<float>(size));
  return actor;
}

// Polylines (or closed polygons when `fill`) of one colour.
vtkSmartPointer<vtkActor> LinesActor(const std::vector<std::vector<Eigen::Vector3d>>& lines, Rgbf color,
                                     double width, double opacity = 1.0, bool fill = false) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& line : lines) {
    std::vector<vtkIdType> ids;
    for (const auto& p : line) ids.push_back(points->InsertNextPoint(p.x(), p.y(), p.z()));
    if (ids.size() >= 2) cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  if (fill) {
    data->SetPolys(cells);
  } else {
    data->SetLines(cells);
  }
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(color.r, color.g, color.b);
  actor->GetProperty()->SetLineWidth(static_cast<float>(width));
  actor->GetProperty()->SetOpacity(opacity);
  actor->GetProperty()->LightingOff();
  return actor;
}

std::vector<Eigen::Vector3d> Lifted(const std::vector<Eigen::Vector2d>& points, double z) {
  std::vector<Eigen::Vector3d> lifted;
  for (const auto& p : points) lifted.emplace_back(p.x(), p.y(), z);
  return lifted;
}

vtkSmartPointer<vtkBillboardTextActor3D> Label(const std::string& text, const Eigen::Vector3d& at,
                                               Rgbf color, int size, bool bold = false) {
  auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
  label->SetInput(text.c_str());
  label->SetPosition(at.x(), at.y(), at.z());
  label->GetTextProperty()->SetFontSize(size);
  label->GetTextProperty()->SetColor(color.r, color.g, color.b);
  label->GetTextProperty()->SetBold(bold);
  label->GetTextProperty()->SetJustificationToCentered();
  return label;
}

vtkSmartPointer<vtkTextActor> ScreenText(const std::string& text, double x, double y, Rgbf color, int size,
                                         bool centred = false) {
  auto actor = vtkSmartPointer<vtkTextActor>::New();
  actor->SetInput(text.c_str());
  actor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  actor->GetPositionCoordinate()->SetValue(x, y);
  actor->GetTextProperty()->SetFontSize(size);
  actor->GetTextProperty()->SetColor(color.r, color.g, color.b);
  actor->GetTextProperty()->SetFontFamilyToCourier();
  if (centred) {
    actor->GetTextProperty()->SetJustificationToCentered();
    actor->GetTextProperty()->SetVerticalJustificationToCentered();
    actor->GetTextProperty()->SetBackgroundColor(1, 1, 1);
    actor->GetTextProperty()->SetBackgroundOpacity(0.9);
  }
  return actor;
}

// A closed box outline and its faces for one object, sides `size`, standing on the floor.
void AddObject(vtkRenderer* renderer, const ObjectSnapshot& object, bool label) {
  const Rgb c = ObjectClassColor(object.class_name);
  const Rgbf color{c.r / 255.0, c.g / 255.0, c.b / 255.0};
  const double h = 0.25, z0 = 0.0, z1 = 0.5;
  const Eigen::Vector2d p = object.position;
  std::vector<std::vector<Eigen::Vector3d>> faces;
  const Eigen::Vector2d corners[4] = {p + Eigen::Vector2d(-h, -h), p + Eigen::Vector2d(h, -h),
                                      p + Eigen::Vector2d(h, h), p + Eigen::Vector2d(-h, h)};
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d a = corners[k], b = corners[(k + 1) % 4];
    faces.push_back({{a.x(), a.y(), z0}, {b.x(), b.y(), z0}, {b.x(), b.y(), z1}, {a.x(), a.y(), z1}});
  }
  faces.push_back(Lifted({corners[0], corners[1], corners[2], corners[3]}, z1));
  renderer->AddActor(LinesActor(faces, color, 1.0, 0.85, true));
  if (label) renderer->AddActor(Label(object.class_name, {p.x(), p.y(), z1 + 0.25}, kText, 13));
}

void AddRooms(vtkRenderer* renderer, const MapSnapshot& map) {
  std::vector<std::vector<Eigen::Vector3d>> real, virtual_walls, real_faces, current_fill, other_fill, corridor_fill;
  for (const RoomSnapshot& room : map.rooms) {
    std::vector<Eigen::Vector2d> polygon(room.polygon.begin(), room.polygon.end());
    (room.id == map.current_room ? current_fill : room.corridor ? corridor_fill : other_fill)
        .push_back(Lifted(polygon, 0.005));
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d a = room.polygon[(k + 3) % 4], b = room.polygon[k];
      if (room.walls[k].real) {
        real.push_back({{a.x(), a.y(), 0.02}, {b.x(), b.y(), 0.02}});
        // The current room's real walls stand up as glass panes; the others are lines.
        if (room.id == map.current_room) {
          real_faces.push_back({{a.x(), a.y(), 0}, {b.x(), b.y(), 0}, {b.x(), b.y(), kWallHeight}, {a.x(), a.y(), kWallHeight}});
        }
      } else {
        virtual_walls.push_back({{a.x(), a.y(), 0.02}, {b.x(), b.y(), 0.02}});
      }
    }
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const auto& p : room.polygon) centre += p / 4.0;
    const std::string text = "R" + std::to_string(room.id) + (room.corridor ? " corridor" : "");
    if (room.part == 0) renderer->AddActor(Label(text, {centre.x(), centre.y(), 0.1}, kText, 15, true));
  }
  // Free walls (a diagonal wall, a half wall): the part that was seen, standing up in the
  // current room.
  for (const FreeWallSnapshot& w : map.free_walls) {
    real.push_back({{w.from.x(), w.from.y(), 0.02}, {w.to.x(), w.to.y(), 0.02}});
    if (w.room == map.current_room) {
      real_faces.push_back({{w.from.x(), w.from.y(), 0}, {w.to.x(), w.to.y(), 0},
                            {w.to.x(), w.to.y(), kWallHeight}, {w.from.x(), w.from.y(), kWallHeight}});
    }
  }
  renderer->AddActor(LinesActor(other_fill, {0.82, 0.88, 0.97}, 1, 0.35, true));
  renderer->AddActor(LinesActor(corridor_fill, {0.98, 0.92, 0.78}, 1, 0.45, true));
  renderer->AddActor(LinesActor(current_fill, {0.55, 0.72, 0.98}, 1, 0.45, true));
  renderer->AddActor(LinesActor(real_faces, kRealWall, 1, 0.12, true));
  renderer->AddActor(LinesActor(real, kRealWall, 4.0));
  renderer->AddActor(LinesActor(virtual_walls, kVirtualWall, 2.5));
}

void AddRobot(vtkRenderer* renderer, const SceneFrame& frame) {
  const Pose2& r = frame.robot;
  const Eigen::Vector2d tip = r * Eigen::Vector2d(0.35, 0), left = r * Eigen::Vector2d(-0.2, 0.2),
                        right = r * Eigen::Vector2d(-0.2, -0.2);
  renderer->AddActor(LinesActor({Lifted({tip, left, right, tip}, 0.05)}, kRobot, 3.0));
  // The camera frustum to 1 m.
  const Eigen::Isometry3d base = Eigen::Translation3d(r.x(), r.y(), 0) *
                                 Eigen::AngleAxisd(r.theta(), Eigen::Vector3d::UnitZ());
  const Eigen::Isometry3d camera = base * frame.sensor.camera_in_base;
  const CameraIntrinsics& k = frame.sensor.camera;
  const Eigen::Vector3d origin = camera.translation();
  std::vector<Eigen::Vector3d> far;
  for (const auto& [u, v] : {std::pair{0.0, 0.0}, std::pair{double(k.width), 0.0},
                             std::pair{double(k.width), double(k.height)}, std::pair{0.0, double(k.height)}}) {
    far.push_back(camera * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0));
  }
  std::vector<std::vector<Eigen::Vector3d>> lines = {{far[0], far[1], far[2], far[3], far[0]}};
  for (const auto& p : far) lines.push_back({origin, p});
  renderer->AddActor(LinesActor(lines, kRobot, 1.5));
}

std::string HudText(const SceneHud& hud) {
  char text[512];
  std::snprintf(text, sizeof(text),
                "frame %d / %d   t = %.2f s\nroom %s%s   graph %d nodes, %d edges\n"
                "front-end %.1f ms   back-end %.1f ms   %.0f fps\n%s",
                hud.frame, hud.frames, hud.timestamp,
                hud.room >= 0 ? ("R" + std::to_string(hud.room)).c_str() : "-",
                hud.corridor ? " (corridor)" : "", hud.nodes, hud.edges, hud.frontend_ms,
                hud.backend_ms, hud.fps, hud.status.c_str());
  return text;
}

}  // namespace

bool& SceneLayers::operator[](int index) {
  bool* layers[kCount] = {&cloud,    &accumulated, &rooms,       &objects, &labels, &estimate,
                          &odometry, &groundtruth, &robot,       &grid,    &legend, &hud};
  return *layers[std::clamp(index, 0, kCount - 1)];
}

const char* SceneLayers::Name(int index) {
  static const char* names[kCount] = {"cloud",    "accumulated cloud", "rooms", "objects",
                                      "labels",   "estimate",          "odometry", "ground truth",
                                      "robot",    "grid",              "legend", "HUD"};
  return names[std::clamp(index, 0, kCount - 1)];
}

void SceneRenderer::Internal::Frame() {
  vtkCamera* camera = renderer->GetActiveCamera();
  const Eigen::Vector2d centre = 0.5 * (low + high);
  const double extent = std::max({high.x() - low.x(), high.y() - low.y(), 4.0});
  if (view == SceneView::kTopDown) {
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(centre.x(), centre.y(), 0.0);
    camera->SetPosition(centre.x(), centre.y(), extent * 2.0);
    camera->SetViewUp(0, 1, 0);
    camera->SetParallelScale(0.55 * std::max(high.y() - low.y(), (high.x() - low.x()) * 0.75) + 1.0);
  } else {
    camera->ParallelProjectionOff();
    const Eigen::Vector2d target = has_robot ? robot.translation() : centre;
    const Eigen::Vector2d back = has_robot ? robot * Eigen::Vector2d(-6.0, 0.0) : centre - Eigen::Vector2d(0, extent);
    camera->SetFocalPoint(target.x(), target.y(), 0.5);
    camera->SetPosition(back.x(), back.y(), 5.0);
    camera->SetViewUp(0, 0, 1);
    camera->SetViewAngle(50);
  }
  renderer->ResetCameraClippingRange();
}

SceneRenderer::SceneRenderer() : internal_(std::make_unique<Internal>()) {
  internal_->renderer = vtkSmartPointer<vtkRenderer>::New();
  internal_->renderer->SetBackground(1.0, 1.0, 1.0);
}

SceneRenderer::~SceneRenderer() = default;

SceneView SceneRenderer::view() const { return internal_->view; }

void SceneRenderer::SetView(SceneView view) {
  internal_->view = view;
  internal_->Frame();
}

void SceneRenderer::ResetCamera() { internal_->Frame(); }

void SceneRenderer::SetHelp(const std::string& text) { internal_->help = text; }

void SceneRenderer::Show(const SceneFrame& frame, const SceneLayers& layers) {
  Internal& s = *internal_;
  // Only this scene's props go: widgets that the viewer put into the renderer stay.
  for (const auto& prop : s.props) s.renderer->RemoveViewProp(prop);
  s.props.clear();
  vtkSmartPointer<vtkRenderer> staging = vtkSmartPointer<vtkRenderer>::New();
  vtkRenderer* renderer = staging;

  // The extent the camera frames: trajectories, objects and rooms (corners kept near them).
  Eigen::Vector2d low(1e18, 1e18), high(-1e18, -1e18);
  auto add = [&](const Eigen::Vector2d& p) { low = low.cwiseMin(p), high = high.cwiseMax(p); };
  for (const auto* line : {&frame.estimate, &frame.odometry, &frame.groundtruth}) {
    for (const auto& p : *line) add(p);
  }
  for (const auto& o : frame.map.objects) add(o.position);
  if (frame.has_robot) add(frame.robot.translation());
  const bool have_bounds = low.x() <= high.x();
  for (const auto& room : frame.map.rooms) {
    for (const auto& p : room.polygon) {
      add(have_bounds ? p.cwiseMax((low.array() - 10.0).matrix()).cwiseMin((high.array() + 10.0).matrix()) : p);
    }
  }
  if (low.x() > high.x()) low = Eigen::Vector2d(-3, -3), high = Eigen::Vector2d(3, 3);
  s.low = low - Eigen::Vector2d(1, 1);
  s.high = high + Eigen::Vector2d(1, 1);
  s.has_robot = frame.has_robot;
  s.robot = frame.robot;

  if (layers.grid) {
    std::vector<std::vector<Eigen::Vector3d>> grid;
    for (double x = std::floor(s.low.x()); x <= s.high.x(); x += 1.0) grid.push_back({{x, s.low.y(), 0}, {x, s.high.y(), 0}});
    for (double y = std::floor(s.low.y()); y <= s.high.y(); y += 1.0) grid.push_back({{s.low.x(), y, 0}, {s.high.x(), y, 0}});
    renderer->AddActor(LinesActor(grid, kGrid, 1.0));
  }
  if (layers.rooms) AddRooms(renderer, frame.map);
  if (layers.accumulated && frame.accumulated && frame.accumulated_count > 0) {
    // A few hundred thousand points: copied only when they changed; a new count alone (stepping
    // back in time) only rebuilds the vertex cell.
    if (!s.accumulated_actor || frame.accumulated_version != s.accumulated_version) {
      s.accumulated_data = PointsData(*frame.accumulated, frame.accumulated_count);
      s.accumulated_actor = PointsActor(s.accumulated_data, 1.0);
      s.accumulated_version = frame.accumulated_version;
      s.accumulated_count = frame.accumulated_count;
    } else if (frame.accumulated_count != s.accumulated_count) {
      SetVertexCount(s.accumulated_data, frame.accumulated_count);
      s.accumulated_data->Modified();
      s.accumulated_count = frame.accumulated_count;
    }
    renderer->AddActor(s.accumulated_actor);
  }
  if (layers.cloud && !frame.cloud.xyz.empty()) {
    renderer->AddActor(PointsActor(PointsData(frame.cloud, frame.cloud.xyz.size()), 3.0));
  }
  if (layers.groundtruth) renderer->AddActor(LinesActor({Lifted(frame.groundtruth, 0.03)}, kGroundTruth, 2.0));
  if (layers.odometry) renderer->AddActor(LinesActor({Lifted(frame.odometry, 0.035)}, kOdometry, 2.0));
  if (layers.estimate) renderer->AddActor(LinesActor({Lifted(frame.estimate, 0.04)}, kEstimate, 3.0));
  if (layers.objects) {
    for (const ObjectSnapshot& object : frame.map.objects) AddObject(renderer, object, layers.labels);
  }
  if (layers.robot && frame.has_robot) AddRobot(renderer, frame);
  if (layers.hud) renderer->AddActor2D(ScreenText(HudText(frame.hud), 0.01, 0.86, kText, 14));
  if (layers.legend) {
    const std::pair<const char*, Rgbf> entries[] = {{"-- real wall", kRealWall},    {"-- virtual wall", kVirtualWall},
                                                    {"-- estimate", kEstimate},     {"-- odometry", kOdometry},
                                                    {"-- ground truth", kGroundTruth}};
    double y = 0.02;
    for (const auto& [text, color] : entries) {
      renderer->AddActor2D(ScreenText(text, 0.01, y, color, 13));
      y += 0.035;
    }
  }
  if (!s.help.empty()) renderer->AddActor2D(ScreenText(s.help, 0.5, 0.5, kText, 14, true));
  // Move what was built into the real renderer, remembering it for the next Show().
  vtkPropCollection* built = staging->GetViewProps();
  built->InitTraversal();
  while (vtkProp* prop = built->GetNextProp()) s.props.emplace_back(prop);
  staging->RemoveAllViewProps();
  for (const auto& prop : s.props) s.renderer->AddViewProp(prop);
  s.Frame();
}

void SceneRenderer::AttachTo(vtkRenderWindow* window) { window->AddRenderer(internal_->renderer); }

void SceneRenderer::AttachWidget(vtkAbstractWidget* widget) { widget->SetCurrentRenderer(internal_->renderer); }

SceneRenderer::Camera SceneRenderer::SaveCamera() const {
  vtkCamera* active = internal_->renderer->GetActiveCamera();
  Camera camera;
  active->GetPosition(camera.position);
  active->GetFocalPoint(camera.focal_point);
  active->GetViewUp(camera.view_up);
  camera.parallel_scale = active->GetParallelScale();
  return camera;
}

void SceneRenderer::RestoreCamera(const Camera& camera) {
  vtkCamera* active = internal_->renderer->GetActiveCamera();
  active->SetPosition(camera.position);
  active->SetFocalPoint(camera.focal_point);
  active->SetViewUp(camera.view_up);
  active->SetParallelScale(camera.parallel_scale);
  internal_->renderer->ResetCameraClippingRange();
}

struct SceneRenderer::Internal::Video {
  explicit Video(const std::filesystem::path& path) : file(path) {}
  AtomicFile file;
  vtkSmartPointer<vtkWindowToImageFilter> capture;
  vtkSmartPointer<vtkOggTheoraWriter> writer;
  int width = 0, height = 0;
};

SceneRenderer::Internal::~Internal() {
  // An unfinished video: the encoder closes its file, which AtomicFile then removes.
  if (video) video->writer->End();
}

void SceneRenderer::Internal::UseOffscreen(int width, int height) {
  if (offscreen && offscreen_width == width && offscreen_height == height) return;
  if (offscreen) offscreen->RemoveRenderer(renderer);
  offscreen = render_internal::CreateOffscreenWindow(width, height);
  offscreen->SetMultiSamples(0);
  offscreen->AddRenderer(renderer);
  offscreen_width = width;
  offscreen_height = height;
}

void SceneRenderer::WritePng(const std::filesystem::path& path, int width, int height) {
  Internal& s = *internal_;
  s.UseOffscreen(width, height);
  s.Frame();
  render_internal::WriteWindowPng(s.offscreen, path);
}

void SceneRenderer::OpenVideo(const std::filesystem::path& path, int width, int height, int frames_per_second) {
  if (path.extension() != ".ogv") throw InputError("--video", 0, "'" + path.string() + "': the video is written as Ogg Theora, FILE.ogv");
  // Theora codes frames in 16 x 16 blocks.
  if (width < 16 || height < 16 || width % 16 != 0 || height % 16 != 0) {
    throw InputError("--video", 0, "the video's width and height must be multiples of 16");
  }
  Internal& s = *internal_;
  CloseVideo();
  s.UseOffscreen(width, height);
  auto video = std::make_unique<Internal::Video>(path);
  video->capture = vtkSmartPointer<vtkWindowToImageFilter>::New();
  video->capture->SetInput(s.offscreen);
  video->capture->SetInputBufferTypeToRGB();
  video->capture->ReadFrontBufferOff();
  video->writer = vtkSmartPointer<vtkOggTheoraWriter>::New();
  video->writer->SetFileName(video->file.temp_path().c_str());
  video->writer->SetInputConnection(video->capture->GetOutputPort());
  video->writer->SetRate(std::clamp(frames_per_second, 1, 120));
  video->writer->SetQuality(1);
  video->width = width;
  video->height = height;
  s.video = std::move(video);
  s.video->writer->Start();
}

void SceneRenderer::AddVideoFrame() {
  Internal& s = *internal_;
  if (!s.video) return;
  s.UseOffscreen(s.video->width, s.video->height);
  s.Frame();
  s.offscreen->Render();
  s.video->capture->Modified();
  s.video->writer->Write();
  if (s.video->writer->GetError()) throw std::runtime_error("could not write the video " + s.video->file.final_path().string());
}

void SceneRenderer::CloseVideo() {
  Internal& s = *internal_;
  if (!s.video) return;
  s.video->writer->End();
  std::unique_ptr<Internal::Video> video = std::move(s.video);
  video->file.Commit();
}

}  // namespace roomslam
