// hmdview's window (docs/hmdview.md): GLFW with no client API and a Vulkan surface. Borderless fullscreen on a
// chosen monitor at its native mode (a headset panel in extended mode), or a normal window; Esc or closing quits;
// a mouse drag looks around (--mouse). Throws vrg::InputError when there is no display or no such monitor.
#pragma once

#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/format.hpp"

struct GLFWwindow;

namespace vrg::hmdview {

struct WindowOptions {
  std::string monitor;  // NAME or INDEX: fullscreen there; empty: a window
  Extent size{};        // the window's size; empty: `panel` scaled down to fit the desktop
  Extent panel{};       // the graph output's size
  std::string title = "hmdview";
};

class Window {
 public:
  explicit Window(const WindowOptions& options);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // Instance extensions the surface needs, and the surface itself (for gpu::ContextOptions).
  static std::vector<std::string> required_instance_extensions();
  VkSurfaceKHR create_surface(VkInstance instance) const;

  VkExtent2D framebuffer() const;  // pixels; 0 x 0 while minimised on some systems
  bool minimised() const;          // iconified, or an empty framebuffer
  bool should_close() const;
  void poll();
  void wait_while_minimised();  // blocks on events until the framebuffer is not empty (or the window closes)
  double refresh_hz() const;    // of the monitor it is on (60 when unknown)
  std::string description() const;

  // Mouse look: the yaw and pitch (degrees) a left-button drag has accumulated; 0.2 degree per pixel.
  double yaw_deg() const { return yaw_deg_; }
  double pitch_deg() const { return pitch_deg_; }

 private:
  static void on_key(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void on_cursor(GLFWwindow* w, double x, double y);
  static void on_button(GLFWwindow* w, int button, int action, int mods);
  GLFWwindow* window_ = nullptr;
  bool fullscreen_ = false;
  double last_x_ = 0, last_y_ = 0;
  bool dragging_ = false;
  double yaw_deg_ = 0, pitch_deg_ = 0;
};

}  // namespace vrg::hmdview
