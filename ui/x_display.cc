#include "ui/x_display.h"

#include <X11/Xlib.h>

#include <chrono>
#include <cstdlib>
#include <future>
#include <memory>
#include <string>
#include <thread>

#include "core/common/error.h"

namespace roomslam {
namespace {

constexpr const char* kHeadless =
    "on a headless machine use `xvfb-run -a roomslam view ...`, or `roomslam run SEQ -o OUT --snapshot-every N` "
    "for pictures";

}  // namespace

void CheckXDisplay() {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) throw InputError("DISPLAY", 0, std::string("is not set: roomslam view needs an X display; ") + kHeadless);
  const std::string name = display;
  // XOpenDisplay blocks for as long as a connection that accepts but never answers; it runs in a
  // thread of its own, left behind if it does not return in time (the process then exits).
  auto answered = std::make_shared<std::promise<bool>>();
  std::future<bool> opened = answered->get_future();
  std::thread([name, answered] {
    Display* connection = XOpenDisplay(name.c_str());
    if (connection) XCloseDisplay(connection);
    answered->set_value(connection != nullptr);
  }).detach();
  constexpr auto kPatience = std::chrono::seconds(10);
  if (opened.wait_for(kPatience) != std::future_status::ready) {
    throw InputError("DISPLAY", 0, "'" + name + "' does not answer (no reply in 10 s); " + kHeadless);
  }
  if (!opened.get()) throw InputError("DISPLAY", 0, "cannot open the X display '" + name + "'; " + kHeadless);
}

}  // namespace roomslam
