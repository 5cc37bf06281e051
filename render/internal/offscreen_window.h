#pragma once

// Private to render/: an offscreen VTK render window that needs no X display.

#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>

#include <filesystem>
#include <string>

namespace roomslam::render_internal {

// A render window drawing into a pixel buffer of `width` x `height`. It uses Mesa's surfaceless
// EGL platform (docs/headless.md); where that fails and an X display is set, it falls back to an
// offscreen X window. Throws std::runtime_error when neither works.
vtkSmartPointer<vtkRenderWindow> CreateOffscreenWindow(int width, int height);

// Renders the window and writes its pixels as a PNG, atomically.
void WriteWindowPng(vtkRenderWindow* window, const std::filesystem::path& path);

}  // namespace roomslam::render_internal
