#include "render/internal/offscreen_window.h"

// GLEW first: VTK's GL headers and EGL's must see its definitions.
#include <GL/glew.h>
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPNGWriter.h>
#include <vtkWindowToImageFilter.h>

#include <cstdlib>
#include <stdexcept>

#include "core/common/atomic_file.h"

namespace roomslam::render_internal {
namespace {

// A vtkGenericOpenGLRenderWindow whose context is a surfaceless EGL pbuffer context.
class EglRenderWindow : public vtkGenericOpenGLRenderWindow {
 public:
  static EglRenderWindow* New();
  vtkTypeMacro(EglRenderWindow, vtkGenericOpenGLRenderWindow)

  // Creates the display, context and pbuffer and makes them current; false when EGL is absent.
  bool CreateContext(int width, int height, std::string* error) {
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_platform_display) return Fail(error, "eglGetPlatformDisplayEXT is unavailable");
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) return Fail(error, "no surfaceless EGL display");
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) {
      display_ = EGL_NO_DISPLAY;
      return Fail(error, "eglInitialize failed");
    }
    const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8,
                                        EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                        EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8,
                                        EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display_, config_attributes, &config, 1, &count) || count < 1) {
      return Fail(error, "no EGL config with RGBA8, depth 24 and OpenGL");
    }
    const EGLint surface_attributes[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
    surface_ = eglCreatePbufferSurface(display_, config, surface_attributes);
    if (surface_ == EGL_NO_SURFACE) return Fail(error, "eglCreatePbufferSurface failed");
    if (!eglBindAPI(EGL_OPENGL_API)) return Fail(error, "eglBindAPI(OpenGL) failed");
    const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 2,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                         EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attributes);
    if (context_ == EGL_NO_CONTEXT) return Fail(error, "eglCreateContext(OpenGL 3.2 core) failed");
    if (!eglMakeCurrent(display_, surface_, surface_, context_)) {
      return Fail(error, "eglMakeCurrent failed");
    }
    SetSize(width, height);
    SetIsDirect(1);
    SetSupportsOpenGL(1);
    SetIsCurrent(true);
    SetOwnContext(0);
    InitializeFromCurrentContext();
    SetReadyForRendering(true);
    return true;
  }

  void MakeCurrent() override {
    if (context_ != EGL_NO_CONTEXT) eglMakeCurrent(display_, surface_, surface_, context_);
  }
  bool IsCurrent() override {
    return context_ != EGL_NO_CONTEXT && eglGetCurrentContext() == context_;
  }
  int SupportsOpenGL() override { return 1; }
  vtkTypeBool IsDirect() override { return 1; }
  void Frame() override {
    vtkGenericOpenGLRenderWindow::Frame();
    glFinish();
  }

  // VTK 9.1's own version, except that glewInit() reporting GLEW_ERROR_NO_GLX_DISPLAY is accepted:
  // Debian's GLEW is a GLX build, and by the time it looks for a GLX display it has already
  // loaded every GL entry point through GLVND, which serves the EGL context just as well.
  void OpenGLInitContext() override {
    ContextCreationTime.Modified();
    if (Initialized) return;
    const GLenum result = glewInit();
    GlewInitValid = (result == GLEW_OK || result == GLEW_ERROR_NO_GLX_DISPLAY);
    if (!GlewInitValid) {
      vtkErrorMacro("GLEW could not be initialized: "
                    << reinterpret_cast<const char*>(glewGetErrorString(result)));
      return;
    }
    if (!GLEW_VERSION_3_2 && !GLEW_VERSION_3_1) {
      vtkErrorMacro("the EGL context does not offer OpenGL 3.2");
      return;
    }
    Initialized = true;
    GLfloat range[2] = {1.0f, 1.0f};
    glGetFloatv(LineSmoothing ? GL_SMOOTH_LINE_WIDTH_RANGE : GL_ALIASED_LINE_WIDTH_RANGE, range);
    MaximumHardwareLineWidth = glGetError() == GL_NO_ERROR ? range[1] : 1.0f;
  }

 protected:
  EglRenderWindow() = default;
  ~EglRenderWindow() override {
    // VTK releases its GL resources while the context is still current.
    Finalize();
    if (display_ != EGL_NO_DISPLAY) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
      if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
      // The display stays initialised: EGL displays are per process and shared by later windows.
    }
  }

 private:
  static bool Fail(std::string* error, const char* message) {
    *error = message;
    return false;
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLSurface surface_ = EGL_NO_SURFACE;
  EGLContext context_ = EGL_NO_CONTEXT;
};

vtkStandardNewMacro(EglRenderWindow);

}  // namespace

vtkSmartPointer<vtkRenderWindow> CreateOffscreenWindow(int width, int height) {
  auto egl = vtkSmartPointer<EglRenderWindow>::New();
  std::string error;
  if (egl->CreateContext(width, height, &error)) return egl;
  if (const char* display = std::getenv("DISPLAY"); display && *display) {
    auto window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetOffScreenRendering(1);
    window->SetSize(width, height);
    return window;
  }
  throw std::runtime_error("cannot render offscreen: " + error +
                           " (install Mesa's EGL, libegl-mesa0, or set DISPLAY)");
}

void WriteWindowPng(vtkRenderWindow* window, const std::filesystem::path& path) {
  window->Render();
  auto capture = vtkSmartPointer<vtkWindowToImageFilter>::New();
  capture->SetInput(window);
  capture->SetInputBufferTypeToRGB();
  capture->ReadFrontBufferOff();
  capture->ShouldRerenderOff();
  capture->Update();
  AtomicFile file(path);
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->SetCompressionLevel(6);
  writer->SetFileName(file.temp_path().c_str());
  writer->SetInputConnection(capture->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0) throw std::runtime_error("could not write " + path.string());
  file.Commit();
}

}  // namespace roomslam::render_internal
