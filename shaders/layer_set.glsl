// The per-frame half of a foveated layer set (shaders/foveated_layers.glsl): members of the reading shader's
// push-constant block, as passes/foveated_raster/layer_input.hpp's LayerSetPush lays them out.
#define LAYER_SET_MEMBERS \
  ivec4 layer_rect[4]; /* finest first: the square in image pixels, x0, y0, x1, y1 (empty: x1 <= x0) */ \
  ivec2 layer_size[4]; /* the layer's render size this frame */
