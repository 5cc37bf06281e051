#include "render/scene.h"

#include <vtkActor.h>
#include <vtkAbstractWidget.h>
#include <vtkActor2D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>
#include <vtkTranslucentPass.h>
#include <vtkProperty.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkOggTheoraWriter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <type_traits>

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
constexpr Rgbf kInspect{0.85, 0.1, 0.75};  // what the inspector highlights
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

// The colour `c` at `opacity` over a white background.
Rgbf OverWhite(Rgbf c, double opacity) {
  return {opacity * c.r + (1.0 - opacity), opacity * c.g + (1.0 - opacity), opacity * c.b + (1.0 - opacity)};
}

std::vector<Eigen::Vector3d> Lifted(const std::vector<Eigen::Vector2d>& points, double z) {
  std::vector<Eigen::Vector3d> lifted;
  for (const auto& p : points) lifted.emplace_back(p.x(), p.y(), z);
  return lifted;
}

render_internal::SceneLabel Caption(const std::string& text, const Eigen::Vector3d& at, int size, bool bold = false) {
  return {text, at, size, bold, {kText.r, kText.g, kText.b}};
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

// The objects as boxes standing on the floor, sides 0.5 m, in their class's colour: one actor
// for all of them (a draw call each costs a software renderer more than their faces).
vtkSmartPointer<vtkActor> ObjectsActor(const MapSnapshot& map) {
  constexpr double h = 0.25, z0 = 0.0, z1 = 0.5;
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto faces = vtkSmartPointer<vtkCellArray>::New();
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetNumberOfComponents(3);
  for (const ObjectSnapshot& object : map.objects) {
    const Rgb c = ObjectClassColor(object.class_name);
    const unsigned char rgb[3] = {c.r, c.g, c.b};
    const Eigen::Vector2d p = object.position;
    const Eigen::Vector2d corners[4] = {p + Eigen::Vector2d(-h, -h), p + Eigen::Vector2d(h, -h),
                                        p + Eigen::Vector2d(h, h), p + Eigen::Vector2d(-h, h)};
    vtkIdType bottom[4], top[4];
    for (int k = 0; k < 4; ++k) {
      bottom[k] = points->InsertNextPoint(corners[k].x(), corners[k].y(), z0);
      top[k] = points->InsertNextPoint(corners[k].x(), corners[k].y(), z1);
    }
    for (int k = 0; k < 4; ++k) {
      const vtkIdType side[4] = {bottom[k], bottom[(k + 1) % 4], top[(k + 1) % 4], top[k]};
      faces->InsertNextCell(4, side);
      colors->InsertNextTypedTuple(rgb);
    }
    faces->InsertNextCell(4, top);
    colors->InsertNextTypedTuple(rgb);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(faces);
  data->GetCellData()->SetScalars(colors);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  return actor;
}

void AddRooms(vtkRenderer* renderer, const MapSnapshot& map, std::vector<render_internal::SceneLabel>* labels) {
  std::vector<std::vector<Eigen::Vector3d>> real, virtual_walls, real_faces, current_fill, other_fill, corridor_fill;
  for (const RoomSnapshot& room : map.rooms) {
    std::vector<Eigen::Vector2d> polygon(room.polygon.begin(), room.polygon.end());
    (room.id == map.current_room ? current_fill : room.corridor ? corridor_fill : other_fill)
        .push_back(Lifted(polygon, 0.002));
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
    if (room.part == 0) labels->push_back(Caption(text, {centre.x(), centre.y(), 0.1}, 15, true));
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
  // The fills are opaque, in the colour their translucent tint over the white background had:
  // translucent geometry over the whole window costs a software renderer more than the cloud.
  renderer->AddActor(LinesActor(other_fill, OverWhite({0.82, 0.88, 0.97}, 0.35), 1, 1.0, true));
  renderer->AddActor(LinesActor(corridor_fill, OverWhite({0.98, 0.92, 0.78}, 0.45), 1, 1.0, true));
  renderer->AddActor(LinesActor(current_fill, OverWhite({0.55, 0.72, 0.98}, 0.45), 1, 1.0, true));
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
  ResetClippingRange();
}

void SceneRenderer::Internal::ResetClippingRange() {
  // What the scene can hold: the framed extent from below the floor to above the labels, and
  // the clouds' points, from bounds VTK keeps until the points change. VTK's own reset asks
  // every prop for its bounds on every call.
  double bounds[6] = {low.x(), high.x(), low.y(), high.y(), -0.5, kWallHeight + 1.0};
  const auto grow = [&bounds](const double* b) {
    for (int axis = 0; axis < 3; ++axis) {
      bounds[2 * axis] = std::min(bounds[2 * axis], b[2 * axis]);
      bounds[2 * axis + 1] = std::max(bounds[2 * axis + 1], b[2 * axis + 1]);
    }
  };
  for (const Chunk& chunk : chunks) {
    if (chunk.visible > 0) grow(chunk.data->GetPoints()->GetBounds());  // kept until the points change
  }
  for (const auto& prop : layers[kCloud].props) grow(prop->GetBounds());
  renderer->ResetCameraClippingRange(bounds);
}

SceneRenderer::SceneRenderer() : internal_(std::make_unique<Internal>()) {
  internal_->renderer = vtkSmartPointer<vtkRenderer>::New();
  internal_->renderer->SetBackground(1.0, 1.0, 1.0);
  // Translucent props (the current room's glass walls) are blended in the order drawn. VTK
  // 9.1's default for them, order-independent translucency, renders them into framebuffers of
  // the whole viewport and composites those: with a software renderer that costs a fixed 10 ms
  // a redraw as soon as one translucent prop is shown, more than a hundred thousand points.
  auto steps = vtkSmartPointer<vtkRenderStepsPass>::New();
  steps->SetTranslucentPass(vtkSmartPointer<vtkTranslucentPass>::New());
  internal_->renderer->SetPass(steps);
  // The labels follow the camera: they are placed just before each render.
  auto place = vtkSmartPointer<vtkCallbackCommand>::New();
  place->SetClientData(internal_.get());
  place->SetCallback([](vtkObject* caller, unsigned long, void* internal, void*) {
    static_cast<Internal*>(internal)->labels.Place(static_cast<vtkRenderer*>(caller));
  });
  internal_->renderer->AddObserver(vtkCommand::StartEvent, place);
}

SceneRenderer::~SceneRenderer() = default;

SceneView SceneRenderer::view() const { return internal_->view; }

void SceneRenderer::SetView(SceneView view) {
  internal_->view = view;
  internal_->Frame();
}

void SceneRenderer::ResetCamera() { internal_->Frame(); }

void SceneRenderer::SetHelp(const std::string& text) { internal_->help = text; }

namespace {

// FNV-1a over the bytes of what a layer draws: equal signatures, equal drawings.
class Signature {
 public:
  template <typename T>
  Signature& Add(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* bytes = reinterpret_cast<const unsigned char*>(&value);
    for (std::size_t i = 0; i < sizeof(T); ++i) hash_ = (hash_ ^ bytes[i]) * 1099511628211ull;
    return *this;
  }
  Signature& Add(const std::string& text) {
    for (const char c : text) Add(c);
    return Add(text.size());
  }
  Signature& Add(const Eigen::Vector2d& p) { return Add(p.x()).Add(p.y()); }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ull;
};

std::uint64_t RoomsSignature(const MapSnapshot& map) {
  Signature s;
  s.Add(map.current_room);
  for (const RoomSnapshot& room : map.rooms) {
    s.Add(room.id).Add(room.part).Add(room.corridor);
    for (const auto& p : room.polygon) s.Add(p);
    for (const WallSnapshot& w : room.walls) s.Add(w.real);
  }
  for (const FreeWallSnapshot& w : map.free_walls) s.Add(w.room).Add(w.from).Add(w.to);
  return s.value();
}

std::uint64_t ObjectsSignature(const MapSnapshot& map, bool labels) {
  Signature s;
  s.Add(labels);
  for (const ObjectSnapshot& o : map.objects) s.Add(o.position).Add(o.class_name);
  return s.value();
}

}  // namespace

namespace {

// Gives the actor `into` what `from` draws (its data and look), so that the props in the
// renderer, and what the graphics card holds for them, stay; false when they are not alike.
bool Recycle(vtkProp* into, vtkProp* from) {
  auto* old_actor = vtkActor::SafeDownCast(into);
  auto* new_actor = vtkActor::SafeDownCast(from);
  if (old_actor && new_actor) {
    auto* old_mapper = vtkPolyDataMapper::SafeDownCast(old_actor->GetMapper());
    auto* new_mapper = vtkPolyDataMapper::SafeDownCast(new_actor->GetMapper());
    if (!old_mapper || !new_mapper) return false;
    old_mapper->SetInputData(new_mapper->GetInput());
    old_actor->GetProperty()->DeepCopy(new_actor->GetProperty());
    return true;
  }
  auto* old_text = vtkTextActor::SafeDownCast(into);
  auto* new_text = vtkTextActor::SafeDownCast(from);
  if (old_text && new_text) {
    old_text->SetInput(new_text->GetInput());
    old_text->GetTextProperty()->ShallowCopy(new_text->GetTextProperty());
    old_text->GetPositionCoordinate()->SetValue(new_text->GetPositionCoordinate()->GetValue());
    return true;
  }
  return false;
}

}  // namespace

template <typename Build>
void SceneRenderer::Internal::UpdateLayer(LayerId id, std::uint64_t signature, Build build) {
  Layer& layer = layers[id];
  if (layer.built && layer.signature == signature) return;
  layer_labels[id].clear();
  vtkSmartPointer<vtkRenderer> staging = vtkSmartPointer<vtkRenderer>::New();
  build(staging.GetPointer());
  std::vector<vtkSmartPointer<vtkProp>> fresh;
  vtkPropCollection* built = staging->GetViewProps();
  built->InitTraversal();
  while (vtkProp* prop = built->GetNextProp()) fresh.emplace_back(prop);
  staging->RemoveAllViewProps();
  // Props alike one for one (a frame's trajectories, robot and HUD after the last frame's)
  // keep their actors.
  bool alike = fresh.size() == layer.props.size();
  for (std::size_t i = 0; alike && i < fresh.size(); ++i) {
    alike = std::string(fresh[i]->GetClassName()) == layer.props[i]->GetClassName();
  }
  if (alike) {
    for (std::size_t i = 0; i < fresh.size() && alike; ++i) alike = Recycle(layer.props[i], fresh[i]);
  }
  if (!alike) layer.props = std::move(fresh);
  layer.signature = signature;
  layer.built = true;
}

void SceneRenderer::Internal::ShowAccumulated(const CloudPoints* cloud, std::size_t count, std::uint64_t version) {
  if (cloud != accumulated_source) chunks.clear(), accumulated_source = cloud;
  if (version != accumulated_version) {
    // Points are only ever appended: the chunks already full keep their data, only those the
    // cloud grew into are copied (and sent to the graphics card) again.
    accumulated_version = version;
    for (std::size_t first = 0; first < cloud->xyz.size(); first += kChunkPoints) {
      const std::size_t index = first / kChunkPoints;
      if (index == chunks.size()) chunks.push_back({nullptr, nullptr, first, 0, 0});
      Chunk& chunk = chunks[index];
      const std::size_t filled = std::min(kChunkPoints, cloud->xyz.size() - first);
      if (chunk.filled == filled && chunk.data) continue;
      CloudPoints part;
      part.xyz.assign(cloud->xyz.begin() + static_cast<std::ptrdiff_t>(first),
                      cloud->xyz.begin() + static_cast<std::ptrdiff_t>(first + filled));
      part.rgb.assign(cloud->rgb.begin() + static_cast<std::ptrdiff_t>(first),
                      cloud->rgb.begin() + static_cast<std::ptrdiff_t>(first + filled));
      chunk.data = PointsData(part, filled);
      chunk.actor = PointsActor(chunk.data, 1.0);
      chunk.filled = filled;
      chunk.visible = filled;
    }
  }
  // A count below what is held (stepping back in time) shows a prefix: only vertex cells change.
  for (Chunk& chunk : chunks) {
    const std::size_t visible = count > chunk.first ? std::min(count - chunk.first, chunk.filled) : 0;
    if (visible != chunk.visible && visible > 0) {
      SetVertexCount(chunk.data, visible);
      chunk.data->Modified();
    }
    chunk.visible = visible;
  }
}

void SceneRenderer::Internal::ReplaceProps(std::vector<vtkSmartPointer<vtkProp>> wanted) {
  // vtkRenderer::RemoveViewProp releases a prop's graphics resources (its points on the card,
  // its textures): only props that go are removed that way. Those that stay are put in the new
  // order in the renderer's collection itself, so that nothing is sent to the card again.
  const auto held = [](const std::vector<vtkSmartPointer<vtkProp>>& among, vtkProp* prop) {
    return std::find(among.begin(), among.end(), prop) != among.end();
  };
  for (const auto& prop : props) {
    if (!held(wanted, prop)) renderer->RemoveViewProp(prop);
  }
  std::vector<vtkSmartPointer<vtkProp>> others;  // the viewer's widgets: they stay, after the scene
  vtkPropCollection* collection = renderer->GetViewProps();
  collection->InitTraversal();
  while (vtkProp* prop = collection->GetNextProp()) {
    if (!held(props, prop)) others.emplace_back(prop);
  }
  collection->RemoveAllItems();
  for (const auto& prop : wanted) {
    collection->AddItem(prop);
    if (!held(props, prop)) prop->AddConsumer(renderer);
  }
  for (const auto& prop : others) collection->AddItem(prop);
  props = std::move(wanted);
}

void SceneRenderer::Show(const SceneFrame& frame, const SceneLayers& layers) {
  Internal& s = *internal_;
  using L = Internal::LayerId;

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

  // The grid on whole metres: it changes when the extent passes one.
  const Eigen::Vector2d grid_low = s.low.array().floor(), grid_high = s.high.array().floor();
  s.UpdateLayer(L::kGrid, Signature().Add(layers.grid).Add(grid_low).Add(grid_high).value(), [&](vtkRenderer* r) {
    if (!layers.grid) return;
    std::vector<std::vector<Eigen::Vector3d>> grid;
    // Just above the opaque room fills.
    constexpr double z = 0.004;
    for (double x = grid_low.x(); x <= s.high.x(); x += 1.0) grid.push_back({{x, s.low.y(), z}, {x, s.high.y(), z}});
    for (double y = grid_low.y(); y <= s.high.y(); y += 1.0) grid.push_back({{s.low.x(), y, z}, {s.high.x(), y, z}});
    r->AddActor(LinesActor(grid, kGrid, 1.0));
  });
  s.UpdateLayer(L::kRooms, Signature().Add(layers.rooms).Add(RoomsSignature(frame.map)).value(), [&](vtkRenderer* r) {
    if (layers.rooms) AddRooms(r, frame.map, &s.layer_labels[L::kRooms]);
  });
  s.UpdateLayer(L::kObjects, Signature().Add(layers.objects).Add(ObjectsSignature(frame.map, layers.labels)).value(),
                [&](vtkRenderer* r) {
                  if (!layers.objects || frame.map.objects.empty()) return;
                  r->AddActor(ObjectsActor(frame.map));
                  if (!layers.labels) return;
                  for (const ObjectSnapshot& object : frame.map.objects) {
                    const Eigen::Vector3d at(object.position.x(), object.position.y(), 0.75);
                    s.layer_labels[L::kObjects].push_back(Caption(object.class_name, at, 13));
                  }
                });
  const bool accumulated = layers.accumulated && frame.accumulated && frame.accumulated_count > 0;
  if (accumulated) s.ShowAccumulated(frame.accumulated, frame.accumulated_count, frame.accumulated_version);
  // What changes every frame is rebuilt every frame: it is small.
  const std::uint64_t every_frame = ++s.shows;
  s.UpdateLayer(L::kCloud, every_frame, [&](vtkRenderer* r) {
    if (layers.cloud && !frame.cloud.xyz.empty()) r->AddActor(PointsActor(PointsData(frame.cloud, frame.cloud.xyz.size()), 3.0));
  });
  s.UpdateLayer(L::kTrajectories, every_frame, [&](vtkRenderer* r) {
    if (layers.groundtruth) r->AddActor(LinesActor({Lifted(frame.groundtruth, 0.03)}, kGroundTruth, 2.0));
    if (layers.odometry) r->AddActor(LinesActor({Lifted(frame.odometry, 0.035)}, kOdometry, 2.0));
    if (layers.estimate) r->AddActor(LinesActor({Lifted(frame.estimate, 0.04)}, kEstimate, 3.0));
  });
  s.UpdateLayer(L::kRobot, every_frame, [&](vtkRenderer* r) {
    if (layers.robot && frame.has_robot) AddRobot(r, frame);
  });
  s.UpdateLayer(L::kHud, every_frame, [&](vtkRenderer* r) {
    if (layers.hud) r->AddActor2D(ScreenText(HudText(frame.hud), 0.01, 0.86, kText, 14));
  });
  s.UpdateLayer(L::kInspection, every_frame, [&](vtkRenderer* r) {
    const SceneInspection& inspection = frame.inspection;
    if (inspection.text.empty()) return;
    std::vector<std::vector<Eigen::Vector3d>> marks, ellipses, segments;
    for (const Eigen::Vector2d& p : inspection.poses) {  // a small cross at each graph pose
      marks.push_back({{p.x() - 0.08, p.y(), 0.06}, {p.x() + 0.08, p.y(), 0.06}});
      marks.push_back({{p.x(), p.y() - 0.08, 0.06}, {p.x(), p.y() + 0.08, 0.06}});
    }
    for (const auto& e : inspection.ellipses) ellipses.push_back(Lifted(CovarianceEllipse(e.centre, e.covariance), 0.07));
    for (const auto& segment : inspection.segments) segments.push_back(Lifted({segment[0], segment[1]}, 0.08));
    if (!marks.empty()) r->AddActor(LinesActor(marks, kInspect, 2.0));
    if (!ellipses.empty()) r->AddActor(LinesActor(ellipses, kInspect, 2.5));
    if (!segments.empty()) r->AddActor(LinesActor(segments, kInspect, 6.0));
    const auto text = ScreenText(inspection.text, 0.01, 0.62, kText, 13);
    text->GetTextProperty()->SetBackgroundColor(1, 1, 1);
    text->GetTextProperty()->SetBackgroundOpacity(0.85);
    r->AddActor2D(text);
  });
  s.UpdateLayer(L::kLegend, Signature().Add(layers.legend).Add(s.help).value(), [&](vtkRenderer* r) {
    if (layers.legend) {
      const std::pair<const char*, Rgbf> entries[] = {{"-- real wall", kRealWall},    {"-- virtual wall", kVirtualWall},
                                                      {"-- estimate", kEstimate},     {"-- odometry", kOdometry},
                                                      {"-- ground truth", kGroundTruth}};
      double y = 0.02;
      for (const auto& [text, color] : entries) {
        r->AddActor2D(ScreenText(text, 0.01, y, color, 13));
        y += 0.035;
      }
    }
    if (!s.help.empty()) r->AddActor2D(ScreenText(s.help, 0.5, 0.5, kText, 14, true));
  });

  // The rooms' and the objects' labels, all in one actor.
  std::vector<render_internal::SceneLabel> labels = s.layer_labels[L::kRooms];
  labels.insert(labels.end(), s.layer_labels[L::kObjects].begin(), s.layer_labels[L::kObjects].end());
  s.labels.Set(std::move(labels));

  // Into the renderer in a fixed order (the translucent fills blend in the order drawn); only
  // this scene's props go: widgets that the viewer put into the renderer stay.
  std::vector<vtkSmartPointer<vtkProp>> wanted;
  const auto append = [&](L id) {
    for (const auto& prop : s.layers[id].props) wanted.push_back(prop);
  };
  append(L::kGrid);
  append(L::kRooms);
  if (accumulated) {
    for (const Internal::Chunk& chunk : s.chunks) {
      if (chunk.visible > 0) wanted.emplace_back(chunk.actor);
    }
  }
  for (const L id : {L::kCloud, L::kTrajectories, L::kObjects, L::kRobot, L::kInspection}) append(id);
  if (s.labels.size() > 0) wanted.emplace_back(s.labels.actor());
  append(L::kHud);
  append(L::kLegend);
  if (wanted != s.props) s.ReplaceProps(std::move(wanted));
  s.Frame();
}

void SceneRenderer::AttachTo(vtkRenderWindow* window) { window->AddRenderer(internal_->renderer); }

void SceneRenderer::AttachWidget(vtkAbstractWidget* widget) { widget->SetCurrentRenderer(internal_->renderer); }

namespace {

// 95 % of a 2D Gaussian lies within a Mahalanobis distance of sqrt(chi2_2(0.95)) = 2.448.
constexpr double kEllipse95 = 2.4477;

Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> Principal(const Eigen::Matrix2d& covariance) {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(0.5 * (covariance + covariance.transpose()));
}

}  // namespace

Eigen::Vector2d CovarianceEllipseAxes(const Eigen::Matrix2d& covariance) {
  return kEllipse95 * Principal(covariance).eigenvalues().cwiseMax(0.0).cwiseSqrt().reverse();  // eigenvalues come ascending
}

std::vector<Eigen::Vector2d> CovarianceEllipse(const Eigen::Vector2d& centre, const Eigen::Matrix2d& covariance,
                                               int count) {
  const auto eigen = Principal(covariance);
  const Eigen::Vector2d axes = kEllipse95 * eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i <= count; ++i) {
    const double a = 2.0 * M_PI * i / count;
    points.push_back(centre + eigen.eigenvectors() * Eigen::Vector2d(axes.x() * std::cos(a), axes.y() * std::sin(a)));
  }
  return points;
}

std::optional<SceneRenderer::Ray> SceneRenderer::RayAt(int display_x, int display_y) const {
  vtkRenderer* renderer = internal_->renderer;
  if (!renderer->IsInViewport(display_x, display_y)) return std::nullopt;
  double ends[2][4];
  for (int i = 0; i < 2; ++i) {
    renderer->SetDisplayPoint(display_x, display_y, i);
    renderer->DisplayToWorld();
    renderer->GetWorldPoint(ends[i]);
    if (ends[i][3] == 0.0) return std::nullopt;
    for (int k = 0; k < 3; ++k) ends[i][k] /= ends[i][3];
  }
  const Eigen::Vector3d near(ends[0][0], ends[0][1], ends[0][2]), far(ends[1][0], ends[1][1], ends[1][2]);
  if ((far - near).norm() < 1e-12) return std::nullopt;
  return Ray{near, (far - near).normalized()};
}

void SceneRenderer::SetViewport(double x0, double y0, double x1, double y1) {
  internal_->renderer->SetViewport(x0, y0, x1, y1);
}

void SceneRenderer::CentreOn(const Eigen::Vector2d& at) {
  vtkCamera* camera = internal_->renderer->GetActiveCamera();
  double focal[3], position[3];
  camera->GetFocalPoint(focal);
  camera->GetPosition(position);
  // The same turn and distance, the focal point moved onto the floor point (its height kept).
  const double dx = at.x() - focal[0], dy = at.y() - focal[1];
  camera->SetFocalPoint(at.x(), at.y(), focal[2]);
  camera->SetPosition(position[0] + dx, position[1] + dy, position[2]);
  internal_->ResetClippingRange();
}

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
  internal_->ResetClippingRange();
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

void CheckVideoPath(const std::filesystem::path& path) {
  if (path.extension() != ".ogv") throw InputError("--video", 0, "'" + path.string() + "': the video is written as Ogg Theora, FILE.ogv");
}

void SceneRenderer::OpenVideo(const std::filesystem::path& path, int width, int height, int frames_per_second) {
  CheckVideoPath(path);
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
