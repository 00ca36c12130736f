#version 460
// distort `method: mesh` (as Cardboard does): a grid over each eye's half of the panel whose vertices carry, per
// color channel, where that panel point samples the rendered eye image (computed on the CPU from
// engine/optics/distortion, in eye pixels). The rasterizer interpolates them linearly across each triangle.
layout(location = 0) in vec2 in_panel_px;  // panel pixels, origin top-left
layout(location = 1) in vec2 in_red;
layout(location = 2) in vec2 in_green;
layout(location = 3) in vec2 in_blue;
layout(location = 0) noperspective out vec2 red;
layout(location = 1) noperspective out vec2 green;
layout(location = 2) noperspective out vec2 blue;
layout(push_constant) uniform Push { vec2 panel_px; int eye; } pc;

void main() {
  red = in_red;
  green = in_green;
  blue = in_blue;
  gl_Position = vec4(in_panel_px / pc.panel_px * 2.0 - 1.0, 0.0, 1.0);  // Vulkan clip y points down, like pixels
}
