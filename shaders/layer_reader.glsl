// What a compute pass needs to read a foveated layer set by tile lists (passes/foveated_raster/layer_tiles.hpp):
// the four layer images at bindings LAYER_BINDING to LAYER_BINDING + 3, finest first, with the load
// shaders/foveated_layers.glsl asks for; the push constants of passes/foveated_raster/layer_tiles.hpp's TiledPush;
// the tile lists at TILES_BINDING, when the includer defines it (a reader dispatched by a list of its own, such as
// the depth of field's, has none); then foveated_layers.glsl itself. The includer defines LAYER_BINDING and
// IN_FORMAT (the layers' format qualifier).
layout(set = 0, binding = LAYER_BINDING, IN_FORMAT) uniform readonly image2D layer0;
layout(set = 0, binding = LAYER_BINDING + 1, IN_FORMAT) uniform readonly image2D layer1;
layout(set = 0, binding = LAYER_BINDING + 2, IN_FORMAT) uniform readonly image2D layer2;
layout(set = 0, binding = LAYER_BINDING + 3, IN_FORMAT) uniform readonly image2D layer3;
vec4 layer_texel(int i, ivec2 p) {
  return i == 0 ? imageLoad(layer0, p) : i == 1 ? imageLoad(layer1, p) : i == 2 ? imageLoad(layer2, p) : imageLoad(layer3, p);
}
#include "layer_set.glsl"
layout(push_constant) uniform Push {
  LAYER_SET_MEMBERS
  uint tile_first;  // the list's first entry in `tiles`
  uint tile_count;
} pc;
#ifdef TILES_BINDING
#include "layer_tiles.glsl"
#endif
#include "foveated_layers.glsl"
