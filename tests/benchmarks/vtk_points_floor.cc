// The floor of this renderer for the viewer's redraw rate (README, "Measured"): plain VTK, one
// window of the viewer's size, N coloured points in one actor (as the accumulated cloud is
// drawn, one pixel each) seen from above, all in the frame, the camera turned a little before
// every render so that each one draws the whole scene. Not part of the tool.
//   vtk_points_floor POINTS WIDTH HEIGHT SECONDS
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: vtk_points_floor POINTS WIDTH HEIGHT SECONDS\n");
    return 2;
  }
  const long n = std::atol(argv[1]);
  const int width = std::atoi(argv[2]), height = std::atoi(argv[3]);
  const double seconds = std::atof(argv[4]);
  // Points on the walls of a 20 x 20 m floor, 0.1 to 2.2 m up, as a mapped building's are.
  std::mt19937 random(1);
  std::uniform_real_distribution<float> along(0.0f, 20.0f), up(0.1f, 2.2f);
  std::uniform_int_distribution<int> wall(0, 3), shade(60, 220);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(n);
  std::vector<vtkIdType> ids(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) {
    const float s = along(random), z = up(random);
    const int w = wall(random);
    const float x = w == 0 ? s : w == 1 ? 20.0f : w == 2 ? 20.0f - s : 0.0f;
    const float y = w == 0 ? 0.0f : w == 1 ? s : w == 2 ? 20.0f : 20.0f - s;
    points->SetPoint(i, x, y, z);
    const unsigned char c = static_cast<unsigned char>(shade(random));
    const unsigned char rgb[3] = {c, static_cast<unsigned char>(c - 20), static_cast<unsigned char>(c - 40)};
    colors->SetTypedTuple(i, rgb);
    ids[static_cast<std::size_t>(i)] = i;
  }
  vtkNew<vtkCellArray> vertices;
  vertices->InsertNextCell(static_cast<vtkIdType>(n), ids.data());
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetVerts(vertices);
  data->GetPointData()->SetScalars(colors);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetPointSize(1.0f);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(width, height);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  // From above, every point in the frame, as the viewer's top-down view shows a map.
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(10, 10, 0);
  camera->SetPosition(10, 10, 40);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(12);
  window->Render();  // the first render uploads the points
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  int renders = 0;
  while (std::chrono::duration<double>(Clock::now() - start).count() < seconds) {
    camera->Roll(0.2);
    renderer->ResetCameraClippingRange();
    window->Render();
    ++renders;
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf("floor: %ld points, %d x %d, %d renders in %.1f s: %.1f per second, %.1f ms each\n", n, width, height,
              renders, elapsed, renders / elapsed, 1000.0 * elapsed / renders);
  return 0;
}
