// Shared by the compute shaders. Images are storage images read with imageLoad (faster than texelFetch on
// lavapipe, docs/platform.md); reads need a format qualifier, writes do not (shaderStorageImageWriteWithoutFormat).

ivec2 clamp_to_image(ivec2 p, ivec2 size) { return clamp(p, ivec2(0), size - 1); }
