#include "window.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/diagnostics.hpp"
#include "gpu/check.hpp"

namespace vrg::hmdview {
namespace {

int g_windows = 0;  // glfwInit once for the windows alive

std::string glfw_error() {
  const char* what = nullptr;
  glfwGetError(&what);
  return what ? what : "unknown error";
}

std::vector<GLFWmonitor*> monitors() {
  int n = 0;
  GLFWmonitor** m = glfwGetMonitors(&n);
  return std::vector<GLFWmonitor*>(m, m + n);
}

std::string monitor_list() {
  std::string out;
  const auto all = monitors();
  for (size_t i = 0; i < all.size(); ++i) {
    const GLFWvidmode* mode = glfwGetVideoMode(all[i]);
    out += (i ? ", " : "") + std::to_string(i) + ": " + glfwGetMonitorName(all[i]) +
           (mode ? " " + std::to_string(mode->width) + "x" + std::to_string(mode->height) + " at " +
                       std::to_string(mode->refreshRate) + " Hz"
                 : "");
  }
  return out.empty() ? "none" : out;
}

GLFWmonitor* find_monitor(const std::string& spec) {
  const auto all = monitors();
  size_t index = 0;
  const auto [end, ec] = std::from_chars(spec.data(), spec.data() + spec.size(), index);
  if (ec == std::errc() && end == spec.data() + spec.size()) {
    if (index < all.size()) return all[index];
  } else {
    for (GLFWmonitor* m : all)
      if (spec == glfwGetMonitorName(m)) return m;
  }
  throw InputError("--monitor " + spec + ": no such monitor; monitors: " + monitor_list());
}

}  // namespace

std::vector<std::string> Window::required_instance_extensions() {
  uint32_t n = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&n);
  if (!names) throw RuntimeFailure("GLFW finds no Vulkan window support: " + glfw_error());
  return std::vector<std::string>(names, names + n);
}

Window::Window(const WindowOptions& o) {
  if (g_windows == 0 && !glfwInit())
    throw InputError("no display to open a window on (" + glfw_error() +
                     "): run hmdview in a desktop session, or under xvfb-run for a virtual one");
  ++g_windows;
  try {
    if (!glfwVulkanSupported()) throw RuntimeFailure("GLFW finds no Vulkan loader for windows: " + glfw_error());
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    GLFWmonitor* monitor = nullptr;
    Extent size = o.size;
    if (!o.monitor.empty()) {
      // Borderless fullscreen at the monitor's own mode: the headset panel as the desktop drives it.
      monitor = find_monitor(o.monitor);
      const GLFWvidmode* mode = glfwGetVideoMode(monitor);
      glfwWindowHint(GLFW_RED_BITS, mode->redBits);
      glfwWindowHint(GLFW_GREEN_BITS, mode->greenBits);
      glfwWindowHint(GLFW_BLUE_BITS, mode->blueBits);
      glfwWindowHint(GLFW_REFRESH_RATE, mode->refreshRate);
      size = {uint32_t(mode->width), uint32_t(mode->height)};
      fullscreen_ = true;
    } else if (size.width == 0) {
      // The panel's size, scaled down to fit the desktop of the primary monitor with a margin.
      size = o.panel.width ? o.panel : Extent{1280, 720};
      if (GLFWmonitor* primary = glfwGetPrimaryMonitor())
        if (const GLFWvidmode* mode = glfwGetVideoMode(primary)) {
          const double fit = std::min({1.0, 0.9 * mode->width / double(size.width), 0.9 * mode->height / double(size.height)});
          size = {uint32_t(std::max(1.0, std::floor(size.width * fit))), uint32_t(std::max(1.0, std::floor(size.height * fit)))};
        }
    }
    window_ = glfwCreateWindow(int(size.width), int(size.height), o.title.c_str(), monitor, nullptr);
    if (!window_) throw RuntimeFailure("the window could not be created: " + glfw_error());
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, on_key);
    glfwSetCursorPosCallback(window_, on_cursor);
    glfwSetMouseButtonCallback(window_, on_button);
  } catch (...) {
    if (--g_windows == 0) glfwTerminate();
    throw;
  }
}

Window::~Window() {
  if (window_) glfwDestroyWindow(window_);
  if (--g_windows == 0) glfwTerminate();
}

VkSurfaceKHR Window::create_surface(VkInstance instance) const {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VK_CHECK(glfwCreateWindowSurface(instance, window_, nullptr, &surface));
  return surface;
}

VkExtent2D Window::framebuffer() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {uint32_t(std::max(0, w)), uint32_t(std::max(0, h))};
}

bool Window::should_close() const { return glfwWindowShouldClose(window_); }

bool Window::minimised() const {
  const VkExtent2D f = framebuffer();
  return f.width == 0 || f.height == 0 || glfwGetWindowAttrib(window_, GLFW_ICONIFIED);
}

void Window::poll() { glfwPollEvents(); }

void Window::wait_while_minimised() {
  while (!should_close() && minimised()) glfwWaitEventsTimeout(0.1);
}

double Window::refresh_hz() const {
  GLFWmonitor* m = glfwGetWindowMonitor(window_);
  if (!m) m = glfwGetPrimaryMonitor();
  const GLFWvidmode* mode = m ? glfwGetVideoMode(m) : nullptr;
  return mode && mode->refreshRate > 0 ? mode->refreshRate : 60.0;
}

std::string Window::description() const {
  const VkExtent2D f = framebuffer();
  GLFWmonitor* m = glfwGetWindowMonitor(window_);
  return (fullscreen_ && m ? std::string("fullscreen on ") + glfwGetMonitorName(m) : std::string("a window")) + ", " +
         std::to_string(f.width) + "x" + std::to_string(f.height) + ", " + std::to_string(int(refresh_hz())) + " Hz";
}

void Window::on_key(GLFWwindow* w, int key, int, int action, int) {
  if (key == GLFW_KEY_ESCAPE && action == GLFW_PRESS) glfwSetWindowShouldClose(w, GLFW_TRUE);
}

void Window::on_button(GLFWwindow* w, int button, int action, int) {
  if (button != GLFW_MOUSE_BUTTON_LEFT) return;
  auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
  // The drag starts where the cursor was last seen (events arrive queued: the server's current position may be
  // where the drag already ended).
  self->dragging_ = action == GLFW_PRESS;
}

void Window::on_cursor(GLFWwindow* w, double x, double y) {
  auto* self = static_cast<Window*>(glfwGetWindowUserPointer(w));
  if (self->dragging_) {
    // Dragging right turns the head right (a negative yaw); dragging down looks down.
    self->yaw_deg_ -= 0.2 * (x - self->last_x_);
    self->pitch_deg_ = std::clamp(self->pitch_deg_ - 0.2 * (y - self->last_y_), -89.0, 89.0);
  }
  self->last_x_ = x, self->last_y_ = y;
}

}  // namespace vrg::hmdview
